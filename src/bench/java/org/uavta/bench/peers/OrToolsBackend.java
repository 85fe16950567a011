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
import org.uavta.planning.Objective;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.Sequences;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TaskKind;
import org.uavta.planning.Unassigned;

/**
 * OR-Tools routing on the whole planning problem, in its own modelling:
 * <ul>
 *   <li>one node per task and direction (a reversible flight has two, in a disjunction of which
 *       exactly one is done), so that the route's arcs run from a task's exit to the next task's
 *       entry;</li>
 *   <li>vehicles grouped by cruise speed: each group has its own travel-time matrices, and a
 *       flight with a deadline (its duration depends on the speed) gets one node per group, each
 *       allowed only to that group's vehicles;</li>
 *   <li>track tasks allowed only to capable vehicles and followed by nothing (their next node is a
 *       route end);</li>
 *   <li>open routes (a dummy end node), a time dimension (service plus travel, waiting allowed)
 *       whose cumul is the task's start, windows as cumul ranges, the vehicle's availability
 *       and endurance on the route's start and end;</li>
 *   <li>every task optional at a prohibitive cost (a first solution exists even when the
 *       construction cannot fit every window; tasks still left out are reported unassigned);</li>
 *   <li>objective: arc cost = travel time and a global span cost on the time dimension, i.e.
 *       the thesis' metric (makespan + move time); first solution by parallel cheapest
 *       insertion (far better than path cheapest arc once there are windows: see
 *       docs/history.md), then guided local search within the budget.</li>
 * </ul>
 * "First" is when the first solution without a left-out task came, "final" the last improvement.
 * Times are integer milliseconds, rounded up where feasibility depends on them (travel,
 * durations, earliest starts) and down for deadlines, so that a plan OR-Tools finds is
 * feasible in continuous time; the plan itself is rebuilt from the task order by
 * {@link Sequences#toPlan}. Only the thesis' objective can be expressed (weighted completion
 * is not a span or arc cost).
 */
public final class OrToolsBackend implements PeerBackend {

    private static volatile boolean loaded;
    /** Cost of leaving a task out, in milliseconds: about three years. */
    private static final long LEFT_OUT_PENALTY = 100_000_000_000L;

    @Override
    public String name() {
        return "ortools";
    }

    @Override
    public boolean canExpress(PlanningProblem problem) {
        // its travel times are lengths at v_opt: no wind
        return !problem.tasks().isEmpty() && problem.objective().name().equals(Objective.THESIS.name()) && problem.wind().isCalm();
    }

    private static synchronized void load() {
        if (!loaded) {
            Loader.loadNativeLibraries();
            loaded = true;
        }
    }

    /** One routing node: task {@code task} in one direction, for one speed group or for all ({@code group < 0}). */
    private record Node(int task, boolean reversed, Point entry, Point exit, int group) {
    }

    @Override
    public PlanningOutcome solve(PlanningProblem p, SolveLimits limits) {
        load();
        long t0 = System.nanoTime();
        Model m = new Model(p);
        m.groups();
        m.nodes();
        m.arcs();
        m.horizon();
        RoutingIndexManager manager = m.manager();
        RoutingModel routing = new RoutingModel(manager);
        RoutingDimension time = m.timeDimension(routing);
        m.constrainNodes(routing, manager, time);
        m.constrainVehicles(routing, time);
        long budget = limits.wallClock().toMillis();
        RoutingSearchParameters params = main.defaultRoutingSearchParameters().toBuilder()
                .setFirstSolutionStrategy(FirstSolutionStrategy.Value.PARALLEL_CHEAPEST_INSERTION)
                .setLocalSearchMetaheuristic(LocalSearchMetaheuristic.Value.GUIDED_LOCAL_SEARCH)
                .setTimeLimit(com.google.protobuf.Duration.newBuilder().setSeconds(budget / 1000)
                        .setNanos((int) (budget % 1000) * 1_000_000))
                .build();
        // when the first solution without a left-out task came, and the last improvement
        long[] firstAndBest = {-1, -1};
        long[] bestCost = {Long.MAX_VALUE};
        routing.addAtSolutionCallback(() -> {
            long c = routing.costVar().value();
            if (c < LEFT_OUT_PENALTY && firstAndBest[0] < 0) {
                firstAndBest[0] = System.nanoTime() - t0;
            }
            if (c < bestCost[0]) {
                bestCost[0] = c;
                firstAndBest[1] = System.nanoTime() - t0;
            }
        });
        Assignment sol = routing.solveWithParameters(params);
        Duration el = Duration.ofNanos(System.nanoTime() - t0);
        if (sol == null) {
            return new PlanningOutcome.TimedOut(name(), el);
        }
        Plan plan = m.plan(sol, routing, manager);
        // without a complete solution, the times are the end of the run
        Duration first = firstAndBest[0] < 0 ? el : Duration.ofNanos(firstAndBest[0]);
        Duration best = firstAndBest[0] < 0 ? el : Duration.ofNanos(firstAndBest[1]);
        return new PlanningOutcome.Solved(name(), el, plan, plan.cost(p), false, first, best, 1);
    }

