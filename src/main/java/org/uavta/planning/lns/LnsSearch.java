package org.uavta.planning.lns;

import java.util.Arrays;
import java.util.SplittableRandom;
import java.util.function.LongSupplier;

import org.uavta.planning.Cancellation;

/**
 * One run of the large neighbourhood search, single-threaded and deterministic for a seed
 * and an iteration budget: a first plan by regret insertion, then iterations of
 * {@link Ruin} and {@link Recreate}, each candidate accepted by {@link Annealing}. Small
 * instances polish promising candidates with {@link IntraRouteSearch}; large ones weigh
 * candidates by a {@link SoftMakespan}, make each new best a local optimum of a
 * {@link TailExchange}, intensify late in the budget (small ruins, greedy recreation) and
 * polish the best once at the end.
 */
final class LnsSearch {

    /** What a run found; {@code bestIteration}: after how many iterations its best (0: the first plan). */
    record Result(Solution best, double cost, long firstNanos, long bestNanos, long bestIteration, long iterations, int improvements,
                  boolean stalled) {
    }

    /**
     * Most of the budget kept for the final local search of a large instance; it stops between
     * routes at the deadline.
     */
    private static final long FINAL_POLISH_NANOS = 200_000_000L;

    private final Instance in;
    private final NativeOptions opt;
    private final SplittableRandom rng;
    private final LongSupplier clock;
    private final boolean[] excluded;
    private final Ruin ruin;
    private final Recreate recreate;
    private final IntraRouteSearch local;
    private final SearchListener listener;
    /** The smoothed makespan the search weighs candidates by, or null for the objective itself (see {@link NativeOptions#smoothMakespan()}). */
    private SoftMakespan sm;
    /**
     * The first solution: a warm start keeps what it can of the plan it is given, in its order,
     * and the rest is inserted; polished when the instance is small. Sets the soft makespan and
     * the tail exchange of the search that follows.
     *
     * @param tasks     how many tasks the search plans (those not excluded)
     * @param warm      whether the warm start kept something
     * @param polishing whether the search polishes as it goes (a small instance)
     */
    private record First(Solution solution, int tasks, boolean warm, boolean polishing) {
    }

    private First construct() {
        Solution cur = new Solution(in);
        int[] all = new int[in.nT];
        int c = 0;
        for (int t = 0; t < in.nT; t++) {
            if (!excluded[t]) {
                all[c++] = t;
            }
        }
        int[] rest = warmStart(cur, Arrays.copyOf(all, c));
        boolean warm = rest.length < c;
        boolean[] fresh = new boolean[in.nT];
        for (int t : rest) {
            fresh[t] = true;
        }
        int regret = in.nT <= opt.regretConstructionLimit() ? 2 : 1;
        recreate(cur, rest, regret, 0.0);
        if (warm && tracksLeftOut(cur)) {
            // a track ends its vehicle's route, so the plan being flown may hold the only vehicle
            // a new tracking can have: first one vehicle's route makes room for it; when a
            // construction from scratch still plans more, the search starts from that (hot, as
            // any search from scratch). Only for trackings: the search itself recovers the other
            // tasks, with fewer moves (docs/performance.md#warm-start-and-trackings)
            cur = makeRoom(cur, regret);
            if (tracksLeftOut(cur)) {
                Solution scratch = new Solution(in);
                recreate(scratch, Arrays.copyOf(all, c), regret, 0.0);
                if (scratch.unassignedCount < cur.unassignedCount) {
                    cur = scratch;
                    warm = false;
                }
            }
        }
        boolean polishing = c <= opt.polishUpTo();
        Solution placed = warm ? placeTrackings(cur, fresh, regret) : cur;
        alternative = placed == cur ? null : placed;
        if (polishing) {
            local.polish(cur);
            if (alternative != null) {
                local.polish(alternative);
            }
        }
        split = new IdleSplit(in);
        if (polishing && split.descend(cur)) {
            local.polish(cur);
        }
        double firstMakespan = cur.makespan();
        sm = !polishing && opt.smoothMakespan() > 0 && firstMakespan > 0 && !in.wc
                ? new SoftMakespan(opt.smoothMakespan() * firstMakespan) : null;
        tails = !polishing && opt.tailNeighbours() > 0 && !in.wc ? new TailExchange(in, clock, opt.tailNeighbours()) : null;
        return new First(cur, c, warm, polishing);
    }

    /**
     * A warm start's new trackings placed by {@link #placeTrackings}, where that gave a cheaper
     * first plan than the warm construction, or null: the search runs from the warm construction
     * (fewer moves on a tie) and returns this instead when its best is not as cheap.
     */
    private Solution alternative;
    /** Tail exchange for new best candidates of large instances, or null (see {@link NativeOptions#tailNeighbours()}). */
    private TailExchange tails;
    /** Gives idle vehicles route tails: the first solution of a small instance (see {@link IdleSplit}). */
    private IdleSplit split;

