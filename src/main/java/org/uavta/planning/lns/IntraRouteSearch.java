package org.uavta.planning.lns;

import java.util.function.LongSupplier;

/**
 * Local search inside routes: reverses segments (flipping the direction of reversible flights,
 * 2-opt) and moves single tasks to other places of their route (or-opt), first improvements,
 * on the routes a solution marks as touched. A final track task stays last.
 */
final class IntraRouteSearch {

    private final Instance in;
    private final LongSupplier clock;

    IntraRouteSearch(Instance in, LongSupplier clock) {
        this.in = in;
        this.clock = clock;
    }


    /**
     * Intra-route improvement of the routes changed since the last copy: reverses segments
     * (flipping the direction of reversible flights, 2-opt) and moves single tasks to other
     * positions of their route (or-opt), until neither improves. Returns whether anything changed.
     */
    boolean polish(Solution s) {
        return polish(s, Long.MAX_VALUE);
    }

    /** The same, stopping between routes once {@code deadlineNanos} has passed. */
    boolean polish(Solution s, long deadlineNanos) {
        boolean any = false;
        for (int ri = 0; ri < s.routes.length; ri++) {
            if (deadlineNanos != Long.MAX_VALUE && clock.getAsLong() >= deadlineNanos) {
                break;
            }
            Route r = s.routes[ri];
            if (r.n == 0 || !s.touched[ri]) {
                continue;
            }
            Route scratch = new Route(r.v, r.n + 1);
            double other = s.makespanWithout(ri);
            double moveOthers = s.moveTime() - r.moveTime;
            double wOthers = in.wc ? s.weighted() - r.weighted : 0.0;
            double score = routeScore(r, other, moveOthers, wOthers);
            // passes of first improvements that go on scanning after a change, at most three
            for (int pass = 0; pass < 3; pass++) {
                boolean improved = false;
                for (int i = 0; i <= lastMovable(r); i++) {
                    for (int j = i; j <= lastMovable(r); j++) {
                        scratch.copyFrom(r);
                        reverse(scratch, i, j);
                        double kept = keepIfBetter(r, scratch, i, score, other, moveOthers, wOthers);
                        improved |= kept < score;
                        score = kept;
                    }
                }
                for (int i = 0; i <= lastMovable(r); i++) {
                    for (int j = 0; j <= lastMovable(r); j++) {
                        if (i == j) {
                            continue;
                        }
                        scratch.copyFrom(r);
                        int t = scratch.task[i];
                        int m = scratch.mode[i];
                        scratch.removeAt(i);
                        scratch.insert(j, t, m);
                        double kept = keepIfBetter(r, scratch, Math.min(i, j), score, other, moveOthers, wOthers);
                        improved |= kept < score;
                        score = kept;
                    }
                }
                any |= improved;
                if (!improved) {
                    break;
                }
            }
            s.reindex(ri);
        }
        return any;
    }

    /**
     * Takes the changed copy of a route, whose tasks before {@code from} are those of {@code r},
     * if it is feasible and scores better than {@code score}; returns the route's score then.
     */
    private double keepIfBetter(Route r, Route changed, int from, double score, double other, double moveOthers,
                                double wOthers) {
        if (!changed.update(in, from)) {
            return score;
        }
        double sc = routeScore(changed, other, moveOthers, wOthers);
        if (sc < score - 1e-9) {
            r.copyFrom(changed);
            return sc;
        }
        return score;
    }

    /** Index of the last task local search may move: a final track task stays last. */
    private int lastMovable(Route r) {
        return r.endsWithTrack(in) ? r.n - 2 : r.n - 1;
    }

    private double routeScore(Route r, double otherMax, double moveOthers, double wOthers) {
        double end = r.n > 0 ? Math.max(otherMax, r.endTime) : otherMax;
        return in.objective.cost(end, moveOthers + r.moveTime, wOthers + r.weighted);
    }

    private void reverse(Route r, int i, int j) {
        while (i <= j) {
            int ti = r.task[i];
            int mi = r.mode[i];
            int tj = r.task[j];
            int mj = r.mode[j];
            r.task[i] = tj;
            r.mode[i] = in.modeCount[tj] == 2 ? 1 - mj : mj;
            if (i != j) {
                r.task[j] = ti;
                r.mode[j] = in.modeCount[ti] == 2 ? 1 - mi : mi;
            }
            i++;
            j--;
        }
    }
}
