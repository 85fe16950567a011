package org.uavta.planning.lns;

import java.util.function.LongSupplier;

/**
 * Inter-route local search by exchanging route tails (2-opt*): route {@code a} keeps its tasks
 * up to {@code i} and takes route {@code b}'s from {@code p} on, {@code b} keeps its tasks before
 * {@code p} and takes {@code a}'s after {@code i}. A tail keeps its order and directions and is
 * flown at the speed of the vehicle that takes it. Only cuts that join a task to one of its
 * nearest tasks are tried. The move time of a candidate is known in constant time (a tail's
 * legs scale with the inverse speed); only candidates that this lower bound does not rule out
 * get their two schedules simulated.
 *
 * <p>Judged by the objective itself (makespan plus move time), first improvement, until no cut
 * improves or the deadline passes. Not for the weighted-completion objective. The search runs it
 * on each candidate better than its best so far, from the routes the candidate changed (see
 * {@link NativeOptions#tailNeighbours()}).
 */
final class TailExchange {

    private final Instance in;
    private final LongSupplier clock;
    /** How many of a task's nearest tasks a cut may join it to. */
    private final int neighbours;
    private double[][] prefix;
    private int[] bufTask = new int[16];
    private int[] bufMode = new int[16];

    TailExchange(Instance in, LongSupplier clock, int neighbours) {
        this.in = in;
        this.clock = clock;
        this.neighbours = neighbours;
    }

    /**
     * Improves {@code s} by cuts after tasks of its routes marked {@link Solution#touched} (those a
     * ruin and recreate changed; the routes an exchange changes join them) until none improves or
     * {@code deadlineNanos} passes; returns whether it changed.
     */
    boolean descend(Solution s, long deadlineNanos) {
        if (in.wc || in.nV < 2) {
            return false;
        }
        prefix = new double[in.nV][];
        for (int r = 0; r < in.nV; r++) {
            prefix[r] = prefixMoves(s.routes[r]);
        }
        boolean any = false;
        boolean improved = true;
        while (improved && clock.getAsLong() < deadlineNanos) {
            improved = false;
            for (int ra = 0; ra < in.nV; ra++) {
                if (!s.touched[ra]) {
                    continue;
                }
                Route a = s.routes[ra];
                for (int i = 0; i < a.n; i++) {
                    if (in.track[a.task[i]]) {
                        continue;
                    }
                    if (tryCuts(s, ra, i)) {
                        improved = true;
                        any = true;
                    }
                }
                if (clock.getAsLong() >= deadlineNanos) {
                    break;
                }
            }
        }
        return any;
    }

    /** Tries the cuts after position {@code i} of route {@code ra}; applies the first that improves. */
    private boolean tryCuts(Solution s, int ra, int i) {
        Route a = s.routes[ra];
        int u = a.task[i];
        int[] near = in.neighbours(u);
        double moveAll = s.moveTime();
        double cur = s.cost(in);
        double penalty = Solution.UNASSIGNED_PENALTY * s.unassignedCount;
        int tried = 0;
        for (int w : near) {
            if (tried >= neighbours) {
                break;
            }
            if (w == u) {
                continue;
            }
            tried++;
            int rb = s.routeOf[w];
            if (rb < 0 || rb == ra) {
                continue;
            }
            Route b = s.routes[rb];
            int p = s.posOf[w];
            int va = a.v;
            int vb = b.v;
            double ratioAB = in.vInvSpeed[va] / in.vInvSpeed[vb];
            // A' = a[0..i] + b[p..], B' = b[0..p-1] + a[i+1..]
            // travel only: the stability term's charge (in moveTime) does not scale with speed, it is priced apart
            double moveA = prefix[ra][i + 1] + in.travel(va, a.exitPt[i], b.entryPt[p])
                    + (b.moveTime - b.keep - prefix[rb][p + 1]) * ratioAB;
            double moveB = prefix[rb][p];
            if (i + 1 < a.n) {
                moveB += in.travel(vb, b.exitPoint(in, p - 1), a.entryPt[i + 1])
                        + (a.moveTime - a.keep - prefix[ra][i + 2]) / ratioAB;
            }
            double move = moveAll - a.moveTime - b.moveTime + moveA + moveB;
            if (in.anyMoveWeight) {
                move += keepOf(va, a, 0, i + 1) + keepOf(va, b, p, b.n) + keepOf(vb, b, 0, p) + keepOf(vb, a, i + 1, a.n);
            }
            double other = s.makespanWithout(ra, rb);
            double lbEnd = Math.max(other, Math.max(a.end[i], p > 0 ? b.end[p - 1] : 0.0));
            if (in.objective.cost(lbEnd, move, 0.0) + penalty >= cur - 1e-9) {
                continue;
            }
            double endA = simulate(va, a.end[i], a.exitPt[i], b, p);
            if (Double.isNaN(endA)) {
                continue;
            }
            double endB;
            if (i + 1 < a.n) {
                endB = simulate(vb, p > 0 ? b.end[p - 1] : in.vAvail[vb], b.exitPoint(in, p - 1), a, i + 1);
                if (Double.isNaN(endB)) {
                    continue;
                }
            } else {
                endB = p > 0 ? b.end[p - 1] : 0.0;
            }
            double cost = in.objective.cost(Math.max(other, Math.max(endA, endB)), move, 0.0) + penalty;
            if (cost < cur - 1e-9 && apply(s, ra, i, rb, p, cur)) {
                return true;
            }
        }
        return false;
    }