    LnsSearch(Instance in, NativeOptions opt, long seed, LongSupplier clock, boolean[] excluded) {
        this(in, opt, seed, clock, excluded, SearchListener.NONE);
    }

    LnsSearch(Instance in, NativeOptions opt, long seed, LongSupplier clock, boolean[] excluded, SearchListener listener) {
        this.listener = listener;
        this.in = in;
        this.opt = opt;
        this.rng = new SplittableRandom(seed);
        this.clock = clock;
        this.excluded = excluded;
        this.ruin = new Ruin(in, opt, rng);
        this.recreate = new Recreate(in, rng);
        this.local = new IntraRouteSearch(in, clock);
    }

    Result run(long maxIterations, long stallIterations, long deadlineNanos) {
        return run(maxIterations, stallIterations, deadlineNanos, Cancellation.NEVER, Double.NEGATIVE_INFINITY);
    }

    /**
     * The search, stopped early (with its best plan so far) when {@code cancel} is requested or
     * once its best leaves no task out at a cost of at most {@code target}.
     */
    Result run(long maxIterations, long stallIterations, long deadlineNanos, Cancellation cancel, double target) {
        Result r = search(maxIterations, stallIterations, deadlineNanos, cancel, target);
        if (alternative != null && alternative.cost(in) < r.cost() - 1e-9) {
            return new Result(alternative, alternative.cost(in), r.firstNanos(), r.bestNanos(), r.bestIteration(), r.iterations(),
                    r.improvements() + 1, r.stalled());
        }
        return r;
    }

