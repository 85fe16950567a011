package org.uavta.report;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import com.fasterxml.jackson.annotation.JsonProperty;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import com.fasterxml.jackson.annotation.JsonSubTypes;
import com.fasterxml.jackson.annotation.JsonTypeInfo;
import com.fasterxml.jackson.annotation.JsonTypeName;
import org.uavta.model.Point;
import org.uavta.scenario.GeoFrame;

/**
 * GeoJSON (RFC 7946) as a typed model that Jackson writes: a feature collection of points, line
 * strings and polygons in WGS84 longitude/latitude, to 1e-8 degree (about 1 mm). Built from the
 * project's local metres through a {@link GeoFrame}; a polygon's ring is closed and wound
 * counter-clockwise, as the RFC asks of exterior rings (section 3.1.6).
 */
public final class GeoJson {

    private GeoJson() {
    }

    /** A geometry, tagged by its GeoJSON type. */
    @JsonTypeInfo(use = JsonTypeInfo.Id.NAME, include = JsonTypeInfo.As.PROPERTY, property = "type")
    @JsonSubTypes({@JsonSubTypes.Type(PointGeometry.class), @JsonSubTypes.Type(LineString.class), @JsonSubTypes.Type(Polygon.class)})
    public sealed interface Geometry permits PointGeometry, LineString, Polygon {
    }

    /** A position: {@code [longitude, latitude]}. */
    @JsonTypeName("Point")
    public record PointGeometry(double[] coordinates) implements Geometry {
    }

    /** Two or more positions. */
    @JsonTypeName("LineString")
    public record LineString(double[][] coordinates) implements Geometry {
    }

    /** Closed rings, the first the exterior. */
    @JsonTypeName("Polygon")
    public record Polygon(double[][][] coordinates) implements Geometry {
    }

    /** A geometry with its properties (kept in the order given). */
    @JsonPropertyOrder({"type", "geometry", "properties"})
    public record Feature(Geometry geometry, Map<String, Object> properties) {

        public Feature {
            properties = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(properties));
        }

        /** Always {@code Feature}. */
        @JsonProperty("type")
        public String type() {
            return "Feature";
        }
    }

    /** The features of one file. */
    @JsonPropertyOrder({"type", "features"})
    public record FeatureCollection(List<Feature> features) {

        public FeatureCollection {
            features = List.copyOf(features);
        }

        /** Always {@code FeatureCollection}. */
        @JsonProperty("type")
        public String type() {
            return "FeatureCollection";
        }
    }

    /** The point {@code p} (local metres) in longitude/latitude. */
    public static PointGeometry point(GeoFrame frame, Point p) {
        return new PointGeometry(position(frame, p));
    }

    /** The line through {@code points} (local metres, at least two). */
    public static LineString line(GeoFrame frame, List<Point> points) {
        if (points.size() < 2) {
            throw new IllegalArgumentException("a line string needs two points or more, got " + points.size());
        }
        return new LineString(points.stream().map(p -> position(frame, p)).toArray(double[][]::new));
    }

    /** The polygon of the ring {@code ring} (local metres, open or closed, at least three corners), closed and counter-clockwise. */
    public static Polygon polygon(GeoFrame frame, List<Point> ring) {
        List<Point> r = new ArrayList<>(ring);
        if (r.size() > 1 && r.get(0).equals(r.get(r.size() - 1))) {
            r.remove(r.size() - 1);
        }
        if (r.size() < 3) {
            throw new IllegalArgumentException("a polygon needs three corners or more, got " + r.size());
        }
        if (signedArea(r) < 0) {
            // clockwise: the same corners the other way round, from the same first corner
            List<Point> ccw = new ArrayList<>(List.of(r.get(0)));
            for (int i = r.size() - 1; i > 0; i--) {
                ccw.add(r.get(i));
            }
            r = ccw;
        }
        r.add(r.get(0));
        return new Polygon(new double[][][]{r.stream().map(p -> position(frame, p)).toArray(double[][]::new)});
    }

    /** The shoelace area of a ring in local metres, positive when it runs counter-clockwise (x east, y north). */
    static double signedArea(List<Point> ring) {
        double a = 0;
        for (int i = 0; i < ring.size(); i++) {
            Point p = ring.get(i);
            Point q = ring.get((i + 1) % ring.size());
            a += p.x() * q.y() - q.x() * p.y();
        }
        return a / 2;
    }

    private static double[] position(GeoFrame frame, Point p) {
        double[] ll = frame.toLonLat(p);
        return new double[]{Math.rint(ll[0] * 1e8) / 1e8, Math.rint(ll[1] * 1e8) / 1e8};
    }
}
