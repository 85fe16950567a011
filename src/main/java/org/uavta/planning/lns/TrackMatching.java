package org.uavta.planning.lns;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Finds a vehicle for a track task left out because every vehicle that may track its target
 * already ends its route with another track (a track task ends its route). The trackings and
 * the vehicles that may take them form a bipartite graph; inserting one task at a time never
 * moves another tracking away, so a search leaves a task out where a matching would place
 * them all. This repair looks for an augmenting path: the left-out tracking goes to a vehicle
 * whose tracking goes to another vehicle, and so on, to one that ends with no tracking (breadth
 * first, at most {@link #MAX_DEPTH} vehicles), each tracking appended where it is taken, and the
 * path applied only if every route it changes stays feasible.
 */
final class TrackMatching {

    /** Longest chain of trackings moved for one left-out tracking. */
    static final int MAX_DEPTH = 4;

    private TrackMatching() {
    }

    /** Places left-out track tasks of {@code s} by augmenting paths; how many it placed. */
    static int repair(Instance in, Solution s, boolean[] excluded) {
        if (s.unassignedCount == 0) {
            return 0;
        }
        int placed = 0;
        for (int t = 0; t < in.nT; t++) {
            if (in.track[t] && !excluded[t] && s.routeOf[t] < 0 && place(in, s, t)) {
                placed++;
                s.unassignedCount--;
            }
        }
        return placed;
    }

    /** One left-out tracking: the shortest augmenting path that keeps every route it changes feasible. */
    private static boolean place(Instance in, Solution s, int t) {
        // breadth first over vehicles: parentOf[v] = the vehicle whose tracking v takes (-1: v takes t itself)
        int[] parentOf = new int[in.nV];
        int[] depth = new int[in.nV];
        Arrays.fill(parentOf, -2);
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        for (int v = 0; v < in.nV; v++) {
            if (in.capable[v][t]) {
                parentOf[v] = -1;
                depth[v] = 1;
                queue.add(v);
            }
        }
        while (!queue.isEmpty()) {
            int v = queue.poll();
            Route r = s.routes[v];
            if (!r.endsWithTrack(in)) {
                if (apply(in, s, t, v, parentOf)) {
                    return true;
                }
                continue;
            }
            if (depth[v] >= MAX_DEPTH) {
                continue;
            }
            // v's own tracking must move on to another vehicle
            int moved = r.task[r.n - 1];
            for (int w = 0; w < in.nV; w++) {
                if (parentOf[w] == -2 && in.capable[w][moved]) {
                    parentOf[w] = v;
                    depth[w] = depth[v] + 1;
                    queue.add(w);
                }
            }
        }
        return false;
    }

    /**
     * Applies the path that ends at {@code end} (a vehicle without a tracking): along it, each
     * vehicle gives its tracking to the next and takes the one before (the first takes
     * {@code t}). Undone, and false, if a route it changes becomes infeasible.
     */
    private static boolean apply(Instance in, Solution s, int t, int end, int[] parentOf) {
        List<Integer> path = new ArrayList<>();
        for (int v = end; v >= 0; v = parentOf[v]) {
            path.add(v);
        }
        // path: end, ..., first (the vehicle that takes t)
        Route[] saved = new Route[path.size()];
        for (int i = 0; i < path.size(); i++) {
            saved[i] = s.routes[path.get(i)].copy();
        }
        int[] taken = new int[path.size()];
        for (int i = 0; i < path.size(); i++) {
            int v = path.get(i);
            // what v takes: the tracking of the vehicle after it on the path (towards the first), or t
            int next = i + 1 < path.size() ? path.get(i + 1) : -1;
            taken[i] = next < 0 ? t : s.routes[next].task[s.routes[next].n - 1];
        }
        boolean ok = true;
        for (int i = 0; i < path.size() && ok; i++) {
            Route r = s.routes[path.get(i)];
            if (i > 0) {
                r.removeAt(r.n - 1);
            }
            ok = r.appendBest(in, taken[i]);
        }
        if (!ok) {
            for (int i = 0; i < path.size(); i++) {
                s.routes[path.get(i)].copyFrom(saved[i]);
            }
            return false;
        }
        for (int i = 0; i < path.size(); i++) {
            int v = path.get(i);
            s.routeOf[taken[i]] = v;
            s.touched[v] = true;
            s.reindex(v);
        }
        return true;
    }
}
