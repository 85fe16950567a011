package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.TestScenarios;
import org.uavta.model.MappingMission;
import org.uavta.json.InputProblem;
import org.uavta.json.LoadResult;

class ScenarioLoaderTest {

    @TempDir
    Path dir;

    private Path write(String name, String json) throws IOException {
        Path p = dir.resolve(name);
        Files.writeString(p, json);
        return p;
    }

    private static List<String> problems(LoadResult<Scenario> r) {
        assertThat(r).isInstanceOf(LoadResult.Rejected.class);
        return ((LoadResult.Rejected<Scenario>) r).problems().stream().map(InputProblem::toString).toList();
    }

    @Test
    void allThesisScenariosLoad() {
        for (String name : List.of("mapping", "tracking", "search", "patrol", "measurement", "replan",
                "measurement-36", "measurement-49", "measurement-64", "measurement-81")) {
            Scenario s = TestScenarios.load(name);
            assertThat(s.name()).isEqualTo(name);
            assertThat(s.spawnAt().millis()).isEqualTo(5000);
            assertThat(s.events()).isNotEmpty().allMatch(e -> e.at().millis() >= 6000);
        }
        Scenario mapping = TestScenarios.load("mapping");
        assertThat(mapping.fleet()).extracting(FleetEntry::id).containsExactly("UAV_1", "UAV_2", "UAV_3");
        assertThat(mapping.fleet().get(0).vehicle().vOpt()).isEqualTo(30.0);
        assertThat(((ScenarioEvent.AddMission) mapping.events().get(0)).mission()).isInstanceOf(MappingMission.class);
    }

    /** A fleet file is an empty operation: the fleet and its world, no events; events in one are refused. */
    @Test
    void aFleetFileIsAnEmptyOperation() throws IOException {
        Scenario s = ((LoadResult.Loaded<Scenario>) ScenarioLoader.loadFleet(TestScenarios.root().resolve("config/fleet.json"))).value();
        assertThat(s.name()).isEqualTo("fleet");
        assertThat(s.fleet()).hasSize(4);
        assertThat(s.events()).isEmpty();
        assertThat(s.spawnAt().millis()).isZero();
        assertThat(s.origin()).isPresent();
        Path bad = write("with-events.json", """
                {"fleet": [{"id": "UAV_1", "type": "fast", "position": [0, 0]}], "events": []}
                """);
        assertThat(problems(ScenarioLoader.loadFleet(bad))).containsExactly(bad + ": $.events: a fleet file has no events (a scenario has: serve it as SCENARIO)");
        Path wrong = write("wrong.json", """
                {"fleet": [{"id": "UAV_1", "type": "jet", "position": [0, 0]}]}
                """);
        assertThat(problems(ScenarioLoader.loadFleet(wrong))).anyMatch(m -> m.startsWith(wrong + ": $.fleet[0].type: "));
    }

    /** A UAV type names the JSBSim aircraft that flies it: its fleet entries carry it; a hovering type or a bad name is refused. */
    @Test
    void aTypeNamesItsJsbsimAircraft() throws IOException {
        Scenario s = ((LoadResult.Loaded<Scenario>) ScenarioLoader.load(TestScenarios.root().resolve("scenarios/jsbsim/patrol.json")))
                .value();
        assertThat(s.fleet()).allSatisfy(f -> assertThat(f.jsbsim()).contains("c172x"));
        assertThat(TestScenarios.load("mapping").fleet()).allSatisfy(f -> assertThat(f.jsbsim()).isEmpty());
        Path bad = write("jsbsim-types.json", """
                {"name": "x", "spawnAt": 5000, "uavTypes": {"types": {
                   "quad": {"vMin": 0, "vOpt": 10, "vMax": 12, "endurance": 100, "jsbsim": "c172x",
                            "sensor": {"fovV": 70, "fovH": 70, "rV": 480, "rH": 640, "fps": 30}},
                   "odd": {"vMin": 20, "vOpt": 30, "vMax": 35, "endurance": 100, "jsbsim": "../etc/passwd",
                           "sensor": {"fovV": 70, "fovH": 70, "rV": 480, "rH": 640, "fps": 30}}}},
                 "fleet": [{"id": "UAV_1", "type": "quad", "position": [0, 0]}], "events": []}
                """);
        assertThat(problems(ScenarioLoader.load(bad)))
                .anyMatch(m -> m.equals(bad + ": $.uavTypes.types.quad.jsbsim: a type that hovers (vMin 0) is not flown by JSBSim:"
                        + " only fixed-wings are"))
                .anyMatch(m -> m.startsWith(bad + ": $.uavTypes.types.odd.jsbsim: value \"../etc/passwd\" is not the name of a JSBSim"));
    }

