package org.uavta.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryCollection;
import org.locationtech.jts.io.geojson.GeoJsonReader;
import org.uavta.report.folder.ReportWriter;
import org.uavta.TestScenarios;
import org.uavta.model.Point;
import org.uavta.scenario.GeoFrame;
import org.uavta.scenario.ScenarioLoader;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/** plan.geojson is RFC 7946: WGS84 longitude/latitude that a GeoJSON reader gives back as the input within 1 cm. */
class GeoJsonTest {

    @TempDir
    Path dir;

    @Test
    void aScenarioWithAnOriginIsWrittenInLongitudeAndLatitudeAndReadsBackToItsMetres() throws Exception {
        Path f = dir.resolve("placed.json");
        Files.writeString(f, """
                {"name": "placed", "origin": {"lat": 49.2, "lon": 16.6}, "spawnAt": 0, "endAt": 120000,
                 "fleet": [{"id": "U1", "type": "fast", "position": [0, 0]}],
                 "events": [{"at": 0, "add": {"id": "ME1", "type": "measurement", "area": [[-300, -200], [400, -200], [400, 350], [-300, 350]],
                                              "spacing": 350, "height": 20, "duration": 2}}]}
                """);
        RunResult r = ScenarioRuns.of(ScenarioLoader.load(f).orElseThrow()).iterations(100).run();
        Path out = dir.resolve("out");
        ReportWriter.write(out, r.scenario(), r.record(), r.summary());
        Geometry all = new GeoJsonReader().read(Files.readString(out.resolve("plan.geojson")));
        assertThat(all).isInstanceOf(GeometryCollection.class);
        GeoFrame frame = r.scenario().frame();
        assertThat(frame).isEqualTo(new GeoFrame(49.2, 16.6));
        // the first feature is the mission's area, its ring closed
        Coordinate[] ring = all.getGeometryN(0).getCoordinates();
        Point[] input = {Point.of(-300, -200), Point.of(400, -200), Point.of(400, 350), Point.of(-300, 350), Point.of(-300, -200)};
        assertThat(ring).hasSize(input.length);
        for (int i = 0; i < ring.length; i++) {
            assertThat(ring[i].x).as("longitude").isBetween(16.5, 16.7);
            assertThat(ring[i].y).as("latitude").isBetween(49.1, 49.3);
            Point back = frame.toLocal(ring[i].x, ring[i].y);
            assertThat(back.distanceTo(input[i])).as("vertex %d", i).isLessThan(0.01);
        }
        // 700 m east at 49.2 N is about 700 / (111320 cos 49.2) degrees of longitude
        assertThat(ring[1].x - ring[0].x).isCloseTo(700 / (111_320 * Math.cos(Math.toRadians(49.2))), within(2e-5));
    }

    /** prague.json gives its points in lon/lat: plan.geojson gives the same lon/lat back, within 1 cm. */
    @Test
    void longitudeAndLatitudeGivenInTheScenarioComeBackInTheGeoJson() throws Exception {
        Path scenario = TestScenarios.path("prague");
        RunResult r = ScenarioRuns.of(scenario).iterations(100).run();
        RunAssert.assertThat(r).everyPlanIsValid().everyMissionMetItsGoal();
        Path out = dir.resolve("out");
        ReportWriter.write(out, r.scenario(), r.record(), r.summary());
        Coordinate[] ring = new GeoJsonReader().read(Files.readString(out.resolve("plan.geojson"))).getGeometryN(0).getCoordinates();
        com.fasterxml.jackson.databind.JsonNode area = new com.fasterxml.jackson.databind.ObjectMapper().readTree(scenario.toFile())
                .at("/events/0/add/area");
        assertThat(ring).hasSize(area.size() + 1);
        GeoFrame frame = r.scenario().frame();
        for (int i = 0; i < ring.length; i++) {
            com.fasterxml.jackson.databind.JsonNode given = area.get(i % area.size());
            Point a = frame.toLocal(given.get(0).asDouble(), given.get(1).asDouble());
            Point b = frame.toLocal(ring[i].x, ring[i].y);
            assertThat(b.distanceTo(a)).as("vertex %d", i).isLessThan(0.01);
        }
    }

