package org.uavta.scenario;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import com.fasterxml.jackson.databind.JsonNode;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Area;
import org.uavta.model.NoFlyZone;
import org.uavta.model.Point;
import org.uavta.model.Vehicle;

/**
 * Reads a scenario's events (missions added and ended, zones added and removed, faults: losses,
 * landings, links down, rejoins), each error named by its JSON path.
 */
final class EventReader {

    private EventReader() {
    }

    static List<ScenarioEvent> events(JsonInput in, JsonNode n, String path, long spawnAt, Map<String, String> missionPaths,
                                              MissionReader.Vocabulary words, MissionReader.MissionCrs crsOf, Map<String, String> zonePaths, List<FleetEntry> fleet,
                                              MissionReader.Crs crs) {
        List<ScenarioEvent> out = new ArrayList<>();
        Map<String, FleetEntry> fleetIds = new java.util.LinkedHashMap<>();
        fleet.forEach(f -> fleetIds.put(f.id(), f));
        // vehicles lost or landed by the events so far (a rejoin needs one), by when
        Map<String, Long> gone = new HashMap<>();
        FaultContext fctx = new FaultContext(fleetIds, gone, crs);
        Map<String, Long> addedAt = new HashMap<>();
        Map<String, Integer> autoIds = new HashMap<>();
        List<JsonNode> items = in.array(n, path).orElse(List.of());
        List<Integer> order = new ArrayList<>();
        for (int i = 0; i < items.size(); i++) {
            order.add(i);
        }
        // stable time order; ids of ended missions are resolved against earlier additions
        order.sort(Comparator.comparingLong(i -> {
            JsonNode at = items.get(i).get("at");
            return at != null && at.isIntegralNumber() ? at.longValue() : Long.MAX_VALUE;
        }));
        Context c = new Context(in, spawnAt, missionPaths, words, crsOf, zonePaths, addedAt, autoIds, out);
        for (int i : order) {
            String p = path + "[" + i + "]";
            in.object(items.get(i), p).ifPresent(o -> {
                Optional<Long> at = o.integer("at", true, 0);
                boolean hasAdd = o.has("add");
                boolean hasEnd = o.has("end");
                boolean hasAddZone = o.has("addZone");
                boolean hasRemoveZone = o.has("removeZone");
                boolean hasWind = o.has("addWind");
                List<String> faults = List.of("lose", "land", "linkLoss", "rejoin", "setHome");
                long nFaults = faults.stream().filter(o::has).count();
                int kinds = (hasAdd ? 1 : 0) + (hasEnd ? 1 : 0) + (hasAddZone ? 1 : 0) + (hasRemoveZone ? 1 : 0) + (hasWind ? 1 : 0)
                        + (int) nFaults;
                if (kinds != 1) {
                    in.report(p, "an event needs exactly one of \"add\" (a mission), \"end\" (a mission id), \"addZone\" (a no-fly zone),"
                            + " \"removeZone\" (a zone id), \"addWind\" (a wind), \"lose\", \"land\" (a vehicle id), \"linkLoss\","
                            + " \"rejoin\" or \"setHome\"");
                    for (String k : List.of("add", "end", "addZone", "removeZone", "addWind", "priority", "stability", "lose", "land",
                            "linkLoss", "rejoin", "setHome")) {
                        o.field(k, false);
                    }
                    o.done();
                    return;
                }
                if (nFaults == 1) {
                    fault(in, o, at, fctx, out);
                    return;
                }
                if (hasWind) {
                    addWind(c, o, at);
                } else if (hasAddZone) {
                    addZone(c, o, at);
                } else if (hasRemoveZone) {
                    removeZone(c, o, at);
                } else if (hasAdd) {
                    addMission(c, o, at);
                } else {
                    endMission(c, o, at);
                }
            });
        }
        return out;
    }

    /** What the readers of the events share: the input, the ids seen so far (by path), and the events read. */
    private record Context(JsonInput in, long spawnAt, Map<String, String> missionPaths, MissionReader.Vocabulary words,
                           MissionReader.MissionCrs crsOf, Map<String, String> zonePaths, Map<String, Long> addedAt,
                           Map<String, Integer> autoIds, List<ScenarioEvent> out) {
    }

