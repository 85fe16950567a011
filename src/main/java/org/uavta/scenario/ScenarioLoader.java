package org.uavta.scenario;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;

import com.fasterxml.jackson.databind.JsonNode;
import org.uavta.decompose.Geometry;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Constants;
import org.uavta.model.Mission;
import org.uavta.model.NoFlyZone;
import org.uavta.model.MissionTooLargeException;
import org.uavta.model.Payload;
import org.uavta.model.Point;
import org.uavta.model.Vehicle;
import org.uavta.json.InputProblem;
import org.uavta.json.Json;
import org.uavta.json.LoadResult;

/**
 * Reads scenario files (the format is documented in {@code docs/scenario-format.md}). Every
 * problem in a file is reported, each with the file, the JSON path and the value; nothing
 * but a {@link LoadResult} comes out, whatever the input.
 */
public final class ScenarioLoader {


    private ScenarioLoader() {
    }

    /** Reads a scenario file; its {@code uavTypes} path, if any, is relative to the file's folder. */
    public static LoadResult<Scenario> load(Path file) {
        String name = file.toString();
        Json.Tree tree = Json.readTree(file);
        if (tree.node() == null) {
            return new LoadResult.Rejected<>(tree.problems());
        }
        try {
            return read(name, tree.node(), file.toAbsolutePath().getParent());
        } catch (RuntimeException e) {
            // a defect of ours, not of the file; still reported as data with what we know
            return new LoadResult.Rejected<>(List.of(new InputProblem(name, "$",
                    "internal error while reading the file: " + e)));
        }
    }

    /**
     * Reads a fleet file: an empty operation, to which an operator adds missions live. It is a
     * scenario without its events: {@code fleet} and, as in a scenario, {@code uavTypes},
     * {@code world}, {@code origin}, {@code crs}, {@code constants}, {@code noFlyZones},
     * {@code description}; {@code name} defaults to the file's name and {@code spawnAt} to 0.
     */
    public static LoadResult<Scenario> loadFleet(Path file) {
        String name = file.toString();
        Json.Tree tree = Json.readTree(file);
        if (tree.node() == null) {
            return new LoadResult.Rejected<>(tree.problems());
        }
        if (!tree.node().isObject()) {
            return new LoadResult.Rejected<>(List.of(new InputProblem(name, "$", "expected an object with \"fleet\", got "
                    + JsonInput.show(tree.node()))));
        }
        if (tree.node().has("events")) {
            return new LoadResult.Rejected<>(List.of(new InputProblem(name, "$.events",
                    "a fleet file has no events (a scenario has: serve it as SCENARIO)")));
        }
        com.fasterxml.jackson.databind.node.ObjectNode n = (com.fasterxml.jackson.databind.node.ObjectNode) tree.node().deepCopy();
        if (!n.has("name")) {
            n.put("name", file.getFileName().toString().replaceFirst("\\.json$", ""));
        }
        if (!n.has("spawnAt")) {
            n.put("spawnAt", 0);
        }
        n.putArray("events");
        return read(name, n, file.toAbsolutePath().getParent());
    }