    /** A scenario's source holds its type file in place, and reads back to the same scenario with no file beside it. */
    @Test
    void uavTypesWrittenInPlaceReadLikeTheirFile() throws IOException {
        Scenario payload = TestScenarios.load("payload");
        com.fasterxml.jackson.databind.JsonNode source = payload.source().orElseThrow();
        assertThat(source.get("uavTypes").isObject()).isTrue();
        Scenario again = ((LoadResult.Loaded<Scenario>) ScenarioLoader.read("copy", source, null)).value();
        assertThat(again.fleet()).isEqualTo(payload.fleet());
        assertThat(again.events()).isEqualTo(payload.events());
        Path bad = write("bad-types.json", """
                {"name": "x", "spawnAt": 5000, "uavTypes": {"types": {"odd": {"vMin": 5, "vOpt": -1, "vMax": 10, "endurance": 100,
                 "sensor": {"kind": "camera"}}}},
                 "fleet": [{"id": "UAV_1", "type": "odd", "position": [0, 0]}], "events": []}
                """);
        assertThat(problems(ScenarioLoader.load(bad))).anyMatch(m -> m.startsWith(bad + ": $.uavTypes.types.odd.vOpt: "));
    }

    @Test
    void threeMistakesGiveThreeMessagesWithFilePathAndValue() throws IOException {
        Path p = write("x.json", """
                {"name": "x", "spawnAt": 5000,
                 "fleet": [{"id": "UAV_1", "type": "fast", "position": [0, 0]},
                           {"id": "UAV_2", "type": "normal", "position": [0, "north"]},
                           {"id": "UAV_3", "type": "fastest", "position": [10, 10]}],
                 "events": [{"at": 6000, "add": {"type": "mapping", "area": [0, 0, 100, 100], "rez": -0.2}}]}
                """);
        List<String> msgs = problems(ScenarioLoader.load(p));
        assertThat(msgs).containsExactlyInAnyOrder(
                p + ": $.fleet[1].position[1]: expected a number, got \"north\"",
                p + ": $.fleet[2].type: unknown UAV type \"fastest\" (known: slow, normal, fast)",
                p + ": $.events[0].add.rez: value -0.2 out of range: must be > 0");
    }

    @Test
    void unknownAndMissingFieldsAreNamed() throws IOException {
        Path p = write("y.json", """
                {"name": "y", "spawnAt": 5000, "colour": "red",
                 "fleet": [{"id": "UAV_1", "position": [0, 0]}],
                 "events": [{"at": 6000, "add": {"type": "tracking", "target": [1, 2], "vMin": 18, "vMax": 12}},
                            {"at": 7000, "end": "T9"}]}
                """);
        List<String> msgs = problems(ScenarioLoader.load(p));
        assertThat(msgs).hasSize(4);
        assertThat(msgs).anyMatch(m -> m.startsWith(p + ": $.colour: unknown field \"colour\""));
        assertThat(msgs).anyMatch(m -> m.equals(p + ": $.fleet[0].type: missing field \"type\""));
        assertThat(msgs).anyMatch(m -> m.startsWith(p + ": $.events[0].add: target speeds of mission T1"));
        assertThat(msgs).anyMatch(m -> m.equals(p + ": $.events[1].end: no mission \"T9\" is added before 7000 ms"));
    }

    @Test
    void malformedJsonGivesItsLineAndColumn() throws IOException {
        Path p = write("z.json", "{\"name\": \"z\",\n \"spawnAt\": 5000,,}");
        List<String> msgs = problems(ScenarioLoader.load(p));
        assertThat(msgs).hasSize(1);
        assertThat(msgs.get(0)).startsWith(p + ": $: not valid JSON (line 2, column");
    }

