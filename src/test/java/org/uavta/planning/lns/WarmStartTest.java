package org.uavta.planning.lns;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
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
        NativeBackend scratch = new NativeBackend(NativeOptions.FROM_SCRATCH, System::nanoTime);
        Plan cold = TestProblems.solvedAndValid(partial, scratch.solve(partial, SolveLimits.iterations(0, 9)));
        assertThat(routes(cold)).isEqualTo(routes(TestProblems.solvedAndValid(p, scratch.solve(p, SolveLimits.iterations(0, 9)))));
    }

    /**
     * The plan being flown gives A the visits v1 and v2; a new tracking T that only A is fast
     * enough for must begin by 12 s, and a track ends its vehicle's route: after v1 and v2 it is
     * too late. The warm start alone leaves T out; the first plan makes room on A: T there, v1 and
     * v2 to B, which is near them.
     */
    @Test
    void aTrackingTheWarmStartLeavesOutGetsTheVehicleItNeeds() {
        PlanningProblem p = PlanningProblem.builder("room", Timeline.SIMULATION)
                .vehicle(ProblemVehicle.builder("A", Point.of(0, 0)).speeds(5, 10, 20).build())
                .vehicle(ProblemVehicle.builder("B", Point.of(150, 0)).speeds(5, 10, 10).build())
                .task(ProblemTask.track("T", "T", Point.of(-100, 0), 12, 15).withWindow(0, 12))
                .task(ProblemTask.visit("v1", "V", Point.of(100, 0), 1).withWindow(0, 15))
                .task(ProblemTask.visit("v2", "V", Point.of(200, 0), 1).withWindow(0, 30))
                .initialRoutes(Map.of("A", List.of("v1", "v2")))
                .build();
        Plan first = TestProblems.solvedAndValid(p, WARM.solve(p, SolveLimits.iterations(0, 1)));
        assertThat(first.unassigned()).isEmpty();
        assertThat(routes(first)).containsEntry("A", List.of("T")).containsEntry("B", List.of("v1", "v2"));
        // where the warm start leaves no tracking out, no route is emptied: v1 stays on A (the idle B
        // takes A's tail, as on any first plan of a small instance)
        PlanningProblem onlyV = PlanningProblem.builder("kept", Timeline.SIMULATION)
                .vehicle(p.vehicles().get(0)).vehicle(p.vehicles().get(1))
                .task(p.tasks().get(1)).task(p.tasks().get(2))
                .initialRoutes(Map.of("A", List.of("v1", "v2"))).build();
        Plan kept = TestProblems.solvedAndValid(onlyV, WARM.solve(onlyV, SolveLimits.iterations(0, 1)));
        assertThat(routes(kept)).containsEntry("A", List.of("v1")).containsEntry("B", List.of("v2"));
    }

    /**
     * The plan being flown sends A (near the new tracking T) away east through v1 and v2, and B
     * from the east back west through v3 and v4. Inserted after the kept tasks, T goes to B,
     * whose route ends nearer it (makespan 125 s); the first plan gives T to A, which is next to
     * it, and A's visits to B, which passes them (70 s), as the thesis' planner does.
     */
    @Test
    void aNewTrackingGoesToTheVehicleThatMakesThePlanCheapestNotBehindTheKeptTasks() {
        PlanningProblem p = PlanningProblem.builder("closer", Timeline.SIMULATION)
                .vehicle(ProblemVehicle.builder("A", Point.of(0, 0)).speeds(5, 10, 20).build())
                .vehicle(ProblemVehicle.builder("B", Point.of(1000, 0)).speeds(5, 10, 20).build())
                .task(ProblemTask.track("T", "T", Point.of(-50, 0), 12, 15))
                .task(ProblemTask.visit("v1", "V", Point.of(300, 0), 1))
                .task(ProblemTask.visit("v2", "V", Point.of(600, 0), 1))
                .task(ProblemTask.visit("v3", "V", Point.of(700, 0), 1))
                .task(ProblemTask.visit("v4", "V", Point.of(400, 0), 1))
                .initialRoutes(Map.of("A", List.of("v1", "v2"), "B", List.of("v3", "v4")))
                .build();
        Plan first = TestProblems.solvedAndValid(p, WARM.solve(p, SolveLimits.iterations(0, 1)));
        assertThat(first.unassigned()).isEmpty();
        assertThat(routes(first)).containsEntry("A", List.of("T"));
        assertThat(routes(first).get("B")).containsExactlyInAnyOrder("v1", "v2", "v3", "v4");
        // from the plan being flown as it is (T behind B's kept tasks) it would cost more
        PlanningProblem behind = p.toBuilder().initialRoutes(Map.of("A", List.of("v1", "v2"), "B", List.of("v3", "v4", "T"))).build();
        Plan asFlown = TestProblems.solvedAndValid(behind, WARM.solve(behind, SolveLimits.iterations(0, 1)));
        assertThat(routes(asFlown).get("B")).endsWith("T");
        assertThat(first.cost(p)).isLessThan(asFlown.cost(behind) - 1.0);
    }
}