    /**
     * Reads a scenario from a JSON tree.
     *
     * @param file   the file name used in messages
     * @param tree   the parsed JSON
     * @param folder folder that relative paths in it start from, or null for none
     */
    public static LoadResult<Scenario> read(String file, JsonNode tree, Path folder) {
        JsonInput in = new JsonInput(file);
        Optional<JsonInput.Obj> rootOpt = in.object(tree, "$");
        if (rootOpt.isEmpty()) {
            return new LoadResult.Rejected<>(in.problems());
        }
        JsonInput.Obj root = rootOpt.get();
        Optional<String> name = root.text("name", true);
        String description = root.text("description", false).orElse("");
        JsonNode[] typesTree = {null};
        UavTypeCatalog catalog = catalog(in, root, folder, typesTree);
        WorldBounds world = root.field("world", false).flatMap(n -> world(in, n, root.path("world"))).orElse(WorldBounds.THESIS);
        Optional<GeoFrame> origin = root.field("origin", false).flatMap(n -> origin(in, n, root.path("origin")));
        boolean originGiven = root.has("origin");
        MissionReader.Crs crs = root.text("crs", false).flatMap(c -> MissionReader.Crs.read(in, c, root.path("crs"), origin, originGiven))
                .orElse(MissionReader.Crs.LOCAL);
        Constants constants = root.field("constants", false).flatMap(n -> constants(in, n, root.path("constants")))
                .orElse(Constants.DEFAULT);
        if (!SizeLimits.kept(in, tree, constants)) {
            return new LoadResult.Rejected<>(in.problems());
        }
        Optional<Long> spawnAt = root.integer("spawnAt", true, 0);
        Optional<Long> endAt = root.integer("endAt", false, 0);
        List<FleetEntry> fleet = root.field("fleet", true)
                .map(n -> fleet(in, n, root.path("fleet"), catalog, world, crs)).orElse(List.of());
        Map<String, String> missionPaths = new HashMap<>();
        MissionReader.MissionCrs crsOf = new MissionReader.MissionCrs(crs, origin, originGiven);
        Map<String, String> zonePaths = new HashMap<>();
        List<ScenarioEvent> zones = new ArrayList<>();
        root.field("noFlyZones", false).ifPresent(n -> zones.addAll(staticZones(in, n, root.path("noFlyZones"), crsOf, zonePaths)));
        List<ScenarioEvent> events = new ArrayList<>();
        // the scenario's wind blows from the start, before anything is planned
        root.field("wind", false).flatMap(n -> EventReader.wind(in, n, root.path("wind")))
                .ifPresent(w -> events.add(new ScenarioEvent.SetWind(AbsoluteTime.ZERO, w)));
        events.addAll(zones);
        events.addAll(root.field("events", true)
                .map(n -> EventReader.events(in, n, root.path("events"), spawnAt.orElse(0L), missionPaths, MissionReader.Vocabulary.of(catalog, fleet), crsOf,
                        zonePaths, fleet, crs))
                .orElse(List.of()));
        events.sort(Comparator.comparing(ScenarioEvent::at));
        root.done();
        if (endAt.isPresent() && spawnAt.isPresent() && endAt.get() <= spawnAt.get()) {
            in.report(root.path("endAt"), "value " + endAt.get() + " must lie after spawnAt (" + spawnAt.get() + ")");
        }
        if (in.hasProblems()) {
            return new LoadResult.Rejected<>(in.problems());
        }
        inTheLocalFrame(in, events, missionPaths);
        if (in.hasProblems()) {
            return new LoadResult.Rejected<>(in.problems());
        }
        airspaceCheck(in, fleet, events, constants, missionPaths, zonePaths, root.path("fleet"));
        if (in.hasProblems()) {
            return new LoadResult.Rejected<>(in.problems());
        }
        com.fasterxml.jackson.databind.node.ObjectNode source = (com.fasterxml.jackson.databind.node.ObjectNode) tree.deepCopy();
        if (typesTree[0] != null) {
            source.set("uavTypes", typesTree[0]);
        }
        Scenario scenario = new Scenario(name.orElseThrow(), description, world, constants,
                AbsoluteTime.ofMillis(spawnAt.orElseThrow()), fleet, events, endAt.map(AbsoluteTime::ofMillis), origin,
                Optional.of(source));
        sizeCheck(in, scenario, missionPaths);
        if (in.hasProblems()) {
            return new LoadResult.Rejected<>(in.problems());
        }
        return new LoadResult.Loaded<>(scenario);
    }

    /** The zones of {@code noFlyZones}, known from the start. */
    private static List<ScenarioEvent> staticZones(JsonInput in, JsonNode n, String path, MissionReader.MissionCrs crsOf,
                                                   Map<String, String> zonePaths) {
        List<ScenarioEvent> zones = new ArrayList<>();
        List<JsonNode> items = in.array(n, path).orElse(List.of());
        for (int i = 0; i < items.size(); i++) {
            EventReader.zone(in, items.get(i), path + "[" + i + "]", crsOf, zonePaths)
                    .ifPresent(z -> zones.add(new ScenarioEvent.AddZone(AbsoluteTime.ZERO, z)));
        }
        return zones;
    }