    @Test
    void anUnclosedArrayNamesWhereItOpensWithoutTheParsersInternals() throws IOException {
        Path p = write("u.json", "{\"name\": \"u\", \"fleet\": [");
        List<String> msgs = problems(ScenarioLoader.load(p));
        assertThat(msgs).hasSize(1);
        assertThat(msgs.get(0)).startsWith(p + ": $: not valid JSON (line 1, column ")
                .contains("expected close marker for Array (start marker at line: 1, column: 24)")
                .doesNotContain("Source");
    }

    @Test
    void aMissingFileIsAProblemNotAnException() {
        List<String> msgs = problems(ScenarioLoader.load(dir.resolve("nope.json")));
        assertThat(msgs).containsExactly(dir.resolve("nope.json") + ": $: no such file");
    }

    @Test
    void aSelfCrossingPolygonIsRejected() throws IOException {
        Path p = write("w.json", """
                {"name": "w", "spawnAt": 5000, "fleet": [{"id": "U", "type": "fast", "position": [0, 0]}],
                 "events": [{"at": 6000, "add": {"type": "measurement", "area": [[0,0],[100,100],[100,0],[0,100]],
                             "spacing": 10, "height": 50, "duration": 5}}]}
                """);
        List<String> msgs = problems(ScenarioLoader.load(p));
        assertThat(msgs).hasSize(1);
        assertThat(msgs.get(0)).startsWith(p + ": $.events[0].add.area: ");
    }

    @Test
    void aPolygonAreaAndAnInlineTypeFileAreAccepted() throws IOException {
        write("types.json", """
                {"types": {"quad": {"vMin": 0, "vOpt": 8, "vMax": 12, "endurance": 1200,
                  "sensor": {"fovV": 60, "fovH": 80, "rV": 1080, "rH": 1920, "fps": 25}}}}
                """);
        Path p = write("v.json", """
                {"name": "v", "spawnAt": 5000, "uavTypes": "types.json",
                 "fleet": [{"id": "Q1", "type": "quad", "position": [0, 0], "endurance": 600}],
                 "events": [{"at": 6000, "add": {"id": "A", "type": "mapping", "rez": 0.1,
                             "area": [[0,0],[400,0],[400,300],[200,500],[0,300]]}, "priority": 3}]}
                """);
        LoadResult<Scenario> r = ScenarioLoader.load(p);
        assertThat(r).isInstanceOf(LoadResult.Loaded.class);
        Scenario s = ((LoadResult.Loaded<Scenario>) r).value();
        assertThat(s.fleet().get(0).vehicle().tRem()).isEqualTo(600.0);
        assertThat(((ScenarioEvent.AddMission) s.events().get(0)).priority()).isEqualTo(3.0);
        assertThat(((ScenarioEvent.AddMission) s.events().get(0)).stability()).isEmpty();
    }

    /** A mission's own stability weight: read, and a negative one refused with its path and value. */
    @Test
    void aMissionsOwnStabilityWeightIsReadAndANegativeOneRefused() throws Exception {
        String fleet = "{\"name\": \"s\", \"spawnAt\": 0, \"fleet\": [{\"id\": \"U\", \"type\": \"fast\", \"position\": [0, 0]}],";
        Path ok = write("s.json", fleet + """
                 "events": [{"at": 1000, "add": {"id": "A", "type": "mapping", "rez": 0.2, "area": [0, 0, 200, 200]}, "stability": 5},
                            {"at": 1000, "add": {"id": "B", "type": "mapping", "rez": 0.2, "area": [300, 0, 500, 200]}}]}
                """);
        Scenario s = ScenarioLoader.load(ok).orElseThrow();
        assertThat(((ScenarioEvent.AddMission) s.events().get(0)).stability()).hasValue(5.0);
        assertThat(((ScenarioEvent.AddMission) s.events().get(1)).stability()).isEmpty();
        Path bad = write("b.json", fleet + """
                 "events": [{"at": 1000, "add": {"id": "A", "type": "mapping", "rez": 0.2, "area": [0, 0, 200, 200]}, "stability": -2}]}
                """);
        assertThat(problems(ScenarioLoader.load(bad))).containsExactly(bad + ": $.events[0].stability: value -2 out of range: must be >= 0");
    }

