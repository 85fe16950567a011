package org.uavta.serve;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.time.Duration;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.uavta.TestScenarios;
import org.uavta.control.ControllerConfig;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.lns.NativeBackend;

/** The console's API on this machine: every route, bad bodies, the token, the event stream. */
class ConsoleServerTest {

    static final ObjectMapper JSON = new ObjectMapper();
    static final HttpClient HTTP = HttpClient.newBuilder().connectTimeout(Duration.ofSeconds(5)).build();
    static LiveOperation op;
    static ConsoleServer local;
    static ConsoleServer guarded;

    @BeforeAll
    static void start() throws Exception {
        ControllerConfig cc = new ControllerConfig(15, SolveLimits.iterations(300, 1), org.uavta.planning.Objective.THESIS,
                org.uavta.planning.TravelModel.STRAIGHT_LINE, false, 40, 30, 1);
        op = new LiveOperation(TestScenarios.load("replan"), new NativeBackend(), cc, 20);
        local = new ConsoleServer(op, "127.0.0.1", 0, null);
        // another loopback address: not "this machine only" to the server, so the token is required
        guarded = new ConsoleServer(op, "127.0.0.2", 0, "0123456789abcdef0123");
        // missions need the fleet in the air
        ConsoleJournalTest.until(op, op.call(w -> w.scenario().spawnAt().millis()).join());
    }

    @AfterAll
    static void stop() {
        guarded.close();
        local.close();
        op.close();
    }

    /** A request to the local console as its page makes it: with its token, a body as JSON. */
    static HttpResponse<String> send(String method, String path, String body) throws Exception {
        return send(local, method, path, body, local.token());
    }

    static HttpResponse<String> send(ConsoleServer s, String method, String path, String body, String token) throws Exception {
        String host = s == local ? "127.0.0.1" : "127.0.0.2";
        HttpRequest.Builder b = HttpRequest.newBuilder(URI.create("http://" + host + ":" + s.port() + path)).timeout(Duration.ofSeconds(15))
                .method(method, body == null ? HttpRequest.BodyPublishers.noBody() : HttpRequest.BodyPublishers.ofString(body));
        if (token != null) {
            b.header("Authorization", "Bearer " + token);
        }
        if (body != null) {
            b.header("Content-Type", "application/json");
        }
        return HTTP.send(b.build(), HttpResponse.BodyHandlers.ofString());
    }

    @Test
    void everyReadRouteAnswersJson() throws Exception {
        for (String r : new String[]{"world", "fleet", "missions", "tasks", "plan", "zones"}) {
            HttpResponse<String> res = send("GET", "/api/" + r, null);
            assertThat(res.statusCode()).as(r).isEqualTo(200);
            JSON.readTree(res.body());
        }
        JsonNode fleet = JSON.readTree(send("GET", "/api/fleet", null).body());
        assertThat(fleet).hasSize(2);
        assertThat(fleet.get(0).path("id").asText()).isEqualTo("UAV_1");
        assertThat(send("GET", "/", null).body()).contains("uavta console");
    }

