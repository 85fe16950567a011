package org.uavta.bench.peers;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;

import org.uavta.model.Point;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.Sequences;
import org.uavta.planning.TaskKind;

/**
 * The shortest route of every vehicle through every subset of the tasks, by dynamic programming
 * over subsets (Held and Karp's recursion, run backwards so that one table serves every start):
 * {@code rest[u][T]} is the fewest metres from the end of node {@code u} (a task in one
 * direction) through every task of {@code T} (tasks other than {@code u}'s), and {@code metres[v][S]}
 * the fewest metres vehicle {@code v} moves to do the tasks of {@code S} from its start, in the
 * best order and directions. A track has no successor (it ends its route).
 *
 * <p>It is exact for problems whose move between two places is the same path for every vehicle
 * (straight lines, or the paths around the zones, in still air, no turn radius in effect), each
 * vehicle flying it at its own v_opt. Tables are floats: route lengths are exact to about 1e-6
 * relative, which the caller's tolerance covers. Memory: {@code n 2^(n-1)} floats per direction
 * plus {@code 2^n} per vehicle (2.1 GB for 25 visits and three vehicles).
 */
final class SubsetRoutes {

    /** Tasks, vehicles and nodes (a task in one of its directions). */
    final int n;
    final int nv;
    final List<ProblemTask> tasks;
    final List<ProblemVehicle> vehicles;
    /** Per node: its task, whether it is the task reversed, where it begins and ends. */
    final int[] taskOf;
    final boolean[] reversed;
    final int[][] nodesOf;
    private final boolean[] isTrack;
    /** Per node pair: metres from the end of one to the start of the other; per vehicle and node: from the start. */
    final float[][] between;
    final float[][] fromStart;
    /** Per vehicle and task: whether it may do it, its duration (s); per vehicle: when it is free (s), its speed. */
    final boolean[][] can;
    final double[][] duration;
    final double[] free;
    final double[] speed;
    /** The tables (see the class comment); a track's row is implicit (0 for the empty set, else none). */
    private final float[][] rest;
    final float[][] metres;

    private SubsetRoutes(PlanningProblem p) {
        this.tasks = p.tasks();
        this.vehicles = p.vehicles();
        this.n = tasks.size();
        this.nv = vehicles.size();
        List<int[]> nodes = new ArrayList<>();
        nodesOf = new int[n][];
        for (int t = 0; t < n; t++) {
            ProblemTask k = tasks.get(t);
            boolean both = k.kind() == TaskKind.FLIGHT && k.reversible();
            nodesOf[t] = both ? new int[]{nodes.size(), nodes.size() + 1} : new int[]{nodes.size()};
            nodes.add(new int[]{t, 0});
            if (both) {
                nodes.add(new int[]{t, 1});
            }
        }
        int nn = nodes.size();
        taskOf = new int[nn];
        reversed = new boolean[nn];
        isTrack = new boolean[nn];
        Point[] begin = new Point[nn];
        Point[] end = new Point[nn];
        for (int u = 0; u < nn; u++) {
            ProblemTask k = tasks.get(nodes.get(u)[0]);
            taskOf[u] = nodes.get(u)[0];
            reversed[u] = nodes.get(u)[1] == 1;
            isTrack[u] = k.kind() == TaskKind.TRACK;
            begin[u] = reversed[u] ? k.b() : k.a();
            end[u] = reversed[u] ? k.a() : k.b();
        }
        between = new float[nn][nn];
        fromStart = new float[nv][nn];
        for (int u = 0; u < nn; u++) {
            for (int w = 0; w < nn; w++) {
                between[u][w] = (float) p.travel().distance(end[u], begin[w]);
            }
        }
        can = new boolean[nv][n];
        duration = new double[nv][n];
        free = new double[nv];
        speed = new double[nv];
        for (int v = 0; v < nv; v++) {
            ProblemVehicle pv = vehicles.get(v);
            free[v] = pv.availableFrom();
            speed[v] = pv.vOpt();
            for (int u = 0; u < nn; u++) {
                fromStart[v][u] = (float) p.travel().distance(pv.start(), begin[u]);
            }
            for (int t = 0; t < n; t++) {
                can[v][t] = p.capable(tasks.get(t), pv) && p.airspaceAllows(pv, tasks.get(t));
                duration[v][t] = tasks.get(t).duration(pv);
            }
        }
        rest = new float[nn][];
        metres = new float[nv][];
    }

    /**
     * Why this problem is not one the tables are exact for or fit, if it is not one: more tables
     * than {@code heap} bytes (or 28 tasks), wind, turns in effect, a window that could make a vehicle wait.
     */
    static Optional<String> unsupported(PlanningProblem p, long heap) {
        int n = p.tasks().size();
        int directions = p.tasks().stream().anyMatch(k -> k.kind() == TaskKind.FLIGHT && k.reversible()) ? 2 : 1;
        if (n > 28) {
            return Optional.of(n + " tasks: the subset tables take at most 28");
        }
        if (bytes(n, p.vehicles().size(), directions) > heap) {
            return Optional.of(String.format(java.util.Locale.ROOT, "%d tasks: the subset tables need %.1f GB, the heap has %.1f GB free",
                    n, bytes(n, p.vehicles().size(), directions) / 1e9, heap / 1e9));
        }
        if (!p.wind().isCalm()) {
            return Optional.of("wind");
        }
        for (ProblemVehicle v : p.vehicles()) {
            if (p.travel().turnAware() && v.turnRadius() > 0) {
                return Optional.of("turn-aware travel");
            }
            for (ProblemTask k : p.tasks()) {
                if (k.capable(v) && (Double.isFinite(k.latest()) || Math.max(0, k.earliest()) > v.availableFrom())) {
                    return Optional.of("time windows (" + k.id() + ")");
                }
            }
        }
        return Optional.empty();
    }

