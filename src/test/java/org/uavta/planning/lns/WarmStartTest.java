package org.uavta.planning.lns;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TestProblems;

/** The embedded planner's warm start: it keeps the plan it is given where it still fits, and inserts the rest. */
class WarmStartTest {

    private static final NativeBackend WARM = new NativeBackend(NativeOptions.builder().warmStart(true).build(), System::nanoTime);

    private static Map<String, List<String>> routes(Plan p) {
        Map<String, List<String>> out = new LinkedHashMap<>();
        p.routes().keySet().forEach(v -> out.put(v, p.taskSteps(v).stream().map(PlanElement.TaskStep::taskId).toList()));
        return out;
    }

    @Test
    void withoutIterationsTheFirstPlanIsTheGivenOneAndNewTasksAreInserted() {
        PlanningProblem p = TestProblems.firstPlanning("measurement").interrupting();
        Plan given = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(500, 1)));
        // the same problem told to start from that plan, with no search: the same assignment and order
        PlanningProblem again = p.toBuilder().initialRoutes(routes(given)).build();
        Plan kept = TestProblems.solvedAndValid(again, WARM.solve(again, SolveLimits.iterations(0, 9)));
        assertThat(routes(kept)).isEqualTo(routes(given));
        // half of each route given: the other tasks are inserted, the given ones keep their vehicle
        Map<String, List<String>> half = new LinkedHashMap<>();
        routes(given).forEach((v, ts) -> half.put(v, ts.subList(0, ts.size() / 2)));
        PlanningProblem partial = p.toBuilder().initialRoutes(half).build();
        Plan grown = TestProblems.solvedAndValid(partial, WARM.solve(partial, SolveLimits.iterations(0, 9)));
        assertThat(grown.unassigned()).isEmpty();
        half.forEach((v, ts) -> ts.forEach(t -> assertThat(grown.vehicleOf(t)).as(t).contains(v)));
        // without the option the hint is ignored
        Plan cold = TestProblems.solvedAndValid(partial, new NativeBackend().solve(partial, SolveLimits.iterations(0, 9)));
        assertThat(routes(cold)).isEqualTo(routes(TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(0, 9)))));
    }
}
