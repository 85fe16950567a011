package org.uavta.bench;

import java.util.List;
import java.util.Map;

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
    static PlanningOutcome solveOutsideZones(PlanningBackend peer, PlanningProblem given, SolveLimits limits) {
        // a peer's matrix is one for all vehicles: it routes in the widest clearance of the fleet, and its
        // sequences are timed again in each vehicle's own airspace (no later, no longer)
        PlanningProblem problem = given.withUniformAirspace();
        PlanningOutcome o = peer.solve(problem.withoutLeftOutByAirspace(), limits);
        if (o instanceof PlanningOutcome.Solved s && problem != given) {
            Plan timed = org.uavta.planning.Sequences.toPlan(given.withoutLeftOutByAirspace(), sequences(problem, s.plan()),
                    s.plan().unassigned());
            o = new PlanningOutcome.Solved(s.backend(), s.elapsed(), timed, timed.cost(given), s.finished(), s.firstPlanAfter(),
                    s.bestPlanAfter(), s.plansFound());
        }
        if (o instanceof PlanningOutcome.Solved s && !problem.leftOutByAirspace().isEmpty()) {
            Plan plan = s.plan().withUnassigned(problem.leftOutByAirspace());
            return new PlanningOutcome.Solved(s.backend(), s.elapsed(), plan, plan.cost(given), s.finished(), s.firstPlanAfter(),
                    s.bestPlanAfter(), s.plansFound());
        }
        return o;
    }

    /** The task order of each vehicle of a plan, each flight as flown (from its a or its b). */
    private static Map<String, List<org.uavta.planning.Sequences.Step>> sequences(PlanningProblem p, Plan plan) {
        Map<String, List<org.uavta.planning.Sequences.Step>> out = new java.util.LinkedHashMap<>();
        for (String v : plan.routes().keySet()) {
            List<org.uavta.planning.Sequences.Step> steps = new java.util.ArrayList<>();
            for (org.uavta.planning.PlanElement.TaskStep s : plan.taskSteps(v)) {
                boolean reversed = p.task(s.taskId()).map(t -> t.reversible() && s.from().distanceTo(t.a()) > s.from().distanceTo(t.b()))
                        .orElse(false);
                steps.add(new org.uavta.planning.Sequences.Step(s.taskId(), reversed));
            }
            out.put(v, steps);
        }
        return out;
    }
}
