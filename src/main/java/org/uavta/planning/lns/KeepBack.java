package org.uavta.planning.lns;

/**
 * After the search, gives tasks back to the vehicle the plan being flown gives them
 * ({@link Instance#keepWith}) for at most a share of the objective
 * ({@link Instance#stabilityPrice}): an ε-constraint on the objective rather than a weight
 * traded against it, so that what stability costs is bounded on every problem whatever the
 * operation's size.
 *
 * <p>Greedy, one task a round: of the tasks on another vehicle than their own, the one whose
 * return (taken out of its route, put at its best position and mode in its own vehicle's route)
 * leaves the objective lowest (by the insertion's estimate) goes back, if the objective then
 * stays within {@code (1 + price)} of the search's plan (measured on the changed routes; a
 * task that does not fit is not tried again); no task is left out for it and every route
 * stays feasible. The objective here is the problem's own, without the stability term's
 * charges. Deterministic: ties go to the lowest task index.
 */
final class KeepBack {

    private KeepBack() {
    }

    /** Gives tasks of {@code s} back as far as the price allows; how many it gave back. */
    static int apply(Instance in, Solution s) {
        double limit = plainObjective(in, s) * (1 + in.stabilityPrice);
        if (!(in.stabilityPrice > 0) || !(limit > 0)) {
            return 0;
        }
        Insertion ins = new Insertion();
        Insertion bestIns = new Insertion();
        boolean[] tried = new boolean[in.nT];
        int back = 0;
        while (true) {
            double moves = 0;
            double weighted = 0;
            for (Route r : s.routes) {
                moves += r.moveTime - r.keep;
                weighted += r.weighted;
            }
            int bestTask = -1;
            double bestScore = Double.POSITIVE_INFINITY;
            for (int t = 0; t < in.nT; t++) {
                int own = in.keepWith[t];
                int at = s.routeOf[t];
                if (own < 0 || at < 0 || at == own || tried[t] || !in.capable[own][t]) {
                    continue;
                }
                Route a = s.routes[at];
                Route saved = a.copy();
                int i = s.posOf[t];
                a.removeAt(i);
                if (a.update(in, i)) {
                    double otherMax = Math.max(s.makespanWithout(at, own), a.n > 0 ? a.endTime : 0.0);
                    double m = moves - (saved.moveTime - saved.keep) + (a.moveTime - a.keep);
                    double w = weighted - saved.weighted + a.weighted;
                    Insertion.best(in, s.routes[own], t, otherMax, m, w, ins, null, -1, null);
                    if (ins.feasible() && ins.score < bestScore - 1e-12) {
                        bestScore = ins.score;
                        bestTask = t;
                        bestIns.set(ins);
                    }
                }
                a.copyFrom(saved);
            }
            if (bestTask < 0 || bestScore > limit) {
                return back;
            }
            tried[bestTask] = true;
            int from = s.routeOf[bestTask];
            int to = in.keepWith[bestTask];
            Route a = s.routes[from];
            Route b = s.routes[to];
            Route oldA = a.copy();
            Route oldB = b.copy();
            int i = s.posOf[bestTask];
            a.removeAt(i);
            a.update(in, i);
            b.insert(bestIns.pos, bestTask, bestIns.mode);
            if (!b.update(in, bestIns.pos) || plainObjective(in, s) > limit) {
                a.copyFrom(oldA);
                b.copyFrom(oldB);
                continue;
            }
            s.routeOf[bestTask] = to;
            s.reindex(from);
            s.reindex(to);
            s.touched[from] = true;
            s.touched[to] = true;
            back++;
        }
    }

    /** The objective of the planned part without the stability term's charge. */
    static double plainObjective(Instance in, Solution s) {
        double keep = 0;
        for (Route r : s.routes) {
            keep += r.keep;
        }
        return in.objective.cost(s.makespan(), s.moveTime() - keep, in.wc ? s.weighted() : 0.0);
    }
}
