package org.uavta.sim;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.model.Vehicle;

/**
 * Fixed-wings flown by JSBSim (the open 6-DOF flight dynamics model of ArduPilot's and PX4's
 * simulation): one JSBSim model per vehicle, stepped by a Python program of this project
 * ({@code jsbsim_bridge.py}, run from the jar) through JSON lines on its standard streams. The
 * simulator's guidance commands each aircraft's course, airspeed and height; the aircraft's own
 * autopilot (heading, altitude and airspeed hold) flies them. Each vehicle's type names its
 * aircraft ({@code "jsbsim": "c172x"} in the UAV types).
 *
 * <p>The process gets an argument list, its standard error is drained into the log, every answer
 * has a deadline, and {@link #close} ends it and its descendants.
 */
public final class JsbsimDynamics implements FixedWingDynamics {

    private static final Logger LOG = LoggerFactory.getLogger(JsbsimDynamics.class);
    private static final ObjectMapper JSON = new ObjectMapper();
    private static final String BRIDGE = "/org/uavta/sim/jsbsim_bridge.py";
    private static final JsonNode EOF = JSON.createObjectNode().put("error", "the JSBSim process ended");

    private final Map<String, String> aircraft;
    private final Process process;
    private final OutputStream in;
    private final BlockingQueue<JsonNode> answers = new LinkedBlockingQueue<>();
    private final Duration deadline;
    private final Path script;
    private String version = "?";

    /** JSBSim cannot be started here: the message says why and what to do. */
    public static final class Unavailable extends Exception {
        public Unavailable(String message) {
            super(message);
        }
    }

