package org.uavta.serve;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Set;
import java.util.stream.Collectors;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.TestScenarios;
import org.uavta.control.ControllerConfig;
import org.uavta.record.Journal;
import org.uavta.model.Task;
import org.uavta.model.TaskState;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.lns.NativeBackend;
import org.uavta.operation.Restoration;

/**
 * The console's operation survives its restart: what the operator does in the browser is
 * journaled as scenario events, and an operation restored from the journal alone has it.
 */
class ConsoleJournalTest {

    static final HttpClient HTTP = HttpClient.newBuilder().connectTimeout(Duration.ofSeconds(5)).build();

    @TempDir
    Path dir;

    static ControllerConfig config() {
        return new ControllerConfig(5, SolveLimits.iterations(300, 1), org.uavta.planning.Objective.THESIS,
                org.uavta.planning.TravelModel.STRAIGHT_LINE, false, 40, 30, 1);
    }

    static int send(ConsoleServer s, String method, String path, String body) throws Exception {
        HttpRequest r = HttpRequest.newBuilder(URI.create("http://127.0.0.1:" + s.port() + path)).timeout(Duration.ofSeconds(15))
                .header("Authorization", "Bearer " + s.token()).header("Content-Type", "application/json")
                .method(method, body == null ? HttpRequest.BodyPublishers.noBody() : HttpRequest.BodyPublishers.ofString(body)).build();
        return HTTP.send(r, HttpResponse.BodyHandlers.ofString()).statusCode();
    }

    /** Waits (at most 60 s of wall time) until the operation's simulated time passes {@code ms}. */
    static void until(LiveOperation op, long ms) throws Exception {
        long deadline = System.nanoTime() + 60_000_000_000L;
        while (op.call(w -> w.sim().now().millis()).get() < ms) {
            assertThat(System.nanoTime()).as("simulated time %d ms reached within 60 s", ms).isLessThan(deadline);
            Thread.sleep(20);
        }
    }

    /** An empty operation of a fleet file (what serve --fleet flies): missions come only from the operator, and are planned. */
    @Test
    void anEmptyOperationOfAFleetTakesTheOperatorsMissions() throws Exception {
        var fleet = ((org.uavta.json.LoadResult.Loaded<org.uavta.scenario.Scenario>) org.uavta.scenario.ScenarioLoader
                .loadFleet(TestScenarios.root().resolve("config/fleet.json"))).value();
        try (LiveOperation op = new LiveOperation(fleet, new NativeBackend(), config(), 20);
             ConsoleServer server = new ConsoleServer(op, "127.0.0.1", 0, null, null)) {
            until(op, 1_000);
            assertThat(op.call(w -> w.model().missions().isEmpty()).get()).isTrue();
            assertThat(send(server, "POST", "/api/missions", "{\"type\": \"mapping\", \"area\": [-400, 100, -100, 300], \"rez\": 0.2}"))
                    .isEqualTo(201);
            // planned: on a loaded machine the planning may take longer than the simulated seconds allow
            long deadline = System.nanoTime() + 60_000_000_000L;
            while (!op.call(w -> w.controller().currentPlan().isPresent()).get()) {
                assertThat(System.nanoTime()).as("a plan for the operator's mission within 60 s").isLessThan(deadline);
                Thread.sleep(20);
            }
        }
    }

    @Test
    void aMissionBeforeTheFleetSpawnsIsRefused() throws Exception {
        // a hundredth of real time: the fleet spawns at 5 s, 500 s of wall time away
        try (LiveOperation op = new LiveOperation(TestScenarios.load("replan"), new NativeBackend(), config(), 0.01);
             ConsoleServer server = new ConsoleServer(op, "127.0.0.1", 0, null)) {
            assertThat(send(server, "POST", "/api/missions", "{\"type\": \"mapping\", \"area\": [-400, 100, -100, 300], \"rez\": 0.2}"))
                    .isEqualTo(400);
        }
    }

