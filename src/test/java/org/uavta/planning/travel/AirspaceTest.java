package org.uavta.planning.travel;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.io.IOException;
import java.nio.file.Files;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;

import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Polygon;
import org.uavta.TestScenarios;
import org.uavta.model.Point;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

/** Shortest paths around no-fly zones against an independent implementation, and their geometry. */
class AirspaceTest {

    private static Point point(JsonNode xy) {
        return Point.of(xy.get(0).asDouble(), xy.get(1).asDouble());
    }

    private static List<Point> ring(JsonNode pts) {
        List<Point> out = new ArrayList<>();
        pts.forEach(p -> out.add(point(p)));
        return out;
    }

    private static double length(List<Point> path) {
        double s = 0;
        for (int i = 1; i < path.size(); i++) {
            s += path.get(i - 1).distanceTo(path.get(i));
        }
        return s;
    }

    /**
     * The 600 start/goal pairs of fixtures/zones/reference.json (60 worlds of 1-8 zones, concave ones
     * among them; extremitypathfinder 2.8.0, clearance 0): every length within 1e-6 relative (the
     * file rounds to 1e-6 m), the same pairs blocked, and every returned path free and as long as
     * its length.
     */
    @Test
    void shortestPathsMatchTheReferenceWithinOnePartPerMillion() throws IOException {
        JsonNode ref = new ObjectMapper().readTree(Files.readString(TestScenarios.fixtures().resolve("zones/reference.json")));
        int pairs = 0;
        int blocked = 0;
        for (JsonNode c : ref.get("cases")) {
            List<Polygon> zones = new ArrayList<>();
            c.get("zones").forEach(z -> zones.add(Airspace.polygon(ring(z))));
            Airspace air = Airspace.of(zones, 0);
            for (JsonNode p : c.get("pairs")) {
                Point a = point(p.get("from"));
                Point b = point(p.get("to"));
                double expected = p.get("length").asDouble();
                assertThat(air.blocked(a, b)).as("blocked %s -> %s", a, b).isEqualTo(p.get("blocked").asBoolean());
                double got = air.distance(a, b).orElseThrow();
                assertThat(Math.abs(got - expected) / expected).as("%s -> %s: %s vs %s", a, b, got, expected).isLessThan(1e-6);
                List<Point> path = air.path(a, b).orElseThrow();
                assertThat(path.get(0)).isEqualTo(a);
                assertThat(path.get(path.size() - 1)).isEqualTo(b);
                assertThat(length(path)).isCloseTo(got, within(1e-9 * got));
                for (int i = 1; i < path.size(); i++) {
                    assertThat(air.blocked(path.get(i - 1), path.get(i))).as("leg %d of %s", i, path).isFalse();
                }
                pairs++;
                blocked += p.get("blocked").asBoolean() ? 1 : 0;
            }
        }
        assertThat(pairs).isEqualTo(600);
        assertThat(blocked).isEqualTo(170);
    }

    /** The matrix gives, pair by pair, what the single queries give (every fourth reference world, 5 m clearance). */
    @Test
    void theTravelMatrixAgreesWithTheSingleQueries() throws IOException {
        JsonNode ref = new ObjectMapper().readTree(Files.readString(TestScenarios.fixtures().resolve("zones/reference.json")));
        for (int k = 0; k < ref.get("cases").size(); k += 4) {
            JsonNode c = ref.get("cases").get(k);
            List<Polygon> zones = new ArrayList<>();
            c.get("zones").forEach(z -> zones.add(Airspace.polygon(ring(z))));
            Airspace air = Airspace.of(zones, 5);
            List<Point> pts = new ArrayList<>();
            c.get("pairs").forEach(p -> {
                pts.add(point(p.get("from")));
                pts.add(point(p.get("to")));
            });
            double[][] m = air.distances(pts);
            for (int a = 0; a < pts.size(); a++) {
                assertThat(m[a][a]).isZero();
                for (int b = 0; b < pts.size(); b++) {
                    double single = air.distance(pts.get(a), pts.get(b)).orElse(Double.POSITIVE_INFINITY);
                    if (Double.isInfinite(single)) {
                        assertThat(m[a][b]).isInfinite();
                    } else {
                        assertThat(m[a][b]).as("%s -> %s", pts.get(a), pts.get(b)).isCloseTo(single,
                                within(1e-9 * Math.max(1, single)));
                    }
                }
            }
        }
    }

