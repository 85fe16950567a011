package org.uavta.scenario;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import com.fasterxml.jackson.databind.JsonNode;
import org.uavta.decompose.Geometry;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Area;
import org.uavta.model.MappingMission;
import org.uavta.model.MeasurementMission;
import org.uavta.model.Mission;
import org.uavta.model.PatrolMission;
import org.uavta.model.PayloadSensor;
import org.uavta.model.Point;
import org.uavta.model.Requirement;
import org.uavta.model.SearchMission;
import org.uavta.model.TrackingMission;

/**
 * Reads a mission of a scenario file or a console request, and the geometry every input shares
 * (points, routes, areas in the scenario's or the mission's frame), with the requirement a mission
 * puts on the payload; each error named by its JSON path.
 */
final class MissionReader {

    /** The mission types a file may name. */
    static final List<String> KINDS = List.of("mapping", "search", "tracking", "patrol", "measurement");

    private MissionReader() {
    }

    static Optional<Mission> mission(JsonInput in, JsonNode n, String path, Map<String, Integer> autoIds, Vocabulary words,
                                             MissionCrs crsOf) {
        return in.object(n, path).flatMap(o -> {
            boolean asksCrs = o.has("crs");
            Optional<Crs> own = o.text("crs", false).flatMap(c -> Crs.read(in, c, o.path("crs"), crsOf.origin(), crsOf.originGiven()));
            if (asksCrs && own.isEmpty()) {
                return Optional.empty();
            }
            Crs crs = own.orElse(crsOf.scenario());
            Optional<String> kind = o.text("type", true);
            Optional<String> givenId = o.text("id", false);
            if (kind.isPresent() && !KINDS.contains(kind.get())) {
                in.report(o.path("type"), "unknown mission type \"" + kind.get() + "\" (known: " + String.join(", ", KINDS) + ")");
                return Optional.empty();
            }
            if (kind.isEmpty()) {
                return Optional.empty();
            }
            String id = givenId.orElseGet(() -> autoId(kind.get(), autoIds));
            Optional<Mission> m = switch (kind.get()) {
                case "mapping" -> {
                    var area = o.field("area", true).flatMap(a -> area(in, a, o.path("area"), crs));
                    var rez = o.number("rez", true, v -> v > 0, "> 0");
                    yield build(in, path, () -> new MappingMission(id, area.orElseThrow(), rez.orElseThrow()),
                            area.isPresent() && rez.isPresent());
                }
                case "search" -> {
                    var area = o.field("area", true).flatMap(a -> area(in, a, o.path("area"), crs));
                    var rez = o.number("rez", true, v -> v > 0, "> 0");
                    var start = o.integer("start", true, 0);
                    yield build(in, path, () -> new SearchMission(id, area.orElseThrow(), rez.orElseThrow(),
                            AbsoluteTime.ofMillis(start.orElseThrow())), area.isPresent() && rez.isPresent() && start.isPresent());
                }
                case "tracking" -> {
                    var target = o.field("target", true).flatMap(a -> point(in, a, o.path("target"), crs));
                    var vMin = o.number("vMin", true, v -> v >= 0, ">= 0 m/s");
                    var vMax = o.number("vMax", true, v -> v >= 0, ">= 0 m/s");
                    var deadline = o.integer("deadline", false, 0);
                    yield build(in, path, () -> new TrackingMission(id, target.orElseThrow(), vMin.orElseThrow(), vMax.orElseThrow(),
                                    deadline.filter(d -> d > 0).map(AbsoluteTime::ofMillis)),
                            target.isPresent() && vMin.isPresent() && vMax.isPresent());
                }
                case "patrol" -> {
                    var route = o.field("route", true).flatMap(a -> route(in, a, o.path("route"), crs));
                    var height = o.number("height", true, v -> v >= 0, ">= 0 m");
                    var period = o.number("period", true, v -> v > 0, "> 0 s");
                    yield build(in, path, () -> new PatrolMission(id, route.orElseThrow(), height.orElseThrow(), period.orElseThrow()),
                            route.isPresent() && height.isPresent() && period.isPresent());
                }
                default -> {
                    var area = o.field("area", true).flatMap(a -> area(in, a, o.path("area"), crs));
                    var spacing = o.number("spacing", true, v -> v > 0, "> 0 m");
                    var height = o.number("height", true, v -> v >= 0, ">= 0 m");
                    var duration = o.number("duration", true, v -> v > 0, "> 0 s");
                    yield build(in, path, () -> new MeasurementMission(id, area.orElseThrow(), spacing.orElseThrow(),
                                    height.orElseThrow(), duration.orElseThrow()),
                            area.isPresent() && spacing.isPresent() && height.isPresent() && duration.isPresent());
                }
            };
            boolean asks = o.has("requires");
            Optional<Requirement> req = o.field("requires", false).flatMap(r -> requirement(in, r, o.path("requires"), words));
            o.done();
            if (asks && req.isEmpty()) {
                return Optional.empty();
            }
            return req.isEmpty() ? m : m.map(x -> x.withRequires(req.get()));
        });
    }

