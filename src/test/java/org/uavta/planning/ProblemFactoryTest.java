package org.uavta.planning;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Map;
import java.util.Optional;

import org.junit.jupiter.api.Test;
import org.uavta.decompose.StandardDecomposer;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Area;
import org.uavta.model.Constants;
import org.uavta.model.MeasurementMission;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Sensor;
import org.uavta.model.TaskState;
import org.uavta.model.Timeline;
import org.uavta.model.TrackingMission;
import org.uavta.model.Vehicle;
import org.uavta.planning.lns.NativeBackend;

/** The estimation of a replanning (thesis 7.3) against a plan worked out by hand. */
class ProblemFactoryTest {

    private static final Sensor CAMERA = new Sensor(70, 70, 480, 640, 30);

    /** One UAV at 10 m/s and three 10 s visits at (100, 0), (200, 0), (300, 0), plan from 0 s. */
    private static OperationModel model() {
        OperationModel m = new OperationModel(Constants.DEFAULT, StandardDecomposer.standard());
        m.putVehicle(new Vehicle("V", Point.of(0, 0), 1000, 0, 10, 12, CAMERA));
        m.addMission(new MeasurementMission("ME", Area.rectangle(100, 0, 300, 1), 100, 50, 10));
        return m;
    }

    /** Move 10 s, visit 10 s, move 10 s, visit 10 s, move 10 s, visit 10 s: the visits run 10-20, 30-40, 50-60. */
    private static Plan handPlan() {
        Point a = Point.of(100, 0);
        Point b = Point.of(200, 0);
        Point c = Point.of(300, 0);
        return new Plan(Timeline.SIMULATION, Map.of("V", List.of(
                new PlanElement.Move(Point.of(0, 0), a, 0, 10), new PlanElement.TaskStep("ME.v1", a, a, 10, 10),
                new PlanElement.Move(a, b, 20, 10), new PlanElement.TaskStep("ME.v2", b, b, 30, 10),
                new PlanElement.Move(b, c, 40, 10), new PlanElement.TaskStep("ME.v3", c, c, 50, 10))), List.of());
    }

    @Test
    void aVisitExecutingAtTheOffsetGoesBackOrCountsAsDone() {
        OperationModel m = model();
        assertThat(m.tasks()).extracting(t -> t.id()).containsExactly("ME.v1", "ME.v2", "ME.v3");
        // the new plan starts at 35 s: v1 is done, v2 runs (30-40), v3 is ahead
        ProblemPair pair = ProblemFactory.build(m, Optional.of(handPlan()), AbsoluteTime.ofSeconds(35), Objective.THESIS,
                TravelModel.STRAIGHT_LINE, "t");
        assertThat(pair.doneByOffset()).containsExactly("ME.v1");
        assertThat(pair.executingAtOffset()).containsExactly(Map.entry("ME.v2", "V"));
        assertThat(pair.interrupting().tasks()).extracting(ProblemTask::id).containsExactly("ME.v2", "ME.v3");
        assertThat(pair.nonInterrupting().tasks()).extracting(ProblemTask::id).containsExactly("ME.v3");
        ProblemVehicle vi = pair.interrupting().vehicle("V").orElseThrow();
        assertThat(vi.start()).isEqualTo(Point.of(200, 0));
        assertThat(vi.availableFrom()).isZero();
        ProblemVehicle vn = pair.nonInterrupting().vehicle("V").orElseThrow();
        assertThat(vn.start()).isEqualTo(Point.of(200, 0));
        assertThat(vn.availableFrom()).isCloseTo(5.0, within(1e-9));
        // endurance 1000 s, 35 s ahead of now (0 s)
        assertThat(vn.enduranceEnd()).isCloseTo(965.0, within(1e-9));
        assertThat(pair.interrupting().timeline().offset()).isEqualTo(AbsoluteTime.ofSeconds(35));
        // the warm start: both problems carry the plan being flown, per vehicle in its order (a planner
        // skips what is no longer in the problem, here the done v1); without a plan, none
        assertThat(pair.interrupting().initialRoutes()).containsExactly(Map.entry("V", List.of("ME.v1", "ME.v2", "ME.v3")));
        assertThat(pair.nonInterrupting().initialRoutes()).isEqualTo(pair.interrupting().initialRoutes());
        assertThat(ProblemFactory.build(m, Optional.empty(), AbsoluteTime.ofSeconds(35), Objective.THESIS, TravelModel.STRAIGHT_LINE, "t")
                .interrupting().initialRoutes()).isEmpty();
    }