    /**
     * The orientation-based segment test agrees with JTS's relate on random segments and on the
     * hard ones: between two vertices (diagonals of concave zones, edges, grazing through vertices).
     */
    @Test
    void theFastSegmentTestAgreesWithRelate() throws IOException {
        JsonNode ref = new ObjectMapper().readTree(Files.readString(TestScenarios.fixtures().resolve("zones/reference.json")));
        Random rnd = new Random(11);
        int checked = 0;
        for (JsonNode c : ref.get("cases")) {
            List<Polygon> zones = new ArrayList<>();
            List<Point> vertices = new ArrayList<>();
            c.get("zones").forEach(z -> {
                zones.add(Airspace.polygon(ring(z)));
                vertices.addAll(ring(z));
            });
            for (double clearance : new double[]{0, 20}) {
                Airspace air = Airspace.of(zones, clearance);
                List<Point> ends = new ArrayList<>(clearance == 0 ? vertices : List.of());
                for (int k = 0; k < 30; k++) {
                    ends.add(Point.of(-1024 + rnd.nextDouble() * 2048, -643 + rnd.nextDouble() * 1286));
                }
                for (Point a : ends) {
                    for (Point b : ends) {
                        assertThat(air.blocked(a, b)).as("%s -> %s, clearance %s", a, b, clearance).isEqualTo(air.blockedByRelate(a, b));
                        checked++;
                    }
                }
            }
        }
        assertThat(checked).isGreaterThan(100_000);
    }

    @Test
    void aClearanceKeepsEveryLegThatFarFromTheZone() {
        Polygon square = Airspace.polygon(List.of(Point.of(-100, -100), Point.of(100, -100), Point.of(100, 100), Point.of(-100, 100)));
        Airspace air = Airspace.of(List.of(square), 30);
        Random rnd = new Random(7);
        for (int k = 0; k < 200; k++) {
            Point a = Point.of(-400 + rnd.nextDouble() * 800, -400 + rnd.nextDouble() * 800);
            Point b = Point.of(-400 + rnd.nextDouble() * 800, -400 + rnd.nextDouble() * 800);
            if (air.inside(a) || air.inside(b)) {
                assertThat(air.distance(a, b)).isEmpty();
                continue;
            }
            List<Point> path = air.path(a, b).orElseThrow();
            for (int i = 1; i < path.size(); i++) {
                double d = new org.locationtech.jts.geom.GeometryFactory().createLineString(new org.locationtech.jts.geom.Coordinate[]{
                        new org.locationtech.jts.geom.Coordinate(path.get(i - 1).x(), path.get(i - 1).y()),
                        new org.locationtech.jts.geom.Coordinate(path.get(i).x(), path.get(i).y())}).distance(square);
                assertThat(d).as("leg %d of %s", i, path).isGreaterThanOrEqualTo(30 - 1e-9);
            }
            assertThat(air.distance(a, b).orElseThrow()).isGreaterThanOrEqualTo(a.distanceTo(b) - 1e-9);
        }
        // straight across the middle: around one side, along the grown edge 30 m out
        double d = air.distance(Point.of(-300, 0), Point.of(300, 0)).orElseThrow();
        double corner = Math.hypot(170, 130);
        assertThat(d).isCloseTo(2 * corner + 260, within(1e-9));
    }

    @Test
    void aPointInsideAZoneOrEnclosedHasNoPath() {
        // a ring of four bars around the origin leaves an enclosed courtyard
        List<Polygon> walls = List.of(
                Airspace.polygon(List.of(Point.of(-100, -100), Point.of(100, -100), Point.of(100, -80), Point.of(-100, -80))),
                Airspace.polygon(List.of(Point.of(-100, 80), Point.of(100, 80), Point.of(100, 100), Point.of(-100, 100))),
                Airspace.polygon(List.of(Point.of(-100, -100), Point.of(-80, -100), Point.of(-80, 100), Point.of(-100, 100))),
                Airspace.polygon(List.of(Point.of(80, -100), Point.of(100, -100), Point.of(100, 100), Point.of(80, 100))));
        Airspace air = Airspace.of(walls, 0);
        assertThat(air.distance(Point.of(0, 0), Point.of(300, 0))).isEmpty();
        assertThat(air.distance(Point.of(-90, 0), Point.of(300, 0))).isEmpty();
        assertThat(air.distance(Point.of(0, 0), Point.of(10, 10))).hasValue(Math.hypot(10, 10));
        assertThat(air.distance(Point.of(-300, 0), Point.of(300, 0)).orElseThrow()).isCloseTo(2 * Math.hypot(200, 100) + 200,
                within(1e-9));
    }

    @Test
    void aSelfIntersectingZoneOrANegativeClearanceIsRefused() {
        Polygon bowTie = Airspace.polygon(List.of(Point.of(0, 0), Point.of(100, 100), Point.of(100, 0), Point.of(0, 100)));
        assertThatThrownBy(() -> Airspace.of(List.of(bowTie), 0)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("not a valid polygon");
        assertThatThrownBy(() -> Airspace.of(List.of(), -1)).hasMessage("clearance must be >= 0 m, got -1.0");
    }
}