    /**
     * How a file gives its points: {@code "local"} (x east, y north metres from the origin; the
     * default) or {@code "WGS84"} ([longitude, latitude] degrees, GeoJSON's order, projected through
     * the scenario's {@link GeoFrame}, which then must be given).
     */
    record Crs(Optional<GeoFrame> frame) {
        static final Crs LOCAL = new Crs(Optional.empty());
        static final List<String> NAMES = List.of("local", "WGS84");

        String pointShape() {
            return frame.isPresent() ? "[lon, lat]" : "[x, y]";
        }

        static Optional<Crs> read(JsonInput in, String name, String path, Optional<GeoFrame> origin, boolean originGiven) {
            if (name.equals("local")) {
                return Optional.of(LOCAL);
            }
            if (!name.equals("WGS84")) {
                in.report(path, "unknown crs \"" + name + "\" (known: " + String.join(", ", NAMES) + ")");
                return Optional.empty();
            }
            if (origin.isEmpty()) {
                if (!originGiven) {
                    in.report(path, "crs \"WGS84\" needs the scenario's \"origin\" {\"lat\", \"lon\"}: the local frame the planner works in is centred there");
                }
                return Optional.empty();
            }
            return Optional.of(new Crs(origin));
        }
    }

    /** What a mission's own {@code crs} is read against: the scenario's crs and origin. */
    record MissionCrs(Crs scenario, Optional<GeoFrame> origin, boolean originGiven) {
    }

    /** The sensor kinds and equipment names the scenario's UAV types and fleet declare. */
    record Vocabulary(java.util.Set<String> sensors, java.util.Set<String> equipment) {
        static Vocabulary of(UavTypeCatalog catalog, List<FleetEntry> fleet) {
            java.util.Set<String> s = new java.util.TreeSet<>(List.of(PayloadSensor.CAMERA));
            java.util.Set<String> e = new java.util.TreeSet<>();
            if (catalog != null) {
                s.addAll(catalog.sensorKinds());
                e.addAll(catalog.equipmentNames());
            }
            for (FleetEntry f : fleet) {
                f.vehicle().payload().sensors().forEach(x -> s.add(x.kind()));
                e.addAll(f.vehicle().payload().equipment().keySet());
            }
            return new Vocabulary(s, e);
        }
    }

    /**
     * A mission's requirement: {@code {"sensor": "camera", "spectrum": "ir", "minPixelsAcross": 1000,
     * "equipment": {"radioRangeM": 1500, "pressureSensor": true}}}. A kind, spectrum or piece of
     * equipment that no UAV type of the scenario knows is an input error; one the fleet lacks is not.
     */
    static Optional<Requirement> requirement(JsonInput in, JsonNode n, String path, Vocabulary words) {
        return in.object(n, path).flatMap(o -> {
            boolean ok = true;
            Optional<String> sensor = o.text("sensor", false);
            if (sensor.isPresent() && !words.sensors().contains(sensor.get())) {
                in.report(o.path("sensor"), "unknown sensor kind \"" + sensor.get() + "\" (the UAV types know: "
                        + String.join(", ", words.sensors()) + ")");
                ok = false;
            }
            Optional<String> spectrum = o.text("spectrum", false);
            if (spectrum.isPresent() && !UavTypeCatalog.SPECTRA.contains(spectrum.get())) {
                in.report(o.path("spectrum"), "unknown spectrum \"" + spectrum.get() + "\" (known: " + String.join(", ", UavTypeCatalog.SPECTRA) + ")");
                ok = false;
            }
            if (spectrum.isPresent() && sensor.filter(k -> !k.equals(PayloadSensor.CAMERA)).isPresent()) {
                in.report(o.path("spectrum"), "a spectrum goes with a camera, not with sensor \"" + sensor.get() + "\"");
                ok = false;
            }
            Optional<Double> px = o.number("minPixelsAcross", false, v -> v > 0, "> 0 px");
            Map<String, Double> equipment = o.field("equipment", false)
                    .map(e -> UavTypeCatalog.readEquipment(in, e, o.path("equipment"), true)).orElse(Map.of());
            if (equipment == null) {
                ok = false;
            } else {
                for (String k : equipment.keySet()) {
                    if (!words.equipment().contains(k)) {
                        in.report(o.path("equipment") + "." + k, "unknown equipment \"" + k + "\" (the UAV types declare: "
                                + (words.equipment().isEmpty() ? "none" : String.join(", ", words.equipment())) + ")");
                        ok = false;
                    }
                }
            }
            o.done();
            if (!ok) {
                return Optional.empty();
            }
            return Optional.of(new Requirement(sensor, spectrum, px.map(java.util.OptionalDouble::of).orElse(java.util.OptionalDouble.empty()),
                    equipment));
        });
    }

