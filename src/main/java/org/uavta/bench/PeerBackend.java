package org.uavta.bench;

import org.uavta.planning.Plan;
import org.uavta.planning.PlanningBackend;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.SolveLimits;

/**
 * A third-party solver compared in {@code uavta bench} (jsprit, OR-Tools routing). They are
 * not dependencies of the library: they are built with the Maven profile {@code peers} and
 * found through {@link java.util.ServiceLoader}.
 */
public interface PeerBackend extends PlanningBackend {

    /** Whether the solver can express this problem (e.g. only visits, no flights or tracks). */
    boolean canExpress(PlanningProblem problem);

    /**
     * Solves a problem with restricted airspace on a peer: the tasks the airspace forbids
     * ({@link PlanningProblem#leftOutByAirspace()}) are left out before the peer sees the problem,
     * whose matrices then hold the lengths of the paths around the zones, and are added to its
     * plan's unassigned tasks.
     */
    static PlanningOutcome solveOutsideZones(PlanningBackend peer, PlanningProblem problem, SolveLimits limits) {
        PlanningOutcome o = peer.solve(problem.withoutLeftOutByAirspace(), limits);
        if (o instanceof PlanningOutcome.Solved s && !problem.leftOutByAirspace().isEmpty()) {
            Plan plan = s.plan().withUnassigned(problem.leftOutByAirspace());
            return new PlanningOutcome.Solved(s.backend(), s.elapsed(), plan, plan.cost(problem), s.finished(), s.firstPlanAfter(),
                    s.bestPlanAfter(), s.plansFound());
        }
        return o;
    }
}
