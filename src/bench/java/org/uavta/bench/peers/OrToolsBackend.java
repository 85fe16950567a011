package org.uavta.bench.peers;

import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import com.google.ortools.Loader;
import com.google.ortools.constraintsolver.Assignment;
import com.google.ortools.constraintsolver.FirstSolutionStrategy;
import com.google.ortools.constraintsolver.LocalSearchMetaheuristic;
import com.google.ortools.constraintsolver.RoutingDimension;
import com.google.ortools.constraintsolver.RoutingIndexManager;
import com.google.ortools.constraintsolver.RoutingModel;
import com.google.ortools.constraintsolver.RoutingSearchParameters;
import com.google.ortools.constraintsolver.main;
import org.uavta.bench.PeerBackend;
import org.uavta.model.Point;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.Sequences;
import org.uavta.planning.SolveLimits;

/**
 * OR-Tools routing on visit problems: open routes (a dummy end node), a time dimension with
 * per-vehicle transit (travel at the vehicle's speed plus the service time), windows as cumul
 * ranges, arc cost = travel time and global span cost = makespan, so the objective is the
 * thesis' metric; guided local search within the wall-clock budget. Times in milliseconds.
 */
public final class OrToolsBackend implements PeerBackend {

    private static volatile boolean loaded;

    @Override
    public String name() {
        return "ortools";
    }

    @Override
    public boolean canExpress(PlanningProblem problem) {
        return VisitsOnly.expressible(problem);
    }

    private static synchronized void load() {
        if (!loaded) {
            Loader.loadNativeLibraries();
            loaded = true;
        }
    }

    @Override
    public PlanningOutcome solve(PlanningProblem p, SolveLimits limits) {
        long t0 = System.nanoTime();
        load();
        List<ProblemTask> tasks = p.tasks();
        List<ProblemVehicle> vs = p.vehicles();
        int n = tasks.size();
        int nv = vs.size();
        int end = n + nv;
        Point[] pts = new Point[n + nv];
        for (int i = 0; i < n; i++) {
            pts[i] = tasks.get(i).a();
        }
        for (int k = 0; k < nv; k++) {
            pts[n + k] = vs.get(k).start();
        }
        int[] starts = new int[nv];
        int[] ends = new int[nv];
        for (int k = 0; k < nv; k++) {
            starts[k] = n + k;
            ends[k] = end;
        }
        RoutingIndexManager manager = new RoutingIndexManager(n + nv + 1, nv, starts, ends);
        RoutingModel routing = new RoutingModel(manager);
        int[] timeCb = new int[nv];
        long horizon = 0;
        for (ProblemTask t : tasks) {
            horizon += (long) (t.visitDuration() * 1000);
        }
        double maxDist = 0;
        for (Point a : pts) {
            for (Point b : pts) {
                maxDist = Math.max(maxDist, a.distanceTo(b));
            }
        }
        double slowest = vs.stream().mapToDouble(ProblemVehicle::vOpt).min().orElse(1);
        horizon += (long) ((n + 1) * maxDist / slowest * 1000) + 3_600_000L;
        for (int k = 0; k < nv; k++) {
            double speed = vs.get(k).vOpt();
            int cost = routing.registerTransitCallback((long i, long j) -> {
                int a = manager.indexToNode(i);
                int b = manager.indexToNode(j);
                return a == end || b == end ? 0 : Math.round(pts[a].distanceTo(pts[b]) / speed * 1000);
            });
            routing.setArcCostEvaluatorOfVehicle(cost, k);
            timeCb[k] = routing.registerTransitCallback((long i, long j) -> {
                int a = manager.indexToNode(i);
                int b = manager.indexToNode(j);
                long service = a < n ? Math.round(tasks.get(a).visitDuration() * 1000) : 0;
                return service + (a == end || b == end ? 0 : Math.round(pts[a].distanceTo(pts[b]) / speed * 1000));
            });
        }
        routing.addDimensionWithVehicleTransits(timeCb, horizon, horizon, false, "Time");
        RoutingDimension time = routing.getMutableDimension("Time");
        time.setGlobalSpanCostCoefficient(1);
        for (int i = 0; i < n; i++) {
            ProblemTask t = tasks.get(i);
            long lo = Math.round(Math.max(0, t.earliest()) * 1000);
            long hi = t.hasDeadline() ? Math.round((t.latest() - t.visitDuration()) * 1000) : horizon;
            time.cumulVar(manager.nodeToIndex(i)).setRange(lo, Math.max(lo, hi));
        }
        for (int k = 0; k < nv; k++) {
            long avail = Math.round(vs.get(k).availableFrom() * 1000);
            time.cumulVar(routing.start(k)).setRange(avail, avail);
            if (Double.isFinite(vs.get(k).enduranceEnd())) {
                time.cumulVar(routing.end(k)).setMax(Math.min(horizon, Math.round(vs.get(k).enduranceEnd() * 1000)));
            }
        }
        long ms = limits.wallClock().toMillis();
        RoutingSearchParameters params = main.defaultRoutingSearchParameters().toBuilder()
                .setFirstSolutionStrategy(FirstSolutionStrategy.Value.PATH_CHEAPEST_ARC)
                .setLocalSearchMetaheuristic(LocalSearchMetaheuristic.Value.GUIDED_LOCAL_SEARCH)
                .setTimeLimit(com.google.protobuf.Duration.newBuilder().setSeconds(ms / 1000).setNanos((int) (ms % 1000) * 1_000_000))
                .build();
        Assignment sol = routing.solveWithParameters(params);
        Duration el = Duration.ofNanos(System.nanoTime() - t0);
        if (sol == null) {
            return new PlanningOutcome.TimedOut(name(), el);
        }
        Map<String, List<Sequences.Step>> seq = new LinkedHashMap<>();
        for (int k = 0; k < nv; k++) {
            List<Sequences.Step> steps = new ArrayList<>();
            long idx = sol.value(routing.nextVar(routing.start(k)));
            while (!routing.isEnd(idx)) {
                steps.add(new Sequences.Step(tasks.get(manager.indexToNode(idx)).id(), false));
                idx = sol.value(routing.nextVar(idx));
            }
            seq.put(vs.get(k).id(), steps);
        }
        Plan plan = Sequences.toPlan(p, seq, List.of());
        return new PlanningOutcome.Solved(name(), el, plan, plan.thesisMetric(), false, el, el, 1);
    }
}
