package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.uavta.TestScenarios;
import org.uavta.control.ControllerConfig;
import org.uavta.control.RunEvent;
import org.uavta.control.RunRecord;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.PlanTime;
import org.uavta.model.Point;
import org.uavta.planning.PlanJson;
import org.uavta.planning.PlanValidator;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.lns.NativeBackend;

/** The six experiments of the thesis (chapter 8) flown in the bundled simulator, virtual time, fixed seed. */
class ThesisScenariosIT {

    /** Simulator times may differ from the plan's by a step and the acceptance radius. */
    private static final double TOLERANCE_S = 0.5;

    static RunRecord run(String name, long seed) {
        Scenario s = TestScenarios.load(name);
        return ScenarioPlayer.play(s, ScenarioPlayer.Options.virtual(new NativeBackend(),
                ControllerConfig.thesis(SolveLimits.iterations(1500, seed))));
    }

    /** Every plan of the run passes the validator. */
    private static void everyPlanValid(RunRecord r) {
        assertThat(r.replannings()).isNotEmpty();
        for (RunRecord.Replanning rp : r.replannings()) {
            assertThat(rp.plan()).as("replanning %d found a plan", rp.generation()).isPresent();
            assertThat(PlanValidator.validate(rp.problem(), rp.plan().get())).as("replanning %d", rp.generation()).isEmpty();
        }
    }

    /** The window of each task in absolute time, from the last applied problem holding it. */
    private static Map<String, double[]> windows(RunRecord r) {
        Map<String, double[]> w = new HashMap<>();
        for (RunRecord.Replanning rp : r.replannings()) {
            if (!rp.applied()) {
                continue;
            }
            for (ProblemTask t : rp.problem().tasks()) {
                double early = rp.problem().timeline().toAbsolute(PlanTime.ofSeconds(Math.max(0, t.earliest()))).millis() / 1000.0;
                double late = t.hasDeadline() ? rp.problem().timeline().toAbsolute(PlanTime.ofSeconds(t.latest())).millis() / 1000.0
                        : Double.POSITIVE_INFINITY;
                w.put(t.id(), new double[]{early, late});
            }
        }
        return w;
    }

    /** Each completed task was done by the UAV the plan gave it, inside its window. */
    private static void flownAsPlanned(RunRecord r) {
        Map<String, double[]> w = windows(r);
        for (RunRecord.TaskRecord t : r.tasks().values()) {
            if (t.completedAt().isEmpty()) {
                continue;
            }
            assertThat(t.doneBy()).as("task %s", t.taskId()).isEqualTo(t.plannedFor());
            double[] win = w.get(t.taskId());
            assertThat(win).as("window of %s", t.taskId()).isNotNull();
            double start = t.startedAt().orElseThrow().millis() / 1000.0;
            double end = t.completedAt().orElseThrow().millis() / 1000.0;
            assertThat(start).as("start of %s", t.taskId()).isGreaterThanOrEqualTo(win[0] - TOLERANCE_S);
            assertThat(end).as("end of %s", t.taskId()).isLessThanOrEqualTo(win[1] + TOLERANCE_S);
        }
    }

    private static void allTasksDone(RunRecord r) {
        assertThat(r.tasks().values()).allSatisfy(t -> assertThat(t.completedAt()).as("task %s", t.taskId()).isPresent());
    }

    @ParameterizedTest
    @ValueSource(strings = {"mapping", "search", "measurement"})
    void everyTaskIsFlownAsPlanned(String name) {
        RunRecord r = run(name, 1);
        everyPlanValid(r);
        allTasksDone(r);
        flownAsPlanned(r);
    }

    @Test
    void searchFliesInFormation() {
        RunRecord r = run("search", 1);
        List<Long> starts = r.tasksOf("S1").stream().map(t -> t.startedAt().orElseThrow().millis()).toList();
        assertThat(starts).hasSize(4).allSatisfy(s -> assertThat(s).isBetween(70_000L, 70_000L + 500));
        assertThat(r.tasksOf("S1").stream().map(t -> t.doneBy().orElseThrow()).distinct()).hasSize(4);
    }

    @Test
    void trackingGivesT1ToUav2AndT2ToUav3WhoStayOnTarget() {
        RunRecord r = run("tracking", 1);
        everyPlanValid(r);
        allTasksDone(r);
        flownAsPlanned(r);
        assertThat(r.tasksOf("T1").get(0).doneBy()).contains("UAV_2");
        assertThat(r.tasksOf("T2").get(0).doneBy()).contains("UAV_3");
        assertStaysOnTarget(r, "T1", "UAV_2", Point.of(-50, 200), 40_000);
        assertStaysOnTarget(r, "T2", "UAV_3", Point.of(100, -100), 40_000);
    }

    private static void assertStaysOnTarget(RunRecord r, String mission, String uav, Point target, long deadline) {
        AbsoluteTime reached = r.tasksOf(mission).get(0).completedAt().orElseThrow();
        assertThat(reached.millis()).isLessThanOrEqualTo(deadline);
        assertThat(r.trajectories().get(uav).stream().filter(s -> s.at().isAfter(reached)))
                .isNotEmpty()
                .allSatisfy(s -> assertThat(s.point().distanceTo(target)).as("%s at %s", uav, s.at()).isLessThan(100));
        assertThat(r.events()).anyMatch(e -> e instanceof RunEvent.TrackingStarted t && t.vehicleId().equals(uav)
                && t.missionId().equals(mission));
    }

    @ParameterizedTest
    @ValueSource(strings = {"patrol", "replan"})
    void everyPatrolPeriodThatEndedIsFlown(String name) {
        RunRecord r = run(name, 1);
        everyPlanValid(r);
        flownAsPlanned(r);
        Map<String, double[]> w = windows(r);
        for (RunRecord.TaskRecord t : r.tasksOf("P1")) {
            double[] win = w.get(t.taskId());
            if (win != null && win[1] * 1000 <= r.end().millis()) {
                assertThat(t.completedAt()).as("segment %s of a period that ended at %.0f s", t.taskId(), win[1]).isPresent();
            }
        }
        assertThat(r.events()).noneMatch(e -> e instanceof RunEvent.TasksDropped);
    }

    @Test
    void replanGivesT1ToUav2AndLeavesThePatrolToUav1() {
        RunRecord r = run("replan", 1);
        assertThat(r.tasksOf("T1").get(0).doneBy()).contains("UAV_2");
        assertStaysOnTarget(r, "T1", "UAV_2", Point.of(300, -200), 100_000);
        AbsoluteTime tracked = r.tasksOf("T1").get(0).completedAt().orElseThrow();
        List<RunRecord.TaskRecord> later = r.tasksOf("P1").stream()
                .filter(t -> t.startedAt().filter(s -> s.isAfter(tracked)).isPresent()).toList();
        assertThat(later).isNotEmpty().allSatisfy(t -> assertThat(t.doneBy()).as(t.taskId()).contains("UAV_1"));
    }

    @Test
    void theSameSeedGivesTheSameRecordTwice() {
        for (String name : List.of("patrol", "replan")) {
            assertThat(fingerprint(run(name, 3))).as(name).isEqualTo(fingerprint(run(name, 3)));
        }
    }

    private static String fingerprint(RunRecord r) {
        return r.events().stream().map(Object::toString).collect(Collectors.joining("\n")) + "\n"
                + r.replannings().stream().map(rp -> rp.generation() + " " + rp.costInterrupting() + " " + rp.costNonInterrupting()
                + " " + rp.plan().map(PlanJson::write).orElse("-")).collect(Collectors.joining("\n")) + "\n"
                + r.trajectories().toString();
    }
}
