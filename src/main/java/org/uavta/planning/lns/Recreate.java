package org.uavta.planning.lns;

import java.util.Arrays;
import java.util.SplittableRandom;

/**
 * The recreate step: inserts removed tasks into a solution by a {@link RecreateStrategy}
 * (regret-k or greedy), each at its cheapest feasible place, costs perturbed by noise. For
 * fleets above {@link #GRANULAR_FLEET} vehicles the insertion is granular: only the routes and
 * places next to a task's nearest planned neighbours, and the vehicles that start nearest to it.
 */
final class Recreate {

    /** Fleets larger than this get granular insertion: only routes near the task are tried. */
    static final int GRANULAR_FLEET = 12;
    /** How many nearest planned tasks granular insertion looks at. */
    static final int GRANULAR_NEIGHBOURS = 20;

    private final Instance in;
    private final SplittableRandom rng;
    /** The places granular insertion allows in one route, written by {@link #positions}. */
    private final int[] positionBuffer = new int[2 * GRANULAR_NEIGHBOURS + 2];
    /** A task's nearest planned tasks, written by {@link #nearestPlanned}. */
    private final int[] nearPlanned = new int[GRANULAR_NEIGHBOURS];
    /** Per position of a route, the call of {@link #positions} that took it last. */
    private int[] positionStamp = new int[0];
    private int stamp;
    /** The smoothed makespan of the current call, or null for the objective itself. */
    private SoftMakespan sm;

    Recreate(Instance in, SplittableRandom rng) {
        this.in = in;
        this.rng = rng;
    }



    /**
     * The routes worth trying for task {@code u}: for a large fleet, the routes of its nearest
     * planned neighbours and of the vehicles that start nearest to it; all routes when that
     * leaves no capable one, or for a small fleet. {@code near}: how many of {@link #nearPlanned}
     * {@link #nearestPlanned} wrote for {@code u}.
     */
    private boolean[] candidates(Solution s, int u, int near, boolean[] out) {
        if (in.nV <= GRANULAR_FLEET) {
            Arrays.fill(out, true);
            return out;
        }
        Arrays.fill(out, false);
        for (int i = 0; i < near; i++) {
            out[s.routeOf[nearPlanned[i]]] = true;
        }
        for (int v : in.nearestStarts(u)) {
            out[v] = true;
        }
        for (int v = 0; v < in.nV; v++) {
            if (out[v] && in.capable[v][u]) {
                return out;
            }
        }
        Arrays.fill(out, true);
        return out;
    }


    /**
     * Granular insertion, positions: for a large fleet, the places of route {@code r} next to
     * {@code u}'s nearest planned neighbours, its end, and its start when the vehicle starts
     * near {@code u}; written to {@link #positionBuffer}. Returns how many, or -1 for all.
     */
    private int positions(Solution s, int u, int near, int r) {
        if (in.nV <= GRANULAR_FLEET) {
            return -1;
        }
        Route route = s.routes[r];
        if (positionStamp.length < route.n + 1) {
            positionStamp = new int[2 * route.n + 2];
        }
        // each position once: a position is taken when its stamp is not this call's
        stamp++;
        int c = addPosition(route.n, 0);
        if (route.n == 0) {
            return c;
        }
        for (int v : in.nearestStarts(u)) {
            if (v == r) {
                c = addPosition(0, c);
            }
        }
        for (int i = 0; i < near; i++) {
            if (s.routeOf[nearPlanned[i]] == r) {
                int p = s.posOf[nearPlanned[i]];
                c = addPosition(p, c);
                c = addPosition(p + 1, c);
            }
        }
        return c;
    }


    /**
     * Writes to {@link #nearPlanned} the planned tasks nearest to {@code u} (itself left out), at
     * most {@link #GRANULAR_NEIGHBOURS}, nearest first; returns how many (none for a small fleet,
     * which has no granular insertion). Granular insertion tries their routes and the places next
     * to them; the recreation finds them once for all the routes it tries for {@code u}.
     */
    private int nearestPlanned(Solution s, int u) {
        if (in.nV <= GRANULAR_FLEET) {
            return 0;
        }
        int[] nb = in.neighbours(u);
        int k = 0;
        for (int i = 0; i < nb.length && k < GRANULAR_NEIGHBOURS; i++) {
            if (nb[i] != u && s.routeOf[nb[i]] >= 0) {
                nearPlanned[k++] = nb[i];
            }
        }
        return k;
    }