    /** Every mission's points lie within {@link WorldBounds#LOCAL_FRAME_LIMIT} of the local frame's origin (else said at the mission). */
    private static void inTheLocalFrame(JsonInput in, List<ScenarioEvent> events, Map<String, String> missionPaths) {
        for (ScenarioEvent e : events) {
            if (e instanceof ScenarioEvent.AddMission a) {
                for (Point q : a.mission().geometry()) {
                    if (Math.abs(q.x()) > WorldBounds.LOCAL_FRAME_LIMIT || Math.abs(q.y()) > WorldBounds.LOCAL_FRAME_LIMIT) {
                        in.report(missionPaths.get(a.mission().id()), "mission " + a.mission().id() + " has the point " + q
                                + String.format(java.util.Locale.ROOT, ", more than %.0f km from the origin of the local frame",
                                WorldBounds.LOCAL_FRAME_LIMIT / 1000));
                        break;
                    }
                }
            }
        }
    }

    /**
     * Decomposes every mission of the scenario as the operation would (the fleet where it
     * spawns, the operator's actions in order), so that a mission too large for the limits,
     * or one that cannot be decomposed, is refused at load time with its JSON path. The
     * decomposers refuse before they build, so this takes a moment even for absurd input.
     */
    private static void sizeCheck(JsonInput in, Scenario s, Map<String, String> missionPaths) {
        try {
            ScenarioModels.at(s, s.events().isEmpty() ? s.spawnAt() : s.events().get(s.events().size() - 1).at());
        } catch (MissionTooLargeException e) {
            String path = missionPaths.getOrDefault(e.missionId(), "$.events");
            in.report(e.field().isEmpty() ? path : path + "." + e.field(), e.getMessage());
        } catch (IllegalArgumentException e) {
            in.report("$.events", e.getMessage());
        }
    }

    /**
     * The scenario's UAV types: the bundled catalogue, the catalogue file {@code uavTypes} names
     * (relative to {@code folder}), or one written in place as an object; {@code tree[0]} gets
     * a file's JSON, so that the scenario's source can hold it in place.
     */
    private static UavTypeCatalog catalog(JsonInput in, JsonInput.Obj root, Path folder, JsonNode[] tree) {
        if (!root.has("uavTypes")) {
            return UavTypeCatalog.bundled();
        }
        JsonNode given = root.field("uavTypes", false).orElseThrow();
        if (given.isObject()) {
            // written in place: its problems under the scenario's own paths
            LoadResult<UavTypeCatalog> r = UavTypeCatalog.read(in.file(), given);
            if (r instanceof LoadResult.Rejected<UavTypeCatalog> rej) {
                rej.problems().forEach(q -> in.report(root.path("uavTypes") + q.path().substring(1), q.message()));
                return null;
            }
            return ((LoadResult.Loaded<UavTypeCatalog>) r).value();
        }
        Optional<String> ref = root.text("uavTypes", false);
        if (ref.isEmpty()) {
            return null;
        }
        Path p = folder == null ? Path.of(ref.get()) : folder.resolve(ref.get()).normalize();
        if (!Files.exists(p)) {
            in.report(root.path("uavTypes"), "no such file \"" + ref.get() + "\" (looked for " + p + ")");
            return null;
        }
        if (!Files.isRegularFile(p)) {
            in.report(root.path("uavTypes"), "\"" + ref.get() + "\" is not a regular file" + (Files.isDirectory(p) ? " (a folder)" : "")
                    + " (" + p + "): a UAV type catalogue is a JSON file");
            return null;
        }
        Json.Tree t = Json.readTree(p);
        tree[0] = t.node();
        LoadResult<UavTypeCatalog> r = t.node() == null ? new LoadResult.Rejected<>(t.problems()) : UavTypeCatalog.read(p.toString(), t.node());
        if (r instanceof LoadResult.Rejected<UavTypeCatalog> rej) {
            for (InputProblem q : rej.problems()) {
                in.report(root.path("uavTypes"), "in " + q);
            }
            return null;
        }
        return ((LoadResult.Loaded<UavTypeCatalog>) r).value();
    }

