package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.TestScenarios;
import org.uavta.model.Point;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.uavta.json.InputProblem;
import org.uavta.json.LoadResult;

/** Scenario points given in WGS84 longitude/latitude ({@code "crs": "WGS84"}) instead of local metres. */
class WgsCoordinatesTest {

    private static final ObjectMapper JSON = new ObjectMapper();
    private static final double CM = 0.01;

    @TempDir
    Path dir;

    /** Every point of a scenario in order: fleet positions, then each added mission's geometry. */
    private static List<Point> points(Scenario s) {
        List<Point> out = new ArrayList<>();
        s.fleet().forEach(f -> out.add(f.vehicle().position()));
        for (ScenarioEvent e : s.events()) {
            if (e instanceof ScenarioEvent.AddMission a) {
                out.addAll(a.mission().geometry());
            }
        }
        return out;
    }

    private static void assertSamePoints(Scenario a, Scenario b) {
        List<Point> pa = points(a);
        List<Point> pb = points(b);
        assertThat(pb).hasSameSizeAs(pa);
        for (int i = 0; i < pa.size(); i++) {
            assertThat(pb.get(i).distanceTo(pa.get(i))).as("point %d: %s vs %s", i, pa.get(i), pb.get(i)).isLessThan(CM);
        }
    }

    @Test
    void pragueIsTheThesisMappingScenarioGivenInLongitudeAndLatitude() {
        Scenario prague = TestScenarios.load("prague");
        assertThat(prague.frame()).isEqualTo(new GeoFrame(50.1310, 14.5290));
        assertSamePoints(TestScenarios.load("mapping"), prague);
    }

    /** operation-16 (every mission kind, boxes, polygons, routes, targets) rewritten in lon/lat loads to the same points. */
    @Test
    void everyKindOfPointReadsBackWithinACentimetre() throws IOException {
        Path local = TestScenarios.path("operation-16");
        GeoFrame frame = new GeoFrame(-33.8688, 151.2093);
        ObjectNode tree = (ObjectNode) JSON.readTree(local.toFile());
        tree.putObject("origin").put("lat", frame.latitude()).put("lon", frame.longitude());
        tree.put("crs", "WGS84");
        for (JsonNode f : tree.get("fleet")) {
            ((ObjectNode) f).set("position", lonLat(frame, f.get("position")));
        }
        for (JsonNode e : tree.get("events")) {
            ObjectNode m = (ObjectNode) e.get("add");
            if (m == null) {
                continue;
            }
            for (String k : List.of("area", "route")) {
                JsonNode v = m.get(k);
                if (v != null) {
                    m.set(k, v.get(0).isNumber() ? boxAsLonLatPolygon(frame, v) : lonLatList(frame, v));
                }
            }
            if (m.has("target")) {
                m.set("target", lonLat(frame, m.get("target")));
            }
        }
        Scenario wgs = loaded(ScenarioLoader.read("op16-wgs84.json", tree, local.getParent()));
        assertThat(wgs.frame()).isEqualTo(frame);
        assertSamePoints(TestScenarios.load("operation-16"), wgs);
    }

    @Test
    void aMissionMayGiveItsOwnCrs() throws IOException {
        GeoFrame f = new GeoFrame(49.0, 16.0);
        double[] t = f.toLonLat(Point.of(100, -50));
        Scenario s = loaded(ScenarioLoader.load(write("m.json", String.format(java.util.Locale.ROOT, """
                {"name": "m", "spawnAt": 5000, "origin": {"lat": 49.0, "lon": 16.0},
                 "fleet": [{"id": "UAV_1", "type": "fast", "position": [0, 0]}],
                 "events": [{"at": 6000, "add": {"id": "T1", "type": "tracking", "crs": "WGS84",
                             "target": [%.10f, %.10f], "vMin": 0, "vMax": 0}},
                            {"at": 6000, "add": {"id": "T2", "type": "tracking", "target": [100, -50], "vMin": 0, "vMax": 0}}]}
                """, t[0], t[1]))));
        List<Point> p = points(s);
        assertThat(p.get(1).distanceTo(Point.of(100, -50))).isLessThan(CM);
        assertThat(p.get(2)).isEqualTo(Point.of(100, -50));
    }

