package org.uavta.serve;

import java.security.SecureRandom;
import java.util.HexFormat;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.concurrent.CompletionException;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.javalin.Javalin;
import io.javalin.http.Context;
import io.javalin.http.sse.SseClient;
import io.javalin.http.staticfiles.Location;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.model.NoFlyZone;
import org.uavta.planning.PlanJson;
import org.uavta.json.Json;
import org.uavta.json.LoadResult;
import org.uavta.scenario.ScenarioLoader;

/**
 * The operator console: an HTTP API and a web page over a {@link LiveOperation} (Javalin).
 * Binds 127.0.0.1 unless told otherwise; on any other address every request must carry the
 * token ({@code Authorization: Bearer TOKEN}, or {@code ?token=TOKEN} for the event stream).
 * Request bodies are limited to {@link #MAX_BODY} bytes. Nothing a client sends reaches a shell
 * or a file path: bodies are JSON read by the scenario reader, ids are looked up.
 *
 * <p>Routes (docs/api.md): {@code GET /api/world}, {@code /api/tiles}, {@code /api/fleet}, {@code /api/missions}, {@code /api/tasks},
 * {@code /api/plan}, {@code /api/zones}, {@code /api/events} (server-sent events: the run's events
 * as they happen and the vehicles' positions at {@link #STREAM_HZ} Hz); {@code POST /api/missions}
 * (a mission as in a scenario's {@code add}; {@code ?priority=}, {@code ?stability=}), {@code DELETE /api/missions/{id}},
 * {@code POST /api/zones}, {@code DELETE /api/zones/{id}}, {@code PUT /api/wind}, {@code POST /api/vehicles/{id}/lose},
 * {@code POST /api/vehicles/{id}/home}, {@code GET /api/replannings}, {@code GET} and {@code PUT /api/settings} (t_rep, planning budget).
 */
public final class ConsoleServer implements AutoCloseable {

    private static final Logger LOG = LoggerFactory.getLogger(ConsoleServer.class);
    private static final ObjectMapper JSON = new ObjectMapper();

    /** Largest request body accepted, bytes. */
    public static final long MAX_BODY = 64 * 1024;
    /** How often vehicle positions are streamed, per second. */
    public static final int STREAM_HZ = 5;
    /** How long a request waits for the operation's thread, ms. */
    static final long CALL_TIMEOUT_MS = 10_000;

    private final LiveOperation op;
    private final String tiles;
    private final Javalin app;
    private final String token;
    private final ConsoleGuard guard;
    private final boolean local;
    private final ConcurrentLinkedQueue<SseClient> clients = new ConcurrentLinkedQueue<>();
    private final ConcurrentLinkedQueue<ConsoleViews.Event> pendingEvents = new ConcurrentLinkedQueue<>();
    private final ScheduledExecutorService streamer = Executors.newSingleThreadScheduledExecutor(r -> {
        Thread t = new Thread(r, "uavta-stream");
        t.setDaemon(true);
        return t;
    });

    /**
     * Starts serving.
     *
     * @param host  the address to bind (127.0.0.1 for this machine only)
     * @param port  the port (0: any free one)
     * @param token the token required off this machine (null: a fresh random one)
     */
    public ConsoleServer(LiveOperation op, String host, int port, String token) {
        this(op, host, port, token, Tiles.OSM);
    }