    /** The routing model of one problem, built step by step. */
    private static final class Model {
        private final PlanningProblem p;
        private final List<ProblemTask> tasks;
        private final List<ProblemVehicle> vs;
        private final int nv;
        private final boolean turns;
        private final List<Double> speeds = new ArrayList<>();
        private final List<ProblemVehicle> firstOfGroup = new ArrayList<>();
        private final int[] groupOf;
        private final List<Node> nodes = new ArrayList<>();
        private final List<long[]> alternatives = new ArrayList<>();
        private int n;
        private int end;
        private int size;
        private Point[] exitPt;
        private Point[] entryPt;
        private double[][][] arc;
        private double maxDist;
        private long horizon;

        Model(PlanningProblem p) {
            this.p = p;
            this.tasks = p.tasks();
            this.vs = p.vehicles();
            this.nv = vs.size();
            this.turns = p.travel().turnAware();
            this.groupOf = new int[nv];
        }

        /**
         * Vehicle groups: travel times and flight durations depend on vOpt, and under turn-aware
         * travel the lengths on the turn radius (0 for a vehicle that can hover).
         */
        void groups() {
            List<List<Double>> groupKeys = new ArrayList<>();
            for (int k = 0; k < nv; k++) {
                double s = vs.get(k).vOpt();
                List<Double> key = List.of(s, turns ? vs.get(k).turnRadius() : 0.0);
                int g = groupKeys.indexOf(key);
                if (g < 0) {
                    g = groupKeys.size();
                    groupKeys.add(key);
                    speeds.add(s);
                    firstOfGroup.add(vs.get(k));
                }
                groupOf[k] = g;
            }
        }

        /** One node per task, direction and (for a flight with a deadline) speed group. */
        void nodes() {
            int ng = speeds.size();
            for (int t = 0; t < tasks.size(); t++) {
                ProblemTask task = tasks.get(t);
                boolean perGroup = task.kind() == TaskKind.FLIGHT && task.hasDeadline() && ng > 1;
                int first = nodes.size();
                for (int dir = 0; dir < (task.kind() == TaskKind.FLIGHT && task.reversible() ? 2 : 1); dir++) {
                    boolean rev = dir == 1;
                    Point en = rev ? task.b() : task.a();
                    Point ex = rev ? task.a() : task.b();
                    for (int g = perGroup ? 0 : -1; g < (perGroup ? ng : 0); g++) {
                        nodes.add(new Node(t, rev, en, ex, g));
                    }
                }
                long[] d = new long[nodes.size() - first];
                for (int i = 0; i < d.length; i++) {
                    d[i] = first + i;
                }
                alternatives.add(d);
            }
            n = nodes.size();
            end = n + nv;
            size = n + nv + 1;
        }

        /**
         * Arc lengths per group, from a node's (or a start's) exit to a task node's entry: the
         * straight matrix, or for a fixed-wing under turn-aware travel the path between headings.
         */
        void arcs() {
            exitPt = new Point[size];
            entryPt = new Point[size];
            // the heading a node is entered and left with: a flight's direction; NaN (any) for a visit or a track
            double[] heading = new double[size];
            java.util.Arrays.fill(heading, Double.NaN);
            for (int i = 0; i < n; i++) {
                Node node = nodes.get(i);
                exitPt[i] = node.exit();
                entryPt[i] = node.entry();
                if (tasks.get(node.task()).kind() == TaskKind.FLIGHT && node.entry().distanceTo(node.exit()) > 0) {
                    heading[i] = node.entry().headingTo(node.exit());
                }
            }
            for (int k = 0; k < nv; k++) {
                exitPt[n + k] = vs.get(k).start();
                entryPt[n + k] = vs.get(k).start();
                heading[n + k] = vs.get(k).startHeading();
            }
            double[][] straight = straightArcs();
            arc = new double[speeds.size()][][];
            for (int g = 0; g < speeds.size(); g++) {
                ProblemVehicle rep = firstOfGroup.get(g);
                if (!turns || rep.turnRadius() <= 0) {
                    arc[g] = straight;
                } else {
                    arc[g] = new double[end][n];
                    for (int i = 0; i < end; i++) {
                        // a start is the group's first vehicle's own: each vehicle's start row is its own
                        ProblemVehicle from = i < n ? rep : vs.get(i - n);
                        for (int j = 0; j < n; j++) {
                            arc[g][i][j] = Double.isFinite(straight[i][j])
                                    ? p.travel().distance(from, exitPt[i], heading[i], entryPt[j], heading[j]) : straight[i][j];
                        }
                    }
                }
                for (double[] row : arc[g]) {
                    for (double dij : row) {
                        if (Double.isFinite(dij)) {
                            maxDist = Math.max(maxDist, dij);
                        }
                    }
                }
            }
        }