    /** The bytes of the tables for {@code n} tasks of at most {@code directions} nodes each and {@code vehicles} vehicles. */
    static long bytes(int n, int vehicles, int directions) {
        return 4L * ((long) directions * n * (1L << (n - 1)) + (long) vehicles * (1L << n));
    }

    /**
     * The tables of {@code p}, which {@link #unsupported} accepts, filled by {@code workers};
     * empty if {@code deadline} (System.nanoTime) passes first.
     */
    static Optional<SubsetRoutes> of(PlanningProblem p, long deadline, Workers workers) {
        SubsetRoutes r = new SubsetRoutes(p);
        return r.fill(deadline, workers) ? Optional.of(r) : Optional.empty();
    }

    /** Index of {@code set} (a set of tasks without task {@code t}) in {@code t}'s nodes' rows. */
    private static int without(int set, int t) {
        return (set & ((1 << t) - 1)) | ((set >>> (t + 1)) << t);
    }

    private boolean track(int u) {
        return isTrack[u];
    }

    /**
     * Layer by layer (sets of k tasks need only those of k - 1), each layer's sets split among the
     * threads in blocks.
     */
    private boolean fill(long deadline, Workers workers) {
        int full = 1 << n;
        for (int u = 0; u < taskOf.length; u++) {
            rest[u] = track(u) ? null : new float[full >>> 1];
        }
        for (int v = 0; v < nv; v++) {
            metres[v] = new float[full];
        }
        int blocks = Math.max(1, Math.min(full, 64 * workers.threads));
        int per = (full + blocks - 1) / blocks;
        for (int k = 0; k <= n; k++) {
            if (System.nanoTime() > deadline) {
                return false;
            }
            int layer = k;
            java.util.concurrent.atomic.AtomicInteger next = new java.util.concurrent.atomic.AtomicInteger();
            List<java.util.concurrent.Callable<Void>> work = new ArrayList<>();
            for (int th = 0; th < workers.threads; th++) {
                work.add(() -> {
                    int[] succ = new int[taskOf.length];
                    float[] succRest = new float[taskOf.length];
                    for (int b = next.getAndIncrement(); b < blocks; b = next.getAndIncrement()) {
                        for (int set = b * per, end = Math.min(full, set + per); set < end; set++) {
                            if (Integer.bitCount(set) == layer) {
                                step(set, succ, succRest);
                            }
                        }
                    }
                    return null;
                });
            }
            workers.all(work);
        }
        return true;
    }

    /** One set: every vehicle's fewest metres through it, and every other node's fewest metres through it after that node. */
    private void step(int set, int[] succ, float[] succRest) {
        int k = 0;
        for (int s = set; s != 0; s &= s - 1) {
            int t = Integer.numberOfTrailingZeros(s);
            for (int w : nodesOf[t]) {
                succ[k] = w;
                succRest[k++] = track(w) ? (set == 1 << t ? 0 : Float.POSITIVE_INFINITY) : rest[w][without(set ^ (1 << t), t)];
            }
        }
        for (int v = 0; v < nv; v++) {
            metres[v][set] = least(fromStart[v], succ, succRest, k, set == 0);
        }
        for (int t = 0; t < n; t++) {
            if ((set & (1 << t)) != 0) {
                continue;
            }
            for (int u : nodesOf[t]) {
                if (track(u)) {
                    continue;
                }
                rest[u][without(set, t)] = least(between[u], succ, succRest, k, set == 0);
            }
        }
    }

    /** The fewest metres of a move by {@code row} to one of the first {@code k} successors and on through the rest of the set. */
    private static float least(float[] row, int[] succ, float[] succRest, int k, boolean empty) {
        float best = empty ? 0 : Float.POSITIVE_INFINITY;
        for (int i = 0; i < k; i++) {
            float x = row[succ[i]] + succRest[i];
            if (x < best) {
                best = x;
            }
        }
        return best;
    }

    /** The fewest metres {@code v} moves through the tasks of {@code set} from its start. */
    double metres(int v, int set) {
        return metres[v][set];
    }

    /** The order and directions of {@code v}'s shortest route through {@code set}. */
    List<Sequences.Step> order(int v, int set) {
        List<Sequences.Step> steps = new ArrayList<>();
        int left = set;
        int at = -1;
        while (left != 0) {
            int pick = -1;
            float best = Float.POSITIVE_INFINITY;
            for (int s = left; s != 0; s &= s - 1) {
                int t = Integer.numberOfTrailingZeros(s);
                int after = left ^ (1 << t);
                for (int w : nodesOf[t]) {
                    float r = track(w) ? (after == 0 ? 0 : Float.POSITIVE_INFINITY) : rest[w][without(after, t)];
                    float x = (at < 0 ? fromStart[v][w] : between[at][w]) + r;
                    if (x < best || pick < 0) {
                        best = x;
                        pick = w;
                    }
                }
            }
            steps.add(new Sequences.Step(tasks.get(taskOf[pick]).id(), reversed[pick]));
            left ^= 1 << taskOf[pick];
            at = pick;
        }
        return steps;
    }
}
