package org.uavta.decompose;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.locationtech.jts.algorithm.ConvexHull;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.buffer.BufferParameters;
import org.locationtech.jts.operation.overlayng.OverlayNG;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Area;
import org.uavta.model.Constants;
import org.uavta.model.DecompositionContext;
import org.uavta.model.FlightTask;
import org.uavta.model.MappingMission;
import org.uavta.model.MeasurementMission;
import org.uavta.model.Point;
import org.uavta.model.Sensor;
import org.uavta.model.Task;
import org.uavta.model.Timeline;
import org.uavta.model.Vehicle;
import org.uavta.model.VisitTask;

/** Invariants of decomposition over random areas. */
class DecompositionProperties {

    private static final Sensor CAMERA = new Sensor(70, 70, 480, 640, 30);
    private static final List<Vehicle> FLEET = List.of(new Vehicle("UAV_1", Point.of(0, 0), 3600, 5, 15, 20, CAMERA));

    private static DecompositionContext ctx() {
        return new DecompositionContext(FLEET, Timeline.SIMULATION, AbsoluteTime.ZERO, AbsoluteTime.ZERO, Constants.DEFAULT);
    }

    @Provide
    Arbitrary<Area> rectangles() {
        Arbitrary<Double> c = Arbitraries.doubles().between(-900, 900).ofScale(1);
        Arbitrary<Double> size = Arbitraries.doubles().between(20, 1200).ofScale(1);
        return Combinators.combine(c, c, size, size).as((x, y, w, h) -> Area.rectangle(x, y, x + w, y + h));
    }

    @Provide
    Arbitrary<Area> convexPolygons() {
        Arbitrary<Double> c = Arbitraries.doubles().between(-800, 800).ofScale(1);
        return Combinators.combine(c, c).as(Point::of).list().ofMinSize(3).ofMaxSize(9)
                .map(DecompositionProperties::hull)
                .filter(a -> a != null);
    }

    private static Area hull(List<Point> pts) {
        Coordinate[] cs = pts.stream().map(p -> new Coordinate(p.x(), p.y())).toArray(Coordinate[]::new);
        org.locationtech.jts.geom.Geometry h = new ConvexHull(cs, Geometry.FACTORY).getConvexHull();
        if (!(h instanceof Polygon p) || p.getArea() < 2000) {
            return null;
        }
        return new Area(Geometry.shell(p));
    }

    @Property(tries = 150, seed = "20261213")
    void swathsCoverARectangle(@ForAll("rectangles") Area area, @ForAll("resolutions") double rez) {
        assertSwathsCover(area, rez);
    }

    @Property(tries = 150, seed = "20261213")
    void swathsCoverAConvexPolygon(@ForAll("convexPolygons") Area area, @ForAll("resolutions") double rez) {
        assertSwathsCover(area, rez);
    }

    @Provide
    Arbitrary<Double> resolutions() {
        return Arbitraries.doubles().between(0.05, 0.5).ofScale(3);
    }

    private static void assertSwathsCover(Area area, double rez) {
        List<Task> tasks = new MappingDecomposer().decompose(new MappingMission("M", area, rez), ctx());
        double width = CAMERA.swathWidth(rez);
        List<org.locationtech.jts.geom.Geometry> swaths = new ArrayList<>();
        for (Task t : tasks) {
            FlightTask f = (FlightTask) t;
            BufferParameters flat = new BufferParameters();
            flat.setEndCapStyle(BufferParameters.CAP_FLAT);
            swaths.add(org.locationtech.jts.operation.buffer.BufferOp.bufferOp(Geometry.line(f.a(), f.b()), width / 2, flat));
        }
        Polygon poly = Geometry.polygon(area);
        org.locationtech.jts.geom.Geometry left = poly;
        for (org.locationtech.jts.geom.Geometry swath : swaths) {
            left = Geometry.FACTORY.buildGeometry(org.locationtech.jts.geom.util.PolygonExtracter.getPolygons(
                    OverlayNGRobust.overlay(left, swath, OverlayNG.DIFFERENCE)));
        }
        double uncovered = left.getArea();
        assertThat(uncovered).as("area left uncovered of %s in %s, strips %s", poly.getArea(), poly, tasks).isLessThan(1e-6 * poly.getArea() + 1e-3);
    }