        /** One travel matrix over the distinct places (around no-fly zones, one pass over the airspace per place). */
        private double[][] straightArcs() {
            java.util.Map<Point, Integer> placeIndex = new java.util.LinkedHashMap<>();
            int[] exitAt = new int[end];
            int[] entryAt = new int[end];
            for (int i = 0; i < end; i++) {
                exitAt[i] = placeIndex.computeIfAbsent(exitPt[i], q -> placeIndex.size());
                entryAt[i] = placeIndex.computeIfAbsent(entryPt[i], q -> placeIndex.size());
            }
            double[][] between = p.travel().distances(new ArrayList<>(placeIndex.keySet()));
            double[][] straight = new double[end][n];
            for (int i = 0; i < end; i++) {
                for (int j = 0; j < n; j++) {
                    straight[i][j] = between[exitAt[i]][entryAt[j]];
                }
            }
            return straight;
        }

        /** A horizon no plan reaches. */
        void horizon() {
            double slowest = speeds.stream().mapToDouble(Double::doubleValue).min().orElse(1);
            horizon = 3_600_000L + (long) Math.ceil((n + 1) * maxDist / slowest * 1000);
            for (ProblemTask t : tasks) {
                horizon += ms(t.kind() == TaskKind.FLIGHT ? t.a().distanceTo(t.b()) / slowest : t.duration(vs.get(0)));
                if (t.hasDeadline()) {
                    horizon = Math.max(horizon, ms(t.latest()) + 1);
                }
            }
            for (ProblemVehicle v : vs) {
                horizon = Math.max(horizon, ms(v.availableFrom()) + 1);
            }
        }

        RoutingIndexManager manager() {
            int[] startIdx = new int[nv];
            int[] endIdx = new int[nv];
            for (int k = 0; k < nv; k++) {
                startIdx[k] = n + k;
                endIdx[k] = end;
            }
            return new RoutingIndexManager(size, nv, startIdx, endIdx);
        }

        /** Arc costs and the time dimension (service plus travel, waiting allowed) per group. */
        RoutingDimension timeDimension(RoutingModel routing) {
            int ng = speeds.size();
            int[] costCb = new int[ng];
            int[] timeCb = new int[ng];
            for (int g = 0; g < ng; g++) {
                long[][] cost = new long[size][size];
                long[][] time = new long[size][size];
                fillTransits(g, cost, time);
                costCb[g] = routing.registerTransitMatrix(cost);
                timeCb[g] = routing.registerTransitMatrix(time);
            }
            int[] vehicleTime = new int[nv];
            for (int k = 0; k < nv; k++) {
                routing.setArcCostEvaluatorOfVehicle(costCb[groupOf[k]], k);
                vehicleTime[k] = timeCb[groupOf[k]];
            }
            routing.addDimensionWithVehicleTransits(vehicleTime, horizon, horizon, false, "Time");
            RoutingDimension time = routing.getMutableDimension("Time");
            time.setGlobalSpanCostCoefficient(1);
            return time;
        }

        private void fillTransits(int g, long[][] cost, long[][] time) {
            double speed = speeds.get(g);
            ProblemVehicle rep = firstOfGroup.get(g);
            for (int i = 0; i < size; i++) {
                long service = i < n ? ms(tasks.get(nodes.get(i).task()).duration(rep)) : 0;
                for (int j = 0; j < size; j++) {
                    if (i == end || j == end || j >= n) {
                        time[i][j] = i == end ? 0 : service;
                        continue;
                    }
                    double dij = arc[g][i][j];
                    if (!Double.isFinite(dij)) {
                        // no path around the zones: an arc longer than the horizon, never taken
                        cost[i][j] = horizon;
                        time[i][j] = horizon + 1;
                        continue;
                    }
                    double tr = dij / speed;
                    cost[i][j] = Math.round(tr * 1000);
                    time[i][j] = service + ms(tr);
                }
            }
        }

