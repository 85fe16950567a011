package org.uavta.bench;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;

import org.locationtech.jts.geom.Polygon;
import org.uavta.model.Point;
import org.uavta.planning.travel.Airspace;
import org.uavta.scenario.WorldBounds;

/**
 * How long the travel matrix around no-fly zones takes to build: random zones (convex and
 * star-shaped concave polygons of 40-150 m radius, seeded) in the thesis' world, random points
 * outside them, {@link Airspace#of} then {@link Airspace#distances}. Median of three builds.
 */
public final class AirspaceBench {

    /** The target: 1000 points among 30 zones in at most this long. */
    public static final long TARGET_MS = 1000;

    /** The sizes of the table: points, zones, clearance m. */
    static final int[][] SIZES = {{100, 10, 0}, {500, 20, 0}, {1000, 30, 0}, {1000, 30, 50}, {2000, 30, 50}};

    private AirspaceBench() {
    }

    /** Random zones: {@code count} polygons, every other one concave; they may overlap. */
    public static List<Polygon> zones(int count, long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        WorldBounds w = WorldBounds.THESIS;
        List<Polygon> out = new ArrayList<>();
        for (int z = 0; z < count; z++) {
            double cx = w.xMin() + 200 + rnd.nextDouble() * (w.xMax() - w.xMin() - 400);
            double cy = w.yMin() + 200 + rnd.nextDouble() * (w.yMax() - w.yMin() - 400);
            double r = 40 + rnd.nextDouble() * 110;
            int k = 3 + rnd.nextInt(6);
            boolean star = z % 2 == 1;
            List<Point> ring = new ArrayList<>();
            int vertices = star ? 2 * k : k;
            double turn = rnd.nextDouble() * 2 * Math.PI;
            for (int i = 0; i < vertices; i++) {
                double a = turn + 2 * Math.PI * i / vertices;
                double ri = star && i % 2 == 1 ? r * 0.45 : r;
                ring.add(Point.of(cx + ri * Math.cos(a), cy + ri * Math.sin(a)));
            }
            out.add(Airspace.polygon(ring));
        }
        return out;
    }

    /** Random points of the world outside the airspace's zones. */
    public static List<Point> points(Airspace air, int count, long seed) {
        SplittableRandom rnd = new SplittableRandom(seed ^ 0x5DEECE66DL);
        WorldBounds w = WorldBounds.THESIS;
        List<Point> out = new ArrayList<>();
        while (out.size() < count) {
            Point p = Point.of(w.xMin() + rnd.nextDouble() * (w.xMax() - w.xMin()), w.yMin() + rnd.nextDouble() * (w.yMax() - w.yMin()));
            if (!air.inside(p)) {
                out.add(p);
            }
        }
        return out;
    }

    /** Prints the table; returns false if the 1000-point, 30-zone rows miss {@link #TARGET_MS}. */
    public static boolean table(PrintWriter out, long seed) {
        out.printf(Locale.ROOT, "travel matrix around no-fly zones (seed %d; median of 3 builds; target: 1000 points, 30 zones <= %d ms)%n",
                seed, TARGET_MS);
        out.printf(Locale.ROOT, "%7s %6s %10s %6s %9s %10s %10s %10s  %s%n", "points", "zones", "clearance", "nodes", "blocked",
                "graph ms", "matrix ms", "total ms", "target");
        boolean ok = true;
        for (int[] s : SIZES) {
            List<Polygon> zs = zones(s[1], seed);
            long[] graph = new long[3];
            long[] matrix = new long[3];
            double blocked = 0;
            int nodes = 0;
            for (int rep = 0; rep < 3; rep++) {
                long t0 = System.nanoTime();
                Airspace air = Airspace.of(zs, s[2]);
                long t1 = System.nanoTime();
                List<Point> pts = points(air, s[0], seed);
                long t2 = System.nanoTime();
                double[][] m = air.distances(pts);
                long t3 = System.nanoTime();
                graph[rep] = (t1 - t0) / 1_000_000;
                matrix[rep] = (t3 - t2) / 1_000_000;
                nodes = air.nodeCount();
                blocked = blockedShare(m, pts);
            }
            long g = median(graph);
            long mx = median(matrix);
            String verdict = "";
            if (s[0] == 1000 && s[1] == 30) {
                boolean met = g + mx <= TARGET_MS;
                ok &= met;
                verdict = met ? "met" : "MISSED";
            }
            out.printf(Locale.ROOT, "%7d %6d %8d m %6d %8.1f%% %10d %10d %10d  %s%n", s[0], s[1], s[2], nodes, 100 * blocked, g, mx, g + mx,
                    verdict);
            out.flush();
        }
        return ok;
    }

    /** The share of pairs whose straight segment is longer than their path (they go round a zone). */
    private static double blockedShare(double[][] m, List<Point> pts) {
        long n = 0;
        long b = 0;
        for (int a = 0; a < pts.size(); a++) {
            for (int c = a + 1; c < pts.size(); c++) {
                n++;
                if (m[a][c] > pts.get(a).distanceTo(pts.get(c)) + 1e-9) {
                    b++;
                }
            }
        }
        return n == 0 ? 0 : (double) b / n;
    }

    private static long median(long[] v) {
        long[] c = v.clone();
        Arrays.sort(c);
        return c[c.length / 2];
    }
}