    @Test
    void aMissionIsAddedAndEndedAndBadOnesGetTheirJsonPath() throws Exception {
        HttpResponse<String> bad = send("POST", "/api/missions", "{\"type\": \"mapping\", \"area\": [0, 0, 100, 100], \"rez\": -1}");
        assertThat(bad.statusCode()).isEqualTo(400);
        assertThat(JSON.readTree(bad.body()).path("errors").get(0).asText()).isEqualTo("$.rez: value -1 out of range: must be > 0");
        assertThat(send("POST", "/api/missions", "not json").statusCode()).isEqualTo(400);
        assertThat(send("POST", "/api/missions", "[1, 2]").statusCode()).isEqualTo(400);
        // read strictly, as a scenario file is: a key twice, or anything after the object, is no mission
        HttpResponse<String> twice = send("POST", "/api/missions",
                "{\"id\": \"D1\", \"id\": \"D2\", \"type\": \"mapping\", \"area\": [-400, 100, -100, 300], \"rez\": 0.2}");
        assertThat(twice.statusCode()).isEqualTo(400);
        assertThat(JSON.readTree(twice.body()).path("errors").get(0).asText()).startsWith("$: not valid JSON (line 1, column ")
                .contains("Duplicate field 'id'");
        HttpResponse<String> after = send("POST", "/api/missions",
                "{\"id\": \"D3\", \"type\": \"mapping\", \"area\": [-400, 100, -100, 300], \"rez\": 0.2} {\"id\": \"D4\"}");
        assertThat(after.statusCode()).isEqualTo(400);
        assertThat(after.body()).contains("$: not valid JSON").contains("Trailing token");
        HttpResponse<String> open = send("POST", "/api/missions", "{\"id\": [1, 2");
        assertThat(JSON.readTree(open.body()).path("errors").get(0).asText()).startsWith("$: not valid JSON").doesNotContain("Source");
        assertThat(send("GET", "/api/missions", null).body()).doesNotContain("\"D1\"").doesNotContain("\"D2\"").doesNotContain("\"D3\"");
        assertThat(send("POST", "/api/missions?priority=-3", "{\"type\": \"mapping\", \"area\": [0, 0, 100, 100], \"rez\": 0.2}")
                .statusCode()).isEqualTo(400);
        HttpResponse<String> st = send("POST", "/api/missions?stability=-1", "{\"type\": \"mapping\", \"area\": [0, 0, 100, 100], \"rez\": 0.2}");
        assertThat(st.statusCode()).isEqualTo(400);
        assertThat(JSON.readTree(st.body()).path("errors").get(0).asText()).isEqualTo("?stability: value -1 out of range: must be >= 0");
        assertThat(send("POST", "/api/missions?stability=lots", "{\"type\": \"mapping\", \"area\": [0, 0, 100, 100], \"rez\": 0.2}")
                .statusCode()).isEqualTo(400);
        String big = "{\"type\": \"patrol\", \"route\": [" + "[1, 1], ".repeat(20_000) + "[2, 2]], \"period\": 60, \"height\": 100}";
        HttpResponse<String> tooBig = send("POST", "/api/missions", big);
        assertThat(tooBig.statusCode()).isEqualTo(413);
        assertThat(JSON.readTree(tooBig.body()).path("errors").get(0).asText()).startsWith("$: the request body is larger than ");
        // a mission beyond the world's edge is refused, not planned off the map
        HttpResponse<String> away = send("POST", "/api/missions", "{\"id\": \"FAR\", \"type\": \"mapping\", \"area\": [5000, 0, 5200, 200], \"rez\": 0.2}");
        assertThat(away.statusCode()).isEqualTo(400);
        assertThat(JSON.readTree(away.body()).path("errors").get(0).asText()).contains("mission FAR reaches (").contains("outside the world");
        HttpResponse<String> ok = send("POST", "/api/missions", "{\"id\": \"W1\", \"type\": \"mapping\", \"area\": [-400, 100, -100, 300], \"rez\": 0.2}");
        assertThat(ok.statusCode()).as(ok.body()).isEqualTo(201);
        assertThat(JSON.readTree(ok.body()).path("tasks").asInt()).isPositive();
        assertThat(send("GET", "/api/missions", null).body()).contains("\"W1\"");
        assertThat(send("POST", "/api/missions", "{\"id\": \"W1\", \"type\": \"mapping\", \"area\": [0, 0, 100, 100], \"rez\": 0.2}")
                .body()).contains("duplicate mission id");
        assertThat(send("DELETE", "/api/missions/W1", null).statusCode()).isEqualTo(200);
        assertThat(send("DELETE", "/api/missions/nope", null).statusCode()).isEqualTo(400);
    }

