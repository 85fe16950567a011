package org.uavta.planning.travel;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.OptionalDouble;

import org.jgrapht.Graph;
import org.jgrapht.GraphPath;
import org.jgrapht.alg.shortestpath.FloydWarshallShortestPaths;
import org.jgrapht.graph.DefaultWeightedEdge;
import org.jgrapht.graph.SimpleWeightedGraph;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Dimension;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.prep.PreparedGeometry;
import org.locationtech.jts.geom.prep.PreparedGeometryFactory;
import org.locationtech.jts.operation.union.UnaryUnionOp;
import org.uavta.model.NoFlyZone;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;

/**
 * Restricted airspace in the local frame: polygons a UAV must not enter, grown by a clearance,
 * and the shortest paths around them. The paths run on the visibility graph of the obstacles'
 * vertices (JTS for the geometry, JGraphT's Floyd-Warshall for the shortest paths between
 * vertices, made once); a query joins its two end points to the vertices they see. A segment
 * is free when it does not meet the interior of an obstacle: it may touch a vertex or run
 * along an edge, so with clearance 0 a path grazes the zones (the reference implementation's
 * convention). Segments are tested by robust orientations per zone after an envelope check
 * (JTS's {@code relate} gives the same answers, {@link #blockedByRelate}, a hundred times slower).
 *
 * <p>The clearance grows each zone by a mitred buffer (bevelled beyond a mitre ratio of 2):
 * every edge of the grown zone lies exactly the clearance away from the zone, never closer.
 * Overlapping grown zones are united; a vertex inside another zone is no node.
 *
 * <p>Immutable and thread-safe once made.
 */
public final class Airspace {

    private static final GeometryFactory GEOMETRY = new GeometryFactory();

    /** No restricted airspace: every segment is free. */
    public static final Airspace NONE = new Airspace(List.of(), 0);

    private final double clearance;
    private final List<Polygon> zones;
    /** The same zones under other clearances (a vehicle whose turn needs more), made once each. */
    private final Map<Double, Airspace> wider = new java.util.concurrent.ConcurrentHashMap<>();
    private final Geometry obstacles;
    private final PreparedGeometry prepared;
    private final Obstacle[] parts;
    private final Point[] nodes;
    private final double[][] between;
    private final FloydWarshallShortestPaths<Integer, DefaultWeightedEdge> paths;

    private Airspace(Collection<Polygon> zones, double clearance) {
        if (!(clearance >= 0) || Double.isInfinite(clearance)) {
            throw new IllegalArgumentException("clearance must be >= 0 m, got " + clearance);
        }
        this.clearance = clearance;
        this.zones = List.copyOf(zones);
        List<Geometry> grown = new ArrayList<>();
        for (Polygon z : zones) {
            if (!z.isValid()) {
                throw new IllegalArgumentException("zone " + z + " is not a valid polygon");
            }
            grown.add(NoFlyZone.grow(z, clearance));
        }
        this.obstacles = grown.isEmpty() ? GEOMETRY.createGeometryCollection() : UnaryUnionOp.union(grown);
        this.prepared = PreparedGeometryFactory.prepare(obstacles);
        this.parts = new Obstacle[obstacles.getNumGeometries()];
        for (int i = 0; i < parts.length; i++) {
            parts[i] = new Obstacle((Polygon) obstacles.getGeometryN(i));
        }
        Map<Coordinate, Integer> index = new LinkedHashMap<>();
        for (Coordinate c : obstacles.getCoordinates()) {
            index.putIfAbsent(new Coordinate(c.x, c.y), index.size());
        }
        this.nodes = index.keySet().stream().map(c -> Point.of(c.x, c.y)).toArray(Point[]::new);
        Graph<Integer, DefaultWeightedEdge> g = new SimpleWeightedGraph<>(DefaultWeightedEdge.class);
        for (int i = 0; i < nodes.length; i++) {
            g.addVertex(i);
        }
        for (int i = 0; i < nodes.length; i++) {
            for (int j = i + 1; j < nodes.length; j++) {
                if (!blocked(nodes[i], nodes[j])) {
                    g.setEdgeWeight(g.addEdge(i, j), nodes[i].distanceTo(nodes[j]));
                }
            }
        }
        this.paths = new FloydWarshallShortestPaths<>(g);
        this.between = new double[nodes.length][nodes.length];
        for (int i = 0; i < nodes.length; i++) {
            for (int j = 0; j < nodes.length; j++) {
                between[i][j] = i == j ? 0 : paths.getPathWeight(i, j);
            }
        }
    }

    /**
     * The airspace of these zones (local metres), each grown by {@code clearance} metres.
     *
     * @throws IllegalArgumentException if a zone is not a valid polygon or the clearance is negative
     */
    public static Airspace of(Collection<Polygon> zones, double clearance) {
        Objects.requireNonNull(zones, "zones");
        return zones.isEmpty() && clearance == 0 ? NONE : new Airspace(List.copyOf(zones), clearance);
    }