    private Result search(long maxIterations, long stallIterations, long deadlineNanos, Cancellation cancel, double target) {
        long t0 = clock.getAsLong();
        First first = construct();
        Solution cur = first.solution();
        int c = first.tasks();
        boolean warm = first.warm();
        boolean polishing = first.polishing();
        RuinMix ruins = polishing ? RuinMix.ALL : RuinMix.LARGE;
        long firstNanos = clock.getAsLong() - t0;
        Solution best = cur.copy();
        double curCost = searchCost(cur);
        double bestCost = cur.cost(in);
        long bestNanos = firstNanos;
        long bestIteration = 0;
        int improvements = 1;
        if (c <= 1 || maxIterations == 0 || reached(best, bestCost, target)) {
            return new Result(best, bestCost, firstNanos, bestNanos, 0, 0, improvements, false);
        }
        Solution cand = cur.copy();
        // the routes in which cand may differ from cur (copied at the start of each iteration)
        boolean[] differ = new boolean[in.nV];
        Annealing annealing = annealing(cur, c, warm);
        Walk walk = new Walk(polishing, ruins, opt.noise() * scale(c), deadlineNanos);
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
            double temperature = annealing.temperature(progress);
            cand.copyFrom(cur, differ);
            double candCost = neighbour(cand, iter, progress, curCost, bestCost, walk);
            iter++;
            sinceBest++;
            // cur and cand differ in the routes this iteration changed, whichever of them is kept
            System.arraycopy(cand.touched, 0, differ, 0, differ.length);
            if (annealing.accepts(candCost, curCost, temperature, rng)) {
                Solution swap = cur;
                cur = cand;
                cand = swap;
                curCost = candCost;
                double trueCost = sm != null ? cur.cost(in) : curCost;
                if (trueCost < bestCost - 1e-9) {
                    best.copyFrom(cur);
                    bestCost = trueCost;
                    bestNanos = clock.getAsLong() - t0;
                    bestIteration = iter;
                    improvements++;
                    sinceBest = 0;
                    if (reached(best, bestCost, target)) {
                        return new Result(best, bestCost, firstNanos, bestNanos, bestIteration, iter, improvements, false);
                    }
                }
            }
        }
        if (!polishing) {
            // large instances: the search leaves local search to the end, once, on the best,
            // as far as the deadline allows
            Arrays.fill(best.touched, true);
            if (local.polish(best, deadlineNanos) && best.cost(in) < bestCost - 1e-9) {
                bestCost = best.cost(in);
                bestNanos = clock.getAsLong() - t0;
                bestIteration = iter;
                improvements++;
            }
        }
        return new Result(best, bestCost, firstNanos, bestNanos, bestIteration, iter, improvements, stalled);
    }

    /** What stays the same over the iterations of one search. */
    private record Walk(boolean polishing, RuinMix ruins, double noise, long deadlineNanos) {
    }

    /**
     * Makes {@code cand} (a copy of the current solution) a neighbour: ruined and recreated;
     * polished when the instance is small and it comes near; a new best made a local optimum of
     * the tail exchange. Its search cost.
     */
    private double neighbour(Solution cand, long iter, double progress, double curCost, double bestCost, Walk walk) {
        // large instances, late in the budget: small ruins and greedy recreation, cheap
        // enough for about four times the iterations when the search is close to a descent
        boolean intensify = !walk.polishing() && progress >= opt.intensifyFrom();
        int[] removed = ruin.apply(cand, intensify ? opt.intensifyMaxRemoved() : opt.maxRemoved(), walk.ruins());
        RecreateStrategy how = intensify ? RecreateStrategy.GREEDY : RecreateStrategy.draw(rng);
        listener.iteration(iter, removed.length, how, intensify);
        recreate(cand, withUnassigned(cand, removed), how.k(), walk.noise() * rng.nextDouble());
        double candCost = searchCost(cand);
        if (walk.polishing() && candCost < Math.min(curCost, bestCost) * (1.0 + opt.polishWithin()) && local.polish(cand)) {
            candCost = searchCost(cand);
        }
        if (tails != null && cand.cost(in) < bestCost - 1e-9) {
            // a new best: make it a local optimum of the tail exchange, from the routes this
            // iteration changed, before the search goes on from it
            tails.descend(cand, walk.deadlineNanos());
            listener.descended(cand);
            candCost = searchCost(cand);
        }
        return candCost;
    }

    /** Whether {@code s}, of cost {@code cost}, meets a target: nothing left out, the cost at most {@code target}. */
    private static boolean reached(Solution s, double cost, double target) {
        return s.unassignedCount == 0 && cost <= target;
    }

    /**
     * The annealing of a search over {@code planned} tasks from {@code first}: temperatures are
     * fractions of the first plan's objective. A cost grows with the number of tasks while a
     * single move changes it by about a task's share, so larger instances cool by
     * {@link #scale}; above {@link NativeOptions#heatAbove()} tasks that rule alone cools too
     * much, hence the heat. A search from a warm start starts at {@link NativeOptions#warmTemperature()}.
     */
    private Annealing annealing(Solution first, int planned, boolean warm) {
        double base = Math.max(1e-9, first.objective(in));
        double heat = planned > opt.heatAbove() ? opt.heat() : 1.0;
        double scale = scale(planned);
        double start = warm ? opt.warmTemperature() : opt.startTemperature();
        return new Annealing(start * base * scale * heat, Math.min(start, opt.endTemperature()) * base * scale * heat);
    }

    private double scale(int planned) {
        return Math.min(1.0, opt.scaleFrom() / (double) Math.max(1, planned));
    }

    /** Cost the search accepts by: with {@link #sm}, the objective of the smoothed makespan. */
    private double searchCost(Solution s) {
        return sm == null ? s.cost(in) : s.cost(in, sm.of(s).value());
    }

    /** Recreation by regret-k ({@code k >= 2}) or greedy insertion ({@code k == 1}), weighed by {@link #sm}. */
    void recreate(Solution s, int[] pending, int k, double noise) {
        recreate.insert(s, pending, k, noise, sm);
        // trackings left out only because their vehicles track already: an augmenting path of trackings
        TrackMatching.repair(in, s, excluded);
    }

    /** Intra-route local search of the touched routes of {@code s}; whether anything changed. */
    boolean polish(Solution s) {
        return local.polish(s);
    }

    /**
     * Places the tasks of {@link org.uavta.planning.PlanningProblem#initialRoutes()} on their
     * vehicles in the order given, each in the direction that ends first, skipping any that the
     * vehicle may not do or that would break its route; returns the tasks of {@code pending} not
     * placed.
     */
    private int[] warmStart(Solution s, int[] pending) {
        var hint = in.problem.initialRoutes();
        if (!opt.warmStart() || hint.isEmpty()) {
            return pending;
        }
        boolean[] want = new boolean[in.nT];
        for (int t : pending) {
            want[t] = true;
        }
        for (var e : hint.entrySet()) {
            Integer v = in.vehicleIndex.get(e.getKey());
            if (v == null) {
                continue;
            }
            Route r = s.routes[v];
            for (String id : e.getValue()) {
                Integer t = in.taskIndex.get(id);
                if (t == null || !want[t] || !in.capable[v][t] || r.endsWithTrack(in)) {
                    continue;
                }
                if (r.appendBest(in, t)) {
                    s.routeOf[t] = v;
                    want[t] = false;
                }
            }
            s.touched[v] = true;
            s.reindex(v);
        }
        int k = 0;
        int[] out = new int[pending.length];
        for (int t : pending) {
            if (want[t]) {
                out[k++] = t;
            }
        }
        return Arrays.copyOf(out, k);
    }

    /** At most this many trials of {@link #makeRoom}. */
    private static final int ROOM_TRIALS = 64;

    /**
     * The warm start with fewer tasks left out, where emptying one vehicle's route makes room:
     * for each track task left out, each vehicle that may do it is tried ({@link #emptiedFor}); of
     * the trials that leave fewer out, the one that gives the fewest of the warm start's tasks
     * another vehicle is kept (the first on a tie) and the next tasks try from it; at most
     * {@link #ROOM_TRIALS} trials.
     */
    private Solution makeRoom(Solution warm, int regret) {
        Solution best = warm;
        int trials = 0;
        for (int t = 0; t < in.nT && tracksLeftOut(best) && trials < ROOM_TRIALS; t++) {
            if (excluded[t] || best.routeOf[t] >= 0 || !in.track[t]) {
                continue;
            }
            Solution chosen = null;
            int fewest = Integer.MAX_VALUE;
            for (int v = 0; v < in.nV && trials < ROOM_TRIALS; v++) {
                Solution trial = in.capable[v][t] ? emptiedFor(best, v, t, regret) : null;
                if (trial == null) {
                    continue;
                }
                trials++;
                int elsewhere = reassignedFrom(warm, trial);
                if (trial.unassignedCount < best.unassignedCount && elsewhere < fewest) {
                    chosen = trial;
                    fewest = elsewhere;
                }
            }
            if (chosen != null) {
                best = chosen;
            }
        }
        return best;
    }

    /**
     * The warm start with its new trackings on the vehicles that make it cheapest (the warm start
     * itself when no trial is cheaper). The warm construction inserts a tracking the plan being
     * flown did not have after the kept tasks, and a track ends its route, so it goes to whichever
     * vehicle's kept tasks end near it, not to the vehicle that would reach it first; the search
     * seldom undoes that, as it means moving that vehicle's whole route. For each such track task
     * (in {@code fresh}), each vehicle that may do it is tried ({@link #emptiedFor}); a trial that
     * leaves no more out is kept when it is cheaper than the plan so far or, as cheap, begins the
     * track sooner, and the next tasks try from it; at most {@link #ROOM_TRIALS} trials.
     */
    private Solution placeTrackings(Solution warm, boolean[] fresh, int regret) {
        Solution best = warm;
        int trials = 0;
        for (int t = 0; t < in.nT && trials < ROOM_TRIALS; t++) {
            if (excluded[t] || !fresh[t] || !in.track[t] || best.routeOf[t] < 0) {
                continue;
            }
            Solution chosen = best;
            for (int v = 0; v < in.nV && trials < ROOM_TRIALS; v++) {
                Solution trial = in.capable[v][t] ? emptiedFor(best, v, t, regret) : null;
                if (trial == null) {
                    continue;
                }
                trials++;
                if (trial.unassignedCount <= best.unassignedCount && before(trial, chosen, t)) {
                    chosen = trial;
                }
            }
            best = chosen;
        }
        return best;
    }

    /** Whether {@code a} costs less than {@code b} or, as much, begins track task {@code t} sooner. */
    private boolean before(Solution a, Solution b, int t) {
        double ca = a.cost(in);
        double cb = b.cost(in);
        double tie = 1e-9 * Math.max(1.0, Math.abs(cb));
        if (Math.abs(ca - cb) > tie) {
            return ca < cb;
        }
        return a.routes[a.routeOf[t]].start[a.posOf[t]] < b.routes[b.routeOf[t]].start[b.posOf[t]] - 1e-9;
    }

    /**
     * {@code s} with vehicle {@code v}'s route emptied for track task {@code t} (taken from its
     * route if it has one): the track alone on {@code v}, then {@code v}'s tasks and those left
     * out inserted again; null when {@code v} cannot do {@code t} even alone.
     */
    private Solution emptiedFor(Solution s, int v, int t, int regret) {
        Solution trial = s.copy();
        boolean out = s.routeOf[t] < 0;
        if (!out && s.routeOf[t] != v) {
            ruin.removeTask(trial, t);
        }
        int[] moved = Arrays.stream(ruin.removeRoute(trial, v)).filter(x -> x != t).toArray();
        if (!trial.routes[v].appendBest(in, t)) {
            return null;
        }
        trial.reassigned(v);
        if (out) {
            trial.unassignedCount--;
        }
        recreate(trial, withUnassigned(trial, moved), regret, 0.0);
        return trial;
    }

    /** Whether {@code s} leaves a track task out. */
    private boolean tracksLeftOut(Solution s) {
        for (int t = 0; t < in.nT && s.unassignedCount > 0; t++) {
            if (!excluded[t] && in.track[t] && s.routeOf[t] < 0) {
                return true;
            }
        }
        return false;
    }

    /** How many tasks {@code from} plans that {@code to} gives another vehicle or leaves out. */
    private int reassignedFrom(Solution from, Solution to) {
        int n = 0;
        for (int t = 0; t < in.nT; t++) {
            if (from.routeOf[t] >= 0 && to.routeOf[t] != from.routeOf[t]) {
                n++;
            }
        }
        return n;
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
}