    @Test
    void zonesAndVehicleFaults() throws Exception {
        assertThat(send("POST", "/api/zones", "{\"id\": \"ZX\", \"area\": [[0, 0], [100, 100], [100, 0], [0, 100]]}").statusCode())
                .isEqualTo(400);
        assertThat(send("POST", "/api/zones", "{\"id\": \"ZA\", \"area\": [-900, 400, -800, 500]}").statusCode()).isEqualTo(201);
        assertThat(send("GET", "/api/zones", null).body()).contains("\"ZA\"");
        assertThat(send("DELETE", "/api/zones/ZA", null).statusCode()).isEqualTo(200);
        assertThat(send("POST", "/api/vehicles/U9/lose", null).statusCode()).isEqualTo(400);
        HttpResponse<String> noPoint = send("PUT", "/api/vehicles/UAV_1/home", "{\"position\": [1, \"x\"]}");
        assertThat(noPoint.statusCode()).isEqualTo(400);
        assertThat(JSON.readTree(noPoint.body()).path("errors").get(0).asText()).isEqualTo("$.position: value [1,\"x\"] is not a point [x, y] in local metres");
        assertThat(JSON.readTree(send("PUT", "/api/vehicles/UAV_1/home", "{\"position\": [9000, 0]}").body()).path("errors").get(0).asText())
                .isEqualTo("$.position: (9000.0, 0.0) lies outside the world");
        assertThat(send("PUT", "/api/vehicles/U9/home", "{\"position\": [0, 0]}").statusCode()).isEqualTo(400);
    }

    @Test
    void theOperatorSetsTheWindAndABadOneIsRefusedNamingItsField() throws Exception {
        assertThat(JSON.readTree(send("GET", "/api/wind", null).body()).path("speed").asDouble()).isZero();
        HttpResponse<String> bad = send("PUT", "/api/wind", "{\"speed\": 5, \"from\": 400}");
        assertThat(bad.statusCode()).isEqualTo(400);
        assertThat(JSON.readTree(bad.body()).path("errors").get(0).asText()).startsWith("$.from: ").contains("400");
        assertThat(send("PUT", "/api/wind", "{\"speed\": 5, \"from\": 90, \"gust\": 1}").statusCode()).isEqualTo(200);
        JsonNode w = JSON.readTree(send("GET", "/api/wind", null).body());
        assertThat(w.path("speed").asDouble()).isEqualTo(5.0);
        assertThat(w.path("from").asDouble()).isEqualTo(90.0);
        assertThat(w.path("gust").asDouble()).isEqualTo(1.0);
    }

    /** Every task with its state as the map draws it; the planned paths and the flown tracks by vehicle. */
    @Test
    void tasksPathsAndTracksForTheMap() throws Exception {
        long deadline = System.nanoTime() + 60_000_000_000L;
        JsonNode paths = JSON.readTree(send("GET", "/api/paths", null).body());
        while (paths.isEmpty() && System.nanoTime() < deadline) {
            Thread.sleep(200);
            paths = JSON.readTree(send("GET", "/api/paths", null).body());
        }
        assertThat(paths.path("UAV_1").size()).as("a planned path from where it was").isGreaterThanOrEqualTo(2);
        JsonNode tasks = JSON.readTree(send("GET", "/api/tasks", null).body());
        assertThat(tasks).isNotEmpty();
        for (JsonNode t : tasks) {
            assertThat(t.path("status").asText()).isIn("pending", "planned", "flying", "done", "late", "missed", "dropped", "left out");
        }
        assertThat(tasks.findValuesAsText("status")).containsAnyOf("planned", "flying", "done");
        JsonNode tracks = JSON.readTree(send("GET", "/api/tracks", null).body());
        while (tracks.path("UAV_1").size() < 2 && System.nanoTime() < deadline) {
            Thread.sleep(200);
            tracks = JSON.readTree(send("GET", "/api/tracks", null).body());
        }
        assertThat(tracks.path("UAV_1").size()).isBetween(2, ConsoleServer.TRACK_POINTS + 1);
    }