    /**
     * The airspace a plan made now in {@code model} must avoid: its zones active now or later,
     * grown by its clearance ({@link OperationModel#zonesAhead()}, {@link OperationModel#clearance()}).
     */
    public static Airspace ahead(OperationModel model) {
        return of(model.zonesAhead().stream().map(NoFlyZone::polygon).toList(), model.clearance());
    }

    /**
     * The same zones grown by {@code other} metres instead (this airspace itself for its own
     * clearance); each clearance's airspace is made once and kept.
     */
    public Airspace withClearance(double other) {
        if (other == clearance || zones.isEmpty()) {
            return this;
        }
        return wider.computeIfAbsent(other, c -> of(zones, c));
    }

    /**
     * The airspace a vehicle of turn radius {@code rho} keeps out of: the zones grown by this
     * clearance or, if more, by twice its radius ({@link org.uavta.model.Constants#clearanceFor}):
     * a fixed-wing that turns at a zone's corner swings out by up to its radius. Hovering
     * vehicles ({@code rho} 0) keep this clearance.
     */
    public Airspace forTurnRadius(double rho) {
        return withClearance(Math.max(clearance, 2 * rho));
    }

    /** A polygon of local points, for {@link #of}; the ring is closed if it is not. */
    public static Polygon polygon(List<Point> ring) {
        List<Coordinate> cs = new ArrayList<>();
        for (Point p : ring) {
            cs.add(new Coordinate(p.x(), p.y()));
        }
        if (!cs.get(0).equals2D(cs.get(cs.size() - 1))) {
            cs.add(cs.get(0));
        }
        return GEOMETRY.createPolygon(cs.toArray(Coordinate[]::new));
    }

    @Override
    public String toString() {
        return isEmpty() ? "no restricted airspace" : parts.length + " no-fly obstacles (clearance " + clearance + " m)";
    }

    /** The clearance the zones were grown by, metres. */
    public double clearance() {
        return clearance;
    }

    /** True when there is no restricted airspace. */
    public boolean isEmpty() {
        return nodes.length == 0;
    }

    /** The grown, united zones (JTS geometry in local metres; do not modify). */
    public Geometry obstacles() {
        return obstacles;
    }

    /** The number of vertices of the visibility graph. */
    public int nodeCount() {
        return nodes.length;
    }

    /** True if {@code p} lies in the interior of a grown zone. */
    public boolean inside(Point p) {
        return !isEmpty() && prepared.containsProperly(GEOMETRY.createPoint(new Coordinate(p.x(), p.y())));
    }

    /**
     * {@code p} itself if it lies outside every grown zone, else the nearest point of their
     * boundary, pushed a decimetre further out: where a vehicle inside is sent, and where a
     * way-point inside is moved.
     */
    public Point outside(Point p) {
        if (!inside(p)) {
            return p;
        }
        Coordinate[] near = org.locationtech.jts.operation.distance.DistanceOp.nearestPoints(obstacles.getBoundary(),
                GEOMETRY.createPoint(new Coordinate(p.x(), p.y())));
        Point q = Point.of(near[0].x, near[0].y);
        double d = p.distanceTo(q);
        for (double push = 0.1; push < 10; push *= 2) {
            Point r = d < 1e-9 ? q : Point.of(q.x() + (q.x() - p.x()) / d * push, q.y() + (q.y() - p.y()) / d * push);
            if (!inside(r)) {
                return r;
            }
        }
        return q;
    }

    /** True if the straight segment from {@code a} to {@code b} meets the interior of a grown zone. */
    public boolean blocked(Point a, Point b) {
        if (isEmpty()) {
            return false;
        }
        if (a.equals(b)) {
            return inside(a);
        }
        for (Obstacle o : parts) {
            if (o.blocks(a.x(), a.y(), b.x(), b.y())) {
                return true;
            }
        }
        return false;
    }

    /**
     * The same question as {@link #blocked} answered by JTS's relate (the DE-9IM interior-interior
     * entry): slower by two orders of magnitude, kept as the tests' oracle.
     */
    public boolean blockedByRelate(Point a, Point b) {
        if (isEmpty() || a.equals(b)) {
            return inside(a);
        }
        LineString s = GEOMETRY.createLineString(new Coordinate[]{new Coordinate(a.x(), a.y()), new Coordinate(b.x(), b.y())});
        return prepared.intersects(s) && obstacles.relate(s).get(0, 0) != Dimension.FALSE;
    }


    /**
     * The length of the shortest path from {@code a} to {@code b} outside every grown zone, or
     * empty if there is none (an end point inside a zone, or enclosed).
     */
    public OptionalDouble distance(Point a, Point b) {
        Route r = route(a, b);
        return r == null ? OptionalDouble.empty() : OptionalDouble.of(r.length);
    }

