package org.uavta.planning.lns;

import java.util.Arrays;
import java.util.SplittableRandom;
import java.util.function.LongSupplier;

/**
 * One run of the large neighbourhood search, single-threaded and deterministic for a seed
 * and an iteration budget.
 */
final class LnsSearch {

    /** What a run found. */
    record Result(Solution best, double cost, long firstNanos, long bestNanos, long iterations, int improvements,
                  boolean stalled) {
    }

    private final Instance in;
    private final NativeOptions opt;
    private final SplittableRandom rng;
    private final LongSupplier clock;
    private final boolean[] excluded;
    /** The smoothed makespan the search weighs candidates by, or null for the objective itself (see {@link NativeOptions#smoothMakespan()}). */
    private SoftMakespan sm;
    /** Tail exchange for new best candidates of large instances, or null (see {@link NativeOptions#tailNeighbours()}). */
    private TailExchange tails;

    LnsSearch(Instance in, NativeOptions opt, long seed, LongSupplier clock, boolean[] excluded) {
        this.in = in;
        this.opt = opt;
        this.rng = new SplittableRandom(seed);
        this.clock = clock;
        this.excluded = excluded;
    }

    Result run(long maxIterations, long stallIterations, long deadlineNanos) {
        return run(maxIterations, stallIterations, deadlineNanos, org.uavta.planning.Cancellation.NEVER);
    }

    /** The search, stopped early (with its best plan so far) when {@code cancel} is requested. */
    Result run(long maxIterations, long stallIterations, long deadlineNanos, org.uavta.planning.Cancellation cancel) {
        long t0 = clock.getAsLong();
        Solution cur = new Solution(in);
        int[] all = new int[in.nT];
        int c = 0;
        for (int t = 0; t < in.nT; t++) {
            if (!excluded[t]) {
                all[c++] = t;
            }
        }
        recreate(cur, Arrays.copyOf(all, c), in.nT <= opt.regretConstructionLimit() ? 2 : 1, 0.0);
        boolean polishing = c <= opt.polishUpTo();
        ruins = polishing ? ALL_RUINS : LARGE_RUINS;
        if (polishing) {
            polish(cur);
        }
        double firstMakespan = cur.makespan();
        sm = !polishing && opt.smoothMakespan() > 0 && firstMakespan > 0 && !in.wc
                ? new SoftMakespan(opt.smoothMakespan() * firstMakespan) : null;
        tails = !polishing && opt.tailNeighbours() > 0 && !in.wc ? new TailExchange(in, clock, opt.tailNeighbours()) : null;
        long firstNanos = clock.getAsLong() - t0;
        Solution best = cur.copy();
        double curCost = searchCost(cur);
        double bestCost = cur.cost(in);
        long bestNanos = firstNanos;
        int improvements = 1;
        int assignedCount = c;
        if (assignedCount <= 1 || maxIterations == 0) {
            return new Result(best, bestCost, firstNanos, bestNanos, 0, improvements, false);
        }
        Solution cand = cur.copy();
        // the routes in which cand may differ from cur (copied at the start of each iteration)
        boolean[] differ = new boolean[in.nV];
        double base = Math.max(1e-9, cur.objective(in));
        // temperatures and noise are fractions of the cost; a cost grows with the number of
        // tasks while a single move changes it by about a task's share, so larger instances cool;
        // above heatAbove tasks that rule alone cools too much (measured), hence the heat
        double scale = Math.min(1.0, opt.scaleFrom() / (double) Math.max(1, c));
        double heat = c > opt.heatAbove() ? opt.heat() : 1.0;
        double tStart = opt.startTemperature() * base * scale * heat;
        double tEnd = opt.endTemperature() * base * scale * heat;
        double noise = opt.noise() * scale;
        long iter = 0;
        long sinceBest = 0;
        boolean stalled = false;
        long budgetNanos = Math.max(1, deadlineNanos - t0);
        // without local search during the search, a twentieth of the budget is kept for it at the
        // end, at most FINAL_POLISH_NANOS
        long loopDeadline = polishing ? deadlineNanos : deadlineNanos - Math.min(budgetNanos / 20, FINAL_POLISH_NANOS);
        while (iter < maxIterations) {
            long now = clock.getAsLong();
            if (now >= loopDeadline || cancel.isCancelled()) {
                break;
            }
            if (sinceBest >= stallIterations) {
                stalled = true;
                break;
            }
            double progress = Math.max(maxIterations == Long.MAX_VALUE ? 0.0 : (double) iter / maxIterations,
                    (double) (now - t0) / budgetNanos);
            double temperature = tStart * Math.pow(tEnd / tStart, Math.min(1.0, progress));
            cand.copyFrom(cur, differ);
            // large instances, late in the budget: small ruins and greedy recreation, cheap
            // enough for about four times the iterations when the search is close to a descent
            boolean intensify = !polishing && progress >= opt.intensifyFrom();
            int[] removed = ruin(cand, intensify ? opt.intensifyMaxRemoved() : opt.maxRemoved());
            recreate(cand, withUnassigned(cand, removed), intensify ? 1 : chooseRegret(), noise * rng.nextDouble());
            double candCost = searchCost(cand);
            if (polishing && candCost < Math.min(curCost, bestCost) * (1.0 + opt.polishWithin()) && polish(cand)) {
                candCost = searchCost(cand);
            }
            if (tails != null && cand.cost(in) < bestCost - 1e-9) {
                // a new best: make it a local optimum of the tail exchange, from the routes this
                // iteration changed, before the search goes on from it (measured: see the README)
                tails.descend(cand, deadlineNanos);
                candCost = searchCost(cand);
            }
            iter++;
            sinceBest++;
            // cur and cand differ in the routes this iteration changed, whichever of them is kept
            System.arraycopy(cand.touched, 0, differ, 0, differ.length);
            if (candCost < curCost - 1e-9 || rng.nextDouble() < Math.exp(-(candCost - curCost) / temperature)) {
                Solution swap = cur;
                cur = cand;
                cand = swap;
                curCost = candCost;
                double trueCost = sm != null ? cur.cost(in) : curCost;
                if (trueCost < bestCost - 1e-9) {
                    best.copyFrom(cur);
                    bestCost = trueCost;
                    bestNanos = clock.getAsLong() - t0;
                    improvements++;
                    sinceBest = 0;
                }
            }
        }
        if (!polishing) {
            // large instances: the search leaves local search to the end, once, on the best,
            // as far as the deadline allows
            Arrays.fill(best.touched, true);
            if (polish(best, deadlineNanos) && best.cost(in) < bestCost - 1e-9) {
                bestCost = best.cost(in);
                bestNanos = clock.getAsLong() - t0;
                improvements++;
            }
        }
        return new Result(best, bestCost, firstNanos, bestNanos, iter, improvements, stalled);
    }