    /**
     * Starts the JSBSim process.
     *
     * @param python   the Python interpreter that has the {@code jsbsim} package
     * @param aircraft the JSBSim aircraft of each vehicle it flies, by vehicle id
     * @param latitude where the local frame's origin lies, degrees
     * @param deadline how long an answer may take
     * @throws Unavailable if the interpreter cannot be run, has no {@code jsbsim}, or does not answer in time
     */
    public JsbsimDynamics(String python, Map<String, String> aircraft, double latitude, double longitude, Duration deadline)
            throws Unavailable {
        this.aircraft = Map.copyOf(aircraft);
        this.deadline = Objects.requireNonNull(deadline, "deadline");
        try {
            script = Files.createTempFile("uavta-jsbsim-", ".py");
            try (InputStream s = JsbsimDynamics.class.getResourceAsStream(BRIDGE)) {
                if (s == null) {
                    throw new IllegalStateException(BRIDGE + " is missing from the class path");
                }
                Files.write(script, s.readAllBytes());
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the JSBSim bridge to a temporary file", e);
        }
        try {
            process = new ProcessBuilder(List.of(python, script.toString())).start();
        } catch (IOException e) {
            deleteScript();
            throw new Unavailable("--sim jsbsim: cannot run the Python interpreter '" + python + "': " + e.getMessage()
                    + " (name one with --python or UAVTA_PYTHON; .ci/run installs one with jsbsim in .tools/venv)");
        }
        in = process.getOutputStream();
        drain(process.getErrorStream(), "jsbsim-stderr", line -> LOG.debug("jsbsim: {}", line));
        drain(process.getInputStream(), "jsbsim-stdout", line -> {
            try {
                answers.add(JSON.readTree(line));
            } catch (IOException e) {
                answers.add(JSON.createObjectNode().put("error", "not a JSON line from the JSBSim bridge: " + line));
            }
        });
        JsonNode ready = next();
        if (!ready.has("ready")) {
            close();
            throw new Unavailable("--sim jsbsim: " + ready.path("error").asText("no answer") + " (pip install jsbsim==1.3.3 into it,"
                    + " or run .ci/run, which installs it in .tools/venv)");
        }
        version = ready.path("ready").asText();
        LOG.info("JSBSim {} runs in {} ({})", version, python, process.pid());
        ask(JSON.createObjectNode().put("op", "origin").put("lat", latitude).put("lon", longitude));
    }

    /** What it flies, for the run's first lines: {@code JSBSim 1.3.3 flies UAV_1 (c172x), ...}. */
    @Override
    public String toString() {
        return "JSBSim " + version + " flies " + aircraft.entrySet().stream().sorted(Map.Entry.comparingByKey())
                .map(e -> e.getKey() + " (" + e.getValue() + ")").collect(java.util.stream.Collectors.joining(", "));
    }

    @Override
    public boolean flies(Vehicle v) {
        return !v.canHover() && aircraft.containsKey(v.id());
    }

    @Override
    public void start(Vehicle v, State s, double height) {
        ask(JSON.createObjectNode().put("op", "add").put("id", v.id()).put("aircraft", aircraft.get(v.id())).put("x", s.x())
                .put("y", s.y()).put("height", height).put("heading", s.heading()).put("speed", Math.max(s.speed(), v.vOpt())));
    }

    @Override
    public State step(String vehicleId, State s, double course, double speed, double height, double dt) {
        JsonNode a = ask(JSON.createObjectNode().put("op", "step").put("id", vehicleId).put("dt", dt).put("course", course)
                .put("speed", speed).put("height", height));
        return new State(a.path("x").asDouble(), a.path("y").asDouble(), a.path("heading").asDouble(), a.path("speed").asDouble());
    }

    /** The steady wind, in every aircraft's atmosphere (JSBSim's {@code atmosphere/wind-north-fps}, {@code -east-fps}). */
    @Override
    public void setWind(org.uavta.model.Wind wind) {
        ask(JSON.createObjectNode().put("op", "wind").put("east", wind.x()).put("north", wind.y()));
    }

    @Override
    public void stop(String vehicleId) {
        ask(JSON.createObjectNode().put("op", "remove").put("id", vehicleId));
    }

    private JsonNode ask(ObjectNode request) {
        try {
            in.write((JSON.writeValueAsString(request) + "\n").getBytes(StandardCharsets.UTF_8));
            in.flush();
        } catch (IOException e) {
            throw new IllegalStateException("the JSBSim process does not take requests: " + e.getMessage(), e);
        }
        JsonNode a = next();
        if (a.has("error")) {
            throw new IllegalStateException("JSBSim: " + a.path("error").asText() + " (request " + request + ")");
        }
        return a;
    }

    private JsonNode next() {
        try {
            JsonNode a = answers.poll(deadline.toMillis(), TimeUnit.MILLISECONDS);
            if (a == null) {
                throw new IllegalStateException("the JSBSim process gave no answer in " + deadline.toMillis() + " ms");
            }
            return a;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while waiting for JSBSim", e);
        }
    }

    private void drain(InputStream s, String name, java.util.function.Consumer<String> sink) {
        Thread t = new Thread(() -> {
            try (BufferedReader r = new BufferedReader(new InputStreamReader(s, StandardCharsets.UTF_8))) {
                for (String line; (line = r.readLine()) != null; ) {
                    sink.accept(line);
                }
            } catch (IOException e) {
                LOG.debug("{}: {}", name, e.toString());
            }
            if (name.endsWith("stdout")) {
                answers.add(EOF);
            }
        }, name);
        t.setDaemon(true);
        t.start();
    }

    /** Asks the process to quit, then ends it and its descendants if it has not after a second. */
    @Override
    public void close() {
        if (process.isAlive()) {
            try {
                in.write("{\"op\":\"quit\"}\n".getBytes(StandardCharsets.UTF_8));
                in.flush();
            } catch (IOException ignored) {
                // it is gone already
            }
            try {
                if (!process.waitFor(1, TimeUnit.SECONDS)) {
                    process.descendants().forEach(ProcessHandle::destroyForcibly);
                    process.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                process.descendants().forEach(ProcessHandle::destroyForcibly);
                process.destroyForcibly();
            }
        }
        deleteScript();
    }

    private void deleteScript() {
        try {
            Files.deleteIfExists(script);
        } catch (IOException e) {
            LOG.debug("cannot delete {}: {}", script, e.toString());
        }
    }
}
