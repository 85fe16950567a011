package org.uavta.planning.lns;

import java.util.Arrays;

/**
 * The tasks of one vehicle in order, each with its mode, and the schedule derived from them:
 * start and end of each task, latest start of each task that keeps the suffix feasible, and
 * the end-time function {@code end(arrival at i) = max(arrival + a[i], b[i])} of each suffix.
 */
final class Route {

    static final double EPS = 1e-7;

    final int v;
    int n;
    int[] task;
    int[] mode;
    double[] start;
    double[] end;
    double[] latestStart;
    double[] fa;
    double[] fb;
    /** Entry and exit place of each task in its mode, kept by {@link #update}. */
    int[] entryPt;
    int[] exitPt;
    /** Travel time to each task from the one before it (the vehicle's start for the first), kept by {@link #update}. */
    double[] linkIn;
    double endTime;
    double moveTime;
    /** The part of {@link #moveTime} that is the stability term's charge (0 without one). */
    double keep;
    double weighted;

    Route(int v, int capacity) {
        this.v = v;
        int c = Math.max(4, capacity);
        task = new int[c];
        mode = new int[c];
        start = new double[c];
        end = new double[c];
        latestStart = new double[c];
        fa = new double[c + 1];
        fb = new double[c + 1];
        entryPt = new int[c];
        exitPt = new int[c];
        linkIn = new double[c];
    }

    Route copy() {
        Route r = new Route(v, task.length);
        r.n = n;
        System.arraycopy(task, 0, r.task, 0, n);
        System.arraycopy(mode, 0, r.mode, 0, n);
        System.arraycopy(start, 0, r.start, 0, n);
        System.arraycopy(end, 0, r.end, 0, n);
        System.arraycopy(latestStart, 0, r.latestStart, 0, n);
        System.arraycopy(fa, 0, r.fa, 0, n + 1);
        System.arraycopy(fb, 0, r.fb, 0, n + 1);
        System.arraycopy(entryPt, 0, r.entryPt, 0, n);
        System.arraycopy(exitPt, 0, r.exitPt, 0, n);
        System.arraycopy(linkIn, 0, r.linkIn, 0, n);
        r.endTime = endTime;
        r.moveTime = moveTime;
        r.keep = keep;
        r.weighted = weighted;
        return r;
    }

    void copyFrom(Route o) {
        if (o.v != v) {
            throw new IllegalArgumentException("route of vehicle " + o.v + " copied into route of vehicle " + v);
        }
        ensure(o.n);
        n = o.n;
        System.arraycopy(o.task, 0, task, 0, n);
        System.arraycopy(o.mode, 0, mode, 0, n);
        System.arraycopy(o.start, 0, start, 0, n);
        System.arraycopy(o.end, 0, end, 0, n);
        System.arraycopy(o.latestStart, 0, latestStart, 0, n);
        System.arraycopy(o.fa, 0, fa, 0, n + 1);
        System.arraycopy(o.fb, 0, fb, 0, n + 1);
        System.arraycopy(o.entryPt, 0, entryPt, 0, n);
        System.arraycopy(o.exitPt, 0, exitPt, 0, n);
        System.arraycopy(o.linkIn, 0, linkIn, 0, n);
        endTime = o.endTime;
        moveTime = o.moveTime;
        keep = o.keep;
        weighted = o.weighted;
    }

    private void ensure(int cap) {
        if (task.length < cap + 1) {
            int c = Math.max(cap + 1, task.length * 2);
            task = Arrays.copyOf(task, c);
            mode = Arrays.copyOf(mode, c);
            start = Arrays.copyOf(start, c);
            end = Arrays.copyOf(end, c);
            latestStart = Arrays.copyOf(latestStart, c);
            fa = Arrays.copyOf(fa, c + 1);
            fb = Arrays.copyOf(fb, c + 1);
            entryPt = Arrays.copyOf(entryPt, c);
            exitPt = Arrays.copyOf(exitPt, c);
            linkIn = Arrays.copyOf(linkIn, c);
        }
    }

    /** Replaces the tasks by {@code len} of {@code tasks} and {@code modes} from {@code off}; call {@link #update} next. */
    void set(int[] tasks, int[] modes, int off, int len) {
        ensure(len);
        System.arraycopy(tasks, off, task, 0, len);
        System.arraycopy(modes, off, mode, 0, len);
        n = len;
    }