    /** Fastest wind a scenario may give, m/s (a hurricane's): a larger one is a typo. */
    static final double MAX_WIND = 70;

    /**
     * A wind: {@code speed} (m/s, 0 to {@link #MAX_WIND}), {@code from} (degrees clockwise from
     * north it blows from, 0 to below 360) and optionally {@code gust} (m/s, the standard
     * deviation of the gusts about it, 0 to the speed's half plus 5).
     */
    static Optional<org.uavta.model.Wind> wind(JsonInput in, JsonNode n, String path) {
        return in.object(n, path).flatMap(o -> {
            Optional<Double> speed = o.number("speed", true, v -> v >= 0 && v <= MAX_WIND, "in [0, " + (int) MAX_WIND + "] m/s");
            Optional<Double> from = o.number("from", true, v -> v >= 0 && v < 360, "in [0, 360) degrees");
            Optional<Double> gust = o.number("gust", false, v -> v >= 0 && v <= 25, "in [0, 25] m/s");
            o.done();
            if (speed.isEmpty() || from.isEmpty()) {
                return Optional.empty();
            }
            return Optional.of(new org.uavta.model.Wind(speed.get(), from.get(), gust.orElse(0.0)));
        });
    }

    /** {@code addWind}: the wind from the event's time on. */
    private static void addWind(Context c, JsonInput.Obj o, Optional<Long> at) {
        Optional<JsonNode> w = o.field("addWind", true);
        o.done();
        w.flatMap(wn -> wind(c.in(), wn, o.path("addWind")))
                .ifPresent(wind -> at.ifPresent(t -> c.out().add(new ScenarioEvent.SetWind(AbsoluteTime.ofMillis(t), wind))));
    }

    /** {@code addZone}: a zone known from the event's time, active from its {@code from}. */
    private static void addZone(Context c, JsonInput.Obj o, Optional<Long> at) {
        Optional<JsonNode> zn = o.field("addZone", true);
        o.done();
        zn.flatMap(z -> zone(c.in(), z, o.path("addZone"), c.crsOf(), c.zonePaths())).ifPresent(z -> at.ifPresent(t -> {
            NoFlyZone known = z.from().millis() < t ? new NoFlyZone(z.id(), z.ring(), AbsoluteTime.ofMillis(t), z.until()) : z;
            if (known.until().isPresent() && !known.until().get().isAfter(known.from())) {
                c.in().report(o.path("addZone") + ".until", "value " + known.until().get().millis()
                        + " ms does not lie after the event's time " + t + " ms");
            } else {
                c.out().add(new ScenarioEvent.AddZone(AbsoluteTime.ofMillis(t), known));
            }
        }));
    }

    /** {@code removeZone}: the end of a zone added before. */
    private static void removeZone(Context c, JsonInput.Obj o, Optional<Long> at) {
        Optional<String> id = o.text("removeZone", true);
        o.done();
        if (id.isPresent() && at.isPresent()) {
            if (!c.zonePaths().containsKey(id.get())) {
                c.in().report(o.path("removeZone"), "no no-fly zone \"" + id.get() + "\" is added before " + at.get() + " ms");
            } else {
                c.out().add(new ScenarioEvent.EndZone(AbsoluteTime.ofMillis(at.get()), id.get()));
            }
        }
    }