    @Test
    void aMoveAtTheOffsetIsInterruptedWhereTheVehicleWillBe() {
        ProblemPair pair = ProblemFactory.build(model(), Optional.of(handPlan()), AbsoluteTime.ofSeconds(25), Objective.THESIS,
                TravelModel.STRAIGHT_LINE, "t");
        assertThat(pair.identical()).isTrue();
        assertThat(pair.interrupting().vehicle("V").orElseThrow().start()).isEqualTo(Point.of(150, 0));
    }

    @Test
    void aVehicleTrackingForAMissionIsLeftOutUntilTheOperatorEndsIt() {
        OperationModel m = model();
        m.addMission(new TrackingMission("T", Point.of(0, 100), 5, 10, Optional.empty()));
        Plan plan = new Plan(Timeline.SIMULATION, Map.of("V", List.of(
                new PlanElement.Move(Point.of(0, 0), Point.of(0, 100), 0, 10),
                new PlanElement.TaskStep("T.track", Point.of(0, 100), Point.of(0, 100), 10, 0))), List.of());
        m.setState("T.track", TaskState.COMPLETED); // the controller's mark: the target is reached, tracking runs
        ProblemPair tracking = ProblemFactory.build(m, Optional.of(plan), AbsoluteTime.ofSeconds(20), Objective.THESIS,
                TravelModel.STRAIGHT_LINE, "t");
        assertThat(tracking.interrupting().vehicles()).isEmpty();
        m.removeMission("T");
        ProblemPair freed = ProblemFactory.build(m, Optional.of(plan), AbsoluteTime.ofSeconds(20), Objective.THESIS,
                TravelModel.STRAIGHT_LINE, "t");
        assertThat(freed.interrupting().vehicles()).extracting(ProblemVehicle::id).containsExactly("V");
        assertThat(freed.interrupting().vehicle("V").orElseThrow().start()).isEqualTo(Point.of(0, 100));
        assertThat(freed.interrupting().tasks()).extracting(ProblemTask::id).containsExactly("ME.v1", "ME.v2", "ME.v3");
    }

    @Test
    void thePlannerSolvesBothVariantsAndKeepsTheBetter() {
        OperationModel m = model();
        ProblemPair pair = ProblemFactory.build(m, Optional.of(handPlan()), AbsoluteTime.ofSeconds(35), Objective.THESIS,
                TravelModel.STRAIGHT_LINE, "t");
        try (Planner planner = new Planner(new NativeBackend())) {
            Planner.Result r = planner.plan(7, pair, SolveLimits.iterations(200, 1));
            Plan pi = TestProblems.solvedAndValid(pair.interrupting(), r.interrupting());
            Plan pn = TestProblems.solvedAndValid(pair.nonInterrupting(), r.nonInterrupting());
            // interrupting: redo v2 from (200, 0) at once (10 s) then move and visit v3 (20 s): 30 + 10 moves = 40
            assertThat(pi.thesisMetric()).isCloseTo(40.0, within(1e-6));
            // non-interrupting: free at 5 s at (200, 0), move 10 s, visit 10 s: 25 + 10 moves = 35
            assertThat(pn.thesisMetric()).isCloseTo(35.0, within(1e-6));
            assertThat(r.generation()).isEqualTo(7);
            assertThat(r.chosen()).contains(Variant.NON_INTERRUPTING);
            assertThat(r.plan()).contains(pn);
        }
    }

