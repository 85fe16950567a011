package org.uavta.model;

/**
 * A point in the plane of the operation area, in metres.
 *
 * @param x east coordinate in metres
 * @param y north coordinate in metres
 */
public record Point(double x, double y) {

    public Point {
        if (!Double.isFinite(x) || !Double.isFinite(y)) {
            throw new IllegalArgumentException("point coordinates must be finite, got (" + x + ", " + y + ")");
        }
    }

    /** The point (x, y). */
    public static Point of(double x, double y) {
        return new Point(x, y);
    }

    /** Euclidean distance to {@code o} in metres. */
    public double distanceTo(Point o) {
        return Math.hypot(x - o.x, y - o.y);
    }

    /** The direction from here to {@code o}, radians counter-clockwise from east (x), in (-pi, pi]. */
    public double headingTo(Point o) {
        return Math.atan2(o.y - y, o.x - x);
    }

    @Override
    public String toString() {
        return String.format(java.util.Locale.ROOT, "(%.1f, %.1f)", x, y);
    }
}
