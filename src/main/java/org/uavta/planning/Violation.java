package org.uavta.planning;

import java.util.Objects;

/**
 * One way a plan breaks its problem, as found by the {@link PlanValidator}.
 *
 * @param rule      which rule
 * @param vehicleId the vehicle concerned, or null
 * @param taskId    the task concerned, or null
 * @param message   what is wrong, with the numbers
 */
public record Violation(Rule rule, String vehicleId, String taskId, String message) {

    /** The rules a plan must keep. */
    public enum Rule {
        /** A vehicle or task the problem does not know. */
        UNKNOWN_ID,
        /** Elements of one vehicle overlap in time or are out of order. */
        OVERLAP,
        /** An element does not start where the previous one ended (or the first not at the start point). */
        DISCONTINUITY,
        /** A duration differs from distance / v_opt, the visit duration or the track duration. */
        DURATION,
        /** A vehicle acts before it is available. */
        BEFORE_AVAILABLE,
        /** A vehicle acts after its endurance runs out. */
        ENDURANCE,
        /** A task is not done, or done more than once, or both planned and reported unassigned. */
        COVERAGE,
        /** A vehicle does a task whose required payload it does not carry. */
        CAPABILITY,
        /** A flight flown in a direction it does not allow, or a task step not at the task's place. */
        DIRECTION,
        /** A task starts before its delay or ends after its deadline. */
        WINDOW,
        /** A track task given to a vehicle outside its speed range, or followed by another element. */
        TRACK,
        /** A move, task or wait enters restricted airspace (a no-fly zone grown by its clearance), or a move has no path around it. */
        AIRSPACE,
        /**
         * Strict (PDDL) mode only: an action of a vehicle starts less than epsilon after the end
         * of its previous one, which it depends on (PDDL 2.1; VAL rejects it).
         */
        EPSILON
    }

    public Violation {
        Objects.requireNonNull(rule, "rule");
        Objects.requireNonNull(message, "message");
    }

    @Override
    public String toString() {
        return rule + (vehicleId != null ? " [" + vehicleId + "]" : "") + (taskId != null ? " [" + taskId + "]" : "")
                + ": " + message;
    }
}
