package org.uavta.planning.lns;

import java.util.Arrays;
import java.util.SplittableRandom;

/**
 * The ruin step: draws how many tasks to remove and a {@link RuinStrategy} from a
 * {@link RuinMix}, lets it mark them, and takes them out of their routes (each changed route
 * rescheduled from its first removal). Holds what the strategies share: the instance, the
 * options, the search's random source.
 */
final class Ruin {

    private final Instance in;
    private final NativeOptions opt;
    private final SplittableRandom rng;

    Ruin(Instance in, NativeOptions opt, SplittableRandom rng) {
        this.in = in;
        this.opt = opt;
        this.rng = rng;
    }

    Instance instance() {
        return in;
    }

    NativeOptions options() {
        return opt;
    }

    SplittableRandom random() {
        return rng;
    }

    /**
     * Removes between {@link NativeOptions#minRemoved()} and {@code maxRemoved} tasks by a
     * strategy of {@code mix}; returns them.
     */
    int[] apply(Solution s, int maxRemoved, RuinMix mix) {
        int planned = countPlanned(s);
        if (planned == 0) {
            return new int[0];
        }
        int qMin = Math.min(planned, opt.minRemoved());
        // small instances may lose every task at once; large ones a fraction, capped
        int byFraction = Math.max((int) Math.round(opt.maxRemovedFraction() * planned), Math.min(planned, 10));
        int qMax = Math.min(planned, Math.max(qMin, Math.min(maxRemoved, byFraction)));
        int q = qMin + (qMax > qMin ? rng.nextInt(qMax - qMin + 1) : 0);
        boolean[] mark = new boolean[in.nT];
        mix.draw(rng).mark(this, s, q, mark);
        return remove(s, mark);
    }

    /** Removes every task of vehicle {@code v}'s route; returns them in the route's order. */
    int[] removeRoute(Solution s, int v) {
        Route r = s.routes[v];
        int[] tasks = Arrays.copyOf(r.task, r.n);
        boolean[] mark = new boolean[in.nT];
        for (int t : tasks) {
            mark[t] = true;
        }
        remove(s, mark);
        return tasks;
    }

    /** Removes task {@code t} from its route. */
    void removeTask(Solution s, int t) {
        boolean[] mark = new boolean[in.nT];
        mark[t] = true;
        remove(s, mark);
    }

    private int[] remove(Solution s, boolean[] mark) {
        int[] out = new int[in.nT];
        int k = 0;
        boolean[] hit = new boolean[in.nV];
        for (int t = 0; t < in.nT; t++) {
            if (mark[t] && s.routeOf[t] >= 0) {
                hit[s.routeOf[t]] = true;
            }
        }
        for (Route r : s.routes) {
            if (!hit[r.v]) {
                continue;
            }
            int first = -1;
            for (int i = r.n - 1; i >= 0; i--) {
                int t = r.task[i];
                if (mark[t]) {
                    r.removeAt(i);
                    s.routeOf[t] = -1;
                    out[k++] = t;
                    first = i;
                }
            }
            if (first >= 0) {
                r.update(in, first);
                s.touched[r.v] = true;
                s.reindex(r.v);
            }
        }
        return Arrays.copyOf(out, k);
    }

    /** A planned task drawn uniformly. */
    int randomPlanned(Solution s) {
        int pick = rng.nextInt(countPlanned(s));
        for (Route r : s.routes) {
            if (pick < r.n) {
                return r.task[pick];
            }
            pick -= r.n;
        }
        throw new IllegalStateException("no planned task");
    }

    /** Marks random planned tasks until {@code got} reaches {@code q}. */
    void markRandom(Solution s, int q, int got, boolean[] mark) {
        while (got < q) {
            int t = randomPlanned(s);
            if (!mark[t]) {
                mark[t] = true;
                got++;
            }
        }
    }

    /** Marks the planned tasks nearest to {@code seed} until {@code got} reaches {@code q}. */
    void markNear(Solution s, int seed, int got, int q, boolean[] mark) {
        for (int t : in.neighbours(seed)) {
            if (got >= q) {
                break;
            }
            if (s.routeOf[t] >= 0 && !mark[t]) {
                mark[t] = true;
                got++;
            }
        }
    }

    static int countPlanned(Solution s) {
        int n = 0;
        for (Route r : s.routes) {
            n += r.n;
        }
        return n;
    }
}