    /** {@code {"lat": degrees north, "lon": degrees east}} (WGS84): where the local frame's origin is. */
    private static Optional<GeoFrame> origin(JsonInput in, JsonNode n, String path) {
        return in.object(n, path).flatMap(o -> {
            var lat = o.number("lat", true, v -> v >= -80 && v <= 84, "in [-80, 84] degrees");
            var lon = o.number("lon", true, v -> v >= -180 && v <= 180, "in [-180, 180] degrees");
            o.done();
            return lat.isPresent() && lon.isPresent() ? Optional.of(new GeoFrame(lat.get(), lon.get())) : Optional.empty();
        });
    }

    private static Optional<WorldBounds> world(JsonInput in, JsonNode n, String path) {
        return in.object(n, path).flatMap(o -> {
            var xMin = o.number("xMin", true, v -> true, "a number");
            var xMax = o.number("xMax", true, v -> true, "a number");
            var yMin = o.number("yMin", true, v -> true, "a number");
            var yMax = o.number("yMax", true, v -> true, "a number");
            o.done();
            if (xMin.isEmpty() || xMax.isEmpty() || yMin.isEmpty() || yMax.isEmpty()) {
                return Optional.empty();
            }
            try {
                return Optional.of(new WorldBounds(xMin.get(), xMax.get(), yMin.get(), yMax.get()));
            } catch (IllegalArgumentException e) {
                in.report(path, e.getMessage());
                return Optional.empty();
            }
        });
    }

    private static Optional<Constants> constants(JsonInput in, JsonNode n, String path) {
        return in.object(n, path).flatMap(o -> {
            double fl = o.number("flightLength", false, v -> v > 0, "> 0 m").orElse(Constants.DEFAULT.flightLength());
            double pa = o.number("planAheadLimit", false, v -> v > 0, "> 0 s").orElse(Constants.DEFAULT.planAheadLimit());
            long perMission = o.integer("maxTasksPerMission", false, 1).orElse((long) Constants.MAX_TASKS_PER_MISSION);
            long perOperation = o.integer("maxTasksPerOperation", false, 1).orElse((long) Constants.MAX_TASKS_PER_OPERATION);
            double clearance = o.number("noFlyClearance", false, v -> v >= 0 && v <= 10_000, "in [0, 10000] m")
                    .orElse(Constants.NO_FLY_CLEARANCE);
            double reserve = o.number("enduranceReserve", false, v -> v >= 0 && v < 1, "in [0, 1)").orElse(Constants.ENDURANCE_RESERVE);
            long zones = o.integer("maxZones", false, 0).orElse((long) Constants.MAX_ZONES);
            long events = o.integer("maxEvents", false, 0).orElse((long) Constants.MAX_EVENTS);
            long vertices = o.integer("maxVertices", false, 3).orElse((long) Constants.MAX_VERTICES);
            o.done();
            if (zones > 10_000 || events > 1_000_000 || vertices > 1_000_000) {
                in.report(path, "maxZones, maxEvents and maxVertices must be at most 10000, 1000000 and 1000000, got " + zones + ", "
                        + events + " and " + vertices);
                return Optional.empty();
            }
            if (perMission > 1_000_000 || perOperation > 1_000_000) {
                in.report(path, "maxTasksPerMission and maxTasksPerOperation must be at most 1000000, got " + perMission + " and "
                        + perOperation);
                return Optional.empty();
            }
            try {
                return Optional.of(new Constants(fl, pa, (int) perMission, (int) perOperation, clearance, reserve, (int) zones, (int) events,
                        (int) vertices));
            } catch (IllegalArgumentException e) {
                in.report(path, e.getMessage());
                return Optional.empty();
            }
        });
    }