    /** The stability term's charge for vehicle {@code v} flying tasks {@code from} to {@code to} (excluded) of {@code r}. */
    private double keepOf(int v, Route r, int from, int to) {
        double k = 0;
        for (int j = from; j < to; j++) {
            k += in.keepCost(v, r.task[j]);
        }
        return k;
    }

    /**
     * End of vehicle {@code v}'s route when, free at {@code t} at place {@code at}, it flies
     * {@code src}'s tasks from {@code from} on; NaN when a window, the endurance or a capability
     * forbids it.
     */
    private double simulate(int v, double t, int at, Route src, int from) {
        for (int k = from; k < src.n; k++) {
            int task = src.task[k];
            if (!in.capable[v][task]) {
                return Double.NaN;
            }
            double s = Math.max(t + in.travel(v, at, src.entryPt[k]), in.earliest[task]);
            double e = s + in.duration(v, task, src.mode[k]);
            if (e > in.latest[task] + Route.EPS) {
                return Double.NaN;
            }
            t = e;
            at = src.exitPt[k];
        }
        return t + in.homeTime(v, at) > in.vEndCap[v] + Route.EPS ? Double.NaN : t;
    }

    /**
     * Makes the exchange; false (and nothing changed) if a schedule turns out infeasible, or,
     * under a shift charge (which the estimate leaves out: it depends on the new starts), if the
     * solution's cost is not below {@code cur} after all.
     */
    private boolean apply(Solution s, int ra, int i, int rb, int p, double cur) {
        Route a = s.routes[ra];
        Route b = s.routes[rb];
        Route oldA = a.copy();
        Route oldB = b.copy();
        int lenA = i + 1 + (b.n - p);
        int lenB = p + (a.n - i - 1);
        ensure(lenA + lenB);
        // A': a[0..i] then b[p..]; B' (written after A' in the buffer): b[0..p-1] then a[i+1..]
        int k = 0;
        for (int x = 0; x <= i; x++, k++) {
            bufTask[k] = a.task[x];
            bufMode[k] = a.mode[x];
        }
        for (int x = p; x < b.n; x++, k++) {
            bufTask[k] = b.task[x];
            bufMode[k] = b.mode[x];
        }
        for (int x = 0; x < p; x++, k++) {
            bufTask[k] = b.task[x];
            bufMode[k] = b.mode[x];
        }
        for (int x = i + 1; x < a.n; x++, k++) {
            bufTask[k] = a.task[x];
            bufMode[k] = a.mode[x];
        }
        a.set(bufTask, bufMode, 0, lenA);
        b.set(bufTask, bufMode, lenA, lenB);
        // each keeps its prefix: a its first i + 1 tasks, b its first p
        if (!a.update(in, i + 1) || !b.update(in, p) || in.shiftWeight > 0 && s.cost(in) >= cur - 1e-9) {
            a.copyFrom(oldA);
            b.copyFrom(oldB);
            return false;
        }
        s.reassigned(ra);
        s.reassigned(rb);
        prefix[ra] = prefixMoves(a);
        prefix[rb] = prefixMoves(b);
        return true;
    }

    private void ensure(int n) {
        if (bufTask.length < n) {
            bufTask = new int[2 * n];
            bufMode = new int[2 * n];
        }
    }

    /** {@code out[k]}: move time of the first {@code k} legs of {@code r} (into its first {@code k} tasks). */
    private static double[] prefixMoves(Route r) {
        double[] out = new double[r.n + 1];
        for (int k = 0; k < r.n; k++) {
            out[k + 1] = out[k] + r.linkIn[k];
        }
        return out;
    }
}