    /**
     * Starts serving, with the map's background tiles from {@code tiles} (a URL template with
     * {@code {z}}, {@code {x}}, {@code {y}}; null: none) when the scenario has a geographic origin.
     *
     * @param host  the address to bind (127.0.0.1 for this machine only)
     * @param port  the port (0: any free one)
     * @param token the token required off this machine (null: a fresh random one)
     */
    public ConsoleServer(LiveOperation op, String host, int port, String token, String tiles) {
        this.op = Objects.requireNonNull(op, "op");
        this.tiles = tiles == null ? null : Tiles.checkTemplate(tiles);
        this.local = host.equals("127.0.0.1") || host.equals("localhost") || host.equals("::1");
        this.token = token != null ? token : HexFormat.of().formatHex(new SecureRandom().generateSeed(16));
        this.guard = new ConsoleGuard(this.token, local, this::port);
        op.listen(e -> pendingEvents.add(ConsoleViews.event(e)));
        this.app = Javalin.create(config -> {
            config.jetty.host = host;
            config.jetty.port = port;
            config.http.maxRequestSize = MAX_BODY;
            config.startup.showJavalinBanner = false;
            config.staticFiles.add("/console", Location.CLASSPATH);
            // Leaflet, from its WebJar in the jar (/webjars/leaflet/VERSION/dist/...): no CDN
            config.staticFiles.enableWebjars();
            config.routes.before(guard::check);
            config.routes.before("/api/*", guard::checkToken);
            config.routes.get("/api/world", ctx -> ctx.json(call(w -> ConsoleViews.world(w, tiles))));
            config.routes.get("/api/fleet", ctx -> ctx.json(call(ConsoleViews::fleet)));
            config.routes.get("/api/tiles", ctx -> ctx.json(call(w -> ConsoleViews.tiles(w, tiles))));
            config.routes.get("/api/missions", ctx -> ctx.json(call(w -> ConsoleViews.missions(w.model()))));
            config.routes.get("/api/tasks", ctx -> ctx.json(call(ConsoleViews::tasks)));
            config.routes.get("/api/paths", ctx -> ctx.json(call(ConsoleViews::paths)));
            config.routes.get("/api/tracks", ctx -> ctx.json(call(w -> ConsoleViews.tracks(w, TRACK_POINTS))));
            config.routes.get("/api/zones", ctx -> ctx.json(call(w -> ConsoleViews.zones(w.model()))));
            config.routes.get("/api/plan", ctx -> ctx.json(call(w -> w.controller().currentPlan()
                    .<JsonNode>map(PlanJson::toTree).orElse(JSON.nullNode()))));
            config.routes.post("/api/missions", this::addMission);
            config.routes.delete("/api/missions/{id}", ctx -> {
                String id = ctx.pathParam("id");
                ctx.json(call(w -> {
                    if (w.model().mission(id).isEmpty()) {
                        throw new BadRequest("$", "no mission \"" + id + "\" in the operation");
                    }
                    w.controller().endMission(id);
                    w.journalCommand(command(w).put("end", id));
                    return Map.of("ended", id);
                }));
            });
            config.routes.post("/api/zones", this::addZone);
            config.routes.delete("/api/zones/{id}", ctx -> {
                String id = ctx.pathParam("id");
                ctx.json(call(w -> {
                    if (w.model().zones().stream().noneMatch(z -> z.id().equals(id))) {
                        throw new BadRequest("$", "no no-fly zone \"" + id + "\"");
                    }
                    w.controller().endZone(id);
                    w.journalCommand(command(w).put("removeZone", id));
                    return Map.of("ended", id);
                }));
            });
            config.routes.get("/api/wind", ctx -> ctx.json(call(w -> ConsoleViews.wind(w.model().wind()))));
            config.routes.put("/api/wind", this::setWind);
            config.routes.get("/api/replannings", ctx -> ctx.json(call(ConsoleViews::replannings)));
            config.routes.get("/api/settings", ctx -> ctx.json(call(w -> ConsoleViews.settings(w.controller().config()))));
            config.routes.put("/api/settings", this::settings);
            config.routes.post("/api/vehicles/{id}/lose", ctx -> vehicle(ctx, "lose"));
            config.routes.post("/api/vehicles/{id}/home", ctx -> vehicle(ctx, "home"));
            config.routes.put("/api/vehicles/{id}/home", this::setHome);
            config.routes.get("/api/vehicles/{id}/mission", this::mission);
            config.routes.sse("/api/events", client -> {
                client.keepAlive();
                clients.add(client);
                client.onClose(() -> clients.remove(client));
            });
            // Javalin's own refusals (a body over the limit: 413) answered as every other error, in JSON
            config.routes.exception(io.javalin.http.HttpResponseException.class, (e, ctx) -> ctx.status(e.getStatus())
                    .json(Map.of("errors", List.of(e.getStatus() == 413 ? "$: the request body is larger than " + MAX_BODY + " bytes"
                            : "$: " + e.getMessage()))));
            config.routes.exception(BadRequest.class, (e, ctx) -> ctx.status(400).json(Map.of("errors", e.errors)));
            config.routes.exception(ConsoleGuard.Refused.class, (e, ctx) -> ctx.status(e.status).json(Map.of("errors", List.of(e.getMessage()))));
        }).start();
        streamer.scheduleAtFixedRate(this::stream, 0, 1000 / STREAM_HZ, TimeUnit.MILLISECONDS);
        LOG.info("console on http://{}:{}/ ({})", host, port(), local ? "this machine only" : "token required");
    }

