package org.uavta.model;

/**
 * The camera-like sensor of a UAV (thesis 3.2), pointed at the ground with its vertical
 * direction along the flight direction and its horizontal direction across it.
 *
 * @param fovV vertical field of view (along the track) in degrees, in (0, 180)
 * @param fovH horizontal field of view (across the track) in degrees, in (0, 180)
 * @param rV   resolution along the track in pixels, &gt; 0
 * @param rH   resolution across the track in pixels, &gt; 0
 * @param fps  frames per second, &gt; 0
 */
public record Sensor(double fovV, double fovH, double rV, double rH, double fps) {

    public Sensor {
        checkFov("fovV", fovV);
        checkFov("fovH", fovH);
        checkPositive("rV", rV);
        checkPositive("rH", rH);
        checkPositive("fps", fps);
    }

    private static void checkFov(String name, double v) {
        if (!(v > 0 && v < 180)) {
            throw new IllegalArgumentException(name + " (" + v + ") must lie in (0, 180) degrees");
        }
    }

    private static void checkPositive(String name, double v) {
        if (!(v > 0) || !Double.isFinite(v)) {
            throw new IllegalArgumentException(name + " (" + v + ") must be a positive number");
        }
    }

    /** Swath width in metres for a required resolution: {@code rez * rH} (thesis 7.1.1). */
    public double swathWidth(double rez) {
        return rez * rH;
    }

    /** Flight height in metres at which the swath is {@code width} wide: {@code width / (2 tan(fovH / 2))}. */
    public double heightForSwath(double width) {
        return width / (2.0 * Math.tan(Math.toRadians(fovH) / 2.0));
    }
}
