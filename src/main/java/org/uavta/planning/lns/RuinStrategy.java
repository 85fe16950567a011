package org.uavta.planning.lns;

import java.util.Arrays;

/**
 * The ways a ruin picks the tasks it removes (jsprit's {@code RuinRandom}, {@code RuinRadial},
 * {@code RuinWorst}, SISR's strings, ...). Each marks {@code q} planned tasks of a solution;
 * {@link Ruin} takes them out. Which one a ruin uses is drawn by the weights of a
 * {@link RuinMix}.
 */
enum RuinStrategy {

    /** Tasks drawn uniformly from the planned ones. */
    RANDOM {
        @Override
        void mark(Ruin r, Solution s, int q, boolean[] mark) {
            r.markRandom(s, q, 0, mark);
        }
    },

    /** A random planned task and its nearest planned neighbours. */
    RADIAL {
        @Override
        void mark(Ruin r, Solution s, int q, boolean[] mark) {
            r.markNear(s, r.randomPlanned(s), 0, q, mark);
        }
    },

    /**
     * Tasks whose removal saves the most (travel into and out of them and the wait before
     * them), drawn with a bias to the worst (rank ~ u^3 of the sorted list).
     */
    WORST {
        @Override
        void mark(Ruin r, Solution s, int q, boolean[] mark) {
            Instance in = r.instance();
            // (gain, task) packed in one long so that a primitive sort orders by gain: the float's
            // bits in the high half (flipped so that they sort as signed longs), the task below
            long[] keyed = new long[in.nT];
            int size = 0;
            for (Route route : s.routes) {
                for (int i = 0; i < route.n; i++) {
                    double gain = route.linkIn[i];
                    if (i + 1 < route.n) {
                        gain += route.linkIn[i + 1] - in.travel(route.v, route.exitPoint(in, i - 1), route.entryPoint(in, i + 1));
                    }
                    gain += route.start[i] - (i == 0 ? in.vAvail[route.v] : route.end[i - 1]);
                    int bits = Float.floatToIntBits((float) -gain);
                    bits ^= (bits >> 31) & 0x7fffffff;
                    keyed[size++] = ((long) bits << 32) | route.task[i];
                }
            }
            Arrays.sort(keyed, 0, size);
            int got = 0;
            while (got < q && size > 0) {
                int idx = (int) Math.floor(Math.pow(r.random().nextDouble(), 3) * size);
                int t = (int) keyed[idx];
                System.arraycopy(keyed, idx + 1, keyed, idx, size - idx - 1);
                size--;
                if (!mark[t]) {
                    mark[t] = true;
                    got++;
                }
            }
        }
    },

    /**
     * Strings (consecutive tasks) cut from the routes of a random task's nearest neighbours,
     * one string per route, at most {@link NativeOptions#maxStringLength()} long.
     */
    STRING {
        @Override
        void mark(Ruin r, Solution s, int q, boolean[] mark) {
            int seed = r.randomPlanned(s);
            int maxLen = Math.max(1, Math.min(r.options().maxStringLength(), q));
            boolean[] routeDone = new boolean[r.instance().nV];
            int got = 0;
            for (int t : r.instance().neighbours(seed)) {
                if (got >= q) {
                    break;
                }
                int ri = s.routeOf[t];
                if (ri < 0 || routeDone[ri]) {
                    continue;
                }
                routeDone[ri] = true;
                Route route = s.routes[ri];
                int len = 1 + r.random().nextInt(Math.min(maxLen, route.n));
                int pos = route.indexOf(t);
                int from = Math.max(0, Math.min(pos - r.random().nextInt(len), route.n - len));
                for (int i = from; i < from + len && got < q; i++) {
                    if (!mark[route.task[i]]) {
                        mark[route.task[i]] = true;
                        got++;
                    }
                }
            }
        }
    },

    /** Whole routes, drawn at random, then random tasks if they hold fewer than {@code q}. */
    ROUTE {
        @Override
        void mark(Ruin r, Solution s, int q, boolean[] mark) {
            Instance in = r.instance();
            int got = 0;
            int tries = 0;
            while (got < q && tries++ < 4 * in.nV) {
                Route route = s.routes[r.random().nextInt(in.nV)];
                for (int i = 0; i < route.n && got < q; i++) {
                    if (!mark[route.task[i]]) {
                        mark[route.task[i]] = true;
                        got++;
                    }
                }
            }
            if (got < q) {
                r.markRandom(s, Math.min(q - got, Ruin.countPlanned(s) - got), 0, mark);
            }
        }
    },

    /**
     * Makespan removal: a string of the route that ends last, and the tasks near it in other
     * routes, so that the recreation may spread the latest route's work.
     */
    MAKESPAN {
        @Override
        void mark(Ruin r, Solution s, int q, boolean[] mark) {
            int last = -1;
            for (int i = 0; i < s.routes.length; i++) {
                if (s.routes[i].n > 0 && (last < 0 || s.routes[i].endTime > s.routes[last].endTime)) {
                    last = i;
                }
            }
            Route route = s.routes[last];
            int len = 1 + r.random().nextInt(Math.min(Math.max(1, Math.min(r.options().maxStringLength(), q)), route.n));
            int from = r.random().nextInt(route.n - len + 1);
            int got = 0;
            for (int i = from; i < from + len; i++) {
                mark[route.task[i]] = true;
                got++;
            }
            r.markNear(s, route.task[from + r.random().nextInt(len)], got, q, mark);
        }
    };

    /** Marks {@code q} planned tasks of {@code s} in {@code mark}, drawing from {@code r}'s random source. */
    abstract void mark(Ruin r, Solution s, int q, boolean[] mark);
}