    private static List<FleetEntry> fleet(JsonInput in, JsonNode n, String path, UavTypeCatalog catalog, WorldBounds world, MissionReader.Crs crs) {
        List<FleetEntry> out = new ArrayList<>();
        Set<String> ids = new HashSet<>();
        List<JsonNode> items = in.array(n, path).orElse(List.of());
        if (items.isEmpty() && n != null && n.isArray()) {
            in.report(path, "the fleet needs at least one vehicle");
        }
        for (int i = 0; i < items.size(); i++) {
            String p = path + "[" + i + "]";
            in.object(items.get(i), p).ifPresent(o -> {
                Optional<String> id = o.text("id", true);
                Optional<String> typeName = o.text("type", true);
                Optional<Point> pos = o.field("position", true).flatMap(v -> MissionReader.point(in, v, o.path("position"), crs));
                Optional<Point> home = o.field("home", false).flatMap(v -> MissionReader.point(in, v, o.path("home"), crs));
                Optional<Double> endurance = o.number("endurance", false, v -> v >= 0, ">= 0 s");
                boolean overrides = o.has("payload");
                Optional<Payload> payload = o.field("payload", false).flatMap(v -> UavTypeCatalog.readPayload(in, v, o.path("payload")));
                o.done();
                id.ifPresent(s -> {
                    if (!ids.add(s)) {
                        in.report(o.path("id"), "duplicate vehicle id \"" + s + "\"");
                    }
                });
                Optional<UavType> type = Optional.empty();
                if (typeName.isPresent() && catalog != null) {
                    type = catalog.type(typeName.get());
                    if (type.isEmpty()) {
                        in.report(o.path("type"), "unknown UAV type \"" + typeName.get() + "\" (known: "
                                + String.join(", ", catalog.names()) + ")");
                    }
                }
                pos.ifPresent(q -> {
                    if (!world.contains(q)) {
                        in.report(o.path("position"), "position " + q + " lies outside the world " + world);
                    }
                });
                if (id.isPresent() && type.isPresent() && pos.isPresent()) {
                    UavType t = type.get();
                    Vehicle v = t.vehicle(id.get(), pos.get(), endurance.orElse(t.endurance()));
                    if (overrides && payload.isEmpty()) {
                        return;
                    }
                    out.add(new FleetEntry(t.name(), payload.map(v::withPayload).orElse(v), home.orElse(pos.get()), t.jsbsim()));
                }
            });
        }
        return out;
    }


    /**
     * A mission given on its own, as in a scenario's {@code add} (and its own {@code crs}), read
     * against a scenario's fleet and origin: what the operator console receives. Errors name
     * {@code source} and the JSON path from {@code $}.
     *
     * @param existing the ids of the missions the operation has (an id given again is refused)
     */
    public static LoadResult<Mission> mission(String source, JsonNode node, Scenario s, java.util.Set<String> existing) {
        JsonInput in = new JsonInput(source);
        MissionReader.Crs crs = MissionReader.Crs.LOCAL;
        Map<String, Integer> autoIds = new HashMap<>();
        for (String id : existing) {
            // automatic ids (M1, ME2, ...) go on after those taken
            java.util.regex.Matcher m = java.util.regex.Pattern.compile("^([A-Z]+)(\\d+)$").matcher(id);
            if (m.matches()) {
                autoIds.merge(m.group(1), Integer.parseInt(m.group(2)), Math::max);
            }
        }
        Optional<Mission> m = MissionReader.mission(in, node, "$", autoIds, MissionReader.Vocabulary.of(null, s.fleet()), new MissionReader.MissionCrs(crs, s.origin(), s.origin().isPresent()));
        if (m.isPresent() && existing.contains(m.get().id())) {
            in.report("$.id", "duplicate mission id \"" + m.get().id() + "\"");
        }
        if (in.hasProblems() || m.isEmpty()) {
            return new LoadResult.Rejected<>(in.problems().isEmpty() ? List.of(new InputProblem(source, "$", "no mission")) : in.problems());
        }
        return new LoadResult.Loaded<>(m.get());
    }