    private int addPosition(int p, int c) {
        if (positionStamp[p] == stamp) {
            return c;
        }
        positionStamp[p] = stamp;
        positionBuffer[c] = p;
        return c + 1;
    }

    /**
     * The best insertion of {@code u} into route {@code r}, over the positions granular insertion
     * allows ({@code near} as for {@link #candidates}).
     */
    private void bestInsertion(Solution s, int u, int near, int r, double otherMax, double moveAll, double wAll, Insertion out) {
        Insertion.best(in, s.routes[r], u, otherMax, moveAll, wAll, out, positionBuffer, positions(s, u, near, r), sm);
    }

    /**
     * Inserts the pending tasks: regret-k ({@code k >= 2}) or greedy in random order
     * ({@code k == 1}), costs perturbed by up to {@code noise} (a fraction), weighed by the
     * smoothed makespan {@code smooth} when it is not null.
     */
    void insert(Solution s, int[] pending, int k, double noise, SoftMakespan smooth) {
        this.sm = smooth;
        if (pending.length == 0) {
            return;
        }
        if (sm != null) {
            sm.of(s);
        }
        if (k <= 1) {
            greedy(s, pending, noise);
        } else {
            regret(s, pending, k, noise);
        }
    }

    private void greedy(Solution s, int[] pending, double noise) {
        int[] order = pending.clone();
        for (int i = order.length - 1; i > 0; i--) {
            int j = rng.nextInt(i + 1);
            int tmp = order[i];
            order[i] = order[j];
            order[j] = tmp;
        }
        Insertion ins = new Insertion();
        Insertion bestIns = new Insertion();
        boolean[] cand = new boolean[in.nV];
        for (int u : order) {
            int near = nearestPlanned(s, u);
            double moveAll = s.moveTime();
            double wAll = in.wc ? s.weighted() : 0.0;
            int bestR = -1;
            double bestScore = Double.POSITIVE_INFINITY;
            RouteEnds ends = RouteEnds.of(s);
            candidates(s, u, near, cand);
            for (int r = 0; r < in.nV; r++) {
                if (!cand[r]) {
                    continue;
                }
                bestInsertion(s, u, near, r, ends.without(r), moveAll, wAll, ins);
                if (ins.feasible()) {
                    double sc = ins.score * (1.0 + noise * rng.nextDouble());
                    if (sc < bestScore) {
                        bestScore = sc;
                        bestR = r;
                        bestIns.set(ins);
                    }
                }
            }
            if (bestR < 0) {
                s.unassignedCount++;
            } else {
                apply(s, bestR, u, bestIns);
            }
        }
    }

    private void apply(Solution s, int r, int u, Insertion ins) {
        Route route = s.routes[r];
        double old = sm == null ? 0.0 : sm.own(route);
        route.insert(ins.pos, u, ins.mode);
        route.update(in, ins.pos);
        if (sm != null) {
            sm.changed(old, route);
        }
        s.routeOf[u] = r;
        s.touched[r] = true;
        s.reindex(r);
    }

