package org.uavta.decompose;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.PrecisionModel;
import org.locationtech.jts.operation.valid.IsSimpleOp;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.locationtech.jts.operation.valid.TopologyValidationError;
import org.uavta.model.Area;
import org.uavta.model.Point;

/**
 * The one JTS {@link GeometryFactory} of the project and conversions between the model's
 * values and JTS geometries.
 */
public final class Geometry {

    /** The factory every geometry of the project is made with (floating precision). */
    public static final GeometryFactory FACTORY = new GeometryFactory(new PrecisionModel(), 0);

    private Geometry() {
    }

    /** The area as a JTS polygon. */
    public static Polygon polygon(Area area) {
        List<Point> v = area.vertices();
        Coordinate[] ring = new Coordinate[v.size() + 1];
        for (int i = 0; i < v.size(); i++) {
            ring[i] = new Coordinate(v.get(i).x(), v.get(i).y());
        }
        ring[v.size()] = ring[0].copy();
        return FACTORY.createPolygon(ring);
    }

    /** A line string through the points. */
    public static LineString line(Point a, Point b) {
        return FACTORY.createLineString(new Coordinate[]{new Coordinate(a.x(), a.y()), new Coordinate(b.x(), b.y())});
    }

    /** The point of a JTS coordinate. */
    public static Point point(Coordinate c) {
        return Point.of(c.x, c.y);
    }

    /**
     * Why the vertices do not make a simple polygon with an area, or empty when they do.
     * Used to validate user input.
     */
    public static Optional<String> whyNotSimplePolygon(List<Point> vertices) {
        if (vertices.size() < 3) {
            return Optional.of("an area needs at least 3 vertices, got " + vertices.size());
        }
        Polygon p = polygon(new Area(vertices));
        if (!new IsSimpleOp(p.getExteriorRing()).isSimple()) {
            return Optional.of("the polygon's edges cross each other");
        }
        IsValidOp op = new IsValidOp(p);
        if (!op.isValid()) {
            TopologyValidationError e = op.getValidationError();
            return Optional.of("invalid polygon: " + e.getMessage() + " at " + point(e.getCoordinate()));
        }
        if (p.getArea() <= 0) {
            return Optional.of("the polygon has no area");
        }
        return Optional.empty();
    }

    /** Coordinates of a JTS polygon's shell as points (closing vertex dropped). */
    static List<Point> shell(Polygon p) {
        Coordinate[] cs = p.getExteriorRing().getCoordinates();
        List<Point> out = new ArrayList<>(cs.length - 1);
        for (int i = 0; i + 1 < cs.length; i++) {
            out.add(point(cs[i]));
        }
        return out;
    }
}