    @Test
    void badCoordinatesGiveOneLineErrorsWithTheirPaths() throws IOException {
        Path noOrigin = write("a.json", """
                {"name": "a", "spawnAt": 5000, "crs": "WGS84",
                 "fleet": [{"id": "UAV_1", "type": "fast", "position": [14.4, 50.0]}],
                 "events": []}
                """);
        assertThat(problems(ScenarioLoader.load(noOrigin))).contains(noOrigin
                + ": $.crs: crs \"WGS84\" needs the scenario's \"origin\" {\"lat\", \"lon\"}: the local frame the planner works in is centred there");
        Path unknown = write("b.json", """
                {"name": "b", "spawnAt": 5000, "origin": {"lat": 50, "lon": 14},
                 "fleet": [{"id": "UAV_1", "type": "fast", "position": [0, 0]}],
                 "events": [{"at": 6000, "add": {"type": "tracking", "crs": "EPSG:5514", "target": [0, 0], "vMin": 0, "vMax": 0}}]}
                """);
        assertThat(problems(ScenarioLoader.load(unknown)))
                .containsExactly(unknown + ": $.events[0].add.crs: unknown crs \"EPSG:5514\" (known: local, WGS84)");
        Path swapped = write("c.json", """
                {"name": "c", "spawnAt": 5000, "origin": {"lat": 50, "lon": 14}, "crs": "WGS84",
                 "fleet": [{"id": "UAV_1", "type": "fast", "position": [14.0, 150.0]}],
                 "events": [{"at": 6000, "add": {"type": "mapping", "area": [14.01, 50.0, 14.0, 50.01], "rez": 0.2}}]}
                """);
        assertThat(problems(ScenarioLoader.load(swapped))).containsExactlyInAnyOrder(
                swapped + ": $.fleet[0].position[1]: value 150.0 out of range: must be a latitude in [-90, 90] degrees",
                swapped + ": $.events[0].add.area: bounding box [14.01,50.0,14.0,50.01] needs lon1 < lon2 and lat1 < lat2");
        Path far = write("d.json", """
                {"name": "d", "spawnAt": 5000, "origin": {"lat": 50, "lon": 14}, "crs": "WGS84",
                 "fleet": [{"id": "UAV_1", "type": "fast", "position": [14.0, 50.0]}],
                 "events": [{"at": 6000, "add": {"id": "T1", "type": "tracking", "target": [-74.0, 40.7], "vMin": 0, "vMax": 0}}]}
                """);
        assertThat(problems(ScenarioLoader.load(far))).singleElement().asString()
                .startsWith(far + ": $.events[0].add: mission T1 has the point ").endsWith("more than 1000 km from the origin of the local frame");
    }

    private Path write(String name, String json) throws IOException {
        Path p = dir.resolve(name);
        Files.writeString(p, json);
        return p;
    }

    private static Scenario loaded(LoadResult<Scenario> r) {
        if (r instanceof LoadResult.Rejected<Scenario> rej) {
            throw new AssertionError("rejected: " + rej.problems());
        }
        return ((LoadResult.Loaded<Scenario>) r).value();
    }

    private static List<String> problems(LoadResult<Scenario> r) {
        assertThat(r).isInstanceOf(LoadResult.Rejected.class);
        return ((LoadResult.Rejected<Scenario>) r).problems().stream().map(InputProblem::toString).toList();
    }

    private static ArrayNode lonLat(GeoFrame f, JsonNode xy) {
        double[] ll = f.toLonLat(Point.of(xy.get(0).asDouble(), xy.get(1).asDouble()));
        return JSON.createArrayNode().add(ll[0]).add(ll[1]);
    }

    private static ArrayNode lonLatList(GeoFrame f, JsonNode pts) {
        ArrayNode out = JSON.createArrayNode();
        pts.forEach(p -> out.add(lonLat(f, p)));
        return out;
    }

    private static ArrayNode boxAsLonLatPolygon(GeoFrame f, JsonNode b) {
        double x1 = b.get(0).asDouble();
        double y1 = b.get(1).asDouble();
        double x2 = b.get(2).asDouble();
        double y2 = b.get(3).asDouble();
        ArrayNode corners = JSON.createArrayNode();
        for (double[] c : new double[][]{{x1, y1}, {x2, y1}, {x2, y2}, {x1, y2}}) {
            corners.add(JSON.createArrayNode().add(c[0]).add(c[1]));
        }
        return lonLatList(f, corners);
    }
}