    static String autoId(String kind, Map<String, Integer> autoIds) {
        String prefix = switch (kind) {
            case "mapping" -> "M";
            case "search" -> "S";
            case "tracking" -> "T";
            case "patrol" -> "P";
            default -> "ME";
        };
        int n = autoIds.merge(prefix, 1, Integer::sum);
        return prefix + n;
    }

    static Optional<Mission> build(JsonInput in, String path, java.util.function.Supplier<Mission> make, boolean complete) {
        if (!complete) {
            return Optional.empty();
        }
        try {
            return Optional.of(make.get());
        } catch (IllegalArgumentException e) {
            in.report(path, e.getMessage());
            return Optional.empty();
        }
    }

    static Optional<Point> point(JsonInput in, JsonNode n, String path, Crs crs) {
        if (n == null || !n.isArray() || n.size() != 2) {
            in.report(path, "expected a point " + crs.pointShape() + ", got " + JsonInput.show(n));
            return Optional.empty();
        }
        if (crs.frame().isPresent()) {
            var lon = in.number(n.get(0), path + "[0]", v -> v >= -180 && v <= 180, "a longitude in [-180, 180] degrees");
            var lat = in.number(n.get(1), path + "[1]", v -> v >= -90 && v <= 90, "a latitude in [-90, 90] degrees");
            return lon.isPresent() && lat.isPresent() ? Optional.of(crs.frame().get().toLocal(lon.get(), lat.get())) : Optional.empty();
        }
        var x = in.number(n.get(0), path + "[0]", v -> true, "a number");
        var y = in.number(n.get(1), path + "[1]", v -> true, "a number");
        return x.isPresent() && y.isPresent() ? Optional.of(Point.of(x.get(), y.get())) : Optional.empty();
    }

    static Optional<List<Point>> route(JsonInput in, JsonNode n, String path, Crs crs) {
        Optional<List<JsonNode>> items = in.array(n, path);
        if (items.isEmpty()) {
            return Optional.empty();
        }
        List<Point> pts = new ArrayList<>();
        boolean ok = true;
        for (int i = 0; i < items.get().size(); i++) {
            Optional<Point> p = point(in, items.get().get(i), path + "[" + i + "]", crs);
            ok &= p.isPresent();
            p.ifPresent(pts::add);
        }
        if (ok && pts.size() < 2) {
            in.report(path, "a route needs at least 2 way-points, got " + pts.size());
            return Optional.empty();
        }
        return ok ? Optional.of(pts) : Optional.empty();
    }

    /**
     * An area: the thesis' bounding box [x1, y1, x2, y2] or a polygon [[x, y], ...]; in WGS84 a box
     * [lon1, lat1, lon2, lat2] becomes the polygon of its four projected corners.
     */
    static Optional<Area> area(JsonInput in, JsonNode n, String path, Crs crs) {
        if (n != null && n.isArray() && n.size() == 4 && n.get(0).isNumber()) {
            double[] v = new double[4];
            for (int i = 0; i < 4; i++) {
                Optional<Double> d = in.number(n.get(i), path + "[" + i + "]", x -> true, "a number");
                if (d.isEmpty()) {
                    return Optional.empty();
                }
                v[i] = d.get();
            }
            if (!(v[0] < v[2]) || !(v[1] < v[3])) {
                in.report(path, "bounding box " + n + (crs.frame().isPresent() ? " needs lon1 < lon2 and lat1 < lat2" : " needs x1 < x2 and y1 < y2"));
                return Optional.empty();
            }
            if (crs.frame().isPresent()) {
                if (v[0] < -180 || v[2] > 180 || v[1] < -90 || v[3] > 90) {
                    in.report(path, "bounding box " + n + " needs longitudes in [-180, 180] and latitudes in [-90, 90] degrees");
                    return Optional.empty();
                }
                GeoFrame f = crs.frame().get();
                return Optional.of(new Area(List.of(f.toLocal(v[0], v[1]), f.toLocal(v[2], v[1]), f.toLocal(v[2], v[3]),
                        f.toLocal(v[0], v[3]))));
            }
            return Optional.of(Area.rectangle(v[0], v[1], v[2], v[3]));
        }
        if (n != null && n.isArray() && n.size() > 0 && n.get(0).isArray()) {
            Optional<List<Point>> pts = route(in, n, path, crs);
            if (pts.isEmpty()) {
                return Optional.empty();
            }
            List<Point> v = new ArrayList<>(pts.get());
            if (v.size() > 3 && v.get(0).equals(v.get(v.size() - 1))) {
                v.remove(v.size() - 1);
            }
            Optional<String> why = Geometry.whyNotSimplePolygon(v);
            if (why.isPresent()) {
                in.report(path, why.get() + ": " + n);
                return Optional.empty();
            }
            return Optional.of(new Area(v));
        }
        in.report(path, crs.frame().isPresent()
                ? "expected a bounding box [lon1, lat1, lon2, lat2] or a polygon [[lon, lat], ...], got " + JsonInput.show(n)
                : "expected a bounding box [x1, y1, x2, y2] or a polygon [[x, y], ...], got " + JsonInput.show(n));
        return Optional.empty();
    }
}