    /**
     * {@code GET /api/vehicles/{id}/mission?format=plan|waypoints}: the way-points the last applied
     * plan sent the vehicle, as a QGroundControl plan file (the default) or a QGC WPL 110 mission, to download.
     */
    private void mission(io.javalin.http.Context ctx) {
        String id = ctx.pathParam("id");
        String format = java.util.Optional.ofNullable(ctx.queryParam("format")).orElse("plan");
        if (!format.equals("plan") && !format.equals("waypoints")) {
            throw new BadRequest("format", "\"" + format + "\" is not plan or waypoints");
        }
        String text = call(w -> {
            if (w.scenario().fleet().stream().noneMatch(f -> f.id().equals(id)) && w.model().vehicle(id).isEmpty()) {
                throw new BadRequest("$", "no vehicle \"" + id + "\" in the operation");
            }
            var m = w.recorder().lastFlightPlan(id).flatMap(f -> org.uavta.report.AutopilotMission.of(w.scenario(), f))
                    .orElseThrow(() -> new BadRequest("$", "no plan has sent \"" + id + "\" way-points yet"));
            return format.equals("plan") ? m.qgcPlan() : m.wpl();
        });
        ctx.header("Content-Disposition", "attachment; filename=\"" + org.uavta.report.AutopilotMission.fileName(id) + "." + format + "\"");
        ctx.contentType(format.equals("plan") ? "application/json" : "text/plain; charset=utf-8").result(text);
    }

    /** The most points of a vehicle's flown track {@code GET /api/tracks} answers. */
    static final int TRACK_POINTS = 2000;

    /** {@code PUT /api/vehicles/{id}/home {"position": [x, y]}}: where the vehicle flies when it is sent home. */
    private void setHome(Context ctx) {
        String id = ctx.pathParam("id");
        JsonNode n = body(ctx);
        JsonNode pos = n.path("position");
        if (!pos.isArray() || pos.size() != 2 || !pos.get(0).isNumber() || !pos.get(1).isNumber()
                || !Double.isFinite(pos.get(0).asDouble()) || !Double.isFinite(pos.get(1).asDouble())) {
            throw new BadRequest("$.position", (pos.isMissingNode() ? "missing" : "value " + pos + " is not")
                    + " a point [x, y] in local metres");
        }
        org.uavta.model.Point home = org.uavta.model.Point.of(pos.get(0).asDouble(), pos.get(1).asDouble());
        ctx.json(call(w -> {
            if (w.scenario().fleet().stream().noneMatch(f -> f.id().equals(id))) {
                throw new BadRequest("$", "no vehicle \"" + id + "\" in the fleet");
            }
            if (!w.scenario().world().contains(home)) {
                throw new BadRequest("$.position", String.format(java.util.Locale.ROOT, "(%.1f, %.1f) lies outside the world", home.x(), home.y()));
            }
            w.controller().setHome(id, home);
            ObjectNode c = command(w);
            c.putObject("setHome").put("vehicle", id).putArray("position").add(home.x()).add(home.y());
            w.journalCommand(c);
            return Map.of("home", List.of(home.x(), home.y()), "vehicle", id);
        }));
    }