    /**
     * Most of the budget kept for the final local search of a large instance: it took 70-80 ms on
     * the best of gen-1000-50 (50 routes of about 20 tasks), and stops between routes at the deadline.
     */
    private static final long FINAL_POLISH_NANOS = 200_000_000L;

    /** Cost the search accepts by: with {@link #sm}, the objective of the smoothed makespan. */
    private double searchCost(Solution s) {
        return sm == null ? s.cost(in) : s.cost(in, sm.of(s).value());
    }

    private int chooseRegret() {
        double x = rng.nextDouble();
        if (x < 0.5) {
            return 2;
        }
        return x < 0.75 ? 3 : 1;
    }

    /** The removed tasks plus those the solution had left out (they get another chance). */
    private int[] withUnassigned(Solution s, int[] removed) {
        if (s.unassignedCount == 0) {
            return removed;
        }
        int[] out = Arrays.copyOf(removed, removed.length + s.unassignedCount);
        int k = removed.length;
        boolean[] inRemoved = new boolean[in.nT];
        for (int r : removed) {
            inRemoved[r] = true;
        }
        for (int t = 0; t < in.nT; t++) {
            if (!excluded[t] && s.routeOf[t] < 0 && !inRemoved[t]) {
                out[k++] = t;
            }
        }
        s.unassignedCount = 0;
        return Arrays.copyOf(out, k);
    }

