package org.uavta.planning.lns;

import java.util.Arrays;

/** Routes of all vehicles and the tasks left out; cost under the instance's objective. */
final class Solution {

    /** Cost of leaving a task out: dominates every objective value of a real plan. */
    static final double UNASSIGNED_PENALTY = 1e9;

    final Route[] routes;
    final int[] routeOf;
    /** Index of each planned task in its route, kept by {@link #reindex}. */
    final int[] posOf;
    /** Routes changed since the last {@link #copyFrom}, for local search on just those. */
    final boolean[] touched;
    int unassignedCount;

    Solution(Instance in) {
        routes = new Route[in.nV];
        for (int v = 0; v < in.nV; v++) {
            routes[v] = new Route(v, Math.max(4, 2 * in.nT / Math.max(1, in.nV)));
        }
        routeOf = new int[in.nT];
        Arrays.fill(routeOf, -1);
        posOf = new int[in.nT];
        touched = new boolean[in.nV];
        Arrays.fill(touched, true);
    }

    private Solution(Route[] routes, int[] routeOf, int[] posOf, int unassignedCount) {
        this.routes = routes;
        this.routeOf = routeOf;
        this.posOf = posOf;
        this.touched = new boolean[routes.length];
        this.unassignedCount = unassignedCount;
    }

    Solution copy() {
        Route[] rs = new Route[routes.length];
        for (int i = 0; i < rs.length; i++) {
            rs[i] = routes[i].copy();
        }
        return new Solution(rs, routeOf.clone(), posOf.clone(), unassignedCount);
    }

    void copyFrom(Solution o) {
        copyFrom(o, null);
    }

    /**
     * The same as {@link #copyFrom(Solution)} when this solution differs from {@code o} in the
     * routes marked in {@code differ} only: just those are copied (all of them for null).
     */
    void copyFrom(Solution o, boolean[] differ) {
        for (int i = 0; i < routes.length; i++) {
            if (differ == null || differ[i]) {
                routes[i].copyFrom(o.routes[i]);
            }
        }
        System.arraycopy(o.routeOf, 0, routeOf, 0, routeOf.length);
        System.arraycopy(o.posOf, 0, posOf, 0, posOf.length);
        Arrays.fill(touched, false);
        unassignedCount = o.unassignedCount;
    }

    /** Records the positions of route {@code r}'s tasks after a change of its order. */
    void reindex(int r) {
        Route route = routes[r];
        for (int i = 0; i < route.n; i++) {
            posOf[route.task[i]] = i;
        }
    }

    /** Route {@code r} holds other tasks than before: each is its, at its position, and the route is touched. */
    void reassigned(int r) {
        Route route = routes[r];
        for (int i = 0; i < route.n; i++) {
            routeOf[route.task[i]] = r;
        }
        reindex(r);
        touched[r] = true;
    }

    double makespan() {
        double m = 0;
        for (Route r : routes) {
            if (r.n > 0) {
                m = Math.max(m, r.endTime);
            }
        }
        return m;
    }

    /** Largest end time of the non-empty routes other than {@code skip}. */
    double makespanWithout(int skip) {
        return makespanWithout(skip, skip);
    }

    /** Largest end time of the non-empty routes other than {@code skip} and {@code skip2}. */
    double makespanWithout(int skip, int skip2) {
        double m = 0;
        for (int i = 0; i < routes.length; i++) {
            if (i != skip && i != skip2 && routes[i].n > 0) {
                m = Math.max(m, routes[i].endTime);
            }
        }
        return m;
    }

    double moveTime() {
        double s = 0;
        for (Route r : routes) {
            s += r.moveTime;
        }
        return s;
    }

    double weighted() {
        double s = 0;
        for (Route r : routes) {
            s += r.weighted;
        }
        return s;
    }

    /** The objective's value of the planned part. */
    double objective(Instance in) {
        return objective(in, makespan());
    }

    private double objective(Instance in, double makespan) {
        return in.objective.cost(makespan, moveTime(), in.wc ? weighted() : 0.0);
    }

    /** Objective plus the penalty for tasks left out. */
    double cost(Instance in) {
        return cost(in, makespan());
    }

    /** The same with {@code makespan} in place of the latest route end (the search's smoothed one). */
    double cost(Instance in, double makespan) {
        return objective(in, makespan) + UNASSIGNED_PENALTY * unassignedCount;
    }
}
