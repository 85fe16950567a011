package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.record.RunEvent;
import org.uavta.record.RunRecord;
import org.uavta.model.AbsoluteTime;
import org.uavta.planning.PlanElement;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/**
 * The operator ends missions while the UAVs fly them: what is left of the mission is dropped
 * and in no later plan, the controller replans at once, and the other missions go on; a UAV
 * that tracked for an ended mission is free again.
 */
class OperatorEndsMissionsIT {

    @TempDir
    Path dir;

    private RunResult run(String json) throws Exception {
        Path f = dir.resolve("scenario.json");
        Files.writeString(f, json);
        RunResult r = ScenarioRuns.of(f).seed(1).iterations(800).run();
        RunAssert.assertThat(r).everyPlanIsValid();
        return r;
    }

    private static RunRecord.Replanning firstReplanningFrom(RunRecord r, AbsoluteTime t) {
        return r.replannings().stream().filter(rp -> !rp.requestedAt().isBefore(t)).findFirst()
                .orElseThrow(() -> new AssertionError("no replanning at or after " + t));
    }

    private static List<String> taskStepsOf(RunRecord.Replanning rp) {
        return rp.plan().orElseThrow().routes().values().stream().flatMap(List::stream)
                .filter(e -> e instanceof PlanElement.TaskStep).map(e -> ((PlanElement.TaskStep) e).taskId()).toList();
    }

    @Test
    void aMappingEndedHalfWayHasItsRestDroppedFromEveryLaterPlanAndTheMeasurementGoesOn() throws Exception {
        RunResult run = run("""
                {"name": "end-mapping", "spawnAt": 5000, "endAt": 400000,
                 "fleet": [{"id": "UAV_1", "type": "fast", "position": [500, -200]},
                           {"id": "UAV_2", "type": "normal", "position": [500, -280]},
                           {"id": "UAV_3", "type": "normal", "position": [500, -360]}],
                 "events": [{"at": 6000, "add": {"id": "M1", "type": "mapping", "area": [-450, -450, 250, 50], "rez": 0.2}},
                            {"at": 6000, "add": {"id": "ME1", "type": "measurement", "area": [300, 0, 500, 200], "spacing": 100,
                                                 "height": 100, "duration": 8}},
                            {"at": 75000, "end": "M1"}]}
                """);
        RunRecord r = run.record();
        AbsoluteTime end = AbsoluteTime.ofMillis(75_000);
        assertThat(r.events()).anyMatch(e -> e instanceof RunEvent.MissionEnded m && m.missionId().equals("M1")
                && m.at().equals(end) && !m.droppedTaskIds().isEmpty());
        List<RunRecord.TaskRecord> m1 = r.tasksOf("M1");
        assertThat(m1).anyMatch(t -> t.completedAt().isPresent()).anyMatch(t -> t.startedAt().isEmpty());
        assertThat(m1).allSatisfy(t -> assertThat(t.startedAt().filter(s -> s.isAfter(end))).as(t.taskId()).isEmpty());
        RunRecord.Replanning after = firstReplanningFrom(r, end);
        assertThat(after.reason()).contains("mission M1 ended");
        assertThat(after.problem().tasks()).map(ProblemTask::id).noneMatch(id -> id.startsWith("M1."));
        assertThat(taskStepsOf(after)).isNotEmpty();
        assertThat(r.replannings()).filteredOn(rp -> !rp.requestedAt().isBefore(end)).isNotEmpty()
                .allSatisfy(rp -> assertThat(taskStepsOf(rp)).as("plan %d", rp.generation()).noneMatch(id -> id.startsWith("M1.")));
        RunAssert.assertThat(run).mission("ME1").metItsGoal();
    }

    @Test
    void aUavThatTrackedForAnEndedMissionIsPlannedAgain() throws Exception {
        RunResult run = run("""
                {"name": "end-tracking", "spawnAt": 5000, "endAt": 200000,
                 "fleet": [{"id": "UAV_1", "type": "normal", "position": [-100, 100]},
                           {"id": "UAV_2", "type": "fast", "position": [100, 100]}],
                 "events": [{"at": 6000, "add": {"id": "T1", "type": "tracking", "target": [-50, 200], "vMin": 25, "vMax": 30,
                                                 "deadline": 40000}},
                            {"at": 50000, "add": {"id": "ME1", "type": "measurement", "area": [0, -300, 200, -100], "spacing": 100,
                                                  "height": 100, "duration": 8}},
                            {"at": 60000, "end": "T1"}]}
                """);
        RunRecord r = run.record();
        // only the fast UAV can follow a 25-30 m/s target
        assertThat(r.events()).anyMatch(e -> e instanceof RunEvent.TrackingStarted t && t.vehicleId().equals("UAV_2"));
        RunRecord.Replanning whileTracking = firstReplanningFrom(r, AbsoluteTime.ofMillis(50_000));
        assertThat(whileTracking.requestedAt().millis()).isLessThan(60_000);
        assertThat(whileTracking.problem().vehicles()).map(ProblemVehicle::id).doesNotContain("UAV_2");
        RunRecord.Replanning freed = firstReplanningFrom(r, AbsoluteTime.ofMillis(60_000));
        assertThat(freed.reason()).contains("mission T1 ended");
        assertThat(freed.problem().vehicles()).map(ProblemVehicle::id).contains("UAV_1", "UAV_2");
        assertThat(freed.problem().tasks()).map(ProblemTask::id).noneMatch(id -> id.startsWith("T1."));
        RunAssert.assertThat(run).mission("ME1").metItsGoal();
    }
}