    // ---------------------------------------------------------------- local search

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
            double[] cur = {routeScore(r, other, moveOthers, wOthers)};
            // passes of first improvements that go on scanning after a change, at most three
            for (int pass = 0; pass < 3; pass++) {
                boolean improved = false;
                for (int i = 0; i <= lastMovable(r); i++) {
                    for (int j = i; j <= lastMovable(r); j++) {
                        scratch.copyFrom(r);
                        reverse(scratch, i, j);
                        improved |= keepIfBetter(r, scratch, i, cur, other, moveOthers, wOthers);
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
                        improved |= keepIfBetter(r, scratch, Math.min(i, j), cur, other, moveOthers, wOthers);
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
     * if it is feasible and scores better than {@code cur[0]}.
     */
    private boolean keepIfBetter(Route r, Route changed, int from, double[] cur, double other, double moveOthers,
                                 double wOthers) {
        if (!changed.update(in, from)) {
            return false;
        }
        double sc = routeScore(changed, other, moveOthers, wOthers);
        if (sc < cur[0] - 1e-9) {
            r.copyFrom(changed);
            cur[0] = sc;
            return true;
        }
        return false;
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

    // ---------------------------------------------------------------- ruin

    /** Ruin operators: 0 random, 1 radial, 2 worst, 3 string, 4 route, 5 makespan; drawn uniformly from a list. */
    private static final int[] ALL_RUINS = {0, 1, 2, 3, 4, 5};
    /**
     * Ruins of a search without local search during the search (large instances): no random or
     * worst removal, makespan removal twice as often. Measured on the 1000-task instance (one
     * thread, 5 s, six seeds: mean 4312 against 4336 with all six alike, and 4459 against 4566
     * before the large instances were heated); on the grids all six do better.
     */
    private static final int[] LARGE_RUINS = {1, 3, 4, 5, 5};
    private int[] ruins = ALL_RUINS;

    /** Removes between {@link NativeOptions#minRemoved()} and {@code maxRemoved} tasks by one of {@link #ruins}. */
    private int[] ruin(Solution s, int maxRemoved) {
        int planned = 0;
        for (Route r : s.routes) {
            planned += r.n;
        }
        if (planned == 0) {
            return new int[0];
        }
        int qMin = Math.min(planned, opt.minRemoved());
        // small instances may lose every task at once; large ones a fraction, capped
        int byFraction = Math.max((int) Math.round(opt.maxRemovedFraction() * planned), Math.min(planned, 10));
        int qMax = Math.min(planned, Math.max(qMin, Math.min(maxRemoved, byFraction)));
        int q = qMin + (qMax > qMin ? rng.nextInt(qMax - qMin + 1) : 0);
        boolean[] mark = new boolean[in.nT];
        int op = ruins[rng.nextInt(ruins.length)];
        switch (op) {
            case 0 -> randomRemoval(s, q, mark);
            case 1 -> radialRemoval(s, q, mark);
            case 2 -> worstRemoval(s, q, mark);
            case 3 -> stringRemoval(s, q, mark);
            case 4 -> routeRemoval(s, q, mark);
            default -> criticalRemoval(s, q, mark);
        }
        return applyRemoval(s, mark);
    }

    private int[] applyRemoval(Solution s, boolean[] mark) {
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

    private int randomPlanned(Solution s) {
        int planned = 0;
        for (Route r : s.routes) {
            planned += r.n;
        }
        int pick = rng.nextInt(planned);
        for (Route r : s.routes) {
            if (pick < r.n) {
                return r.task[pick];
            }
            pick -= r.n;
        }
        throw new IllegalStateException("no planned task");
    }

    private void randomRemoval(Solution s, int q, boolean[] mark) {
        int got = 0;
        while (got < q) {
            int t = randomPlanned(s);
            if (!mark[t]) {
                mark[t] = true;
                got++;
            }
        }
    }

    private int[] neighboursOf(int t) {
        return in.neighbours(t);
    }

    private void radialRemoval(Solution s, int q, boolean[] mark) {
        markNear(s, randomPlanned(s), 0, q, mark);
    }

    /** Marks the planned tasks nearest to {@code seed} until {@code got} reaches {@code q}. */
    private void markNear(Solution s, int seed, int got, int q, boolean[] mark) {
        for (int t : neighboursOf(seed)) {
            if (got >= q) {
                break;
            }
            if (s.routeOf[t] >= 0 && !mark[t]) {
                mark[t] = true;
                got++;
            }
        }
    }

    private void worstRemoval(Solution s, int q, boolean[] mark) {
        // (gain, task) packed in one long so that a primitive sort orders by gain: the float's
        // bits in the high half (flipped so that they sort as signed longs), the task below
        long[] keyed = new long[in.nT];
        int size = 0;
        for (Route r : s.routes) {
            for (int i = 0; i < r.n; i++) {
                double gain = r.linkIn[i];
                if (i + 1 < r.n) {
                    gain += r.linkIn[i + 1] - in.travel(r.v, r.exitPoint(in, i - 1), r.entryPoint(in, i + 1));
                }
                gain += (r.start[i] - (i == 0 ? in.vAvail[r.v] : r.end[i - 1]));
                int bits = Float.floatToIntBits((float) -gain);
                bits ^= (bits >> 31) & 0x7fffffff;
                keyed[size++] = ((long) bits << 32) | r.task[i];
            }
        }
        Arrays.sort(keyed, 0, size);
        int got = 0;
        while (got < q && size > 0) {
            int idx = (int) Math.floor(Math.pow(rng.nextDouble(), 3) * size);
            int t = (int) keyed[idx];
            System.arraycopy(keyed, idx + 1, keyed, idx, size - idx - 1);
            size--;
            if (!mark[t]) {
                mark[t] = true;
                got++;
            }
        }
    }

    private void stringRemoval(Solution s, int q, boolean[] mark) {
        int seed = randomPlanned(s);
        int maxLen = Math.max(1, Math.min(opt.maxStringLength(), q));
        boolean[] routeDone = new boolean[in.nV];
        int got = 0;
        for (int t : neighboursOf(seed)) {
            if (got >= q) {
                break;
            }
            int ri = s.routeOf[t];
            if (ri < 0 || routeDone[ri]) {
                continue;
            }
            routeDone[ri] = true;
            Route r = s.routes[ri];
            int len = 1 + rng.nextInt(Math.min(maxLen, r.n));
            int pos = r.indexOf(t);
            int from = Math.max(0, Math.min(pos - rng.nextInt(len), r.n - len));
            for (int i = from; i < from + len && got < q; i++) {
                if (!mark[r.task[i]]) {
                    mark[r.task[i]] = true;
                    got++;
                }
            }
        }
    }

    /**
     * Makespan removal: a string of the route that ends last, and the tasks near it in other
     * routes, so that the recreation may spread the latest route's work.
     */
    private void criticalRemoval(Solution s, int q, boolean[] mark) {
        int last = -1;
        for (int i = 0; i < s.routes.length; i++) {
            if (s.routes[i].n > 0 && (last < 0 || s.routes[i].endTime > s.routes[last].endTime)) {
                last = i;
            }
        }
        Route r = s.routes[last];
        int len = 1 + rng.nextInt(Math.min(Math.max(1, Math.min(opt.maxStringLength(), q)), r.n));
        int from = rng.nextInt(r.n - len + 1);
        int got = 0;
        for (int i = from; i < from + len; i++) {
            mark[r.task[i]] = true;
            got++;
        }
        markNear(s, r.task[from + rng.nextInt(len)], got, q, mark);
    }

    private void routeRemoval(Solution s, int q, boolean[] mark) {
        int got = 0;
        int tries = 0;
        while (got < q && tries++ < 4 * in.nV) {
            Route r = s.routes[rng.nextInt(in.nV)];
            for (int i = 0; i < r.n && got < q; i++) {
                if (!mark[r.task[i]]) {
                    mark[r.task[i]] = true;
                    got++;
                }
            }
        }
        if (got < q) {
            randomRemoval(s, Math.min(q - got, countPlanned(s) - got), mark);
        }
    }

    private static int countPlanned(Solution s) {
        int n = 0;
        for (Route r : s.routes) {
            n += r.n;
        }
        return n;
    }

    // ---------------------------------------------------------------- recreate

    /** Fleets larger than this get granular insertion: only routes near the task are tried. */
    private static final int GRANULAR_FLEET = 12;
    private static final int GRANULAR_NEIGHBOURS = 20;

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

    private final int[] positionBuffer = new int[2 * GRANULAR_NEIGHBOURS + 2];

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

    private final int[] nearPlanned = new int[GRANULAR_NEIGHBOURS];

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
        int[] nb = neighboursOf(u);
        int k = 0;
        for (int i = 0; i < nb.length && k < GRANULAR_NEIGHBOURS; i++) {
            if (nb[i] != u && s.routeOf[nb[i]] >= 0) {
                nearPlanned[k++] = nb[i];
            }
        }
        return k;
    }

    private int[] positionStamp = new int[0];
    private int stamp;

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
     * ({@code k == 1}), costs perturbed by up to {@code noise} (a fraction).
     */
    void recreate(Solution s, int[] pending, int k, double noise) {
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
            double[] top = top2(s);
            candidates(s, u, near, cand);
            for (int r = 0; r < in.nV; r++) {
                if (!cand[r]) {
                    continue;
                }
                double other = r == (int) top[2] ? top[1] : top[0];
                bestInsertion(s, u, near, r, other, moveAll, wAll, ins);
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

    /** [max end, second max end, index of the route with the max] over non-empty routes. */
    private static double[] top2(Solution s) {
        double m1 = 0;
        double m2 = 0;
        int arg = -1;
        for (int i = 0; i < s.routes.length; i++) {
            Route r = s.routes[i];
            if (r.n == 0) {
                continue;
            }
            if (r.endTime > m1) {
                m2 = m1;
                m1 = r.endTime;
                arg = i;
            } else if (r.endTime > m2) {
                m2 = r.endTime;
            }
        }
        return new double[]{m1, m2, arg};
    }

    private void regret(Solution s, int[] pending, int k, double noise) {
        int q = pending.length;
        int nV = in.nV;
        Insertion[][] cache = new Insertion[q][nV];
        boolean[] done = new boolean[q];
        double[] top = top2(s);
        double moveAll = s.moveTime();
        double wAll = in.wc ? s.weighted() : 0.0;
        boolean[][] cand = new boolean[q][nV];
        // the candidate routes of each task as a list, which the scan of each pick runs through
        int[][] candList = new int[q][];
        int[] buffer = new int[nV];
        for (int i = 0; i < q; i++) {
            int near = nearestPlanned(s, pending[i]);
            candidates(s, pending[i], near, cand[i]);
            int nc = 0;
            for (int r = 0; r < nV; r++) {
                cache[i][r] = new Insertion();
                if (cand[i][r]) {
                    buffer[nc++] = r;
                    double other = r == (int) top[2] ? top[1] : top[0];
                    bestInsertion(s, pending[i], near, r, other, moveAll, wAll, cache[i][r]);
                }
            }
            candList[i] = Arrays.copyOf(buffer, nc);
        }
        double[] scores = new double[nV];
        double[] ownTerm = sm == null ? null : new double[nV];
        int left = q;
        while (left > 0) {
            top = top2(s);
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
                    double sc;
                    if (sm == null) {
                        double other = r == (int) top[2] ? top[1] : top[0];
                        sc = in.objective.cost(Math.max(other, c.newEnd), moveAll + c.dMove, wAll + c.dWeighted);
                    } else {
                        sc = in.objective.cost(sm.with(ownTerm[r], c.endTerm), moveAll + c.dMove, wAll + c.dWeighted);
                    }
                    if (noise > 0) {
                        sc *= 1.0 + noise * rng.nextDouble();
                    }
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
            double[] top2 = top2(s);
            double mv = s.moveTime();
            double wa = in.wc ? s.weighted() : 0.0;
            for (int i = 0; i < q; i++) {
                if (!done[i] && cand[i][pickRoute]) {
                    double other = pickRoute == (int) top2[2] ? top2[1] : top2[0];
                    bestInsertion(s, pending[i], nearestPlanned(s, pending[i]), pickRoute, other, mv, wa, cache[i][pickRoute]);
                }
            }
        }
    }
}
