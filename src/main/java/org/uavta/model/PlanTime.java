package org.uavta.model;

/**
 * A point on a plan's own timeline, in seconds from the plan's start (thesis 7.3.2). Task
 * windows and plans are in plan-relative time; a {@link Timeline} converts to and from
 * {@link AbsoluteTime}. {@link #NEVER} (positive infinity) stands for "no deadline".
 *
 * @param seconds seconds from the start of the plan; may be negative (before the plan) or
 *                positive infinity
 */
public record PlanTime(double seconds) implements Comparable<PlanTime> {

    /** The start of the plan. */
    public static final PlanTime ZERO = new PlanTime(0.0);

    /** No time at all: used as the deadline of a task without one. */
    public static final PlanTime NEVER = new PlanTime(Double.POSITIVE_INFINITY);

    public PlanTime {
        if (Double.isNaN(seconds) || seconds == Double.NEGATIVE_INFINITY) {
            throw new IllegalArgumentException("plan time must be a number or +infinity, got " + seconds);
        }
    }

    /** Plan time from seconds. */
    public static PlanTime ofSeconds(double seconds) {
        return new PlanTime(seconds);
    }

    /** Whether this is a finite time (not {@link #NEVER}). */
    public boolean isFinite() {
        return Double.isFinite(seconds);
    }

    /** This time moved by {@code delta} seconds. */
    public PlanTime plus(double delta) {
        return new PlanTime(seconds + delta);
    }

    @Override
    public int compareTo(PlanTime o) {
        return Double.compare(seconds, o.seconds);
    }

    @Override
    public String toString() {
        return isFinite() ? String.format(java.util.Locale.ROOT, "%.3f s", seconds) : "never";
    }
}