    /** The way-points the last plan sent a vehicle download as an autopilot mission, in both formats. */
    @Test
    void aVehiclesMissionDownloads() throws Exception {
        assertThat(send("GET", "/api/vehicles/U9/mission", null).statusCode()).isEqualTo(400);
        HttpResponse<String> bad = send("GET", "/api/vehicles/UAV_1/mission?format=kml", null);
        assertThat(bad.statusCode()).isEqualTo(400);
        assertThat(JSON.readTree(bad.body()).path("errors").get(0).asText()).isEqualTo("format: \"kml\" is not plan or waypoints");
        long deadline = System.nanoTime() + 60_000_000_000L;
        HttpResponse<String> plan = send("GET", "/api/vehicles/UAV_1/mission", null);
        while (plan.statusCode() != 200 && System.nanoTime() < deadline) {
            assertThat(plan.body()).contains("no plan has sent");
            Thread.sleep(200);
            plan = send("GET", "/api/vehicles/UAV_1/mission", null);
        }
        assertThat(plan.statusCode()).as(plan.body()).isEqualTo(200);
        assertThat(plan.headers().firstValue("Content-Disposition").orElse("")).contains("UAV_1.plan");
        JsonNode file = JSON.readTree(plan.body());
        assertThat(file.path("fileType").asText()).isEqualTo("Plan");
        assertThat(file.path("mission").path("items").size()).isPositive();
        HttpResponse<String> wpl = send("GET", "/api/vehicles/UAV_1/mission?format=waypoints", null);
        assertThat(wpl.statusCode()).isEqualTo(200);
        assertThat(wpl.body()).startsWith("QGC WPL 110\n0\t0\t0\t16\t");
    }

    /** A scenario placed on the Earth lists the tiles under it; one that is not, or a server without tiles, lists none. */
    @Test
    void theTilesOfAScenarioWithAnOrigin() throws Exception {
        assertThat(JSON.readTree(send("GET", "/api/tiles", null).body())).isEmpty();
        assertThat(JSON.readTree(send("GET", "/api/world", null).body()).has("origin")).isFalse();
        ControllerConfig cc = new ControllerConfig(15, SolveLimits.iterations(300, 1), org.uavta.planning.Objective.THESIS,
                org.uavta.planning.TravelModel.STRAIGHT_LINE, false, 40, 30, 1);
        try (LiveOperation prague = new LiveOperation(TestScenarios.load("prague"), new NativeBackend(), cc, 1);
             ConsoleServer osm = new ConsoleServer(prague, "127.0.0.1", 0, null);
             ConsoleServer bare = new ConsoleServer(prague, "127.0.0.1", 0, null, null)) {
            HttpRequest.Builder b = HttpRequest.newBuilder(URI.create("http://127.0.0.1:" + osm.port() + "/api/world"));
            JsonNode world = JSON.readTree(HTTP.send(b.build(), HttpResponse.BodyHandlers.ofString()).body());
            assertThat(world.path("origin").path("lat").asDouble()).isEqualTo(50.131);
            assertThat(world.path("tiles").path("attribution").asText()).isEqualTo(Tiles.OSM_ATTRIBUTION);
            JsonNode tiles = JSON.readTree(HTTP.send(HttpRequest.newBuilder(URI.create("http://127.0.0.1:" + osm.port() + "/api/tiles"))
                    .build(), HttpResponse.BodyHandlers.ofString()).body());
            assertThat(tiles).isNotEmpty();
            assertThat(tiles.get(0).path("url").asText()).startsWith("https://tile.openstreetmap.org/");
            assertThat(tiles.get(0).path("west").asDouble()).isLessThan(tiles.get(0).path("east").asDouble());
            JsonNode none = JSON.readTree(HTTP.send(HttpRequest.newBuilder(URI.create("http://127.0.0.1:" + bare.port() + "/api/tiles"))
                    .build(), HttpResponse.BodyHandlers.ofString()).body());
            assertThat(none).isEmpty();
        }
    }

    /** docs/api.md names every route, and every route it names is served (not 404 or 405). */
    @Test
    void theApiDocumentNamesTheRoutesServed() throws Exception {
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("\\| `(GET|POST|PUT|DELETE) (/api/[^`\\[ ]*)")
                .matcher(java.nio.file.Files.readString(TestScenarios.root().resolve("docs/api.md")));
        java.util.Set<String> documented = new java.util.TreeSet<>();
        while (m.find()) {
            documented.add(m.group(1) + " " + m.group(2));
        }
        assertThat(documented).contains("GET /api/fleet", "POST /api/missions", "DELETE /api/missions/{id}", "PUT /api/settings",
                "GET /api/events", "GET /api/replannings", "PUT /api/wind", "GET /api/wind");
        for (String route : documented) {
            String[] mp = route.split(" ");
            if (mp[1].equals("/api/events")) {
                continue;
            }
            HttpResponse<String> r = send(mp[0], mp[1].replace("{id}", "NO-SUCH-ID"), mp[0].equals("GET") || mp[0].equals("DELETE") ? null : "{}");
            assertThat(r.statusCode()).as(route + ": " + r.body()).isNotIn(404, 405);
        }
    }

