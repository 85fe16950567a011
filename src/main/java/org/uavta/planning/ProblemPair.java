package org.uavta.planning;

import java.util.Map;
import java.util.Objects;
import java.util.Set;

/**
 * The two problems of one replanning (thesis 7.3.1) and what the estimation assumed.
 *
 * @param interrupting      executing tasks go back into the problem, their vehicles free at once
 * @param nonInterrupting   executing tasks count as done, their vehicles free when they end
 * @param doneByOffset      tasks the current plan completes before the new plan starts (in both)
 * @param executingAtOffset tasks being executed when the new plan starts, with their vehicle
 */
public record ProblemPair(PlanningProblem interrupting, PlanningProblem nonInterrupting, Set<String> doneByOffset,
                          Map<String, String> executingAtOffset) {

    public ProblemPair {
        Objects.requireNonNull(interrupting, "interrupting");
        Objects.requireNonNull(nonInterrupting, "nonInterrupting");
        doneByOffset = Set.copyOf(doneByOffset);
        executingAtOffset = Map.copyOf(executingAtOffset);
    }

    /** Whether the two problems are the same (nothing executes at the offset). */
    public boolean identical() {
        return executingAtOffset.isEmpty();
    }

    /** The problem of one variant. */
    public PlanningProblem get(Variant v) {
        return v == Variant.INTERRUPTING ? interrupting : nonInterrupting;
    }
}
