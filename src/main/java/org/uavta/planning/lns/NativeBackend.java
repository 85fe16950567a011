package org.uavta.planning.lns;

import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.LongSupplier;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.model.Point;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.PlanningBackend;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.Unassigned;

/**
 * The embedded planner ({@code --planner native}): pure Java, no external binary.
 *
 * <p>It runs {@link SolveLimits#threads()} independent searches (seeds {@code seed},
 * {@code seed + 1}, ...) in parallel and keeps the best, the lowest seed on a tie; with an
 * iteration budget the result is the same on every run and machine. Each search stops at
 * the first of its iteration budget, the wall-clock budget, or its stall limit. Tasks no
 * vehicle can do alone are reported unassigned with the reason and the rest is planned.
 */
public final class NativeBackend implements PlanningBackend {

    private static final Logger LOG = LoggerFactory.getLogger(NativeBackend.class);

    private final NativeOptions options;
    private final LongSupplier clock;

    /** The backend with default options and the system's monotonic clock. */
    public NativeBackend() {
        this(NativeOptions.DEFAULT, System::nanoTime);
    }

    /**
     * The backend with these options and clock.
     *
     * @param clock monotonic nanoseconds, as {@link System#nanoTime()}
     */
    public NativeBackend(NativeOptions options, LongSupplier clock) {
        this.options = options;
        this.clock = clock;
    }

    @Override
    public String name() {
        return "native";
    }