    /**
     * Appends task {@code t} in the mode that keeps the route feasible and ends first; false if
     * no mode does (the route is then as before). The route is up to date either way.
     */
    boolean appendBest(Instance in, int t) {
        int bestMode = -1;
        double bestEnd = Double.POSITIVE_INFINITY;
        for (int m = 0; m < in.modeCount[t]; m++) {
            insert(n, t, m);
            if (update(in, n - 1) && endTime < bestEnd) {
                bestEnd = endTime;
                bestMode = m;
            }
            removeAt(n - 1);
        }
        if (bestMode >= 0) {
            insert(n, t, bestMode);
        }
        update(in, 0);
        return bestMode >= 0;
    }

    boolean endsWithTrack(Instance in) {
        return n > 0 && in.track[task[n - 1]];
    }

    void insert(int pos, int t, int m) {
        ensure(n + 1);
        System.arraycopy(task, pos, task, pos + 1, n - pos);
        System.arraycopy(mode, pos, mode, pos + 1, n - pos);
        task[pos] = t;
        mode[pos] = m;
        n++;
    }

    void removeAt(int pos) {
        System.arraycopy(task, pos + 1, task, pos, n - pos - 1);
        System.arraycopy(mode, pos + 1, mode, pos, n - pos - 1);
        n--;
    }

    int indexOf(int t) {
        for (int i = 0; i < n; i++) {
            if (task[i] == t) {
                return i;
            }
        }
        return -1;
    }

    /** Exit place of task {@code i} (valid after {@link #update}), the vehicle's start for -1. */
    int exitPoint(Instance in, int i) {
        return i < 0 ? in.vStart[v] : exitPt[i];
    }

    /** Entry place of task {@code i} (valid after {@link #update}). */
    int entryPoint(Instance in, int i) {
        return entryPt[i];
    }

    /**
     * Recomputes the schedule. Returns false if the sequence is infeasible (a window or the
     * endurance is broken), which the search never lets happen for a route it keeps.
     */
    boolean update(Instance in) {
        return update(in, 0);
    }

    /**
     * The same when only the tasks from index {@code from} on changed (inserted, removed or
     * reordered) since the last update: the schedule before {@code from} is kept and its travel
     * times are not recomputed, and its windows are taken as checked by that update. The
     * schedule is exactly the one {@link #update(Instance)} gives (the sums run over the same
     * terms in the same order), and so is the result when the route was feasible before.
     */
    boolean update(Instance in, int from) {
        from = Math.max(0, Math.min(from, n));
        double t = in.vAvail[v];
        int at = in.vStart[v];
        double moves = 0;
        double keeps = 0;
        double wsum = 0;
        boolean ok = true;
        for (int i = 0; i < from; i++) {
            double kc = in.keepCost(v, task[i]) + in.shiftCost(task[i], start[i]);
            moves += linkIn[i] + kc;
            keeps += kc;
            wsum += in.priority[task[i]] * end[i];
        }
        if (from > 0) {
            t = end[from - 1];
            at = exitPt[from - 1];
        }
        for (int i = from; i < n; i++) {
            int k = task[i];
            int e = in.entry[k][mode[i]];
            entryPt[i] = e;
            exitPt[i] = in.exit[k][mode[i]];
            double tr = in.travel(v, at, e);
            linkIn[i] = tr;
            double s = Math.max(t + tr, in.earliest[k]);
            // the stability term rides on the move time (a task moved from the vehicle the flown
            // plan gave it, or started later than that plan did)
            double kc = in.keepCost(v, k) + in.shiftCost(k, s);
            moves += tr + kc;
            keeps += kc;
            double f = s + in.duration(v, k, mode[i]);
            if (f > in.latest[k] + EPS || f == Double.POSITIVE_INFINITY) {
                ok = false;
            }
            start[i] = s;
            end[i] = f;
            wsum += in.priority[k] * f;
            t = f;
            at = in.exit[k][mode[i]];
        }
        endTime = n == 0 ? 0.0 : t;
        if (n > 0 && t + in.homeTime(v, at) > in.vEndCap[v] + EPS) {
            ok = false;
        }
        moveTime = moves;
        keep = keeps;
        weighted = wsum;
        fa[n] = 0.0;
        fb[n] = Double.NEGATIVE_INFINITY;
        double nextLs = Double.POSITIVE_INFINITY;
        for (int i = n - 1; i >= 0; i--) {
            int k = task[i];
            double dur = in.duration(v, k, mode[i]);
            double link = i == n - 1 ? 0.0 : linkIn[i + 1];
            double d = dur + link;
            fa[i] = d + fa[i + 1];
            fb[i] = Math.max(in.earliest[k] + d + fa[i + 1], fb[i + 1]);
            double ls = i == n - 1 ? Math.min(in.latest[k], in.vEndCap[v] - in.homeTime(v, exitPt[i])) - dur
                    : Math.min(in.latest[k] - dur, nextLs - link - dur);
            latestStart[i] = ls;
            nextLs = ls;
        }
        return ok;
    }
}
