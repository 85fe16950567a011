package org.uavta.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.uavta.report.folder.ReportWriter;
import org.uavta.record.RunRecord;
import org.uavta.model.WayPoint;
import org.uavta.model.Point;
import org.uavta.scenario.ScenarioLoader;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/**
 * Every autopilot mission a run writes is read by pymavlink ({@code mavwp.MAVWPLoader}, installed
 * by {@code .ci/run} under {@code .tools/venv}) as the items this project meant, and each item
 * stands for the way-point it was made of: its place (back through the scenario's frame), its
 * altitude, its hold. The plan file holds the same items and the zones in force as its geofence.
 */
class AutopilotMissionIT {

    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    @ParameterizedTest
    @ValueSource(strings = {"airspace", "measurement", "patrol", "operation-12"})
    void pymavlinkReadsEveryMissionAsThePlanMadeIt(String name) throws Exception {
        Path python = python();
        RunResult r = ScenarioRuns.of(ScenarioLoader.load(Path.of("scenarios", name + ".json")).orElseThrow())
                .seed(7).iterations(100).until(java.time.Duration.ofSeconds(400)).run();
        assertThat(r.record().flightPlans()).isNotEmpty();
        List<Path> written = ReportWriter.writeMissions(dir, r.scenario(), r.record());
        List<String> files = new ArrayList<>();
        written.stream().filter(p -> p.toString().endsWith(".waypoints")).forEach(p -> files.add(p.toString()));
        JsonNode read = readWithPymavlink(python, files);
        int holds = 0;
        for (RunRecord.FlightPlan f : r.record().flightPlans()) {
            AutopilotMission m = AutopilotMission.of(r.scenario(), f).orElseThrow();
            Path wpl = dir.resolve("plan-" + f.generation() + "-" + f.vehicleId() + ".waypoints");
            JsonNode items = read.get(wpl.toString());
            assertThat(items).as(wpl.toString()).isNotNull();
            assertThat(items.size()).as(wpl + ": home and the items").isEqualTo(m.items().size() + 1);
            assertThat(items.get(0).get("frame").asInt()).isEqualTo(AutopilotMission.FRAME_GLOBAL);
            assertThat(items.get(1).get("current").asInt()).isEqualTo(1);
            JsonNode plan = JSON.readTree(Files.readString(dir.resolve("plan-" + f.generation() + "-" + f.vehicleId() + ".plan")));
            JsonNode planItems = plan.get("mission").get("items");
            assertThat(planItems.size()).isEqualTo(m.items().size());
            assertThat(plan.get("geoFence").get("polygons").size()).isEqualTo(AutopilotMission.zonesAt(r.scenario(), f.at()).size());
            int position = 0;
            for (int i = 0; i < m.items().size(); i++) {
                AutopilotMission.Item it = m.items().get(i);
                JsonNode got = items.get(i + 1);
                String where = wpl.getFileName() + " item " + (i + 1);
                assertThat(got.get("seq").asInt()).as(where).isEqualTo(i + 1);
                assertThat(got.get("command").asInt()).as(where).isEqualTo(it.command());
                assertThat(got.get("frame").asInt()).as(where).isEqualTo(it.frame());
                assertThat(planItems.get(i).get("command").asInt()).as(where).isEqualTo(it.command());
                for (int k = 0; k < 4; k++) {
                    assertThat(got.get("params").get(k).asDouble()).as(where + " param " + (k + 1)).isCloseTo(it.params()[k], within(1e-3));
                    assertThat(planItems.get(i).get("params").get(k).asDouble()).as(where).isCloseTo(it.params()[k], within(1e-9));
                }
                if (it.index() == AutopilotMission.FINAL_HOLD) {
                    assertThat(i).as(where + ": the hold after the last way-point comes last").isEqualTo(m.items().size() - 1);
                    assertThat(it.command()).isEqualTo(AutopilotMission.NAV_LOITER_UNLIM);
                    Point end = f.wayPoints().isEmpty() ? f.from() : f.wayPoints().get(f.wayPoints().size() - 1).point();
                    Point back = r.scenario().frame().toLocal(got.get("y").asDouble(), got.get("x").asDouble());
                    assertThat(back.distanceTo(end)).as(where).isLessThan(0.05);
                    continue;
                }
                if (!it.isPosition()) {
                    assertThat(it.command()).isEqualTo(AutopilotMission.DO_CHANGE_SPEED);
                    double v = got.get("params").get(1).asDouble();
                    var vehicle = r.scenario().fleet().stream().filter(e -> e.id().equals(f.vehicleId())).findFirst().orElseThrow().vehicle();
                    assertThat(v).as(where + ": a speed the vehicle flies").isBetween(vehicle.vMin() - 0.05, vehicle.vMax() + 0.05);
                    continue;
                }
                assertThat(it.index()).as(where + ": the way-points in order").isEqualTo(position);
                WayPoint wp = f.wayPoints().get(position++);
                Point back = r.scenario().frame().toLocal(got.get("y").asDouble(), got.get("x").asDouble());
                assertThat(back.distanceTo(wp.point())).as(where + ": back in the local frame").isLessThan(0.05);
                assertThat(got.get("z").asDouble()).as(where).isCloseTo(wp.height(), within(1e-3));
                if (wp.holdSeconds() > AutopilotMission.MIN_HOLD) {
                    holds++;
                    assertThat(it.params()[0]).as(where + ": a visit holds at least its measurement").isGreaterThanOrEqualTo(wp.holdSeconds() - 0.05);
                    assertThat(it.command()).isIn(AutopilotMission.NAV_WAYPOINT, AutopilotMission.NAV_LOITER_TIME);
                }
            }
            assertThat(position).as(wpl + ": every way-point").isEqualTo(f.wayPoints().size());
        }
        if (name.equals("measurement")) {
            assertThat(holds).as("the measurements' holds").isPositive();
        }
    }

    /** The virtual environment's Python with pymavlink ({@code .tools/venv}, or {@code UAVTA_PYTHON}); the test skips without it. */
    private static Path python() throws Exception {
        return org.uavta.TestPython.with("pymavlink.mavwp");
    }

    private JsonNode readWithPymavlink(Path python, List<String> files) throws Exception {
        List<String> cmd = new ArrayList<>(List.of(python.toString(), "src/test/python/read_missions.py"));
        cmd.addAll(files);
        Path out = dir.resolve("read.json");
        Path err = dir.resolve("read.err");
        Process p = new ProcessBuilder(cmd).redirectOutput(out.toFile()).redirectError(err.toFile()).start();
        if (!p.waitFor(120, TimeUnit.SECONDS)) {
            p.descendants().forEach(ProcessHandle::destroyForcibly);
            p.destroyForcibly();
            throw new AssertionError("pymavlink did not read the missions within 120 s");
        }
        assertThat(p.exitValue()).as(Files.readString(err, StandardCharsets.UTF_8)).isZero();
        return JSON.readTree(out.toFile());
    }
}
