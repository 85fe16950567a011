package org.uavta.planning.lns;

/**
 * Gives an idle vehicle the tail of a route (2-opt* with an empty route): route {@code a} keeps
 * its tasks before a cut, the idle vehicle flies the rest in their order and directions. Ruin and
 * recreate cannot find such a move one task at a time: each task alone pays the idle vehicle's
 * whole approach before the makespan falls (a fleet starting far from its work kept a vehicle
 * idle at 18 % above a plain split of the strips). Deterministic; judged by the objective
 * itself (makespan plus move time, or the weighted completion), best improvement until none,
 * at most {@link #MAX_MOVES} moves.
 */
final class IdleSplit {

    /** How many splits one descent makes at most. */
    static final int MAX_MOVES = 16;

    private final Instance in;
    private Route keep;
    private Route give;

    IdleSplit(Instance in) {
        this.in = in;
    }

    /** Improves {@code s} by giving route tails to its idle vehicles; returns whether it changed. */
    boolean descend(Solution s) {
        boolean any = false;
        for (int moves = 0; moves < MAX_MOVES && best(s); moves++) {
            any = true;
        }
        return any;
    }

    /** The best split that improves {@code s}, applied; false if none does. */
    private boolean best(Solution s) {
        double cost = s.cost(in);
        double bestCost = cost - 1e-9;
        int bestA = -1;
        int bestE = -1;
        int bestCut = -1;
        for (int e = 0; e < in.nV; e++) {
            if (s.routes[e].n != 0) {
                continue;
            }
            for (int a = 0; a < in.nV; a++) {
                Route ra = s.routes[a];
                if (a == e || ra.n < 2) {
                    continue;
                }
                for (int cut = ra.n - 1; cut >= 1; cut--) {
                    if (!capable(e, ra, cut)) {
                        break;
                    }
                    double c = costWith(s, a, e, cut);
                    if (c < bestCost) {
                        bestCost = c;
                        bestA = a;
                        bestE = e;
                        bestCut = cut;
                    }
                }
            }
        }
        if (bestA < 0) {
            return false;
        }
        Route ra = s.routes[bestA];
        Route re = s.routes[bestE];
        re.set(ra.task, ra.mode, bestCut, ra.n - bestCut);
        re.update(in);
        ra.n = bestCut;
        ra.update(in, bestCut);
        s.reassigned(bestA);
        s.reassigned(bestE);
        return true;
    }

    /** Whether vehicle {@code e} may do the task at {@code cut} of route {@code ra} (the tail from it on was checked before). */
    private boolean capable(int e, Route ra, int cut) {
        return in.capable[e][ra.task[cut]];
    }

    /** The cost of {@code s} with route {@code a} cut before {@code cut} and its tail flown by idle vehicle {@code e}; infinite if infeasible. */
    private double costWith(Solution s, int a, int e, int cut) {
        Route ra = s.routes[a];
        if (keep == null || keep.v != a) {
            keep = new Route(a, ra.n);
        }
        if (give == null || give.v != e) {
            give = new Route(e, ra.n);
        }
        keep.set(ra.task, ra.mode, 0, cut);
        give.set(ra.task, ra.mode, cut, ra.n - cut);
        if (!keep.update(in) || !give.update(in)) {
            return Double.POSITIVE_INFINITY;
        }
        double makespan = Math.max(s.makespanWithout(a, e), Math.max(keep.endTime, give.endTime));
        double move = s.moveTime() - ra.moveTime + keep.moveTime + give.moveTime;
        double weighted = in.wc ? s.weighted() - ra.weighted + keep.weighted + give.weighted : 0.0;
        return in.objective.cost(makespan, move, weighted) + Solution.UNASSIGNED_PENALTY * s.unassignedCount;
    }
}
