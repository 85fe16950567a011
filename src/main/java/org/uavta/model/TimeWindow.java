package org.uavta.model;

import java.util.Objects;

/**
 * When a task may be executed, in plan-relative time: it must start at or after
 * {@code delay} and end at or before {@code deadline} ({@link PlanTime#NEVER} for none).
 *
 * @param delay    earliest start
 * @param deadline latest end, or {@link PlanTime#NEVER}
 */
public record TimeWindow(PlanTime delay, PlanTime deadline) {

    /** No constraint at all. */
    public static final TimeWindow ALWAYS = new TimeWindow(PlanTime.ZERO, PlanTime.NEVER);

    public TimeWindow {
        Objects.requireNonNull(delay, "delay");
        Objects.requireNonNull(deadline, "deadline");
        if (!delay.isFinite()) {
            throw new IllegalArgumentException("delay must be finite, got " + delay);
        }
    }

    /**
     * A window in the thesis' convention: delay and deadline in seconds, deadline 0 meaning none.
     */
    public static TimeWindow thesis(double delay, double deadline) {
        return new TimeWindow(PlanTime.ofSeconds(delay), deadline == 0 ? PlanTime.NEVER : PlanTime.ofSeconds(deadline));
    }

    /** Whether a deadline is set. */
    public boolean hasDeadline() {
        return deadline.isFinite();
    }

    /** The same instants expressed on {@code to} instead of {@code from}. */
    public TimeWindow rebase(Timeline from, Timeline to) {
        return new TimeWindow(to.rebase(delay, from), to.rebase(deadline, from));
    }
}
