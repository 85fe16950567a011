package org.uavta.bench.peers;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.Objective;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.PlanValidator;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.Unassigned;

/** OR-Tools' modelling of the planning problem: each hard rule on an instance that needs it. */
class OrToolsBackendTest {

    private static final double INF = Double.POSITIVE_INFINITY;
    private static final ProblemVehicle SLOW = new ProblemVehicle("slow", Point.of(0, 0), 0, INF, 0, 7, 10);
    private static final ProblemVehicle FAST = new ProblemVehicle("fast", Point.of(2000, 0), 0, INF, 10, 30, 35);

    private static Plan solve(PlanningProblem p) {
        OrToolsBackend b = new OrToolsBackend();
        assertThat(b.canExpress(p)).isTrue();
        PlanningOutcome o = b.solve(p, new SolveLimits(Duration.ofMillis(300), Long.MAX_VALUE, Long.MAX_VALUE, 1, 1));
        assertThat(o).isInstanceOf(PlanningOutcome.Solved.class);
        Plan plan = ((PlanningOutcome.Solved) o).plan();
        assertThat(PlanValidator.validate(p, plan)).isEmpty();
        return plan;
    }

    private static List<String> taskOrder(Plan plan, String vehicle) {
        return plan.routes().getOrDefault(vehicle, List.of()).stream()
                .filter(e -> e instanceof PlanElement.TaskStep).map(e -> ((PlanElement.TaskStep) e).taskId()).toList();
    }

    @Test
    void aTrackTaskEndsTheRouteEvenWhenItIsNearest() {
        // the track's place is nearer the start than the visit's; only the slow UAV's speeds cover the target
        PlanningProblem p = PlanningProblem.builder("track", Timeline.SIMULATION).objective(Objective.THESIS)
                .vehicle(SLOW).vehicle(FAST)
                .task(ProblemTask.track("T", "M1", Point.of(5, 0), 0, 8))
                .task(ProblemTask.visit("V", "M2", Point.of(60, 0), 10))
                .build();
        assertThat(taskOrder(solve(p), "slow")).containsExactly("V", "T");
    }

    @Test
    void aFlightWithADeadlineGoesToTheSpeedThatMeetsItTheShortWayRound() {
        // 500 m take the slow UAV 71 s and the fast one 17 s; its start is 100 m from B and 600 m from A
        PlanningProblem p = PlanningProblem.builder("flight", Timeline.SIMULATION).objective(Objective.THESIS)
                .vehicle(SLOW).vehicle(FAST)
                .task(ProblemTask.flight("F", "M1", Point.of(2600, 0), Point.of(2100, 0)).asReversible().withWindow(0, 25))
                .task(ProblemTask.visit("V", "M2", Point.of(10, 0), 5))
                .build();
        Plan plan = solve(p);
        assertThat(taskOrder(plan, "fast")).containsExactly("F");
        PlanElement.TaskStep f = (PlanElement.TaskStep) plan.routes().get("fast").stream()
                .filter(e -> e instanceof PlanElement.TaskStep).findFirst().orElseThrow();
        assertThat(f.from()).isEqualTo(Point.of(2100, 0));
        assertThat(taskOrder(plan, "slow")).containsExactly("V");
    }

    @Test
    void underTurnAwareTravelAFixedWingMustTurnAroundForAVisitBehindIt() {
        // heading east at 30 m/s with a 50 m turn radius: the visit 100 m behind it is 3.3 s away in a
        // straight line, but the U-turn alone is 5.2 s: past its 5 s deadline
        ProblemVehicle wing = new ProblemVehicle("wing", Point.of(0, 0), 0, INF, 15, 30, 35, org.uavta.model.Payload.EMPTY, 50, 0);
        PlanningProblem.Builder b = PlanningProblem.builder("behind", Timeline.SIMULATION).objective(Objective.THESIS).vehicle(wing)
                .task(ProblemTask.visit("V", "M1", Point.of(-100, 0), 1).withWindow(0, 5))
                .task(ProblemTask.visit("W", "M1", Point.of(400, 0), 1));
        Plan straight = solve(b.build());
        assertThat(straight.unassigned()).isEmpty();
        Plan turning = solve(b.travel(org.uavta.planning.TravelModel.TURN_AWARE).build());
        assertThat(turning.unassigned()).extracting(Unassigned::taskId).containsExactly("V");
        assertThat(taskOrder(turning, "wing")).containsExactly("W");
    }

    @Test
    void aTaskNoVehicleCanReachInTimeIsReportedAndTheRestPlanned() {
        PlanningProblem p = PlanningProblem.builder("late", Timeline.SIMULATION).objective(Objective.THESIS)
                .vehicle(SLOW)
                .task(ProblemTask.visit("FAR", "M1", Point.of(5000, 0), 5).withWindow(0, 60))
                .task(ProblemTask.visit("NEAR", "M2", Point.of(10, 0), 5))
                // a window shorter than the visit, at the vehicle's start
                .task(ProblemTask.visit("SHORT", "M3", Point.of(0, 0), 5).withWindow(0, 3))
                .build();
        Plan plan = solve(p);
        assertThat(plan.unassigned()).extracting(Unassigned::taskId).containsExactlyInAnyOrder("FAR", "SHORT");
        assertThat(taskOrder(plan, "slow")).containsExactly("NEAR");
    }

    @Test
    void weightedCompletionIsNotExpressible() {
        PlanningProblem p = PlanningProblem.builder("wc", Timeline.SIMULATION).objective(Objective.WEIGHTED_COMPLETION)
                .vehicle(SLOW)
                .task(ProblemTask.visit("V", "M1", Point.of(10, 0), 5))
                .build();
        assertThat(new OrToolsBackend().canExpress(p)).isFalse();
    }

    @Test
    void payloadRequirementsKeepTasksOnTheVehiclesThatCarryWhatTheyNeed() {
        // the gas sensor is on the far, slow UAV; both visits need it although the fast one is next to them
        org.uavta.model.Payload gas = new org.uavta.model.Payload(List.of(org.uavta.model.PayloadSensor.of("gas")), java.util.Map.of());
        org.uavta.model.Requirement needsGas = new org.uavta.model.Requirement(java.util.Optional.of("gas"), java.util.Optional.empty(),
                java.util.OptionalDouble.empty(), java.util.Map.of());
        PlanningProblem p = PlanningProblem.builder("gas", Timeline.SIMULATION).objective(Objective.THESIS)
                .vehicle(new ProblemVehicle("slow", Point.of(0, 0), 0, INF, 0, 7, 10, gas)).vehicle(FAST)
                .task(ProblemTask.visit("G1", "ME", Point.of(1900, 0), 5).withRequirement(needsGas))
                .task(ProblemTask.visit("G2", "ME", Point.of(1950, 0), 5).withRequirement(needsGas))
                .task(ProblemTask.visit("V", "M", Point.of(2050, 0), 5))
                .build();
        Plan plan = solve(p);
        assertThat(taskOrder(plan, "slow")).containsExactlyInAnyOrder("G1", "G2");
        assertThat(plan.vehicleOf("V")).isPresent();
        Plan js = ((PlanningOutcome.Solved) new JspritBackend().solve(p, new SolveLimits(Duration.ofMillis(300), Long.MAX_VALUE,
                Long.MAX_VALUE, 1, 1))).plan();
        assertThat(PlanValidator.validate(p, js)).isEmpty();
        assertThat(js.vehicleOf("G1")).contains("slow");
        assertThat(js.vehicleOf("G2")).contains("slow");
    }
}
