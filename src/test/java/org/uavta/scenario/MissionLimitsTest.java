package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.uavta.decompose.StandardDecomposer;
import org.uavta.model.Area;
import org.uavta.model.Constants;
import org.uavta.model.MeasurementMission;
import org.uavta.model.MissionTooLargeException;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Sensor;
import org.uavta.model.Vehicle;
import org.uavta.json.InputProblem;
import org.uavta.json.LoadResult;

/**
 * Missions that would decompose into absurd numbers of tasks, or that lie outside the world,
 * are refused at load time with one line naming the file, the JSON path, the value and the
 * count, and by the library before anything is added. (The preemptive timeout only guards
 * against a hang: each case takes milliseconds.)
 */
class MissionLimitsTest {

    private static final Duration HANG = Duration.ofSeconds(20);

    @TempDir
    Path dir;

    private Path scenario(String world, String mission) throws IOException {
        Path p = dir.resolve("big.json");
        Files.writeString(p, """
                {"name": "big", "spawnAt": 5000, %s
                 "fleet": [{"id": "UAV_1", "type": "fast", "position": [0, 0]}],
                 "events": [{"at": 6000, "add": %s}]}
                """.formatted(world, mission));
        return p;
    }

    private static List<String> problems(LoadResult<Scenario> r) {
        assertThat(r).isInstanceOf(LoadResult.Rejected.class);
        return ((LoadResult.Rejected<Scenario>) r).problems().stream().map(InputProblem::toString).toList();
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "| {\"type\": \"measurement\", \"area\": [0, 0, 100, 100], \"spacing\": 0.001, \"height\": 50, \"duration\": 5}"
                + " | $.events[0].add.spacing | mission ME1 would make 10000000000 tasks (about 10000000000 grid points at spacing 0.001 m",
        "| {\"type\": \"measurement\", \"area\": [0, 0, 600, 600], \"spacing\": 2, \"height\": 50, \"duration\": 5}"
                + " | $.events[0].add.spacing | mission ME1 would make 5001 tasks (more than 5000 grid points at spacing 2.0 m)",
        "| {\"type\": \"mapping\", \"area\": [0, 0, 500, 500], \"rez\": 1e-9}"
                + " | $.events[0].add.rez | mission M1 would make ",
        "| {\"type\": \"search\", \"area\": [0, 0, 500, 500], \"rez\": 1e-9, \"start\": 7000}"
                + " | $.events[0].add.rez | mission S1 would make ",
        "| {\"type\": \"patrol\", \"route\": [[0, 0], [100, 0]], \"height\": 50, \"period\": 0.001}"
                + " | $.events[0].add.period | mission P1 would make 150000 tasks (1 segments in each of 150000 periods of 0.001 s",
        "\"world\": {\"xMin\": -1e6, \"xMax\": 1e6, \"yMin\": -1e6, \"yMax\": 1e6}, | {\"type\": \"mapping\","
                + " \"area\": [-1e6, -1e6, 1e6, 1e6], \"rez\": 0.2} | $.events[0].add.rez | mission M1 would make ",
    })
    void anAbsurdMissionIsRefusedAtLoadTimeWithItsPathValueAndCount(String world, String mission, String path, String message)
            throws IOException {
        Path p = scenario(world == null ? "" : world, mission);
        List<String> msgs = assertTimeoutPreemptively(HANG, () -> problems(ScenarioLoader.load(p)));
        assertThat(msgs).singleElement().asString().startsWith(p + ": " + path + ": " + message)
                .contains("are allowed per mission (constants.maxTasksPerMission)");
    }

    /** Too many events, zones or points: refused by the constants' limits before anything is built, with the count and the limit. */
    @Test
    void tooManyEventsZonesOrPointsAreRefusedByTheirLimit() throws IOException {
        Path events = dir.resolve("events.json");
        StringBuilder many = new StringBuilder();
        for (int i = 0; i < 11; i++) {
            many.append(i == 0 ? "" : ", ").append("{\"at\": ").append(6000 + i).append(", \"end\": \"M").append(i).append("\"}");
        }
        Files.writeString(events, """
                {"name": "many", "spawnAt": 5000, "constants": {"maxEvents": 10},
                 "fleet": [{"id": "UAV_1", "type": "fast", "position": [0, 0]}], "events": [%s]}
                """.formatted(many));
        assertThat(assertTimeoutPreemptively(HANG, () -> problems(ScenarioLoader.load(events)))).singleElement().asString()
                .isEqualTo(events + ": $.events: 11 events, more than the 10 a scenario may hold (constants.maxEvents)");
        Path zones = dir.resolve("zones.json");
        Files.writeString(zones, """
                {"name": "zones", "spawnAt": 5000, "constants": {"maxZones": 1},
                 "noFlyZones": [{"id": "Z1", "area": [100, 100, 110, 110]}],
                 "fleet": [{"id": "UAV_1", "type": "fast", "position": [0, 0]}],
                 "events": [{"at": 6000, "addZone": {"id": "Z2", "area": [200, 200, 210, 210]}}]}
                """);
        assertThat(problems(ScenarioLoader.load(zones))).singleElement().asString().isEqualTo(zones + ": $.noFlyZones: 2 no-fly zones"
                + " (declared and added), more than the 1 an operation may have (constants.maxZones)");
        Path points = scenario("\"constants\": {\"maxVertices\": 4},",
                "{\"type\": \"mapping\", \"area\": [[0, 0], [100, 0], [100, 100], [50, 150], [0, 100]], \"rez\": 0.2}");
        assertThat(problems(ScenarioLoader.load(points))).singleElement().asString().isEqualTo(points + ": $.events[0].add.area: 5 points,"
                + " more than the 4 a polygon or route may have (constants.maxVertices)");
        // by default: 100 zones, 10000 events, 100000 points
        assertThat(org.uavta.model.Constants.DEFAULT.maxZones()).isEqualTo(100);
        assertThat(org.uavta.model.Constants.DEFAULT.maxEvents()).isEqualTo(10_000);
        assertThat(org.uavta.model.Constants.DEFAULT.maxVertices()).isEqualTo(100_000);
    }

    /** The JSON reader's own limits are said in the project's words, not Jackson's. */
    @Test
    void theJsonReadersLimitsAreSaidInOurWords() throws IOException {
        Path deep = dir.resolve("deep.json");
        Files.writeString(deep, "[".repeat(2000) + "]".repeat(2000));
        assertThat(problems(ScenarioLoader.load(deep))).singleElement().asString()
                .isEqualTo(deep + ": $: not valid JSON: nested deeper than 1000 levels of arrays and objects"
                        + " (a limit of the JSON reader)");
        Path number = dir.resolve("number.json");
        Files.writeString(number, "{\"name\": " + "9".repeat(2000) + "}");
        assertThat(problems(ScenarioLoader.load(number))).singleElement().asString()
                .contains("a number of 2000 digits, more than the 1000 allowed (a limit of the JSON reader)");
    }

    @Test
    void aMissionOutsideTheWorldIsRefused() throws IOException {
        Path p = scenario("", "{\"type\": \"mapping\", \"area\": [0, 0, 2e7, 2e7], \"rez\": 0.2}");
        assertThat(problems(ScenarioLoader.load(p))).singleElement().asString()
                .isEqualTo(p + ": $.events[0].add: mission M1 has the point (20000000.0, 0.0), more than 1000 km from the origin of the local frame");
    }

    @Test
    void theLimitIsAConstantOfTheScenario() throws IOException {
        String mission = "{\"type\": \"measurement\", \"area\": [0, 0, 100, 100], \"spacing\": 10, \"height\": 50, \"duration\": 5}";
        assertThat(ScenarioLoader.load(scenario("", mission))).isInstanceOf(LoadResult.Loaded.class); // 121 points
        Path tight = scenario("\"constants\": {\"maxTasksPerMission\": 100},", mission);
        assertThat(problems(ScenarioLoader.load(tight))).singleElement().asString()
                .contains("$.events[0].add.spacing: mission ME1 would make 101 tasks").contains("at most 100 are allowed per mission");
        Path bad = scenario("\"constants\": {\"maxTasksPerMission\": 100, \"maxTasksPerOperation\": 50},", mission);
        assertThat(problems(ScenarioLoader.load(bad))).singleElement().asString()
                .contains("$.constants: maxTasksPerOperation (50) must be >= maxTasksPerMission (100)");
    }

    @Test
    void theLibraryRefusesBeforeAddingAnything() {
        OperationModel model = new OperationModel(new Constants(200, 150, 100, 140), StandardDecomposer.standard());
        model.putVehicle(new Vehicle("UAV_1", Point.of(0, 0), 15, 30, 35, 3600, new Sensor(70, 70, 480, 640, 30)));
        MeasurementMission small = new MeasurementMission("ME1", Area.rectangle(0, 0, 90, 90), 10, 50, 5); // 100 points
        assertThat(model.addMission(small)).hasSize(100);
        MeasurementMission fine = new MeasurementMission("ME2", Area.rectangle(0, 0, 1000, 1000), 0.01, 50, 5);
        assertThatThrownBy(() -> assertTimeoutPreemptively(HANG, () -> model.addMission(fine)))
                .isInstanceOf(MissionTooLargeException.class).hasMessageStartingWith("mission ME2 would make 10000000000 tasks");
        MeasurementMission more = new MeasurementMission("ME3", Area.rectangle(0, 0, 60, 60), 10, 50, 5); // 49 points
        assertThatThrownBy(() -> model.addMission(more)).isInstanceOf(MissionTooLargeException.class)
                .hasMessage("mission ME3 adds 49 tasks to the 100 open ones; at most 140 are allowed in an operation"
                        + " (constants.maxTasksPerOperation)");
        assertThat(model.missions()).hasSize(1);
        assertThat(model.tasks()).hasSize(100);
    }
}
