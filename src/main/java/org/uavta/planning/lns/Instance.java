package org.uavta.planning.lns;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.function.IntUnaryOperator;

import org.uavta.model.Point;
import org.uavta.planning.Objective;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.TaskKind;

/** A planning problem as flat arrays: distinct places, distances, per-task modes (directions). */
final class Instance {

    final PlanningProblem problem;
    final Objective objective;
    final boolean wc;
    final int nV;
    final int nT;
    final int nP;
    final Point[] points;
    /** Straight-line travel: distances come from the coordinates (cheaper than a matrix that misses the cache). */
    final boolean euclid;
    final double[] px;
    final double[] py;
    /** Distances of another travel model, row by row; null for straight lines. */
    final double[] dist;
    final double[] vAvail;
    final double[] vEndCap;
    final double[] vInvSpeed;
    final int[] vStart;
    final int[] modeCount;
    final int[][] entry;
    final int[][] exit;
    final double[] earliest;
    final double[] latest;
    final boolean[] track;
    final boolean[] flight;
    /** Duration of each task on each vehicle, {@code [v * nT + t]}: flights take their length at v_opt. */
    private final double[] durations;
    final double[] priority;
    final boolean[][] capable;
    /** See {@link #neighbours(int)} and {@link #nearestStarts(int)}. */
    private final int[][] neighbours;
    private final int[][] nearestStarts;

    Instance(PlanningProblem p) {
        this.problem = p;
        this.objective = p.objective();
        this.wc = objective.usesCompletionTimes();
        List<ProblemVehicle> vs = p.vehicles();
        List<ProblemTask> ts = p.tasks();
        nV = vs.size();
        nT = ts.size();
        Map<Point, Integer> index = new HashMap<>();
        java.util.ArrayList<Point> pts = new java.util.ArrayList<>();
        vAvail = new double[nV];
        vEndCap = new double[nV];
        vInvSpeed = new double[nV];
        vStart = new int[nV];
        for (int v = 0; v < nV; v++) {
            ProblemVehicle pv = vs.get(v);
            vAvail[v] = pv.availableFrom();
            vEndCap[v] = pv.enduranceEnd();
            vInvSpeed[v] = 1.0 / pv.vOpt();
            vStart[v] = indexOf(pv.start(), index, pts);
        }
        modeCount = new int[nT];
        entry = new int[nT][];
        exit = new int[nT][];
        earliest = new double[nT];
        latest = new double[nT];
        track = new boolean[nT];
        flight = new boolean[nT];
        durations = new double[nV * nT];
        priority = new double[nT];
        capable = new boolean[nV][nT];
        for (int t = 0; t < nT; t++) {
            ProblemTask pt = ts.get(t);
            int a = indexOf(pt.a(), index, pts);
            int b = indexOf(pt.b(), index, pts);
            flight[t] = pt.kind() == TaskKind.FLIGHT;
            track[t] = pt.kind() == TaskKind.TRACK;
            if (flight[t] && pt.reversible()) {
                modeCount[t] = 2;
                entry[t] = new int[]{a, b};
                exit[t] = new int[]{b, a};
            } else {
                modeCount[t] = 1;
                entry[t] = new int[]{a};
                exit[t] = new int[]{b};
            }
            earliest[t] = Math.max(0.0, pt.earliest());
            latest[t] = pt.latest();
            priority[t] = pt.priority();
            for (int v = 0; v < nV; v++) {
                capable[v][t] = pt.capable(vs.get(v));
                durations[v * nT + t] = pt.duration(vs.get(v));
            }
        }
        nP = pts.size();
        points = pts.toArray(new Point[0]);
        px = new double[nP];
        py = new double[nP];
        for (int i = 0; i < nP; i++) {
            px[i] = points[i].x();
            py[i] = points[i].y();
        }
        euclid = p.travel() == org.uavta.planning.TravelModel.STRAIGHT_LINE;
        if (euclid) {
            dist = null;
        } else {
            dist = new double[nP * nP];
            for (int i = 0; i < nP; i++) {
                for (int j = 0; j < nP; j++) {
                    dist[i * nP + j] = i == j ? 0.0 : p.travel().distance(points[i], points[j]);
                }
            }
        }
        neighbours = nearestToEachTask(nT, b -> entry[b][0], NEIGHBOURS);
        nearestStarts = nearestToEachTask(nV, v -> vStart[v], NEAREST_STARTS);
    }

    /** Distance in metres between two places. */
    double distance(int from, int to) {
        if (euclid) {
            double dx = px[from] - px[to];
            double dy = py[from] - py[to];
            return Math.sqrt(dx * dx + dy * dy);
        }
        return dist[from * nP + to];
    }

    /** How many nearest tasks each task keeps as neighbours. */
    static final int NEIGHBOURS = 64;

    /**
     * The tasks nearest to {@code t} (by their first entry points), nearest first, itself
     * included; at most {@link #NEIGHBOURS}. Computed with the instance, shared by threads.
     */
    int[] neighbours(int t) {
        return neighbours[t];
    }

    /** For each task, the {@code k} of {@code 0 .. count - 1} nearest to its first entry point (see {@link #nearest}). */
    private int[][] nearestToEachTask(int count, IntUnaryOperator place, int k) {
        int[][] all = new int[nT][];
        for (int t = 0; t < nT; t++) {
            all[t] = nearest(entry[t][0], count, place, k);
        }
        return all;
    }

    /**
     * The {@code k} (at most {@code count}) of the indices {@code 0 .. count - 1} whose places
     * ({@code place}) are nearest to {@code from}, nearest first, the lower index first on a tie.
     */
    private int[] nearest(int from, int count, IntUnaryOperator place, int k) {
        k = Math.min(k, count);
        int[] best = new int[k];
        double[] bd = new double[k];
        int n = 0;
        for (int b = 0; b < count; b++) {
            double d = distance(from, place.applyAsInt(b));
            if (n == k && d >= bd[k - 1]) {
                continue;
            }
            int i = n < k ? n++ : k - 1;
            while (i > 0 && bd[i - 1] > d) {
                bd[i] = bd[i - 1];
                best[i] = best[i - 1];
                i--;
            }
            bd[i] = d;
            best[i] = b;
        }
        return best;
    }

    /** How many vehicles {@link #nearestStarts} gives. */
    static final int NEAREST_STARTS = 3;

    /**
     * The vehicles that start nearest to task {@code t}'s first entry point, nearest first; at
     * most {@link #NEAREST_STARTS}. Computed with the instance, shared by threads.
     */
    int[] nearestStarts(int t) {
        return nearestStarts[t];
    }

    private static int indexOf(Point p, Map<Point, Integer> index, List<Point> pts) {
        Integer i = index.get(p);
        if (i == null) {
            i = pts.size();
            index.put(p, i);
            pts.add(p);
        }
        return i;
    }

    double travel(int v, int from, int to) {
        return distance(from, to) * vInvSpeed[v];
    }

    double duration(int v, int t) {
        return durations[v * nT + t];
    }
}
