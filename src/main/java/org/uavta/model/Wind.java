package org.uavta.model;

/**
 * A steady wind over the whole operation area: the air mass moves at {@code speed} m/s,
 * coming from {@code fromDeg} degrees clockwise from north (the meteorological convention:
 * {@code 270} is a west wind, which blows toward the east), with gusts of standard deviation
 * {@code gust} m/s about it (the bundled simulator flies them; plans use the steady part).
 * In the local frame (x east, y north) the air moves by {@code (x(), y())} m/s.
 *
 * <p>An aircraft flying at airspeed {@code v} on a ground course {@code chi} (radians
 * counter-clockwise from east, as every heading of the project) crabs into the wind: it heads
 * {@link #heading(double, double)}, and makes {@link #groundSpeed(double, double)} over the
 * ground; where the crosswind is at least {@code v}, or the headwind leaves no way forward,
 * it cannot fly that course at all (NaN).
 */
public record Wind(double speed, double fromDeg, double gust) {

    /** Still air. */
    public static final Wind CALM = new Wind(0, 0, 0);

    public Wind {
        if (!(speed >= 0) || !Double.isFinite(speed)) {
            throw new IllegalArgumentException("wind speed must be >= 0 m/s, got " + speed);
        }
        if (!(fromDeg >= 0 && fromDeg < 360)) {
            throw new IllegalArgumentException("wind direction must be in [0, 360) degrees, got " + fromDeg);
        }
        if (!(gust >= 0) || !Double.isFinite(gust)) {
            throw new IllegalArgumentException("gust must be >= 0 m/s, got " + gust);
        }
    }

    /** A steady wind without gusts. */
    public static Wind of(double speed, double fromDeg) {
        return new Wind(speed, fromDeg, 0);
    }

    /** Whether the air is still (gusts aside): plans are those of still air. */
    public boolean isCalm() {
        return speed == 0;
    }

    /** East component of the air's motion, m/s. */
    public double x() {
        return -speed * Math.sin(Math.toRadians(fromDeg));
    }

    /** North component of the air's motion, m/s. */
    public double y() {
        return -speed * Math.cos(Math.toRadians(fromDeg));
    }

    /** The part of the wind across course {@code chi}, positive from the right (it pushes to the left). */
    private double cross(double chi) {
        return -x() * Math.sin(chi) + y() * Math.cos(chi);
    }

    /**
     * Speed over the ground on course {@code chi} at airspeed {@code v}, m/s; NaN where that
     * course cannot be flown (crosswind at least {@code v}, or no way forward against it).
     */
    public double groundSpeed(double v, double chi) {
        double c = cross(chi);
        if (c * c >= v * v) {
            return Double.NaN;
        }
        double g = x() * Math.cos(chi) + y() * Math.sin(chi) + Math.sqrt(v * v - c * c);
        return g > 1e-9 ? g : Double.NaN;
    }

    /** The heading that keeps an aircraft at airspeed {@code v} on ground course {@code chi} (its crab), radians. */
    public double heading(double v, double chi) {
        if (isCalm() || !(v > 0)) {
            return chi;
        }
        return chi - Math.asin(Math.max(-1, Math.min(1, cross(chi) / v)));
    }

    /** The airspeed that makes {@code g} m/s over the ground on course {@code chi}. */
    public double airspeedFor(double g, double chi) {
        return Math.hypot(g * Math.cos(chi) - x(), g * Math.sin(chi) - y());
    }

    @Override
    public String toString() {
        return isCalm() ? "calm" : String.format(java.util.Locale.ROOT, "%.1f m/s from %.0f deg%s", speed, fromDeg,
                gust > 0 ? String.format(java.util.Locale.ROOT, ", gusts %.1f m/s", gust) : "");
    }
}