    /** The port served. */
    public int port() {
        return app.port();
    }

    /** The token required of requests that change the operation, and of every request from off this machine. */
    public String token() {
        return token;
    }

    /** Whether every request needs the token, reads too (the server binds an address other than this machine's). */
    public boolean needsToken() {
        return !local;
    }

    /** A request the client got wrong: 400 with one line per problem (JSON path, value). */
    static final class BadRequest extends RuntimeException {
        final List<String> errors;

        BadRequest(List<String> errors) {
            super(String.join("; ", errors));
            this.errors = List.copyOf(errors);
        }

        BadRequest(String path, String message) {
            this(List.of(path + ": " + message));
        }

        /** The problems of a rejected input, each as "path: message" (the source is the request). */
        static BadRequest of(List<org.uavta.json.InputProblem> problems) {
            return new BadRequest(problems.stream().map(x -> x.path() + ": " + x.message()).toList());
        }
    }

    /** The cookie the printed address sets ({@link ConsoleGuard#COOKIE}). */
    static final String COOKIE = ConsoleGuard.COOKIE;

    /** The page's Content-Security-Policy ({@link ConsoleGuard#CSP}). */
    static final String CSP = ConsoleGuard.CSP;

    private <T> T call(java.util.function.Function<LiveOperation.World, T> f) {
        try {
            return op.call(f).get(CALL_TIMEOUT_MS, TimeUnit.MILLISECONDS);
        } catch (ExecutionException | CompletionException e) {
            if (e.getCause() instanceof BadRequest b) {
                throw b;
            }
            if (e.getCause() instanceof IllegalArgumentException i) {
                throw new BadRequest("$", i.getMessage());
            }
            throw new IllegalStateException(e.getCause());
        } catch (TimeoutException e) {
            throw new IllegalStateException("the operation did not answer within " + CALL_TIMEOUT_MS + " ms");
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(e);
        }
    }

    /** The request's body, a JSON object read strictly ({@link Json}: no key twice, nothing after it). */
    private static JsonNode body(Context ctx) {
        LoadResult<JsonNode> r = Json.parse("request", ctx.body());
        if (r instanceof LoadResult.Rejected<JsonNode> rej) {
            throw BadRequest.of(rej.problems());
        }
        JsonNode n = ((LoadResult.Loaded<JsonNode>) r).value();
        if (!n.isObject()) {
            throw new BadRequest("$", "expected a JSON object");
        }
        return n;
    }

    /** An optional number in the query, finite and {@code ok}; a 400 naming it and its value otherwise. */
    private static java.util.OptionalDouble queryNumber(Context ctx, String name, java.util.function.DoublePredicate ok, String expectation) {
        String text = ctx.queryParam(name);
        if (text == null) {
            return java.util.OptionalDouble.empty();
        }
        double v;
        try {
            v = Double.parseDouble(text);
        } catch (NumberFormatException e) {
            throw new BadRequest("?" + name, "value \"" + text + "\" is no number");
        }
        if (!Double.isFinite(v) || !ok.test(v)) {
            throw new BadRequest("?" + name, "value " + text + " out of range: must be " + expectation);
        }
        return java.util.OptionalDouble.of(v);
    }

