package org.uavta.planning.lns;

/**
 * The cheapest way to put one task into one route: constant-time feasibility and end-time
 * checks per position from the route's latest starts and suffix end functions.
 */
final class Insertion {

    int pos = -1;
    int mode = -1;
    double newEnd;
    double dMove;
    double dWeighted;
    /** Objective of the whole solution after the insertion (against the makespan of the other routes then). */
    double score = Double.POSITIVE_INFINITY;
    /** With a {@link SoftMakespan}: the new end's term of its sum. */
    double endTerm;

    boolean feasible() {
        return pos >= 0;
    }

    void clear() {
        pos = -1;
        mode = -1;
        score = Double.POSITIVE_INFINITY;
    }

    void set(Insertion o) {
        pos = o.pos;
        mode = o.mode;
        newEnd = o.newEnd;
        dMove = o.dMove;
        dWeighted = o.dWeighted;
        score = o.score;
        endTerm = o.endTerm;
    }

    /**
     * Finds the best position and mode of task {@code u} in route {@code r}, over the first
     * {@code count} of {@code positions} only (granular insertion), or all positions when
     * {@code count < 0}. Positions a track task forbids are skipped. Scored against the smoothed
     * makespan {@code sm} when it is not null, else against {@code otherMax}.
     *
     * @param otherMax makespan of the other routes
     * @param moveAll  total move time of the solution
     * @param wAll     total weighted completion of the solution
     */
    static void best(Instance in, Route r, int u, double otherMax, double moveAll, double wAll, Insertion out,
                     int[] positions, int count, SoftMakespan sm) {
        out.clear();
        int v = r.v;
        if (!in.capable[v][u]) {
            return;
        }
        int n = r.n;
        boolean rTrack = r.endsWithTrack(in);
        int firstPos = 0;
        int lastPos = n;
        if (in.track[u]) {
            if (rTrack) {
                return;
            }
            firstPos = n;
        } else if (rTrack) {
            lastPos = n - 1;
        }
        double old = sm == null ? 0.0 : sm.own(r);
        double softNow = sm == null ? 0.0 : sm.value();
        // the smoothed makespan is convex in this route's end, with slope old / sum at its
        // current end: the tangent there bounds it from below for every new end
        double share = sm == null || r.n == 0 ? 0.0 : old / sm.sum;
        if (count < 0) {
            for (int p = firstPos; p <= lastPos; p++) {
                at(in, r, u, p, otherMax, moveAll, wAll, out, sm, old, softNow, share);
            }
        } else {
            for (int k = 0; k < count; k++) {
                int p = positions[k];
                if (p >= firstPos && p <= lastPos) {
                    at(in, r, u, p, otherMax, moveAll, wAll, out, sm, old, softNow, share);
                }
            }
        }
    }

    /** Tries {@code u} at position {@code p} of {@code r} in each of its modes; keeps it in {@code out} if better. */
    private static void at(Instance in, Route r, int u, int p, double otherMax, double moveAll, double wAll, Insertion out,
                           SoftMakespan sm, double old, double softNow, double share) {
        int v = r.v;
        int n = r.n;
        double prevEnd = p == 0 ? in.vAvail[v] : r.end[p - 1];
        int prevPt = r.exitPoint(in, p - 1);
        int nextPt = p < n ? r.entryPoint(in, p) : -1;
        double oldLink = p < n ? r.linkIn[p] : 0.0;
        for (int m = 0; m < in.modeCount[u]; m++) {
            double dur = in.duration(v, u, m);
            int en = in.entry[u][m];
            int ex = in.exit[u][m];
            double tIn = in.travel(v, prevPt, en);
            double s = Math.max(prevEnd + tIn, in.earliest[u]);
            double e = s + dur;
            if (e > in.latest[u] + Route.EPS || e == Double.POSITIVE_INFINITY) {
                continue;
            }
            double newEnd;
            double dMove;
            double tOut = 0.0;
            if (p == n) {
                if (e + in.homeTime(v, ex) > in.vEndCap[v] + Route.EPS) {
                    continue;
                }
                newEnd = e;
                dMove = tIn;
            } else {
                tOut = in.travel(v, ex, nextPt);
                double arr = e + tOut;
                if (arr > r.latestStart[p] + Route.EPS) {
                    continue;
                }
                newEnd = Math.max(arr + r.fa[p], r.fb[p]);
                dMove = tIn + tOut - oldLink;
            }
            dMove += in.keepCost(v, u) + in.shiftCost(u, s);
            if (in.shiftWeight > 0 && p < n) {
                dMove += suffixDelta(in, r, p, e + tOut, true);
            }
            double dW = in.wc ? in.priority[u] * e + suffixDelta(in, r, p, e + tOut, false) : 0.0;
            double score;
            double term = 0.0;
            if (sm == null) {
                score = in.objective.cost(Math.max(otherMax, newEnd), moveAll + dMove, wAll + dW);
            } else {
                // a lower bound first (the tangent, less a margin for rounding), which spares
                // most candidates the exponential and the logarithm
                double bound = softNow + share * (newEnd - r.endTime);
                if (in.objective.cost(bound - 1e-9 * Math.abs(bound), moveAll + dMove, wAll + dW) >= out.score - 1e-12) {
                    continue;
                }
                term = sm.term(newEnd);
                score = in.objective.cost(sm.with(old, term), moveAll + dMove, wAll + dW);
            }
            if (score < out.score - 1e-12) {
                out.endTerm = term;
                out.pos = p;
                out.mode = m;
                out.newEnd = newEnd;
                out.dMove = dMove;
                out.dWeighted = dW;
                out.score = score;
            }
        }
    }

    /**
     * The change the suffix from {@code p} sees when its first task is reached at
     * {@code arrival} instead of as now: of its weighted completion ({@code charges} false) or of
     * the stability term's shift charges (true). Walks the suffix until the delay is absorbed.
     */
    private static double suffixDelta(Instance in, Route r, int p, double arrival, boolean charges) {
        double delta = 0.0;
        double a = arrival;
        for (int i = p; i < r.n; i++) {
            int k = r.task[i];
            double s = Math.max(a, in.earliest[k]);
            double shift = s - r.start[i];
            if (shift <= 1e-12) {
                break;
            }
            delta += charges ? in.shiftCost(k, s) - in.shiftCost(k, r.start[i]) : in.priority[k] * shift;
            double e = s + in.duration(r.v, k, r.mode[i]);
            a = i + 1 < r.n ? e + r.linkIn[i + 1] : e;
        }
        return delta;
    }
}
