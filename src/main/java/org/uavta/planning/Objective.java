package org.uavta.planning;

/**
 * What a plan is judged by: a function of three aggregates of a plan, so that every backend
 * and the validator compute it the same way. Lower is better.
 */
public interface Objective {

    /** The thesis' metric {@code total-time + move-time} (7.2.3): makespan plus total move time. */
    Objective THESIS = new Objective() {
        @Override
        public String name() {
            return "makespan+move-time";
        }

        @Override
        public double cost(double makespan, double moveTime, double weightedCompletion) {
            return makespan + moveTime;
        }

        @Override
        public boolean usesCompletionTimes() {
            return false;
        }
    };

    /**
     * Weighted completion time: the sum over tasks of priority times end time, which the
     * thesis could not express in PDDL (7.2.3). Tracking and search (higher priority by
     * default) then start as soon as possible.
     */
    Objective WEIGHTED_COMPLETION = new Objective() {
        @Override
        public String name() {
            return "weighted-completion";
        }

        @Override
        public double cost(double makespan, double moveTime, double weightedCompletion) {
            return weightedCompletion;
        }

        @Override
        public boolean usesCompletionTimes() {
            return true;
        }
    };

    /** Short name, as printed and written to plan files. */
    String name();

    /**
     * The cost of a plan. It must not decrease when any of its arguments grows: the embedded
     * planner bounds candidates from below by it (a route's end and the move time only grow
     * where it prunes).
     *
     * @param makespan           end of the last task or move of any vehicle, seconds
     * @param moveTime           sum of the durations of all moves, seconds
     * @param weightedCompletion sum over planned tasks of priority times end time
     */
    double cost(double makespan, double moveTime, double weightedCompletion);

    /** Whether {@link #cost} reads {@code weightedCompletion} (searches skip computing it otherwise). */
    boolean usesCompletionTimes();

    /** The objective of that name. */
    static Objective named(String name) {
        if (THESIS.name().equals(name)) {
            return THESIS;
        }
        if (WEIGHTED_COMPLETION.name().equals(name)) {
            return WEIGHTED_COMPLETION;
        }
        throw new IllegalArgumentException("unknown objective \"" + name + "\" (known: " + THESIS.name() + ", "
                + WEIGHTED_COMPLETION.name() + ")");
    }
}