    @Property(tries = 150, seed = "20261213")
    void partsOfAStripJoinEndToEndAndAreEqual(@ForAll("convexPolygons") Area area, @ForAll("resolutions") double rez) {
        List<Task> tasks = new MappingDecomposer().decompose(new MappingMission("M", area, rez), ctx());
        List<List<FlightTask>> byStrip = new ArrayList<>();
        String last = null;
        for (Task t : tasks) {
            String strip = t.id().substring(0, t.id().lastIndexOf(".p"));
            if (!strip.equals(last)) {
                byStrip.add(new ArrayList<>());
                last = strip;
            }
            byStrip.get(byStrip.size() - 1).add((FlightTask) t);
        }
        for (List<FlightTask> parts : byStrip) {
            double len = parts.get(0).length();
            double total = 0;
            for (int i = 0; i < parts.size(); i++) {
                total += parts.get(i).length();
                assertThat(parts.get(i).length()).isCloseTo(len, org.assertj.core.data.Offset.offset(1e-3));
                if (i > 0) {
                    assertThat(parts.get(i).a().distanceTo(parts.get(i - 1).b())).isLessThan(1e-3);
                }
            }
            int expected = Math.max(1, (int) Math.floor(total / Constants.DEFAULT.flightLength() + 1e-9));
            assertThat(parts.size()).isBetween(expected - 1, expected + 1);
        }
    }

    @Property(tries = 150, seed = "20261213")
    void gridPointsLieInsideTheAreaOnTheGrid(@ForAll("convexPolygons") Area area,
                                            @ForAll("spacings") double spacing) {
        List<Task> tasks = new MeasurementDecomposer().decompose(new MeasurementMission("ME", area, spacing, 100, 8), ctx());
        Polygon poly = Geometry.polygon(area);
        for (Task t : tasks) {
            Point p = ((VisitTask) t).at();
            assertThat(poly.distance(Geometry.FACTORY.createPoint(new Coordinate(p.x(), p.y())))).isLessThan(1e-6);
            double gx = (p.x() - area.minX()) / spacing;
            double gy = (p.y() - area.minY()) / spacing;
            assertThat(Math.abs(gx - Math.rint(gx))).isLessThan(1e-6);
            assertThat(Math.abs(gy - Math.rint(gy))).isLessThan(1e-6);
        }
        for (int i = 0; i < tasks.size(); i++) {
            for (int j = i + 1; j < tasks.size(); j++) {
                assertThat(((VisitTask) tasks.get(i)).at().distanceTo(((VisitTask) tasks.get(j)).at()))
                        .isGreaterThanOrEqualTo(spacing - 1e-6);
            }
        }
    }

    @Provide
    Arbitrary<Double> spacings() {
        return Arbitraries.doubles().between(40, 400).ofScale(1);
    }

    @Property(tries = 50, seed = "20261213")
    void aConcaveAreaIsNotFlownAsItsBoundingBox(@ForAll("resolutions") double rez) {
        // an L: the strips over the missing quarter must not cross it
        Area l = new Area(List.of(Point.of(0, 0), Point.of(800, 0), Point.of(800, 300), Point.of(300, 300),
                Point.of(300, 800), Point.of(0, 800)));
        List<Task> tasks = new MappingDecomposer().decompose(new MappingMission("M", l, rez), ctx());
        double width = CAMERA.swathWidth(rez);
        for (Task t : tasks) {
            FlightTask f = (FlightTask) t;
            // no point of a centre line lies farther than half a swath from the L
            for (int i = 0; i <= 50; i++) {
                double f2 = i / 50.0;
                Point q = Point.of(f.a().x() + f2 * (f.b().x() - f.a().x()), f.a().y() + f2 * (f.b().y() - f.a().y()));
                assertThat(Geometry.polygon(l).distance(Geometry.FACTORY.createPoint(new Coordinate(q.x(), q.y()))))
                        .isLessThanOrEqualTo(width / 2 + 1e-6);
            }
        }
        assertSwathsCover(l, rez);
    }
}
