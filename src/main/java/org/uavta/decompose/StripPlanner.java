package org.uavta.decompose;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

import org.locationtech.jts.algorithm.MinimumAreaRectangle;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.overlayng.OverlayNG;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;
import org.uavta.model.Area;
import org.uavta.model.Point;

/**
 * Lays parallel sweep strips over an area (thesis 7.1.1): strips run parallel to the longer
 * side of the area's minimum-area bounding rectangle (for an axis-aligned rectangle, its own
 * longer side; on a tie, the side nearer the x axis), as many as needed for swaths of the
 * given width to cover it, evenly spaced. Each strip's centre line is clipped to the part of
 * the polygon its slice holds, so a polygon that is not a rectangle is covered without flying
 * its bounding box; a slice the polygon enters twice (a concave area) gives two strips.
 */
public final class StripPlanner {

    private static final double EPS = 1e-9;

    private StripPlanner() {
    }

    /**
     * How many strips {@link #strips} makes for {@code area} and {@code width}, without making
     * them (a double: a width far too small for the area gives more than an int holds).
     */
    public static double stripCount(Area area, double width) {
        Polygon poly = Geometry.polygon(area);
        double[] e = extents(poly, sweepDirection(poly));
        return Math.max(1, Math.ceil((e[1] - e[0]) / width - 1e-9));
    }

    /** {nMin, nMax, uMin, uMax}: the polygon's extent across ({@code n}) and along ({@code u}) the sweep direction. */
    private static double[] extents(Polygon poly, double[] u) {
        double[] n = {-u[1], u[0]};
        double[] e = {Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY};
        for (Coordinate c : poly.getCoordinates()) {
            double pn = c.x * n[0] + c.y * n[1];
            double pu = c.x * u[0] + c.y * u[1];
            e[0] = Math.min(e[0], pn);
            e[1] = Math.max(e[1], pn);
            e[2] = Math.min(e[2], pu);
            e[3] = Math.max(e[3], pu);
        }
        return e;
    }

    /**
     * The strips covering {@code area} with swaths {@code width} metres wide, ordered by
     * offset across the sweep direction, then along it.
     *
     * @throws IllegalArgumentException if width is not positive
     */
    public static List<Strip> strips(Area area, double width) {
        if (!(width > 0) || !Double.isFinite(width)) {
            throw new IllegalArgumentException("swath width (" + width + ") must be > 0");
        }
        Polygon poly = Geometry.polygon(area);
        double[] u = sweepDirection(poly);
        double[] n = {-u[1], u[0]};
        double[] ext = extents(poly, u);
        double nMin = ext[0];
        double nMax = ext[1];
        double uMin = ext[2];
        double uMax = ext[3];
        double extent = nMax - nMin;
        int count = Math.max(1, (int) Math.ceil(extent / width - 1e-9));
        double spacing = extent / count;
        double margin = (uMax - uMin) + 1.0;
        List<Strip> out = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            double lo = nMin + i * spacing;
            double hi = nMin + (i + 1) * spacing;
            double centre = (lo + hi) / 2.0;
            Polygon slice = band(u, n, lo, hi, uMin - margin, uMax + margin);
            org.locationtech.jts.geom.Geometry part = OverlayNGRobust.overlay(poly, slice, OverlayNG.INTERSECTION);
            List<double[]> spans = new ArrayList<>();
            for (int g = 0; g < part.getNumGeometries(); g++) {
                org.locationtech.jts.geom.Geometry piece = part.getGeometryN(g);
                if (piece.getArea() <= EPS * Math.max(1.0, extent)) {
                    continue;
                }
                double a = Double.POSITIVE_INFINITY;
                double b = Double.NEGATIVE_INFINITY;
                for (Coordinate c : piece.getCoordinates()) {
                    double pu = c.x * u[0] + c.y * u[1];
                    a = Math.min(a, pu);
                    b = Math.max(b, pu);
                }
                spans.add(new double[]{a, b});
            }
            spans.sort(Comparator.comparingDouble(s -> s[0]));
            for (double[] s : mergeOverlapping(spans)) {
                if (s[1] - s[0] <= EPS) {
                    continue;
                }
                out.add(new Strip(i, toPoint(u, n, s[0], centre), toPoint(u, n, s[1], centre), width));
            }
        }
        return List.copyOf(out);
    }

    private static List<double[]> mergeOverlapping(List<double[]> sorted) {
        List<double[]> merged = new ArrayList<>();
        for (double[] s : sorted) {
            if (!merged.isEmpty() && s[0] <= merged.get(merged.size() - 1)[1] + EPS) {
                double[] last = merged.get(merged.size() - 1);
                last[1] = Math.max(last[1], s[1]);
            } else {
                merged.add(s.clone());
            }
        }
        return merged;
    }

    private static Point toPoint(double[] u, double[] n, double pu, double pn) {
        double x = pu * u[0] + pn * n[0];
        double y = pu * u[1] + pn * n[1];
        return Point.of(clean(x), clean(y));
    }

    private static double clean(double v) {
        double r = Math.rint(v * 1e6) / 1e6;
        return r == 0.0 ? 0.0 : r;
    }

    private static Polygon band(double[] u, double[] n, double lo, double hi, double a, double b) {
        Coordinate[] ring = {
                coord(u, n, a, lo), coord(u, n, b, lo), coord(u, n, b, hi), coord(u, n, a, hi), coord(u, n, a, lo)};
        return Geometry.FACTORY.createPolygon(ring);
    }

    private static Coordinate coord(double[] u, double[] n, double pu, double pn) {
        return new Coordinate(pu * u[0] + pn * n[0], pu * u[1] + pn * n[1]);
    }

    /** Unit vector along the longer side of the minimum-area bounding rectangle, pointing to +x (or +y). */
    static double[] sweepDirection(Polygon poly) {
        Envelope env = poly.getEnvelopeInternal();
        if (Math.abs(poly.getArea() - env.getArea()) <= 1e-9 * env.getArea()) {
            return env.getWidth() >= env.getHeight() ? new double[]{1, 0} : new double[]{0, 1};
        }
        Coordinate[] r = MinimumAreaRectangle.getMinimumRectangle(poly).getCoordinates();
        double[] s1 = {r[1].x - r[0].x, r[1].y - r[0].y};
        double[] s2 = {r[2].x - r[1].x, r[2].y - r[1].y};
        double l1 = Math.hypot(s1[0], s1[1]);
        double l2 = Math.hypot(s2[0], s2[1]);
        double[] d;
        if (Math.abs(l1 - l2) <= 1e-9 * Math.max(l1, l2)) {
            d = Math.abs(s1[0]) / l1 >= Math.abs(s2[0]) / l2 ? s1 : s2;
        } else {
            d = l1 > l2 ? s1 : s2;
        }
        double len = Math.hypot(d[0], d[1]);
        double ux = d[0] / len;
        double uy = d[1] / len;
        if (ux < -1e-12 || (Math.abs(ux) <= 1e-12 && uy < 0)) {
            ux = -ux;
            uy = -uy;
        }
        return new double[]{ux, uy};
    }
}