    private void addMission(Context ctx) {
        JsonNode n = body(ctx);
        java.util.OptionalDouble priority = queryNumber(ctx, "priority", v -> v > 0, "> 0");
        java.util.OptionalDouble stability = queryNumber(ctx, "stability", v -> v >= 0, ">= 0");
        ctx.status(201).json(call(w -> {
            Set<String> ids = w.model().usedMissionIds();
            LoadResult<org.uavta.model.Mission> r = ScenarioLoader.mission("request", n, w.scenario(), ids);
            if (r instanceof LoadResult.Rejected<org.uavta.model.Mission> rej) {
                throw BadRequest.of(rej.problems());
            }
            org.uavta.model.Mission m = ((LoadResult.Loaded<org.uavta.model.Mission>) r).value();
            var world = w.scenario().world();
            java.util.Optional<org.uavta.model.Point> outside = m.geometry().stream().filter(p -> !world.contains(p)).findFirst();
            if (outside.isPresent()) {
                throw new BadRequest("$", String.format(java.util.Locale.ROOT, "mission %s reaches (%.1f, %.1f), outside the world"
                        + " (x in [%.0f, %.0f], y in [%.0f, %.0f]): the operator's map shows only the world", m.id(), outside.get().x(),
                        outside.get().y(), world.xMin(), world.xMax(), world.yMin(), world.yMax()));
            }
            if (w.sim().now().isBefore(w.scenario().spawnAt())) {
                throw new BadRequest("$", "the fleet is not in the air yet (it spawns at " + w.scenario().spawnAt().millis()
                        + " ms, now " + w.sim().now().millis() + " ms): a mission needs it");
            }
            double prio = priority.orElse(m.defaultPriority());
            try {
                w.controller().addMission(m, prio, stability);
            } catch (org.uavta.model.MissionTooLargeException e) {
                throw new BadRequest("$", e.getMessage());
            }
            ObjectNode c = command(w).<ObjectNode>set("add", asGiven(n, m.id())).put("priority", prio);
            stability.ifPresent(x -> c.put("stability", x));
            w.journalCommand(c);
            return Map.of("added", m.id(), "tasks", w.model().tasksOf(m.id()).size());
        }));
    }

    private void addZone(Context ctx) {
        JsonNode n = body(ctx);
        ctx.status(201).json(call(w -> {
            LoadResult<NoFlyZone> r = ScenarioLoader.zone("request", n, w.scenario(),
                    w.model().zones().stream().map(NoFlyZone::id).collect(java.util.stream.Collectors.toSet()), w.sim().now());
            if (r instanceof LoadResult.Rejected<NoFlyZone> rej) {
                throw BadRequest.of(rej.problems());
            }
            NoFlyZone z = ((LoadResult.Loaded<NoFlyZone>) r).value();
            int most = w.model().constants().maxZones();
            if (w.model().zones().size() >= most) {
                throw new BadRequest("$", "the operation has " + w.model().zones().size() + " no-fly zones, the most it may have"
                        + " (constants.maxZones " + most + ")");
            }
            if (z.ring().size() > w.model().constants().maxVertices()) {
                throw new BadRequest("$.area", z.ring().size() + " points, more than the " + w.model().constants().maxVertices()
                        + " a polygon may have (constants.maxVertices)");
            }
            w.controller().addZone(z);
            w.journalCommand(command(w).set("addZone", asGiven(n, z.id())));
            return Map.of("added", z.id());
        }));
    }

    /** {@code PUT /api/wind}: {@code {"speed": m/s, "from": deg, "gust": m/s}}, as a scenario's {@code addWind}. */
    private void setWind(Context ctx) {
        JsonNode n = body(ctx);
        ctx.json(call(w -> {
            LoadResult<org.uavta.model.Wind> r = ScenarioLoader.wind("request", n);
            if (r instanceof LoadResult.Rejected<org.uavta.model.Wind> rej) {
                throw BadRequest.of(rej.problems());
            }
            org.uavta.model.Wind wind = ((LoadResult.Loaded<org.uavta.model.Wind>) r).value();
            w.sim().setWind(wind);
            w.controller().setWind(wind);
            w.journalCommand(command(w).set("addWind", n.deepCopy()));
            return ConsoleViews.wind(wind);
        }));
    }

    /** A command for the journal: a scenario event at the operation's time. */
    private static ObjectNode command(LiveOperation.World w) {
        return JSON.createObjectNode().put("at", w.sim().now().millis());
    }