    /** {@code add}: a mission, with its priority and stability weight, once the fleet is in the air. */
    private static void addMission(Context c, JsonInput.Obj o, Optional<Long> at) {
        JsonInput in = c.in();
        Optional<JsonNode> m = o.field("add", true);
        Optional<Double> priority = o.number("priority", false, v -> v > 0, "> 0");
        Optional<Double> stability = o.number("stability", false, v -> v >= 0, ">= 0");
        o.done();
        at.ifPresent(t -> {
            if (t < c.spawnAt()) {
                in.report(o.path("at"), "value " + t + " lies before spawnAt (" + c.spawnAt()
                        + "): a mission needs the fleet in the air");
            }
        });
        m.flatMap(mn -> MissionReader.mission(in, mn, o.path("add"), c.autoIds(), c.words(), c.crsOf())).ifPresent(mission -> {
            if (c.addedAt().containsKey(mission.id())) {
                in.report(o.path("add") + ".id", "duplicate mission id \"" + mission.id() + "\"");
            } else if (at.isPresent()) {
                c.addedAt().put(mission.id(), at.get());
                c.missionPaths().put(mission.id(), o.path("add"));
                c.out().add(new ScenarioEvent.AddMission(AbsoluteTime.ofMillis(at.get()), mission,
                        priority.orElse(mission.defaultPriority()),
                        stability.map(java.util.OptionalDouble::of).orElse(java.util.OptionalDouble.empty())));
            }
        });
    }

    /** {@code end}: the end of a mission added before. */
    private static void endMission(Context c, JsonInput.Obj o, Optional<Long> at) {
        Optional<String> id = o.text("end", true);
        o.done();
        if (id.isPresent() && at.isPresent()) {
            Long added = c.addedAt().get(id.get());
            if (added == null) {
                c.in().report(o.path("end"), "no mission \"" + id.get() + "\" is added before " + at.get() + " ms");
            } else {
                c.out().add(new ScenarioEvent.EndMission(AbsoluteTime.ofMillis(at.get()), id.get()));
            }
        }
    }