    @Test
    void anInterruptingPlanThatWouldLeaveOutAStartedTaskIsNeverKept() {
        ProblemPair pair = ProblemFactory.build(model(), Optional.of(handPlan()), AbsoluteTime.ofSeconds(35), Objective.THESIS,
                TravelModel.STRAIGHT_LINE, "t");
        Point b = Point.of(200, 0);
        Point c = Point.of(300, 0);
        // interrupting: v3 only, v2 (executing) left out, and cheaper than the non-interrupting plan
        Plan intr = new Plan(pair.interrupting().timeline(), Map.of("V", List.of(new PlanElement.Move(b, c, 0, 10),
                new PlanElement.TaskStep("ME.v3", c, c, 10, 10))),
                List.of(new Unassigned("ME.v2", Unassigned.Reason.WINDOW_UNREACHABLE, "by hand")));
        Plan non = new Plan(pair.nonInterrupting().timeline(), Map.of("V", List.of(new PlanElement.Wait(b, 0, 5),
                new PlanElement.Move(b, c, 5, 10), new PlanElement.TaskStep("ME.v3", c, c, 15, 10))), List.of());
        java.time.Duration z = java.time.Duration.ZERO;
        PlanningOutcome oi = new PlanningOutcome.Solved("hand", z, intr, 0, true, z, z, 1);
        PlanningOutcome on = new PlanningOutcome.Solved("hand", z, non, 0, true, z, z, 1);
        assertThat(intr.cost(pair.interrupting())).isLessThan(non.cost(pair.nonInterrupting()));
        assertThat(Planner.choose(pair, oi, on)).contains(Variant.NON_INTERRUPTING);
        // when it plans v2 again, the cheaper interrupting plan wins as before
        Plan again = new Plan(pair.interrupting().timeline(), Map.of("V", List.of(new PlanElement.TaskStep("ME.v2", b, b, 0, 10),
                new PlanElement.Move(b, c, 10, 10), new PlanElement.TaskStep("ME.v3", c, c, 20, 10))), List.of());
        Plan slow = new Plan(pair.nonInterrupting().timeline(), Map.of("V", List.of(new PlanElement.Wait(b, 0, 30),
                new PlanElement.Move(b, c, 30, 10), new PlanElement.TaskStep("ME.v3", c, c, 40, 10))), List.of());
        assertThat(Planner.choose(pair, new PlanningOutcome.Solved("hand", z, again, 0, true, z, z, 1),
                new PlanningOutcome.Solved("hand", z, slow, 0, true, z, z, 1))).contains(Variant.INTERRUPTING);
    }

