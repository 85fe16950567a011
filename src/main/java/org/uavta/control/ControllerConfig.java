package org.uavta.control;

import java.util.Objects;

import org.uavta.planning.Objective;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.Stability;
import org.uavta.planning.TravelModel;

/**
 * How the controller replans.
 *
 * @param tRepSeconds       a new plan starts this long after its replanning starts (t_rep, 15 s in the thesis)
 * @param limits            limits of each planning
 * @param objective         objective of every problem
 * @param travel            travel model of every problem
 * @param waitForPlans      virtual time: the simulation waits at t_offset until the plan is there (reproducible);
 *                          false in real time, where a late plan starts from the vehicle's current position
 * @param trackingRadius    auto-tracking: random way-points within this many metres of the target
 * @param waitLoopSeconds   a vehicle without a plan holds in loops of this length
 * @param seed              seed of the controller's own random choices (auto-tracking way-points)
 * @param linkTimeoutSeconds a vehicle heard from before and then not for this long is taken as lost until it is heard again
 * @param stability         what each replanning does to keep the plan being flown ({@link Stability#NONE}: nothing)
 * @param commitSeconds     a task without a deadline must end at most this long after the end the first plan that
 *                          held it promised (its planned end, as a deadline of the later problems), so that no
 *                          replanning postpones it for ever; when no plan can keep a promise, the task is planned
 *                          without it and promised anew. {@code +inf}: no promises (the thesis' controller)
 */
