package org.uavta.planning;

/**
 * A planner: takes a {@link PlanningProblem} and returns a {@link PlanningOutcome}. It must
 * not throw for anything the planner does; it may be called from several threads at once
 * with different problems.
 */
public interface PlanningBackend {

    /** Short name, e.g. {@code native}, {@code optic}, {@code lpg}. */
    String name();

    /** Solves the problem within the limits; blocks until done. */
    PlanningOutcome solve(PlanningProblem problem, SolveLimits limits);
}