    @Test
    void tRepAndTheBudgetChangeWhileItFlies() throws Exception {
        HttpResponse<String> ok = send("PUT", "/api/settings", "{\"tRep\": 10, \"budgetMs\": 800}");
        assertThat(ok.statusCode()).as(ok.body()).isEqualTo(200);
        JsonNode s = JSON.readTree(send("GET", "/api/settings", null).body());
        assertThat(s.path("tRep").asDouble()).isEqualTo(10);
        assertThat(s.path("budgetMs").asLong()).isEqualTo(800);
        HttpResponse<String> bad = send("PUT", "/api/settings", "{\"tRep\": -1, \"speed\": 3}");
        assertThat(bad.statusCode()).isEqualTo(400);
        assertThat(bad.body()).contains("$.speed: unknown field").contains("$.tRep: value -1 out of range");
        assertThat(send("PUT", "/api/settings", "{\"tRep\": 5, \"tRep\": 500}").statusCode()).isEqualTo(400);
        assertThat(JSON.readTree(send("GET", "/api/settings", null).body()).path("tRep").asDouble()).isEqualTo(10);
        send("PUT", "/api/settings", "{\"tRep\": 15}");
    }

    @Test
    void offThisMachineEveryRequestNeedsTheToken() throws Exception {
        assertThat(send(guarded, "GET", "/api/fleet", null, null).statusCode()).isEqualTo(401);
        assertThat(send(guarded, "GET", "/api/fleet", null, "wrong-token-wrong-token").statusCode()).isEqualTo(401);
        assertThat(send(guarded, "GET", "/api/fleet", null, guarded.token()).statusCode()).isEqualTo(200);
        assertThat(send(guarded, "GET", "/api/fleet?token=" + guarded.token(), null, null).statusCode()).isEqualTo(200);
        assertThat(local.needsToken()).isFalse();
        assertThat(guarded.needsToken()).isTrue();
    }

    /** A request with headers of its own, to the local console. */
    private static HttpResponse<String> raw(String method, String path, String body, String... headers) throws Exception {
        HttpRequest.Builder b = HttpRequest.newBuilder(URI.create("http://127.0.0.1:" + local.port() + path)).timeout(Duration.ofSeconds(15))
                .method(method, body == null ? HttpRequest.BodyPublishers.noBody() : HttpRequest.BodyPublishers.ofString(body));
        for (int i = 0; i < headers.length; i += 2) {
            b.header(headers[i], headers[i + 1]);
        }
        return HTTP.send(b.build(), HttpResponse.BodyHandlers.ofString());
    }

    private static boolean hasMission(String id) throws Exception {
        return JSON.readTree(send("GET", "/api/missions", null).body()).findValuesAsText("id").contains(id);
    }

