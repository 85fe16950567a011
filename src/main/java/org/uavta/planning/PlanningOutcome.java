package org.uavta.planning;

import java.time.Duration;
import java.util.List;
import java.util.Objects;

/**
 * How a backend's run ended. Nothing is thrown at the caller: every way a planner can fail
 * is one of these records.
 */
public sealed interface PlanningOutcome permits PlanningOutcome.Solved, PlanningOutcome.Unsolvable,
        PlanningOutcome.TimedOut, PlanningOutcome.Crashed, PlanningOutcome.NotInstalled, PlanningOutcome.UnreadableOutput,
        PlanningOutcome.Refused {

    /** Which backend ran, e.g. {@code native}, {@code optic}. */
    String backend();

    /** Wall-clock time the run took. */
    Duration elapsed();

    /**
     * A plan was found.
     *
     * @param plan            the best plan
     * @param metric          its metric as the backend reports it (the plan's own cost for the native backend)
     * @param finished        whether the backend ended its search by itself (false: stopped at a limit)
     * @param firstPlanAfter  when the first plan was found
     * @param bestPlanAfter   when the returned plan was found
     * @param plansFound      how many improving plans were found
     * @param bestIteration   after how many iterations of the iterative search that found it the returned plan was
     *                        found, 0 for its first plan; -1 when the backend does not say
     */
    record Solved(String backend, Duration elapsed, Plan plan, double metric, boolean finished,
                  Duration firstPlanAfter, Duration bestPlanAfter, int plansFound, long bestIteration) implements PlanningOutcome {
        public Solved {
            Objects.requireNonNull(plan, "plan");
        }

        /** A plan from a backend that does not count iterations. */
        public Solved(String backend, Duration elapsed, Plan plan, double metric, boolean finished,
                      Duration firstPlanAfter, Duration bestPlanAfter, int plansFound) {
            this(backend, elapsed, plan, metric, finished, firstPlanAfter, bestPlanAfter, plansFound, -1);
        }
    }

    /** The backend established that no plan exists. */
    record Unsolvable(String backend, Duration elapsed, String reason) implements PlanningOutcome {
    }

    /** The limit came before any plan. */
    record TimedOut(String backend, Duration elapsed) implements PlanningOutcome {
    }

    /**
     * The planner process failed.
     *
     * @param exitStatus exit status (128 + N for signal N)
     * @param stderrTail the last lines it wrote
     */
    record Crashed(String backend, Duration elapsed, int exitStatus, List<String> stderrTail) implements PlanningOutcome {
        public Crashed {
            stderrTail = List.copyOf(stderrTail);
        }
    }

    /** The planner binary is not there. */
    record NotInstalled(String backend, Duration elapsed, String pathTried) implements PlanningOutcome {
    }

    /** The planner wrote something that cannot be read as its output. */
    record UnreadableOutput(String backend, Duration elapsed, String line, String why) implements PlanningOutcome {
    }

    /** The backend cannot take this problem, e.g. one too large for its input format; nothing was run. */
    record Refused(String backend, Duration elapsed, String reason) implements PlanningOutcome {
    }
}