    @Test
    void aScenarioWithoutAnOriginIsPlacedAtTheDefaultOrigin() {
        GeoFrame f = TestScenarios.load("mapping").frame();
        assertThat(f).isEqualTo(GeoFrame.DEFAULT);
        double[] ll = f.toLonLat(Point.of(0, 0));
        assertThat(ll[0]).isCloseTo(14.4378, within(1e-9));
        assertThat(ll[1]).isCloseTo(50.0755, within(1e-9));
        assertThat(f.toLocal(ll[0], ll[1]).distanceTo(Point.of(0, 0))).isLessThan(1e-6);
    }

    @Test
    void anOriginOffTheMapIsAnInputErrorWithItsPath() throws Exception {
        Path f = dir.resolve("bad.json");
        Files.writeString(f, """
                {"name": "bad", "origin": {"lat": 91, "lon": 16.6}, "spawnAt": 0,
                 "fleet": [{"id": "U1", "type": "fast", "position": [0, 0]}], "events": []}
                """);
        var r = ScenarioLoader.load(f);
        assertThat(r).isInstanceOf(org.uavta.json.LoadResult.Rejected.class);
        assertThat(((org.uavta.json.LoadResult.Rejected<?>) r).problems()).singleElement().asString()
                .isEqualTo(f + ": $.origin.lat: value 91 out of range: must be in [-80, 84] degrees");
    }

    /** The typed model writes RFC 7946: type first, rings closed and counter-clockwise, properties in the order given. */
    @Test
    void theModelWritesClosedCounterClockwiseRingsAndOrderedProperties() throws Exception {
        GeoFrame frame = new GeoFrame(49.2, 16.6);
        java.util.List<Point> clockwise = java.util.List.of(Point.of(0, 0), Point.of(0, 100), Point.of(100, 100), Point.of(100, 0));
        java.util.Map<String, Object> props = new java.util.LinkedHashMap<>();
        props.put("zone", "Z1");
        props.put("role", "no-fly zone");
        props.put("from", 0.0);
        GeoJson.FeatureCollection c = new GeoJson.FeatureCollection(java.util.List.of(
                new GeoJson.Feature(GeoJson.polygon(frame, clockwise), props),
                new GeoJson.Feature(GeoJson.line(frame, java.util.List.of(Point.of(0, 0), Point.of(50, 20))), java.util.Map.of("role", "path")),
                new GeoJson.Feature(GeoJson.point(frame, Point.of(10, 10)), java.util.Map.of("role", "target"))));
        String text = new com.fasterxml.jackson.databind.ObjectMapper().writeValueAsString(c);
        assertThat(text).startsWith("{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"geometry\":{\"type\":\"Polygon\"")
                .contains("\"properties\":{\"zone\":\"Z1\",\"role\":\"no-fly zone\",\"from\":0.0}");
        Geometry all = new GeoJsonReader().read(text);
        org.locationtech.jts.geom.Polygon p = (org.locationtech.jts.geom.Polygon) all.getGeometryN(0);
        assertThat(org.locationtech.jts.algorithm.Orientation.isCCW(p.getExteriorRing().getCoordinates())).isTrue();
        Coordinate[] ring = p.getExteriorRing().getCoordinates();
        assertThat(ring).hasSize(5);
        assertThat(frame.toLocal(ring[0].x, ring[0].y).distanceTo(Point.of(0, 0))).as("it starts where it was given").isLessThan(0.01);
        assertThat(frame.toLocal(ring[1].x, ring[1].y).distanceTo(Point.of(100, 0))).as("and runs the other way").isLessThan(0.01);
        assertThat(all.getGeometryN(1).getGeometryType()).isEqualTo("LineString");
        assertThat(all.getGeometryN(2).getGeometryType()).isEqualTo("Point");
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> GeoJson.polygon(frame, java.util.List.of(Point.of(0, 0), Point.of(1, 1))))
                .hasMessageContaining("three corners");
    }
}