    /**
     * With a stability term, the two plans of a replanning are compared as their searches
     * compared candidates: the objective plus the charge for each task moved off the vehicle of
     * the plan being flown.
     */
    @Test
    void theStabilityChargeWeighsTheChoiceBetweenTheTwoPlans() {
        OperationModel m = model();
        m.putVehicle(new Vehicle("W", Point.of(200, 50), 1000, 0, 10, 12, CAMERA));
        ProblemPair pair = ProblemFactory.build(m, Optional.of(handPlan()), AbsoluteTime.ofSeconds(35), Objective.THESIS,
                TravelModel.STRAIGHT_LINE, "t");
        Point b = Point.of(200, 0);
        Point c = Point.of(300, 0);
        double wToC = Point.of(200, 50).distanceTo(c) / 10;
        // interrupting: V redoes v2 (0-10), W flies to v3 and visits it: 21.18 + 11.18 moves = 32.36, v3 moved to W
        Plan intr = new Plan(pair.interrupting().timeline(), Map.of("V", List.of(new PlanElement.TaskStep("ME.v2", b, b, 0, 10)),
                "W", List.of(new PlanElement.Move(Point.of(200, 50), c, 0, wToC), new PlanElement.TaskStep("ME.v3", c, c, wToC, 10))),
                List.of());
        // non-interrupting: V ends v2 at 5 s, moves 10 s, visits v3 (15-25): 25 + 10 moves = 35, nothing moved
        Plan non = new Plan(pair.nonInterrupting().timeline(), Map.of("V", List.of(new PlanElement.Wait(b, 0, 5),
                new PlanElement.Move(b, c, 5, 10), new PlanElement.TaskStep("ME.v3", c, c, 15, 10))), List.of());
        java.time.Duration z = java.time.Duration.ZERO;
        PlanningOutcome oi = new PlanningOutcome.Solved("hand", z, intr, 0, true, z, z, 1);
        PlanningOutcome on = new PlanningOutcome.Solved("hand", z, non, 0, true, z, z, 1);
        assertThat(intr.cost(pair.interrupting())).isCloseTo(32.36, within(0.01));
        assertThat(Planner.choose(pair, oi, on)).contains(Variant.INTERRUPTING);
        ProblemPair light = ProblemFactory.withStability(pair, handPlan(), Stability.moves(1, 900));
        assertThat(light.interrupting().keepWith()).containsEntry("ME.v3", "V");
        assertThat(intr.stabilityCharge(light.interrupting())).isEqualTo(1.0);
        assertThat(non.stabilityCharge(light.nonInterrupting())).isZero();
        assertThat(Planner.choose(light, oi, on)).contains(Variant.INTERRUPTING);
        ProblemPair heavy = ProblemFactory.withStability(pair, handPlan(), Stability.moves(5, 900));
        assertThat(Planner.choose(heavy, oi, on)).contains(Variant.NON_INTERRUPTING);
        // a late start is charged too: the flown plan starts v3 15 s after the offset; at 30 s it is 15 s late, at 15 s not
        ProblemPair late = ProblemFactory.withStability(pair, handPlan(), Stability.NONE.withShift(3, 5).withHorizon(900));
        assertThat(late.nonInterrupting().keepStart()).containsEntry("ME.v3", 15.0);
        Plan slow = new Plan(pair.nonInterrupting().timeline(), Map.of("V", List.of(new PlanElement.Wait(b, 0, 20),
                new PlanElement.Move(b, c, 20, 10), new PlanElement.TaskStep("ME.v3", c, c, 30, 10))), List.of());
        assertThat(non.stabilityCharge(late.nonInterrupting())).isZero();
        assertThat(slow.stabilityCharge(late.nonInterrupting())).isEqualTo(3.0);
    }

    @Test
    void doneMissedDroppedAndClosedTasksNeverEnterAProblem() {
        OperationModel m = model();
        m.addMission(new TrackingMission("T", Point.of(0, 100), 5, 10, Optional.of(AbsoluteTime.ofSeconds(20))));
        m.addMission(new MeasurementMission("ME2", Area.rectangle(0, 500, 100, 501), 100, 50, 10));
        m.setState("ME.v1", TaskState.COMPLETED);
        m.dropTasks(List.of("ME.v2"));
        m.removeMission("ME2");
        assertThat(m.task("ME.v2").orElseThrow().state()).isEqualTo(TaskState.MISSED);
        assertThat(m.tasksOf("ME2")).extracting(t -> t.state()).containsOnly(TaskState.DROPPED);
        assertThat(m.wasEnded("ME2")).isTrue();
        // the tracking's window closes at 20 s: a plan from 30 s cannot hold it
        ProblemPair pair = ProblemFactory.build(m, Optional.empty(), AbsoluteTime.ofSeconds(30), Objective.THESIS,
                TravelModel.STRAIGHT_LINE, "t");
        assertThat(pair.interrupting().tasks()).extracting(ProblemTask::id).containsExactly("ME.v3");
        ProblemPair early = ProblemFactory.build(m, Optional.empty(), AbsoluteTime.ofSeconds(10), Objective.THESIS,
                TravelModel.STRAIGHT_LINE, "t");
        assertThat(early.interrupting().tasks()).extracting(ProblemTask::id).containsExactly("ME.v3", "T.track");
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> m.setState("ME.v2", TaskState.PENDING))
                .isInstanceOf(IllegalStateException.class).hasMessageContaining("ended already (MISSED)");
    }
}
