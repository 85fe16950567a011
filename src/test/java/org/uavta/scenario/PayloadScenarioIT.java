package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.TestScenarios;
import org.uavta.record.RunRecord;
import org.uavta.record.TaskOutcome;
import org.uavta.model.Vehicle;
import org.uavta.report.RunSummary;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/** {@code scenarios/payload.json}: every mission flown only by UAVs that carry what it requires. */
class PayloadScenarioIT {

    @Test
    void eachMissionIsFlownOnlyByCapableUavs() {
        RunResult r = ScenarioRuns.of(TestScenarios.path("payload")).seed(1).iterations(1500).run();
        RunAssert.assertThat(r).everyPlanIsValid().booksAreStraight().neverInNoFlyZone().everyMissionMetItsGoal();
        Map<String, Vehicle> fleet = new java.util.HashMap<>();
        r.scenario().fleet().forEach(f -> fleet.put(f.id(), f.vehicle()));
        Map<String, org.uavta.model.Mission> missions = new java.util.HashMap<>();
        r.scenario().events().forEach(e -> {
            if (e instanceof ScenarioEvent.AddMission a) {
                missions.put(a.mission().id(), a.mission());
            }
        });
        int done = 0;
        for (RunRecord.TaskRecord t : r.record().tasks().values()) {
            if (t.doneBy().isPresent()) {
                done++;
                assertThat(missions.get(t.missionId()).requires().metBy(fleet.get(t.doneBy().get()).payload()))
                        .as("%s done by %s", t.taskId(), t.doneBy().get()).isTrue();
            }
        }
        assertThat(done).isGreaterThan(15);
        assertThat(r.record().tasksOf("ME1")).allSatisfy(t -> assertThat(t.doneBy()).contains("GAS_1"));
        assertThat(r.record().tasksOf("S1")).allSatisfy(t -> assertThat(t.doneBy().orElseThrow()).isIn("IR_1", "IR_2", "WING_1"));
        assertThat(r.record().tasksOf("M1")).allSatisfy(t -> assertThat(t.doneBy()).contains("WING_1"));
        RunSummary s = r.summary();
        assertThat(s.missions()).filteredOn(m -> m.id().equals("S1")).singleElement()
                .satisfies(m -> assertThat(m.requires()).isEqualTo("camera ir"));
        assertThat(s.vehicles()).filteredOn(v -> v.id().equals("GAS_1")).singleElement()
                .satisfies(v -> assertThat(v.payload()).isEqualTo("camera visible 640 px, gas; radioRangeM 800"));
    }

    @Test
    void aRequirementNoUavMeetsLeavesItsTasksOutAndTheSummaryNamesIt(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("unmet.json");
        Files.writeString(f, """
                {"name": "unmet", "uavTypes": "%s", "spawnAt": 0, "endAt": 120000,
                 "fleet": [{"id": "RGB_1", "type": "quad-rgb", "position": [0, 0]}],
                 "events": [{"at": 0, "add": {"id": "ME1", "type": "measurement", "area": [0, 0, 100, 100], "spacing": 50, "height": 20,
                                              "duration": 5, "requires": {"sensor": "gas"}}},
                            {"at": 0, "add": {"id": "ME2", "type": "measurement", "area": [0, 0, 100, 100], "spacing": 100, "height": 20,
                                              "duration": 5}}]}
                """.formatted(TestScenarios.path("payload-types").toString().replace("\\\\", "/")));
        RunResult r = ScenarioRuns.of(f).iterations(300).run();
        RunAssert.assertThat(r).everyPlanIsValid().booksAreStraight().neverInNoFlyZone();
        RunSummary.MissionLine me1 = r.summary().missions().get(0);
        assertThat(me1.ok()).isFalse();
        assertThat(me1.note()).contains("no UAV that carries gas could take them");
        assertThat(r.summary().tasks()).filteredOn(t -> t.missionId().equals("ME1"))
                .allSatisfy(t -> assertThat(t.reason()).contains("NO_CAPABLE_VEHICLE").contains("it requires gas; no vehicle carries it"))
                .allSatisfy(t -> assertThat(t.outcome()).isEqualTo(TaskOutcome.LEFT_OUT));
        assertThat(r.summary().missions().get(1).ok()).isTrue();
    }
}