    /** A mission or zone as the operator gave it, with the id it got and its frame said (local metres unless it said). */
    private static ObjectNode asGiven(JsonNode request, String id) {
        ObjectNode n = (ObjectNode) request.deepCopy();
        n.put("id", id);
        if (!n.has("crs")) {
            n.put("crs", "local");
        }
        return n;
    }

    /** {@code {"tRep": s, "budgetMs": ms}}, either or both: t_rep in [0, 600] s, the planning budget in [10, 600000] ms. */
    private void settings(Context ctx) {
        JsonNode n = body(ctx);
        List<String> errors = new java.util.ArrayList<>();
        n.fieldNames().forEachRemaining(f -> {
            if (!f.equals("tRep") && !f.equals("budgetMs")) {
                errors.add("$." + f + ": unknown field (known: tRep, budgetMs)");
            }
        });
        JsonNode t = n.get("tRep");
        JsonNode b = n.get("budgetMs");
        if (t != null && !(t.isNumber() && t.asDouble() >= 0 && t.asDouble() <= 600)) {
            errors.add("$.tRep: value " + t + " out of range: must be a number in [0, 600] s");
        }
        if (b != null && !(b.canConvertToLong() && b.isIntegralNumber() && b.asLong() >= 10 && b.asLong() <= 600_000)) {
            errors.add("$.budgetMs: value " + b + " out of range: must be an integer in [10, 600000] ms");
        }
        if (!errors.isEmpty()) {
            throw new BadRequest(errors);
        }
        ctx.json(call(w -> {
            var c = w.controller().config();
            var limits = b == null ? c.limits() : c.limits().withWallClock(java.time.Duration.ofMillis(b.asLong()));
            w.controller().reconfigure(c.with(t == null ? c.tRepSeconds() : t.asDouble(), limits));
            return ConsoleViews.settings(w.controller().config());
        }));
    }

    private void vehicle(Context ctx, String what) {
        String id = ctx.pathParam("id");
        ctx.json(call(w -> {
            if (!w.sim().vehicles().contains(id)) {
                throw new BadRequest("$", "no vehicle \"" + id + "\" in the fleet");
            }
            if (w.sim().gone(id) || w.controller().outOfOperation().containsKey(id)) {
                throw new BadRequest("$", "vehicle " + id + " is out of the operation already");
            }
            if (what.equals("lose")) {
                w.sim().lose(id);
                w.journalCommand(command(w).put("lose", id));
            } else {
                w.controller().sendHome(id, "the operator sends it home");
                w.journalCommand(command(w).put("land", id));
            }
            return Map.of(what, id);
        }));
    }

    /** Sends what happened since the last time and where the vehicles are to every open page. */
    private void stream() {
        try {
            if (clients.isEmpty()) {
                pendingEvents.clear();
                return;
            }
            List<ConsoleViews.Event> evs = new java.util.ArrayList<>();
            for (ConsoleViews.Event e; (e = pendingEvents.poll()) != null; ) {
                evs.add(e);
            }
            ObjectNode pos = JSON.createObjectNode();
            // the operation's time with the positions: the page's forms count "in s" from it
            ObjectNode now = op.call(w -> {
                ObjectNode n = JSON.createObjectNode();
                n.put("now", w.sim().now().millis());
                n.set("fleet", JSON.valueToTree(ConsoleViews.fleet(w)));
                return n;
            }).get(CALL_TIMEOUT_MS, TimeUnit.MILLISECONDS);
            pos.setAll(now);
            String positions = JSON.writeValueAsString(pos);
            for (SseClient c : clients) {
                if (c.terminated()) {
                    clients.remove(c);
                    continue;
                }
                for (ConsoleViews.Event e : evs) {
                    c.sendEvent("run", JSON.writeValueAsString(e));
                }
                c.sendEvent("positions", positions);
            }
        } catch (Exception e) {
            LOG.debug("stream: {}", e.toString());
        }
    }

    /** Stops serving (the operation goes on; close it apart). */
    @Override
    public void close() {
        streamer.shutdownNow();
        clients.forEach(SseClient::close);
        app.stop();
    }
}
