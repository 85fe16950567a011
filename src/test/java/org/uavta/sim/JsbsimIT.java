package org.uavta.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.cli.Main;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;
import org.uavta.model.Sensor;
import org.uavta.model.Vehicle;
import org.uavta.testkit.SimulatorContract;

/**
 * JSBSim behind the bundled simulator: its c172x against the simulator contract, and
 * {@code uavta run --sim jsbsim} of scenarios/jsbsim/patrol.json end to end. Needs a Python with
 * the {@code jsbsim} package ({@code .tools/venv}, which .ci/run makes, or {@code UAVTA_PYTHON});
 * skipped without it.
 */
class JsbsimIT {

    /** The c172x of scenarios/jsbsim/uav-types.json: speeds and turn rate measured under the bridge's autopilot. */
    static final Vehicle C172X = new Vehicle("c172x", Point.of(0, 0), 7200, 30, 40, 45, org.uavta.model.Payload.camera(
            new Sensor(70, 70, 480, 640, 30)), 7.4);

    static String python;

    @TempDir
    Path dir;

    @BeforeAll
    static void needsJsbsim() throws Exception {
        python = org.uavta.TestPython.with("jsbsim").toString();
    }

    /** The bundled simulator's harness of the contract, its fixed-wings flown by a JSBSim process of their own (closed by the caller). */
    private static SimulatorContract.Harness harness(List<JsbsimDynamics> opened) {
        return FlightSimulatorContractTest.harness(() -> {
            try {
                JsbsimDynamics jsbsim = new JsbsimDynamics(python, Map.of(C172X.id(), "c172x"), 49.2, 16.6, Duration.ofSeconds(30));
                opened.add(jsbsim);
                return new FlightSimulator(FlightSimulator.Config.DEFAULT, AbsoluteTime.ZERO, jsbsim);
            } catch (JsbsimDynamics.Unavailable e) {
                throw new AssertionError(e.getMessage());
            }
        }, java.util.function.UnaryOperator.identity());
    }

    /**
     * The contract's checks with a c172x: its turns (170-350 m of radius) and its loiter (255 m
     * around the point, its turn at v_min) take the tolerance to 300 m and 2 s. Two checks do not
     * apply at the contract's scale, which is a small UAV's (points 150-300 m apart): "waits until
     * notBefore" and "stays after the last way-point" look for the vehicle within the tolerance of
     * the point it holds at, and a c172x arriving at 45 m/s overshoots it by up to two turn radii
     * before its orbit settles. Every other check holds; the test fails when that changes either way.
     */
    @Test
    void theC172xKeepsTheContractWithinItsTurns() {
        List<JsbsimDynamics> opened = new java.util.ArrayList<>();
        try {
            List<SimulatorContract.Failure> failures = SimulatorContract.check(() -> harness(opened), List.of(C172X),
                    new SimulatorContract.Tolerance(300, 2));
            assertThat(failures).as("the contract's checks with a c172x").extracting(SimulatorContract.Failure::check)
                    .containsExactlyInAnyOrder("waits until notBefore", "stays after the last way-point");
        } finally {
            opened.forEach(JsbsimDynamics::close);
        }
    }

    /**
     * {@code uavta run --sim jsbsim} of the JSBSim scenarios (patrol, mapping, airspace) end to
     * end: every task done, no zone entered, the report written, and the flights within a few
     * seconds of their plans (measured 2026-12-23: p90 0.9, 7.5 and 7.5 s; the bound is 10 s).
     */
    @org.junit.jupiter.params.ParameterizedTest
    @org.junit.jupiter.params.provider.CsvSource({"patrol, P1     patrol       12 / 12", "mapping, M1     mapping      80 / 80",
            "airspace, M1     mapping      80 / 80"})
    void theJsbsimScenariosAreFlownEndToEnd(String name, String done) throws Exception {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        Path run = dir.resolve(name);
        int code = Main.commandLine(new PrintWriter(out, true), new PrintWriter(err, true)).execute("run",
                "scenarios/jsbsim/" + name + ".json", "--sim", "jsbsim", "--python", python, "--out", run.toString(), "--iterations", "300");
        assertThat(code).as(out + "\n" + err).isZero();
        assertThat(out.toString()).contains("JSBSim 1.3.3 flies UAV_1 (c172x), UAV_2 (c172x)").contains(done);
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("all +\\d+ completions +median +(-?[\\d.]+) s +p90 +(-?[\\d.]+) s +max +"
                + "(-?[\\d.]+) s").matcher(out.toString());
        assertThat(m.find()).as(out.toString()).isTrue();
        assertThat(Double.parseDouble(m.group(2))).as("drift p90").isLessThanOrEqualTo(10.0);
        assertThat(run.resolve("report.html")).exists();
        assertThat(Files.readString(run.resolve("events.jsonl"))).doesNotContain("\"Incursion\"");
    }

