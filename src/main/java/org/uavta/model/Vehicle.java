package org.uavta.model;

import java.util.Objects;

/**
 * A UAV as the planner sees it (thesis 3.1): {@code V = [x, y, t_rem, v_min, v_opt, v_max,
 * sensor]}, the sensor generalised to a payload (thesis 2.2). {@code vOpt} is the cruise speed used for planning.
 *
 * @param id       unique id, e.g. {@code UAV_1}
 * @param position current position in metres
 * @param tRem     remaining flight time (endurance) in seconds, &ge; 0
 * @param vMin     minimal speed in m/s (0 for a VTOL that can hover)
 * @param vOpt     optimal cruise speed in m/s, in [vMin, vMax], &gt; 0
 * @param vMax     maximal speed in m/s
 * @param payload  what it carries: sensors and equipment
 * @param turnRateDegPerS how fast a fixed-wing turns, degrees per second (its turn radius at v is v / rate);
 *                 a vehicle that can hover turns on the spot
 */
public record Vehicle(String id, Point position, double tRem, double vMin, double vOpt, double vMax, Payload payload,
                      double turnRateDegPerS) {

    /** The turn rate of a fixed-wing when its type does not say: the bundled simulator's. */
    public static final double DEFAULT_TURN_RATE = 60;

    /** A vehicle whose payload is one visible-light camera (the thesis' UAVs). */
    public Vehicle(String id, Point position, double tRem, double vMin, double vOpt, double vMax, Sensor camera) {
        this(id, position, tRem, vMin, vOpt, vMax, Payload.camera(Objects.requireNonNull(camera, "sensor of vehicle " + id)));
    }

    /** A vehicle with the default turn rate. */
    public Vehicle(String id, Point position, double tRem, double vMin, double vOpt, double vMax, Payload payload) {
        this(id, position, tRem, vMin, vOpt, vMax, payload, DEFAULT_TURN_RATE);
    }

    /**
     * The radius of the turns it is planned with, metres: at v_max, the widest of its speeds, so
     * that a planned curve can be flown at any speed it takes to keep its schedule; 0 for a
     * vehicle that can hover.
     */
    public double turnRadius() {
        return canHover() ? 0 : vMax / Math.toRadians(turnRateDegPerS);
    }

    public Vehicle {
        Objects.requireNonNull(id, "id");
        if (id.isBlank()) {
            throw new IllegalArgumentException("vehicle id must not be blank");
        }
        Objects.requireNonNull(position, "position of vehicle " + id);
        Objects.requireNonNull(payload, "payload of vehicle " + id);
        if (!(turnRateDegPerS > 0) || !Double.isFinite(turnRateDegPerS)) {
            throw new IllegalArgumentException("turnRateDegPerS (" + turnRateDegPerS + ") of vehicle " + id + " must be > 0");
        }
        if (!(tRem >= 0) || Double.isNaN(tRem)) {
            throw new IllegalArgumentException("tRem (" + tRem + ") of vehicle " + id + " must be >= 0");
        }
        if (!(vMin >= 0) || !Double.isFinite(vMin)) {
            throw new IllegalArgumentException("vMin (" + vMin + ") of vehicle " + id + " must be >= 0");
        }
        if (!(vMax >= 0) || !Double.isFinite(vMax)) {
            throw new IllegalArgumentException("vMax (" + vMax + ") of vehicle " + id + " must be >= 0");
        }
        if (!(vOpt > 0) || vOpt < vMin || vOpt > vMax) {
            throw new IllegalArgumentException("vOpt (" + vOpt + ") of vehicle " + id
                    + " must be positive and lie in [vMin " + vMin + ", vMax " + vMax + "]");
        }
    }

    /** Whether it can hover (a VTOL: minimal speed 0); a fixed-wing loiters in a circle instead. */
    public boolean canHover() {
        return vMin == 0.0;
    }

    /** The same vehicle at another position. */
    public Vehicle at(Point newPosition) {
        return new Vehicle(id, newPosition, tRem, vMin, vOpt, vMax, payload, turnRateDegPerS);
    }

    /** The same vehicle with another remaining flight time. */
    public Vehicle withRemaining(double newTRem) {
        return new Vehicle(id, position, newTRem, vMin, vOpt, vMax, payload, turnRateDegPerS);
    }

    /** The same vehicle with another payload. */
    public Vehicle withPayload(Payload p) {
        return new Vehicle(id, position, tRem, vMin, vOpt, vMax, p, turnRateDegPerS);
    }
}