public record ControllerConfig(double tRepSeconds, SolveLimits limits, Objective objective, TravelModel travel,
                               boolean waitForPlans, double trackingRadius, double waitLoopSeconds, long seed,
                               double linkTimeoutSeconds, Stability stability, double commitSeconds) {

    /** Default {@link #commitSeconds()}: two minutes past the first promise. */
    public static final double COMMIT_S = 120;

    /** A configuration that keeps nothing of the plan being flown, with the default promise. */
    public ControllerConfig(double tRepSeconds, SolveLimits limits, Objective objective, TravelModel travel,
                            boolean waitForPlans, double trackingRadius, double waitLoopSeconds, long seed, double linkTimeoutSeconds) {
        this(tRepSeconds, limits, objective, travel, waitForPlans, trackingRadius, waitLoopSeconds, seed, linkTimeoutSeconds,
                Stability.NONE, COMMIT_S);
    }

    /** The same with another t_rep and other planning limits. */
    public ControllerConfig with(double tRep, SolveLimits l) {
        return new ControllerConfig(tRep, l, objective, travel, waitForPlans, trackingRadius, waitLoopSeconds, seed, linkTimeoutSeconds,
                stability, commitSeconds);
    }

    /** The same keeping the plan being flown as {@code s} says. */
    public ControllerConfig withStability(Stability s) {
        return new ControllerConfig(tRepSeconds, limits, objective, travel, waitForPlans, trackingRadius, waitLoopSeconds, seed,
                linkTimeoutSeconds, s, commitSeconds);
    }

    /** The same with another promise ({@code +inf}: none). */
    public ControllerConfig withCommitment(double seconds) {
        return new ControllerConfig(tRepSeconds, limits, objective, travel, waitForPlans, trackingRadius, waitLoopSeconds, seed,
                linkTimeoutSeconds, stability, seconds);
    }

    /** Default {@link #linkTimeoutSeconds()}: 5 s, five missed telemetry messages at 1 Hz. */
    public static final double LINK_TIMEOUT_S = 5;

    /** A configuration with the default link timeout. */
    public ControllerConfig(double tRepSeconds, SolveLimits limits, Objective objective, TravelModel travel,
                            boolean waitForPlans, double trackingRadius, double waitLoopSeconds, long seed) {
        this(tRepSeconds, limits, objective, travel, waitForPlans, trackingRadius, waitLoopSeconds, seed, LINK_TIMEOUT_S);
    }

    public ControllerConfig {
        Objects.requireNonNull(limits, "limits");
        Objects.requireNonNull(objective, "objective");
        Objects.requireNonNull(travel, "travel");
        if (!(tRepSeconds >= 0) || !Double.isFinite(tRepSeconds)) {
            throw new IllegalArgumentException("tRepSeconds (" + tRepSeconds + ") must be >= 0");
        }
        Objects.requireNonNull(stability, "stability");
        if (!(commitSeconds >= 0)) {
            throw new IllegalArgumentException("commitSeconds (" + commitSeconds + ") must be >= 0 (+inf: no promises)");
        }
        if (!(linkTimeoutSeconds > 0) || !Double.isFinite(linkTimeoutSeconds)) {
            throw new IllegalArgumentException("linkTimeoutSeconds (" + linkTimeoutSeconds + ") must be > 0");
        }
        if (!(trackingRadius > 0) || !(waitLoopSeconds > 0)) {
            throw new IllegalArgumentException("trackingRadius (" + trackingRadius + ") and waitLoopSeconds ("
                    + waitLoopSeconds + ") must be > 0");
        }
    }

    /** The thesis' settings (t_rep 15 s) with these limits, waiting for plans in virtual time. */
    public static ControllerConfig thesis(SolveLimits limits) {
        return builder().limits(limits).build();
    }

    /** Default {@link #trackingRadius()}: way-points drawn within 40 m of a tracked target. */
    public static final double TRACKING_RADIUS_M = 40;

    /** Default {@link #waitLoopSeconds()}: a vehicle with nothing to do holds for 30 s at a time. */
    public static final double WAIT_LOOP_S = 30;

    /**
     * A builder: t_rep 15 s, the thesis' objective, straight lines, virtual time (waiting for
     * plans), the default tracking radius, hold, link timeout, promise and no stability term,
     * the seed of the limits; the limits must be given.
     */
    public static Builder builder() {
        return new Builder();
    }

    /** Builds a {@link ControllerConfig}; see {@link #builder()} for its defaults. */
    public static final class Builder {
        private double tRep = 15;
        private SolveLimits limits;
        private Objective objective = Objective.THESIS;
        private TravelModel travel = TravelModel.STRAIGHT_LINE;
        private boolean waitForPlans = true;
        private double trackingRadius = TRACKING_RADIUS_M;
        private double waitLoop = WAIT_LOOP_S;
        private Long seed;
        private double linkTimeout = LINK_TIMEOUT_S;
        private Stability stability = Stability.NONE;
        private double commit = COMMIT_S;

        private Builder() {
        }

        public Builder tRep(double seconds) {
            this.tRep = seconds;
            return this;
        }

        public Builder limits(SolveLimits l) {
            this.limits = Objects.requireNonNull(l, "limits");
            return this;
        }

        public Builder objective(Objective o) {
            this.objective = Objects.requireNonNull(o, "objective");
            return this;
        }

        public Builder travel(TravelModel t) {
            this.travel = Objects.requireNonNull(t, "travel");
            return this;
        }

        /** Virtual time (true: the simulation waits for each plan at its offset) or real time. */
        public Builder waitForPlans(boolean wait) {
            this.waitForPlans = wait;
            return this;
        }

        public Builder trackingRadius(double metres) {
            this.trackingRadius = metres;
            return this;
        }

        public Builder waitLoop(double seconds) {
            this.waitLoop = seconds;
            return this;
        }

        /** The seed of the controller's own draws (default: the limits'). */
        public Builder seed(long s) {
            this.seed = s;
            return this;
        }

        public Builder linkTimeout(double seconds) {
            this.linkTimeout = seconds;
            return this;
        }

        public Builder stability(Stability s) {
            this.stability = Objects.requireNonNull(s, "stability");
            return this;
        }

        /** The promise's slack, s ({@code +inf}: no promises). */
        public Builder commit(double seconds) {
            this.commit = seconds;
            return this;
        }

        /**
         * The configuration.
         *
         * @throws IllegalStateException    without limits
         * @throws IllegalArgumentException for a value out of its range
         */
        public ControllerConfig build() {
            if (limits == null) {
                throw new IllegalStateException("a controller configuration needs its planning limits");
            }
            return new ControllerConfig(tRep, limits, objective, travel, waitForPlans, trackingRadius, waitLoop,
                    seed == null ? limits.seed() : seed, linkTimeout, stability, commit);
        }
    }
}