    /**
     * The shortest path from {@code a} to {@code b} outside every grown zone: {@code a}, the zone
     * vertices it turns at, {@code b}; or empty if there is none.
     */
    public Optional<List<Point>> path(Point a, Point b) {
        Route r = route(a, b);
        if (r == null) {
            return Optional.empty();
        }
        List<Point> out = new ArrayList<>();
        out.add(a);
        if (r.first >= 0) {
            GraphPath<Integer, DefaultWeightedEdge> p = paths.getPath(r.first, r.last);
            for (int v : r.first == r.last ? List.of(r.first) : p.getVertexList()) {
                out.add(nodes[v]);
            }
        }
        out.add(b);
        return Optional.of(out);
    }

    private record Route(double length, int first, int last) {
    }

    private Route route(Point a, Point b) {
        if (!blocked(a, b)) {
            return new Route(a.distanceTo(b), -1, -1);
        }
        if (inside(a) || inside(b)) {
            return null;
        }
        double[] fromA = seen(a);
        double[] toB = seen(b);
        double best = Double.POSITIVE_INFINITY;
        int bi = -1;
        int bj = -1;
        for (int i = 0; i < nodes.length; i++) {
            if (Double.isInfinite(fromA[i])) {
                continue;
            }
            for (int j = 0; j < nodes.length; j++) {
                double d = fromA[i] + between[i][j] + toB[j];
                if (d < best) {
                    best = d;
                    bi = i;
                    bj = j;
                }
            }
        }
        return bi < 0 ? null : new Route(best, bi, bj);
    }

    /**
     * The lengths of the shortest paths between every two of {@code points}, {@code +inf} where
     * there is none: a travel matrix. Each point is joined to the nodes it sees once, and to every
     * node through the precomputed node distances once, so a blocked pair costs one pass over the
     * nodes (n points, m nodes: n m segment tests, n m^2 + n^2 m additions).
     */
    public double[][] distances(List<Point> points) {
        int n = points.size();
        double[][] out = new double[n][n];
        double[][] seen = new double[n][];
        double[][] reach = new double[n][];
        boolean[] in = new boolean[n];
        for (int a = 0; a < n; a++) {
            in[a] = inside(points.get(a));
            seen[a] = in[a] ? null : seen(points.get(a));
            reach[a] = in[a] ? null : reach(seen[a]);
        }
        for (int a = 0; a < n; a++) {
            Point pa = points.get(a);
            for (int b = a + 1; b < n; b++) {
                Point pb = points.get(b);
                double d;
                if (!blocked(pa, pb)) {
                    d = pa.distanceTo(pb);
                } else if (in[a] || in[b]) {
                    d = Double.POSITIVE_INFINITY;
                } else {
                    d = Double.POSITIVE_INFINITY;
                    double[] ra = reach[a];
                    double[] sb = seen[b];
                    for (int j = 0; j < ra.length; j++) {
                        d = Math.min(d, ra[j] + sb[j]);
                    }
                }
                out[a][b] = d;
                out[b][a] = d;
            }
        }
        return out;
    }

    /**
     * Which of {@code targets} some path outside every grown zone joins to one of {@code sources}
     * (the vehicles' starts and the tasks they might fly to): a target inside a zone, or in a
     * part of the plane the zones close off from every source, is not.
     */
    public boolean[] reachable(List<Point> sources, List<Point> targets) {
        boolean[] out = new boolean[targets.size()];
        if (isEmpty()) {
            Arrays.fill(out, !sources.isEmpty());
            return out;
        }
        boolean[] node = new boolean[nodes.length];
        List<Point> outside = sources.stream().filter(p -> !inside(p)).toList();
        for (Point s : outside) {
            double[] r = reach(seen(s));
            for (int j = 0; j < nodes.length; j++) {
                node[j] |= Double.isFinite(r[j]);
            }
        }
        for (int t = 0; t < out.length; t++) {
            Point p = targets.get(t);
            if (inside(p)) {
                continue;
            }
            for (int j = 0; j < nodes.length && !out[t]; j++) {
                out[t] = node[j] && !blocked(p, nodes[j]);
            }
            for (int k = 0; k < outside.size() && !out[t]; k++) {
                out[t] = !blocked(outside.get(k), p);
            }
        }
        return out;
    }

    /** The shortest distance from a point to every node, given the straight distances to the nodes it sees. */
    private double[] reach(double[] seen) {
        double[] r = new double[nodes.length];
        Arrays.fill(r, Double.POSITIVE_INFINITY);
        for (int i = 0; i < nodes.length; i++) {
            if (Double.isInfinite(seen[i])) {
                continue;
            }
            double[] row = between[i];
            for (int j = 0; j < nodes.length; j++) {
                r[j] = Math.min(r[j], seen[i] + row[j]);
            }
        }
        return r;
    }

    /** The straight distance from {@code p} to every node it sees, infinity to the others. */
    private double[] seen(Point p) {
        double[] d = new double[nodes.length];
        for (int i = 0; i < nodes.length; i++) {
            d[i] = blocked(p, nodes[i]) ? Double.POSITIVE_INFINITY : p.distanceTo(nodes[i]);
        }
        return d;
    }
}