    @Test
    void theOperatorsCommandsAreJournaledAndARestartFromTheJournalAloneHasThem() throws Exception {
        Path j = dir.resolve("console.jsonl");
        LiveOperation.World world;
        try (Journal journal = Journal.open(j, 0, System::nanoTime);
             LiveOperation op = new LiveOperation(TestScenarios.load("replan"), new NativeBackend(), config(), 40, journal);
             ConsoleServer server = new ConsoleServer(op, "127.0.0.1", 0, null)) {
            until(op, 8_000);
            assertThat(send(server, "POST", "/api/missions?priority=2&stability=4", "{\"type\": \"mapping\", \"area\": [-400, 100, -100, 300], \"rez\": 0.2}"))
                    .isEqualTo(201);
            assertThat(send(server, "POST", "/api/zones", "{\"id\": \"ZA\", \"area\": [-900, 400, -800, 500]}")).isEqualTo(201);
            until(op, 70_000);
            assertThat(send(server, "DELETE", "/api/zones/ZA", null)).isEqualTo(200);
            assertThat(send(server, "PUT", "/api/vehicles/UAV_1/home", "{\"position\": [-500, 100]}")).isEqualTo(200);
            assertThat(send(server, "PUT", "/api/wind", "{\"speed\": 3, \"from\": 45}")).isEqualTo(200);
            until(op, 90_000);
            world = op.call(w -> w).get();
        }
        // read once the operation has stopped: it flies on between a look at it and its end, and journals what it does
        Set<String> doneBefore = world.model().tasks().stream().filter(t -> t.state() == TaskState.COMPLETED).map(Task::id)
                .collect(Collectors.toSet());
        Journal.Read read = Journal.read(j);
        assertThat(read.entries().get(0).path("type").asText()).isEqualTo("Operation");
        assertThat(read.ofType("Command")).extracting(c -> c.get("event").has("add") ? "add" : c.get("event").has("addZone") ? "addZone"
                : c.get("event").has("removeZone") ? "removeZone" : c.get("event").has("setHome") ? "setHome"
                : c.get("event").has("addWind") ? "addWind" : "?")
                .containsExactly("add", "addZone", "removeZone", "setHome", "addWind");
        String added = read.ofType("Command").get(0).get("event").get("add").path("id").asText();
        assertThat(read.ofType("Command").get(0).get("event").path("priority").asDouble()).isEqualTo(2.0);
        assertThat(read.ofType("Command").get(0).get("event").path("stability").asDouble()).isEqualTo(4.0);

        Restoration r = Restoration.of(read);
        assertThat(r.scenario().name()).isEqualTo("replan");
        assertThat(r.model().mission(added)).isPresent();
        assertThat(r.model().mission(added).orElseThrow().stability()).hasValue(4.0);
        assertThat(r.model().mission(added).orElseThrow().priority()).isEqualTo(2.0);
        assertThat(r.model().zones()).extracting(z -> z.id()).containsExactly("ZA");
        assertThat(r.model().wind()).as("the operator's wind").isEqualTo(org.uavta.model.Wind.of(3, 45));
        assertThat(r.model().zones().get(0).until()).as("the operator's removal is in the restored zone's interval").isPresent();
        Set<String> doneAfter = r.model().tasks().stream().filter(t -> t.state() == TaskState.COMPLETED).map(Task::id).collect(Collectors.toSet());
        // the journal's last entries may lag the model by the step that was under way
        assertThat(doneAfter).isSubsetOf(doneBefore).isNotEmpty();
        assertThat(r.model().tasksOf(added)).isNotEmpty();

        Path j2 = dir.resolve("console-2.jsonl");
        try (Journal journal = Journal.open(j2, 0, System::nanoTime);
             LiveOperation op = new LiveOperation(r, read, new NativeBackend(), config(), 40, journal)) {
            long t0 = r.at().millis();
            until(op, t0 + 20_000);
            assertThat(op.call(w -> w.recorder().replannings().get(0).reason()).get()).startsWith("resumed from the journal");
            assertThat(op.call(w -> w.model().mission(added).isPresent()).get()).isTrue();
            assertThat(op.call(w -> w.model().home("UAV_1")).get()).as("the home the operator set").hasValue(org.uavta.model.Point.of(-500, 100));
            assertThat(op.call(w -> w.model().wind()).get()).as("the wind the operator set").isEqualTo(org.uavta.model.Wind.of(3, 45));
            assertThat(op.call(w -> doneAfter.stream().allMatch(id -> w.model().task(id).orElseThrow().state() == TaskState.COMPLETED)).get())
                    .as("done before the restart, done after").isTrue();
        }
        Journal.Read second = Journal.read(j2);
        assertThat(second.operation()).as("a resumed run journaled to a new file can be resumed from it alone").isPresent();
        assertThat(second.ofType("Command")).hasSize(5);
        assertThat(second.ofType("Resumed")).hasSize(1);
        assertThat(Restoration.of(second).model().mission(added)).isPresent();
    }
}