    /**
     * Also on this machine, nothing changes the operation without the token, and nothing comes
     * from another page or as another kind of body: the requests another local page's script
     * could make (no-cors, text/plain, with or without the cookie) are refused.
     */
    @Test
    void onThisMachineNoOtherPageCommandsTheFleet() throws Exception {
        String evil = "{\"id\": \"EVIL\", \"type\": \"mapping\", \"area\": [0, 0, 100, 100], \"rez\": 0.2}";
        String cookie = ConsoleServer.COOKIE + "=" + local.token();
        assertThat(raw("POST", "/api/missions", evil, "Content-Type", "application/json").statusCode()).as("no token").isEqualTo(401);
        assertThat(raw("POST", "/api/missions", evil, "Content-Type", "text/plain", "Cookie", cookie).statusCode())
                .as("text/plain").isEqualTo(415);
        HttpResponse<String> foreign = raw("POST", "/api/missions", evil, "Content-Type", "application/json", "Cookie", cookie,
                "Origin", "http://evil.example");
        assertThat(foreign.statusCode()).as("foreign Origin").isEqualTo(403);
        assertThat(foreign.body()).contains("a request from http://evil.example, not from this console's page");
        assertThat(raw("POST", "/api/missions", evil, "Content-Type", "application/json", "Cookie", cookie,
                "Origin", "http://127.0.0.1:1").statusCode()).as("another port of this machine").isEqualTo(403);
        assertThat(raw("POST", "/api/missions", evil, "Content-Type", "application/json", "Cookie", cookie,
                "Sec-Fetch-Site", "same-site").statusCode()).as("another page of the same site").isEqualTo(403);
        assertThat(raw("POST", "/api/vehicles/UAV_2/home", null, "Origin", "http://evil.example").statusCode())
                .as("a body-less command from another page").isEqualTo(403);
        assertThat(hasMission("EVIL")).isFalse();
        // the printed address sets the token as a same-site cookie, which the page's own requests carry
        HttpResponse<String> page = raw("GET", "/?token=" + local.token(), null);
        assertThat(page.headers().firstValue("Set-Cookie")).hasValueSatisfying(c -> assertThat(c)
                .startsWith(cookie).contains("HttpOnly").contains("SameSite=Strict"));
        assertThat(page.headers().firstValue("Content-Security-Policy")).contains(ConsoleServer.CSP);
        assertThat(page.headers().firstValue("Referrer-Policy")).contains("no-referrer");
        assertThat(raw("GET", "/", null).headers().firstValue("Set-Cookie")).as("no token, no cookie").isEmpty();
        String own = "{\"id\": \"OWN\", \"type\": \"mapping\", \"area\": [0, 0, 100, 100], \"rez\": 0.2}";
        assertThat(raw("POST", "/api/missions", own, "Content-Type", "application/json; charset=utf-8", "Cookie", cookie,
                "Origin", "http://127.0.0.1:" + local.port(), "Sec-Fetch-Site", "same-origin").statusCode()).isEqualTo(201);
        assertThat(send("DELETE", "/api/missions/OWN", null).statusCode()).isEqualTo(200);
    }

    /** A Host other than this machine's is refused (a DNS-rebinding page reads nothing). */
    @Test
    void aForeignHostIsRefused() throws Exception {
        try (java.net.Socket socket = new java.net.Socket("127.0.0.1", local.port())) {
            socket.setSoTimeout(15_000);
            socket.getOutputStream().write(("GET /api/fleet HTTP/1.1\r\nHost: rebound.example:" + local.port()
                    + "\r\nConnection: close\r\n\r\n").getBytes(java.nio.charset.StandardCharsets.US_ASCII));
            String answer = new String(socket.getInputStream().readAllBytes(), java.nio.charset.StandardCharsets.UTF_8);
            assertThat(answer).startsWith("HTTP/1.1 403").contains("Host rebound.example:" + local.port() + " is not this console's");
        }
        assertThat(send("GET", "/api/fleet", null).statusCode()).isEqualTo(200);
    }

    @Test
    void theEventStreamSendsPositions() throws Exception {
        HttpRequest req = HttpRequest.newBuilder(URI.create("http://127.0.0.1:" + local.port() + "/api/events"))
                .header("Accept", "text/event-stream").timeout(Duration.ofSeconds(10)).build();
        HttpResponse<java.io.InputStream> res = HTTP.send(req, HttpResponse.BodyHandlers.ofInputStream());
        assertThat(res.statusCode()).isEqualTo(200);
        try (BufferedReader r = new BufferedReader(new InputStreamReader(res.body()))) {
            String line;
            boolean positions = false;
            long until = System.currentTimeMillis() + 5_000;
            while (!positions && System.currentTimeMillis() < until && (line = r.readLine()) != null) {
                positions = line.equals("event: positions");
            }
            assertThat(positions).as("a positions event within 5 s").isTrue();
        }
    }
}
