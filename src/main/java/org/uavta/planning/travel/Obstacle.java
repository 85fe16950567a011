package org.uavta.planning.travel;

import java.util.Arrays;
import org.locationtech.jts.algorithm.Orientation;
import org.locationtech.jts.algorithm.locate.IndexedPointInAreaLocator;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Location;
import org.locationtech.jts.geom.Polygon;

/**
 * One grown, united zone: its rings and envelope, for a segment test by robust orientations.
 * A segment meets the interior iff it properly crosses an edge, or one of the pieces it is cut
 * into at the boundary points it touches has its middle inside (pieces lying along an edge are
 * on the boundary and skipped).
 */
final class Obstacle {
    private final Coordinate[][] rings;
    private final double minX;
    private final double minY;
    private final double maxX;
    private final double maxY;
    private final IndexedPointInAreaLocator locator;

    Obstacle(Polygon p) {
        rings = new Coordinate[1 + p.getNumInteriorRing()][];
        rings[0] = p.getExteriorRing().getCoordinates();
        for (int i = 0; i < p.getNumInteriorRing(); i++) {
            rings[1 + i] = p.getInteriorRingN(i).getCoordinates();
        }
        var e = p.getEnvelopeInternal();
        minX = e.getMinX();
        minY = e.getMinY();
        maxX = e.getMaxX();
        maxY = e.getMaxY();
        locator = new IndexedPointInAreaLocator(p);
        locator.locate(rings[0][0]); // builds the index now: later reads are concurrent
    }

    boolean blocks(double ax, double ay, double bx, double by) {
        if (Math.max(ax, bx) < minX || Math.min(ax, bx) > maxX || Math.max(ay, by) < minY || Math.min(ay, by) > maxY) {
            return false;
        }
        Coordinate a = new Coordinate(ax, ay);
        Coordinate b = new Coordinate(bx, by);
        double dx = bx - ax;
        double dy = by - ay;
        double len2 = dx * dx + dy * dy;
        double[] cuts = new double[8];
        int nCuts = 0;
        double[] along = new double[8];
        int nAlong = 0;
        for (Coordinate[] ring : rings) {
            for (int i = 0; i + 1 < ring.length; i++) {
                Coordinate p = ring[i];
                Coordinate q = ring[i + 1];
                int o1 = Orientation.index(a, b, p);
                int o2 = Orientation.index(a, b, q);
                if (o1 * o2 > 0) {
                    continue;
                }
                if (o1 == 0 && o2 == 0) {
                    // the edge lies on the segment's line: the overlap is boundary
                    double tp = ((p.x - ax) * dx + (p.y - ay) * dy) / len2;
                    double tq = ((q.x - ax) * dx + (q.y - ay) * dy) / len2;
                    if (nAlong + 2 > along.length) {
                        along = Arrays.copyOf(along, 2 * along.length);
                    }
                    along[nAlong++] = Math.min(tp, tq);
                    along[nAlong++] = Math.max(tp, tq);
                    continue;
                }
                int o3 = Orientation.index(p, q, a);
                int o4 = Orientation.index(p, q, b);
                if (o3 * o4 > 0) {
                    continue;
                }
                if (o1 * o2 < 0 && o3 * o4 < 0) {
                    return true;
                }
                // they touch at a vertex on the segment (the segment's own ends need no cut)
                Coordinate touch = o1 == 0 ? p : o2 == 0 ? q : null;
                if (touch != null) {
                    double t = ((touch.x - ax) * dx + (touch.y - ay) * dy) / len2;
                    if (t > 0 && t < 1) {
                        if (nCuts == cuts.length) {
                            cuts = Arrays.copyOf(cuts, 2 * nCuts);
                        }
                        cuts[nCuts++] = t;
                    }
                }
            }
        }
        if (nCuts + 2 > cuts.length) {
            cuts = Arrays.copyOf(cuts, nCuts + 2);
        }
        cuts[nCuts++] = 0;
        cuts[nCuts++] = 1;
        Arrays.sort(cuts, 0, nCuts);
        for (int i = 0; i + 1 < nCuts; i++) {
            double t0 = cuts[i];
            double t1 = cuts[i + 1];
            if (t1 - t0 < 1e-12 || onBoundary(t0, t1, along, nAlong)) {
                continue;
            }
            double tm = (t0 + t1) / 2;
            if (locator.locate(new Coordinate(ax + tm * dx, ay + tm * dy)) == Location.INTERIOR) {
                return true;
            }
        }
        return false;
    }

    private static boolean onBoundary(double t0, double t1, double[] along, int n) {
        for (int i = 0; i < n; i += 2) {
            if (along[i] <= t0 + 1e-12 && along[i + 1] >= t1 - 1e-12) {
                return true;
            }
        }
        return false;
    }
}