    @Test
    void payloadsAndRequirementsAreReadAndUnknownWordsAreErrorsWithTheirPath() throws IOException {
        Scenario pay = TestScenarios.load("payload");
        FleetEntry wing = pay.fleet().stream().filter(f -> f.id().equals("WING_1")).findFirst().orElseThrow();
        assertThat(wing.vehicle().payload().describe()).isEqualTo("camera visible 1920 px, camera ir 640 px; radioRangeM 5000");
        org.uavta.model.Mission s1 = pay.events().stream().filter(e -> e instanceof ScenarioEvent.AddMission a && a.mission().id().equals("S1"))
                .map(e -> ((ScenarioEvent.AddMission) e).mission()).findFirst().orElseThrow();
        assertThat(s1.requires().describe()).isEqualTo("camera ir");

        Path types = write("types.json", """
                {"types": {"q": {"vMin": 0, "vOpt": 10, "vMax": 12, "endurance": 900,
                                 "payload": {"sensors": [{"kind": "camera", "spectrum": "ir", "fovV": 40, "fovH": 50, "rV": 240, "rH": 320,
                                                          "fps": 9}, {"kind": "gas"}], "equipment": {"radioRangeM": 800}}}}}
                """);
        Path bad = write("bad.json", """
                {"name": "bad", "uavTypes": "types.json", "spawnAt": 0,
                 "fleet": [{"id": "U1", "type": "q", "position": [0, 0], "payload": {"sensors": [{"kind": "camera", "spectrum": "xray",
                            "fovV": 40, "fovH": 50, "rV": 240, "rH": 320, "fps": 9}]}}],
                 "events": [{"at": 0, "add": {"type": "measurement", "area": [0, 0, 50, 50], "spacing": 25, "height": 10, "duration": 2,
                                              "requires": {"sensor": "sonar"}}},
                            {"at": 0, "add": {"type": "patrol", "route": [[0, 0], [10, 0]], "height": 10, "period": 60,
                                              "requires": {"equipment": {"radioRangeM": "far", "laser": true}}}},
                            {"at": 0, "add": {"type": "search", "area": [0, 0, 50, 50], "rez": 0.1, "start": 1000,
                                              "requires": {"spectrum": "uvb"}}}]}
                """);
        assertThat(problems(ScenarioLoader.load(bad))).containsExactlyInAnyOrder(
                bad + ": $.fleet[0].payload.sensors[0].spectrum: unknown spectrum \"xray\" (known: visible, ir, nir, thermal, uv, multispectral)",
                bad + ": $.events[0].add.requires.sensor: unknown sensor kind \"sonar\" (the UAV types know: camera, gas)",
                bad + ": $.events[1].add.requires.equipment.radioRangeM: expected true or a least value, got \"far\"",
                bad + ": $.events[2].add.requires.spectrum: unknown spectrum \"uvb\" (known: visible, ir, nir, thermal, uv, multispectral)");
        Path unknownEquipment = write("eq.json", """
                {"name": "eq", "uavTypes": "types.json", "spawnAt": 0,
                 "fleet": [{"id": "U1", "type": "q", "position": [0, 0]}],
                 "events": [{"at": 0, "add": {"type": "patrol", "route": [[0, 0], [10, 0]], "height": 10, "period": 60,
                                              "requires": {"equipment": {"laser": true}}}}]}
                """);
        assertThat(problems(ScenarioLoader.load(unknownEquipment))).containsExactly(
                unknownEquipment + ": $.events[0].add.requires.equipment.laser: unknown equipment \"laser\" (the UAV types declare: radioRangeM)");
        // a requirement the fleet cannot meet is not an input error
        Path unmet = write("unmet.json", """
                {"name": "unmet", "uavTypes": "types.json", "spawnAt": 0,
                 "fleet": [{"id": "U1", "type": "q", "position": [0, 0]}],
                 "events": [{"at": 0, "add": {"type": "patrol", "route": [[0, 0], [10, 0]], "height": 10, "period": 60,
                                              "requires": {"equipment": {"radioRangeM": 5000}}}}]}
                """);
        assertThat(ScenarioLoader.load(unmet)).isInstanceOf(LoadResult.Loaded.class);
    }
}