    /**
     * A no-fly zone given on its own, as in a scenario's {@code addZone}, read against a
     * scenario's origin; active from {@code now} at the earliest. Errors name {@code source} and the JSON path.
     *
     * @param existing the ids of the zones the operation has
     */
    public static LoadResult<NoFlyZone> zone(String source, JsonNode node, Scenario s, java.util.Set<String> existing, AbsoluteTime now) {
        JsonInput in = new JsonInput(source);
        Map<String, String> paths = new HashMap<>();
        existing.forEach(id -> paths.put(id, "the operation"));
        Optional<NoFlyZone> z = EventReader.zone(in, node, "$", new MissionReader.MissionCrs(MissionReader.Crs.LOCAL, s.origin(), s.origin().isPresent()), paths);
        if (in.hasProblems() || z.isEmpty()) {
            return new LoadResult.Rejected<>(in.problems().isEmpty() ? List.of(new InputProblem(source, "$", "no zone")) : in.problems());
        }
        NoFlyZone zone = z.get();
        if (zone.from().isBefore(now)) {
            if (zone.until().isPresent() && !zone.until().get().isAfter(now)) {
                return new LoadResult.Rejected<>(List.of(new InputProblem(source, "$.until", "value " + zone.until().get().millis()
                        + " ms lies in the past (now " + now.millis() + " ms)")));
            }
            zone = new NoFlyZone(zone.id(), zone.ring(), now, zone.until());
        }
        return new LoadResult.Loaded<>(zone);
    }

    /** A wind given on its own, as in a scenario's {@code addWind}. Errors name {@code source} and the JSON path. */
    public static LoadResult<org.uavta.model.Wind> wind(String source, JsonNode node) {
        JsonInput in = new JsonInput(source);
        Optional<org.uavta.model.Wind> w = EventReader.wind(in, node, "$");
        if (in.hasProblems() || w.isEmpty()) {
            return new LoadResult.Rejected<>(in.problems().isEmpty() ? List.of(new InputProblem(source, "$", "no wind")) : in.problems());
        }
        return new LoadResult.Loaded<>(w.get());
    }

    /**
     * Restricted airspace against the fleet and the missions: no vehicle may start inside a zone
     * active when the fleet spawns (nothing could bring it out), and no mission may lie wholly
     * inside a zone active when it is added (nothing of it could be flown).
     */
    private static void airspaceCheck(JsonInput in, List<FleetEntry> fleet, List<ScenarioEvent> events, Constants constants,
                                      Map<String, String> missionPaths, Map<String, String> zonePaths, String fleetPath) {
        List<NoFlyZone> zones = events.stream().filter(e -> e instanceof ScenarioEvent.AddZone).map(e -> ((ScenarioEvent.AddZone) e).zone())
                .toList();
        if (zones.isEmpty()) {
            return;
        }
        for (int i = 0; i < fleet.size(); i++) {
            Point p = fleet.get(i).vehicle().position();
            org.locationtech.jts.geom.Point at = org.uavta.decompose.Geometry.FACTORY.createPoint(new org.locationtech.jts.geom.Coordinate(p.x(), p.y()));
            for (NoFlyZone z : zones) {
                if (z.from().equals(AbsoluteTime.ZERO) && z.polygon().intersects(at)) {
                    in.report(fleetPath + "[" + i + "].position", "vehicle " + fleet.get(i).id() + " starts at " + p
                            + ", inside no-fly zone " + z.id() + " (" + zonePaths.get(z.id()) + ")");
                }
            }
        }
        for (ScenarioEvent e : events) {
            if (!(e instanceof ScenarioEvent.AddMission a) || a.mission().coveredArea().isEmpty()) {
                continue;
            }
            org.locationtech.jts.geom.Polygon area = org.uavta.decompose.Geometry.polygon(a.mission().coveredArea().get());
            for (NoFlyZone z : zones) {
                if (z.activeFrom(a.at()) && !z.from().isAfter(a.at()) && z.polygon().covers(area)) {
                    in.report(missionPaths.get(a.mission().id()), "mission " + a.mission().id() + " lies wholly inside no-fly zone "
                            + z.id() + " (" + zonePaths.get(z.id()) + "): nothing of it may be flown");
                }
            }
        }
    }

}