    @Override
    public PlanningOutcome solve(PlanningProblem problem, SolveLimits limits) {
        long t0 = clock.getAsLong();
        Instance in = new Instance(problem);
        boolean[] excluded = new boolean[in.nT];
        List<Unassigned> impossible = screen(in, excluded);
        long deadline = t0 + limits.wallClock().toNanos();
        int threads = Math.max(1, limits.threads());
        List<LnsSearch.Result> results = new ArrayList<>();
        if (threads == 1) {
            results.add(new LnsSearch(in, options, limits.seed(), clock, excluded)
                    .run(limits.maxIterations(), limits.stallIterations(), deadline, limits.cancellation(), limits.target()));
        } else {
            ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
                Thread t = new Thread(r, "uavta-native");
                t.setDaemon(true);
                return t;
            });
            try {
                List<Future<LnsSearch.Result>> fs = new ArrayList<>();
                for (int i = 0; i < threads; i++) {
                    long seed = limits.seed() + i;
                    fs.add(pool.submit(() -> new LnsSearch(in, options, seed, clock, excluded)
                            .run(limits.maxIterations(), limits.stallIterations(), deadline, limits.cancellation(), limits.target())));
                }
                for (Future<LnsSearch.Result> f : fs) {
                    results.add(f.get());
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("interrupted while planning " + problem.name(), e);
            } catch (ExecutionException e) {
                throw new IllegalStateException("the embedded planner failed on " + problem.name(), e.getCause());
            } finally {
                pool.shutdownNow();
            }
        }
        LnsSearch.Result best = results.get(0);
        for (LnsSearch.Result r : results) {
            if (r.cost() < best.cost() - 1e-9) {
                best = r;
            }
        }
        Solution chosen = best.best();
        if (in.stabilityPrice > 0) {
            // non-disruptive replanning: tasks back to the vehicles of the plan being flown, within the price
            chosen = chosen.copy();
            int back = KeepBack.apply(in, chosen);
            LOG.debug("{}: {} task(s) given back to the vehicle the plan being flown gives them", problem.name(), back);
        }
        Plan plan = toPlan(in, chosen, impossible, excluded);
        long elapsed = clock.getAsLong() - t0;
        long iterations = results.stream().mapToLong(LnsSearch.Result::iterations).sum();
        boolean finished = results.stream().allMatch(r -> r.stalled() || r.iterations() >= limits.maxIterations());
        double metric = plan.cost(problem);
        LOG.debug("{}: metric {} after {} iterations in {} ms ({} unassigned)", problem.name(),
                String.format(Locale.ROOT, "%.2f", metric), iterations, elapsed / 1_000_000, plan.unassigned().size());
        return new PlanningOutcome.Solved(name(), Duration.ofNanos(elapsed), plan, metric, finished,
                Duration.ofNanos(best.firstNanos()), Duration.ofNanos(best.bestNanos()), best.improvements(), best.bestIteration());
    }

    /** Tasks no capable vehicle can do even alone; they are left out of the search. */
    private static List<Unassigned> screen(Instance in, boolean[] excluded) {
        List<Unassigned> out = new ArrayList<>();
        List<ProblemTask> tasks = in.problem.tasks();
        List<ProblemVehicle> vs = in.problem.vehicles();
        Map<String, Unassigned> airspace = new java.util.HashMap<>();
        in.problem.leftOutByAirspace().forEach(u -> airspace.put(u.taskId(), u));
        for (int t = 0; t < in.nT; t++) {
            Unassigned air = airspace.get(tasks.get(t).id());
            if (air != null) {
                excluded[t] = true;
                out.add(air);
                continue;
            }
            boolean anyCapable = false;
            boolean windowOk = false;
            boolean feasible = false;
            double bestEnd = Double.POSITIVE_INFINITY;
            for (int v = 0; v < in.nV; v++) {
                if (!in.capable[v][t]) {
                    continue;
                }
                anyCapable = true;
                for (int m = 0; m < in.modeCount[t]; m++) {
                    double s = Math.max(in.vAvail[v] + in.travel(v, in.vStart[v], in.entry[t][m]), in.earliest[t]);
                    double e = s + in.duration(v, t, m);
                    bestEnd = Math.min(bestEnd, e);
                    boolean w = Double.isFinite(e) && e <= in.latest[t] + Route.EPS;
                    windowOk |= w;
                    feasible |= w && e + in.homeTime(v, in.exit[t][m]) <= in.vEndCap[v] + Route.EPS;
                }
            }
            if (feasible) {
                continue;
            }
            excluded[t] = true;
            ProblemTask pt = tasks.get(t);
            if (!anyCapable) {
                out.add(new Unassigned(pt.id(), Unassigned.Reason.NO_CAPABLE_VEHICLE, noCapableVehicle(in.problem, pt, vs)));
            } else if (bestEnd == Double.POSITIVE_INFINITY && !in.problem.wind().isCalm()) {
                out.add(new Unassigned(pt.id(), Unassigned.Reason.WIND, "in the wind (" + in.problem.wind()
                        + ") no capable vehicle makes way on its course or on the way there at its v_opt"));
            } else if (!windowOk) {
                out.add(new Unassigned(pt.id(), Unassigned.Reason.WINDOW_UNREACHABLE, String.format(Locale.ROOT,
                        "the earliest any capable vehicle can end it is %.2f s; its deadline is %.2f s", bestEnd, pt.latest())));
            } else {
                out.add(new Unassigned(pt.id(), Unassigned.Reason.ENDURANCE,
                        "every capable vehicle that can meet the window runs out of endurance first (with the flight home, where it has one)"));
            }
        }
        if (!out.isEmpty()) {
            LOG.info("{}: {} of {} tasks cannot be done by any vehicle", in.problem.name(), out.size(), in.nT);
        }
        return out;
    }

    /** Why no vehicle may take a task: the payload it requires, or a track's speed range. */
    static String noCapableVehicle(org.uavta.planning.PlanningProblem p, ProblemTask pt, List<ProblemVehicle> vs) {
        if (vs.isEmpty()) {
            return "no vehicle is left in the operation";
        }
        if (!pt.requires().isNone() && vs.stream().noneMatch(v -> pt.requires().metBy(v.payload()))) {
            return "it requires " + pt.requires().describe() + "; no vehicle carries it";
        }
        if (vs.stream().anyMatch(v -> p.capable(pt, v)) && vs.stream().filter(v -> p.capable(pt, v)).noneMatch(v -> p.airspaceAllows(v, pt))) {
            return "the vehicles that could fly it keep a clearance from the no-fly zones it lies within (their turns need it)";
        }
        // in wind, the speeds over the ground a tracker must hold whichever way the target goes (ProblemTask.speedCapable)
        boolean calm = p.wind().isCalm();
        double w = p.wind().speed();
        return String.format(Locale.ROOT, "target speeds [%.1f, %.1f] m/s%s; no vehicle%s has vMin <= %.1f%s and vMax >= %.1f",
                pt.targetMinSpeed(), pt.targetMaxSpeed(), calm ? "" : " over the ground in the wind (" + p.wind() + ")",
                pt.requires().isNone() ? "" : " carrying " + pt.requires().describe(), pt.targetMinSpeed() - w, calm ? "" : " (or hovers)",
                pt.targetMaxSpeed() + w);
    }

    static Plan toPlan(Instance in, Solution s, List<Unassigned> impossible, boolean[] excluded) {
        List<ProblemVehicle> vs = in.problem.vehicles();
        List<ProblemTask> ts = in.problem.tasks();
        Map<String, List<PlanElement>> routes = new LinkedHashMap<>();
        for (int v = 0; v < in.nV; v++) {
            Route r = s.routes[v];
            List<PlanElement> els = new ArrayList<>();
            double t = in.vAvail[v];
            int at = in.vStart[v];
            for (int i = 0; i < r.n; i++) {
                int k = r.task[i];
                int en = in.entry[k][r.mode[i]];
                int ex = in.exit[k][r.mode[i]];
                double tr = in.travel(v, at, en);
                // (a fly-by turn between two flights at one corner is no move)
                if (at != en && (tr > 0 || in.points[at].distanceTo(in.points[en]) > 1e-9)) {
                    els.add(new PlanElement.Move(in.points[at], in.points[en], t, tr));
                }
                double arrive = t + tr;
                if (r.start[i] > arrive + 1e-9) {
                    els.add(new PlanElement.Wait(in.points[en], arrive, r.start[i] - arrive));
                }
                Point from = in.points[en];
                Point to = in.points[ex];
                els.add(new PlanElement.TaskStep(ts.get(k).id(), from, to, r.start[i], r.end[i] - r.start[i]));
                t = r.end[i];
                at = ex;
            }
            if (!els.isEmpty()) {
                routes.put(vs.get(v).id(), els);
            }
        }
        List<Unassigned> un = new ArrayList<>(impossible);
        for (int k = 0; k < in.nT; k++) {
            if (!excluded[k] && s.routeOf[k] < 0) {
                un.add(new Unassigned(ts.get(k).id(), Unassigned.Reason.CONFLICT,
                        "a capable vehicle could do it alone, but not together with the tasks the plan gives it"));
            }
        }
        return new Plan(in.problem.timeline(), routes, un);
    }
}