        /** Capabilities, speed groups, windows, tracks last, and every task optional at a prohibitive cost. */
        void constrainNodes(RoutingModel routing, RoutingIndexManager manager, RoutingDimension time) {
            for (int i = 0; i < n; i++) {
                Node node = nodes.get(i);
                ProblemTask t = tasks.get(node.task());
                long index = manager.nodeToIndex(i);
                List<Long> barred = new ArrayList<>();
                double longest = 0;
                for (int k = 0; k < nv; k++) {
                    ProblemVehicle v = vs.get(k);
                    if (!t.capable(v) || (node.group() >= 0 && groupOf[k] != node.group())) {
                        barred.add((long) k);
                    } else {
                        longest = Math.max(longest, t.duration(v));
                    }
                }
                if (!barred.isEmpty()) {
                    routing.vehicleVar(index).removeValues(barred.stream().mapToLong(Long::longValue).toArray());
                }
                long lo = Math.min(ms(Math.max(0, t.earliest())), horizon);
                long hi = t.hasDeadline() ? Math.min((long) Math.floor((t.latest() - longest) * 1000), horizon) : horizon;
                if (hi < lo) {
                    // the window is shorter than the task: this node can never be done
                    routing.activeVar(index).setMax(0);
                } else {
                    time.cumulVar(index).setRange(lo, hi);
                }
                if (t.kind() == TaskKind.TRACK) {
                    // nothing after a track task: its successor is a route end (or itself, when left out)
                    routing.nextVar(index).removeInterval(0, index - 1);
                    routing.nextVar(index).removeInterval(index + 1, routing.size() - 1);
                }
            }
            for (long[] d : alternatives) {
                long[] idx = new long[d.length];
                for (int i = 0; i < d.length; i++) {
                    idx[i] = manager.nodeToIndex((int) d[i]);
                }
                // every task optional at a cost far above any plan's: a first solution exists even
                // when the construction heuristic cannot fit every window, and the search puts
                // left-out tasks back; those it cannot are reported unassigned
                routing.addDisjunction(idx, LEFT_OUT_PENALTY);
            }
        }

        /** Each vehicle's availability on its route's start, its endurance on its end. */
        void constrainVehicles(RoutingModel routing, RoutingDimension time) {
            for (int k = 0; k < nv; k++) {
                ProblemVehicle v = vs.get(k);
                long avail = ms(v.availableFrom());
                time.cumulVar(routing.start(k)).setRange(avail, avail);
                if (Double.isFinite(v.enduranceEnd())) {
                    time.cumulVar(routing.end(k)).setMax(Math.min(horizon, (long) Math.floor(v.enduranceEnd() * 1000)));
                }
            }
        }

        /** The plan of a solution: the routes' task orders, rebuilt in continuous time. */
        Plan plan(Assignment sol, RoutingModel routing, RoutingIndexManager manager) {
            Map<String, List<Sequences.Step>> seq = new LinkedHashMap<>();
            boolean[] planned = new boolean[tasks.size()];
            for (int k = 0; k < nv; k++) {
                List<Sequences.Step> steps = new ArrayList<>();
                long idx = sol.value(routing.nextVar(routing.start(k)));
                while (!routing.isEnd(idx)) {
                    Node node = nodes.get(manager.indexToNode(idx));
                    steps.add(new Sequences.Step(tasks.get(node.task()).id(), node.reversed()));
                    planned[node.task()] = true;
                    idx = sol.value(routing.nextVar(idx));
                }
                seq.put(vs.get(k).id(), steps);
            }
            List<Unassigned> left = new ArrayList<>();
            for (int t = 0; t < tasks.size(); t++) {
                if (!planned[t]) {
                    left.add(new Unassigned(tasks.get(t).id(), Unassigned.Reason.CONFLICT, "OR-Tools left it out"));
                }
            }
            return Sequences.toPlan(p, seq, left);
        }
    }

    /** Milliseconds, rounded up: a feasible integer schedule stays feasible in continuous time. */
    private static long ms(double seconds) {
        return (long) Math.ceil(seconds * 1000 - 1e-6);
    }
}