    /**
     * The JSBSim patrol in a wind of 12 m/s from the north (30 % of the c172x-uav's v_opt): the
     * aircraft fly in JSBSim's atmosphere with that wind, crabbing on the plan's courses, and keep
     * to plans made for it (measured 2026-12-23: p90 0.7 s, max 0.9 s; the bound is 3 s).
     */
    @Test
    void theJsbsimPatrolIsFlownInWind() throws Exception {
        com.fasterxml.jackson.databind.node.ObjectNode sc = (com.fasterxml.jackson.databind.node.ObjectNode) new com.fasterxml.jackson
                .databind.ObjectMapper().readTree(Path.of("scenarios/jsbsim/patrol.json").toFile());
        sc.putObject("wind").put("speed", 12).put("from", 0);
        sc.put("uavTypes", Path.of("scenarios/jsbsim").toAbsolutePath().resolve(sc.path("uavTypes").asText("uav-types.json")).toString());
        Path file = dir.resolve("patrol-wind.json");
        Files.writeString(file, sc.toString());
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.commandLine(new PrintWriter(out, true), new PrintWriter(err, true)).execute("run", file.toString(), "--sim",
                "jsbsim", "--python", python, "--out", dir.resolve("wind").toString(), "--iterations", "300");
        assertThat(code).as(out + "\n" + err).isZero();
        assertThat(out.toString()).contains("P1     patrol       12 / 12");
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("all +\\d+ completions +median +(-?[\\d.]+) s +p90 +(-?[\\d.]+) s +max +"
                + "(-?[\\d.]+) s").matcher(out.toString());
        assertThat(m.find()).as(out.toString()).isTrue();
        assertThat(Double.parseDouble(m.group(2))).as("drift p90").isLessThanOrEqualTo(3.0);
        assertThat(Files.readString(dir.resolve("wind").resolve("events.jsonl"))).contains("\"WindChanged\"");
    }

    /** The console's live operation with JSBSim: in real time (50x) the aircraft fly at their airspeed and the patrol starts. */
    @Test
    void aLiveOperationFliesByJsbsim() throws Exception {
        org.uavta.scenario.Scenario s = ((org.uavta.json.LoadResult.Loaded<org.uavta.scenario.Scenario>) org.uavta.scenario.ScenarioLoader
                .load(Path.of("scenarios/jsbsim/patrol.json"))).value();
        try (JsbsimDynamics jsbsim = new JsbsimDynamics(python, Map.of("UAV_1", "c172x", "UAV_2", "c172x"), s.frame().latitude(),
                s.frame().longitude(), Duration.ofSeconds(30));
             org.uavta.serve.LiveOperation op = new org.uavta.serve.LiveOperation(org.uavta.operation.Operation.of(s)
                     .backend(new org.uavta.planning.lns.NativeBackend()).controller(org.uavta.control.ControllerConfig.builder()
                             .limits(org.uavta.planning.SolveLimits.iterations(300, 1)).build()).dynamics(jsbsim), 50)) {
            long until = System.nanoTime() + 30_000_000_000L;
            double[] seen = {0, 0};
            while (System.nanoTime() < until && !(seen[0] > 60 && seen[1] > 0)) {
                Thread.sleep(200);
                double[] now = op.call(w -> new double[]{w.sim().now().millis() / 1000.0, w.recorder().replanningCount()}).get();
                seen[0] = now[0];
                seen[1] = now[1];
            }
            assertThat(seen[0]).as("simulated seconds").isGreaterThan(60);
            assertThat(seen[1]).as("replannings").isPositive();
            double speed = op.call(w -> w.sim().speed("UAV_1")).get();
            assertThat(speed).as("UAV_1's speed over the ground").isBetween(25.0, 55.0);
        }
    }
}