    private void regret(Solution s, int[] pending, int k, double noise) {
        int q = pending.length;
        int nV = in.nV;
        Insertion[][] cache = new Insertion[q][nV];
        boolean[] done = new boolean[q];
        RouteEnds ends = RouteEnds.of(s);
        double moveAll = s.moveTime();
        double wAll = in.wc ? s.weighted() : 0.0;
        boolean[][] cand = new boolean[q][nV];
        // the candidate routes of each task as a list, which the scan of each pick runs through
        int[][] candList = new int[q][];
        int[] buffer = new int[nV];
        for (int i = 0; i < q; i++) {
            candList[i] = firstInsertions(s, pending[i], ends, moveAll, wAll, cand[i], cache[i], buffer);
        }
        double[] scores = new double[nV];
        double[] ownTerm = sm == null ? null : new double[nV];
        int left = q;
        while (left > 0) {
            ends = RouteEnds.of(s);
            if (sm != null) {
                for (int r = 0; r < nV; r++) {
                    ownTerm[r] = sm.own(s.routes[r]);
                }
            }
            moveAll = s.moveTime();
            wAll = in.wc ? s.weighted() : 0.0;
            int pick = -1;
            int pickRoute = -1;
            double pickRegret = Double.NEGATIVE_INFINITY;
            double pickBest = Double.POSITIVE_INFINITY;
            for (int i = 0; i < q; i++) {
                if (done[i]) {
                    continue;
                }
                int feasible = 0;
                int bestR = -1;
                double bs = Double.POSITIVE_INFINITY;
                for (int r : candList[i]) {
                    Insertion c = cache[i][r];
                    if (!c.feasible()) {
                        continue;
                    }
                    double sc = score(c, r, ends, ownTerm, moveAll, wAll, noise);
                    scores[feasible++] = sc;
                    if (sc < bs) {
                        bs = sc;
                        bestR = r;
                    }
                }
                if (feasible == 0) {
                    done[i] = true;
                    left--;
                    s.unassignedCount++;
                    continue;
                }
                double regret = regretOf(scores, feasible, k);
                if (regret > pickRegret + 1e-9 || (Math.abs(regret - pickRegret) <= 1e-9 && scores[0] < pickBest)) {
                    pick = i;
                    pickRoute = bestR;
                    pickRegret = regret;
                    pickBest = scores[0];
                }
            }
            if (pick < 0) {
                break;
            }
            apply(s, pickRoute, pending[pick], cache[pick][pickRoute]);
            done[pick] = true;
            left--;
            renew(s, pending, done, cand, cache, pickRoute);
        }
    }

    /**
     * The candidate routes of {@code task} (marked in {@code cand}, listed in the result) with
     * the best insertion into each ({@code cache}); {@code buffer} is scratch space of one slot per route.
     */
    private int[] firstInsertions(Solution s, int task, RouteEnds ends, double moveAll, double wAll, boolean[] cand, Insertion[] cache,
                                  int[] buffer) {
        int near = nearestPlanned(s, task);
        candidates(s, task, near, cand);
        int nc = 0;
        for (int r = 0; r < in.nV; r++) {
            cache[r] = new Insertion();
            if (cand[r]) {
                buffer[nc++] = r;
                bestInsertion(s, task, near, r, ends.without(r), moveAll, wAll, cache[r]);
            }
        }
        return Arrays.copyOf(buffer, nc);
    }

    /** The cost of the solution with insertion {@code c} into route {@code r}, with noise. */
    private double score(Insertion c, int r, RouteEnds ends, double[] ownTerm, double moveAll, double wAll, double noise) {
        double sc;
        if (sm == null) {
            sc = in.objective.cost(Math.max(ends.without(r), c.newEnd), moveAll + c.dMove, wAll + c.dWeighted);
        } else {
            sc = in.objective.cost(sm.with(ownTerm[r], c.endTerm), moveAll + c.dMove, wAll + c.dWeighted);
        }
        if (noise > 0) {
            sc *= 1.0 + noise * rng.nextDouble();
        }
        return sc;
    }

    /**
     * The regret of a task: what its 2nd to k-th best insertions cost more than its best (a large
     * number for each it lacks). Puts the {@code k} smallest of {@code scores[0 .. feasible - 1]}
     * first, in order.
     */
    static double regretOf(double[] scores, int feasible, int k) {
        int kk = Math.min(k, feasible);
        for (int a = 0; a < kk; a++) {
            int m = a;
            for (int b = a + 1; b < feasible; b++) {
                if (scores[b] < scores[m]) {
                    m = b;
                }
            }
            double tmp = scores[a];
            scores[a] = scores[m];
            scores[m] = tmp;
        }
        double regret = 0;
        for (int j = 1; j < k; j++) {
            regret += j < feasible ? scores[j] - scores[0] : 1e7;
        }
        return regret;
    }

    /** The best insertions into route {@code r}, which just changed, of the tasks still pending that may go there. */
    private void renew(Solution s, int[] pending, boolean[] done, boolean[][] cand, Insertion[][] cache, int r) {
        RouteEnds after = RouteEnds.of(s);
        double mv = s.moveTime();
        double wa = in.wc ? s.weighted() : 0.0;
        for (int i = 0; i < pending.length; i++) {
            if (!done[i] && cand[i][r]) {
                bestInsertion(s, pending[i], nearestPlanned(s, pending[i]), r, after.without(r), mv, wa, cache[i][r]);
            }
        }
    }
}