    /** What a vehicle fault event is read against. */
    record FaultContext(Map<String, FleetEntry> fleet, Map<String, Long> gone, MissionReader.Crs crs) {
    }
    /**
     * A vehicle fault: {@code "lose": id}, {@code "land": id}, {@code "linkLoss": {"vehicle": id,
     * "seconds": s}}, {@code "rejoin": {"vehicle": id, "position": [x, y], "endurance": s}} (the
     * vehicle's type and payload as in the fleet; endurance default its type's), {@code "setHome":
     * {"vehicle": id, "position": [x, y]}}.
     */
    static void fault(JsonInput in, JsonInput.Obj o, Optional<Long> at, FaultContext c, List<ScenarioEvent> out) {
        Optional<String> lose = o.text("lose", false);
        Optional<String> land = o.text("land", false);
        Optional<JsonNode> link = o.field("linkLoss", false);
        Optional<JsonNode> rejoin = o.field("rejoin", false);
        Optional<JsonNode> setHome = o.field("setHome", false);
        o.done();
        if (at.isEmpty()) {
            return;
        }
        AbsoluteTime t = AbsoluteTime.ofMillis(at.get());
        java.util.function.BiFunction<String, String, Optional<FleetEntry>> vehicle = (id, path) -> {
            FleetEntry f = c.fleet().get(id);
            if (f == null) {
                in.report(path, "no vehicle \"" + id + "\" in the fleet (known: " + String.join(", ", c.fleet().keySet()) + ")");
            }
            return Optional.ofNullable(f);
        };
        if (lose.isPresent() || land.isPresent()) {
            String key = lose.isPresent() ? "lose" : "land";
            String id = lose.orElseGet(land::get);
            vehicle.apply(id, o.path(key)).ifPresent(f -> {
                if (c.gone().containsKey(id)) {
                    in.report(o.path(key), "vehicle " + id + " is gone already (at " + c.gone().get(id) + " ms)");
                    return;
                }
                c.gone().put(id, at.get());
                out.add(lose.isPresent() ? new ScenarioEvent.Lose(t, id) : new ScenarioEvent.Land(t, id));
            });
            return;
        }
        if (link.isPresent()) {
            in.object(link.get(), o.path("linkLoss")).ifPresent(l -> {
                Optional<String> id = l.text("vehicle", true);
                Optional<Double> secs = l.number("seconds", true, v -> v > 0 && v <= 86_400, "in (0, 86400] s");
                l.done();
                if (id.isPresent() && secs.isPresent() && vehicle.apply(id.get(), l.path("vehicle")).isPresent()) {
                    out.add(new ScenarioEvent.LinkLoss(t, id.get(), secs.get()));
                }
            });
            return;
        }
        if (setHome.isPresent()) {
            in.object(setHome.get(), o.path("setHome")).ifPresent(h -> {
                Optional<String> id = h.text("vehicle", true);
                Optional<Point> pos = h.field("position", true).flatMap(v -> MissionReader.point(in, v, h.path("position"), c.crs()));
                h.done();
                if (id.isPresent() && pos.isPresent() && vehicle.apply(id.get(), h.path("vehicle")).isPresent()) {
                    out.add(new ScenarioEvent.SetHome(t, id.get(), pos.get()));
                }
            });
            return;
        }
        in.object(rejoin.orElseThrow(), o.path("rejoin")).ifPresent(r -> {
            Optional<String> id = r.text("vehicle", true);
            Optional<Point> pos = r.field("position", true).flatMap(v -> MissionReader.point(in, v, r.path("position"), c.crs()));
            Optional<Double> endurance = r.number("endurance", false, v -> v >= 0, ">= 0 s");
            r.done();
            if (id.isEmpty() || pos.isEmpty()) {
                return;
            }
            vehicle.apply(id.get(), r.path("vehicle")).ifPresent(f -> {
                if (!c.gone().containsKey(id.get())) {
                    in.report(r.path("vehicle"), "vehicle " + id.get() + " is not lost or landed before " + at.get() + " ms; only such a vehicle rejoins");
                    return;
                }
                c.gone().remove(id.get());
                Vehicle v = f.vehicle();
                out.add(new ScenarioEvent.Rejoin(t, new Vehicle(v.id(), pos.get(), endurance.orElse(v.tRem()), v.vMin(), v.vOpt(), v.vMax(),
                        v.payload(), v.turnRateDegPerS())));
            });
        });
    }
    /**
     * A no-fly zone: {@code id}, {@code area} (a bounding box or a simple polygon, in the
     * scenario's or the zone's own {@code crs}), and optionally {@code from} and {@code until}
     * (ms) when it is active.
     */
    static Optional<NoFlyZone> zone(JsonInput in, JsonNode n, String path, MissionReader.MissionCrs crsOf, Map<String, String> zonePaths) {
        return in.object(n, path).flatMap(o -> {
            Optional<String> id = o.text("id", true);
            boolean asksCrs = o.has("crs");
            Optional<MissionReader.Crs> own = o.text("crs", false).flatMap(c -> MissionReader.Crs.read(in, c, o.path("crs"), crsOf.origin(), crsOf.originGiven()));
            MissionReader.Crs crs = own.orElse(crsOf.scenario());
            Optional<Area> area = o.field("area", true).flatMap(a -> asksCrs && own.isEmpty() ? Optional.empty() : MissionReader.area(in, a, o.path("area"), crs));
            Optional<Long> from = o.integer("from", false, 0);
            Optional<Long> until = o.integer("until", false, 0);
            o.done();
            if (id.isPresent() && zonePaths.containsKey(id.get())) {
                in.report(o.path("id"), "duplicate no-fly zone id \"" + id.get() + "\" (first at " + zonePaths.get(id.get()) + ")");
                return Optional.empty();
            }
            if (id.isEmpty() || area.isEmpty()) {
                return Optional.empty();
            }
            if (until.isPresent() && until.get() <= from.orElse(0L)) {
                in.report(o.path("until"), "value " + until.get() + " ms must lie after \"from\" (" + from.orElse(0L) + " ms)");
                return Optional.empty();
            }
            try {
                NoFlyZone z = new NoFlyZone(id.get(), area.get().vertices(), AbsoluteTime.ofMillis(from.orElse(0L)),
                        until.map(AbsoluteTime::ofMillis));
                zonePaths.put(z.id(), path);
                return Optional.of(z);
            } catch (IllegalArgumentException e) {
                in.report(o.path("area"), e.getMessage());
                return Optional.empty();
            }
        });
    }
}
