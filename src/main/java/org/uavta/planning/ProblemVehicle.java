package org.uavta.planning;

import java.util.Objects;

import org.uavta.model.Payload;
import org.uavta.model.Point;

/**
 * A vehicle as one planning problem sees it, in plan-relative seconds.
 *
 * @param id             vehicle id
 * @param start          where it is when it becomes available
 * @param availableFrom  when it may start its first action, &ge; 0
 * @param enduranceEnd   when its endurance runs out: every action must end by then
 *                       ({@code Double.POSITIVE_INFINITY} for none)
 * @param vMin           minimal speed, m/s
 * @param vOpt           cruise speed used for every duration, m/s
 * @param vMax           maximal speed, m/s
 * @param payload        what it carries (tasks may require some of it)
 * @param turnRadius     radius of the turns it flies, metres; 0 for a vehicle that can hover
 * @param startHeading   its heading at {@code start}, radians counter-clockwise from east; NaN for any
 * @param home           where it must be able to fly back to: with a home, its last task must end early
 *                       enough that the flight home (at v_opt, by the travel model) ends by
 *                       {@code enduranceEnd}; the flight home is not part of the plan or its cost
 *                       (a vehicle done with its tasks holds, available for new ones)
 */
public record ProblemVehicle(String id, Point start, double availableFrom, double enduranceEnd,
                             double vMin, double vOpt, double vMax, Payload payload, double turnRadius, double startHeading,
                             java.util.Optional<Point> home) {

    /** A vehicle without a home: its endurance bounds its last action only. */
    public ProblemVehicle(String id, Point start, double availableFrom, double enduranceEnd, double vMin, double vOpt, double vMax,
                          Payload payload, double turnRadius, double startHeading) {
        this(id, start, availableFrom, enduranceEnd, vMin, vOpt, vMax, payload, turnRadius, startHeading, java.util.Optional.empty());
    }

    /** The same vehicle with a home. */
    public ProblemVehicle withHome(Point h) {
        return new ProblemVehicle(id, start, availableFrom, enduranceEnd, vMin, vOpt, vMax, payload, turnRadius, startHeading,
                java.util.Optional.of(h));
    }

    /** A vehicle that carries nothing a task could require. */
    public ProblemVehicle(String id, Point start, double availableFrom, double enduranceEnd, double vMin, double vOpt, double vMax) {
        this(id, start, availableFrom, enduranceEnd, vMin, vOpt, vMax, Payload.EMPTY);
    }

    /** A vehicle that turns on the spot (no turn radius), its heading free. */
    public ProblemVehicle(String id, Point start, double availableFrom, double enduranceEnd, double vMin, double vOpt, double vMax,
                          Payload payload) {
        this(id, start, availableFrom, enduranceEnd, vMin, vOpt, vMax, payload, 0, Double.NaN);
    }

    public ProblemVehicle {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(payload, "payload of vehicle " + id);
        if (!(turnRadius >= 0) || !Double.isFinite(turnRadius)) {
            throw new IllegalArgumentException("turnRadius (" + turnRadius + ") of vehicle " + id + " must be >= 0");
        }
        Objects.requireNonNull(start, "start of vehicle " + id);
        Objects.requireNonNull(home, "home of vehicle " + id);
        if (!(availableFrom >= 0) || !Double.isFinite(availableFrom)) {
            throw new IllegalArgumentException("availableFrom (" + availableFrom + ") of vehicle " + id + " must be >= 0");
        }
        if (Double.isNaN(enduranceEnd)) {
            throw new IllegalArgumentException("enduranceEnd of vehicle " + id + " is NaN");
        }
        if (!(vOpt > 0) || vOpt < vMin || vOpt > vMax) {
            throw new IllegalArgumentException("vOpt (" + vOpt + ") of vehicle " + id + " must lie in [vMin " + vMin
                    + ", vMax " + vMax + "] and be > 0");
        }
    }

    /**
     * A builder of a vehicle at {@code start}: available at once, no endurance limit, carrying
     * nothing, hovering (no turn radius, any heading), without a home; its speeds must be given.
     */
    public static Builder builder(String id, Point start) {
        return new Builder(id, start);
    }

    /** Builds a {@link ProblemVehicle}; see {@link #builder} for its defaults. */
    public static final class Builder {
        private final String id;
        private final Point start;
        private double availableFrom;
        private double enduranceEnd = Double.POSITIVE_INFINITY;
        private double vMin = Double.NaN;
        private double vOpt = Double.NaN;
        private double vMax = Double.NaN;
        private Payload payload = Payload.EMPTY;
        private double turnRadius;
        private double startHeading = Double.NaN;
        private java.util.Optional<Point> home = java.util.Optional.empty();

        private Builder(String id, Point start) {
            this.id = id;
            this.start = start;
        }

        /** Its minimal, cruise and maximal speeds, m/s. */
        public Builder speeds(double min, double opt, double max) {
            this.vMin = min;
            this.vOpt = opt;
            this.vMax = max;
            return this;
        }

        public Builder availableFrom(double seconds) {
            this.availableFrom = seconds;
            return this;
        }

        public Builder enduranceEnd(double seconds) {
            this.enduranceEnd = seconds;
            return this;
        }

        public Builder payload(Payload p) {
            this.payload = p;
            return this;
        }

        /** A fixed-wing's turn radius, metres, and its heading at the start (NaN: any). */
        public Builder turns(double radius, double heading) {
            this.turnRadius = radius;
            this.startHeading = heading;
            return this;
        }

        public Builder home(java.util.Optional<Point> h) {
            this.home = Objects.requireNonNull(h, "home");
            return this;
        }

        /**
         * The vehicle.
         *
         * @throws IllegalArgumentException for a value out of its range (speeds not given among them)
         */
        public ProblemVehicle build() {
            return new ProblemVehicle(id, start, availableFrom, enduranceEnd, vMin, vOpt, vMax, payload, turnRadius, startHeading, home);
        }
    }
}
