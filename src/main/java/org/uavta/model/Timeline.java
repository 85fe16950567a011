package org.uavta.model;

/**
 * A plan-relative timeline, fixed by its simulation offset: {@code absolute = 1000 * relative
 * + offset} (thesis 7.3.2). It is the only way to turn one kind of time into the other.
 *
 * @param offset the absolute time at which plan time 0 lies
 */
public record Timeline(AbsoluteTime offset) {

    /** The timeline whose plan time 0 is the start of the simulation. */
    public static final Timeline SIMULATION = new Timeline(AbsoluteTime.ZERO);

    public Timeline {
        java.util.Objects.requireNonNull(offset, "offset");
    }

    /** The timeline whose plan time 0 lies at {@code offset}. */
    public static Timeline startingAt(AbsoluteTime offset) {
        return new Timeline(offset);
    }

    /**
     * Absolute time of a plan time on this timeline, rounded to the millisecond.
     *
     * @throws IllegalArgumentException for {@link PlanTime#NEVER}
     */
    public AbsoluteTime toAbsolute(PlanTime t) {
        if (!t.isFinite()) {
            throw new IllegalArgumentException("plan time " + t + " has no absolute time");
        }
        return new AbsoluteTime(Math.round(1000.0 * t.seconds()) + offset.millis());
    }

    /** Plan time on this timeline of an absolute time. */
    public PlanTime toPlan(AbsoluteTime t) {
        return new PlanTime((t.millis() - offset.millis()) / 1000.0);
    }

    /** The same instant as {@code t} of {@code from}, expressed on this timeline; NEVER stays NEVER. */
    public PlanTime rebase(PlanTime t, Timeline from) {
        if (!t.isFinite()) {
            return t;
        }
        return new PlanTime(t.seconds() + (from.offset.millis() - offset.millis()) / 1000.0);
    }
}
