package org.uavta.bench.peers;

import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import com.google.ortools.Loader;
import com.google.ortools.sat.BoolVar;
import com.google.ortools.sat.CircuitConstraint;
import com.google.ortools.sat.CpModel;
import com.google.ortools.sat.CpSolver;
import com.google.ortools.sat.CpSolverStatus;
import com.google.ortools.sat.IntVar;
import com.google.ortools.sat.LinearExpr;
import com.google.ortools.sat.LinearExprBuilder;
import org.uavta.model.Point;
import org.uavta.planning.Objective;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.Sequences;
import org.uavta.planning.TaskKind;

/**
 * An exact model of the thesis' problem for OR-Tools' CP-SAT, to prove how far a plan is from
 * the optimum: every task done by one capable vehicle (each direction of a reversible flight a
 * node of its own), one circuit per vehicle through its depot (a self-loop: a node it does not
 * visit), task starts after the vehicle is free and has flown there (the travel model's time
 * between the exit heading of one node and the entry heading of the next, from the vehicle's own
 * start and heading), time windows, a track only last, every task and the flight home before the
 * endurance ends; the objective is the thesis' metric, makespan + move time.
 *
 * <p>Times are integer milliseconds, rounded down: the model is a relaxation of the problem by
 * at most a millisecond per step, so its bound is a bound of the true optimum; its sequences are
 * timed again by {@link Sequences} and the plan reported is that one (the caller validates it).
 * It leaves out what the thesis' metric does not need: priorities, stability, promises.
 */
public final class CpSatExact implements org.uavta.bench.ExactSolver {

    /** A task in one direction. */
    private record Node(int task, boolean reversed, Point from, Point to, double entry, double exit) {
    }

    /** For the service loader. */
    public CpSatExact() {
    }

    @Override
    public String name() {
        return "CP-SAT";
    }

    @Override
    public Optional<String> unsupported(PlanningProblem p) {
        return p.objective() != Objective.THESIS ? Optional.of("the objective " + p.objective().name())
                : p.wind().isCalm() ? Optional.empty() : Optional.of("wind");
    }

    /**
     * Solves {@code p} (thesis metric) within {@code budget} on {@code workers} threads, from
     * {@code hint}'s sequences if given.
     *
     * @throws IllegalArgumentException for a problem {@link #unsupported} names
     */
    @Override
    public Result solve(PlanningProblem p, Optional<Plan> hint, Duration budget, int workers) {
        Optional<String> no = unsupported(p);
        if (no.isPresent()) {
            throw new IllegalArgumentException("the exact model does not take this problem: " + no.get());
        }
        Loader.loadNativeLibraries();
        Model x = new Model(p);
        x.times();
        x.circuits();
        x.tasksOnce();
        hint.ifPresent(h -> hintFrom(x.m, h, p, x.nodes, x.arcs, x.visit, x.unusedOf, x.start));
        CpSolver solver = new CpSolver();
        solver.getParameters().setMaxTimeInSeconds(Math.max(0.01, budget.toMillis() / 1000.0)).setNumWorkers(Math.max(1, workers))
                .setRandomSeed(1);
        long t0 = System.nanoTime();
        CpSolverStatus status = solver.solve(x.m);
        double secs = (System.nanoTime() - t0) / 1e9;
        if (status != CpSolverStatus.OPTIMAL && status != CpSolverStatus.FEASIBLE) {
            double bound = status == CpSolverStatus.INFEASIBLE ? Double.POSITIVE_INFINITY : solver.bestObjectiveBound() / 1000.0;
            return new Result(status.name(), Optional.empty(), bound, secs);
        }
        Plan plan = Sequences.toPlan(p, x.sequences(solver), List.of());
        return new Result(status.name(), Optional.of(plan), solver.bestObjectiveBound() / 1000.0, secs);
    }

    /** The CP-SAT model of one problem, built step by step. */
    private static final class Model {
        final CpModel m = new CpModel();
        final PlanningProblem p;
        final List<ProblemTask> tasks;
        final List<ProblemVehicle> vehicles;
        final List<Node> nodes = new ArrayList<>();
        final List<List<Integer>> nodesOf = new ArrayList<>();
        final int n;
        final Map<String, BoolVar> arcs = new LinkedHashMap<>();
        // per vehicle: which nodes it may do, its durations and travel times (ms)
        boolean[][] can;
        long[][] dur;
        long[][] fromStart;
        long[][][] travel;
        long[][] home;
        long horizon;
        IntVar[] start;
        BoolVar[][] visit;
        BoolVar[] unusedOf;
        final LinearExprBuilder moves = LinearExpr.newBuilder();
        // per vehicle: its durations and moves, which its last end (so the makespan) is at least, from when it is free
        LinearExprBuilder[] load;

        Model(PlanningProblem p) {
            this.p = p;
            this.tasks = p.tasks();
            this.vehicles = p.vehicles();
            for (int t = 0; t < tasks.size(); t++) {
                ProblemTask k = tasks.get(t);
                List<Integer> mine = new ArrayList<>();
                for (boolean rev : k.reversible() && k.kind() == TaskKind.FLIGHT ? new boolean[]{false, true} : new boolean[]{false}) {
                    Point from = rev ? k.b() : k.a();
                    Point to = rev ? k.a() : k.b();
                    double h = k.kind() == TaskKind.FLIGHT && from.distanceTo(to) > 0 ? from.headingTo(to) : Double.NaN;
                    mine.add(nodes.size());
                    nodes.add(new Node(t, rev, from, to, h, h));
                }
                nodesOf.add(mine);
            }
            this.n = nodes.size();
        }

        /** Capabilities, durations, moves and flights home per vehicle, and a horizon no plan reaches. */
        void times() {
            int nv = vehicles.size();
            can = new boolean[nv][n];
            dur = new long[nv][n];
            fromStart = new long[nv][n];
            travel = new long[nv][n][n];
            home = new long[nv][n];
            for (int v = 0; v < nv; v++) {
                ProblemVehicle pv = vehicles.get(v);
                boolean turns = p.travel().turnAware() && pv.turnRadius() > 0;
                for (int i = 0; i < n; i++) {
                    Node a = nodes.get(i);
                    ProblemTask k = tasks.get(a.task());
                    can[v][i] = p.capable(k, pv) && p.airspaceAllows(pv, k);
                    dur[v][i] = ms(k.duration(pv));
                    fromStart[v][i] = ms(move(p, pv, turns, pv.start(), turns ? pv.startHeading() : Double.NaN, a.from(), a.entry()));
                    home[v][i] = pv.home().isPresent() ? ms(p.travel().distance(pv, a.to(), turns ? a.exit() : Double.NaN,
                            pv.home().get(), Double.NaN) / pv.vOpt()) : 0;
                    for (int j = 0; j < n; j++) {
                        Node b = nodes.get(j);
                        travel[v][i][j] = i == j ? 0 : ms(move(p, pv, turns, a.to(), turns ? a.exit() : Double.NaN, b.from(), b.entry()));
                    }
                }
            }
            for (ProblemTask k : tasks) {
                horizon = Math.max(horizon, Double.isFinite(k.latest()) ? ms(k.latest()) : 0);
            }
            long sum = 0;
            for (int v = 0; v < nv; v++) {
                long most = 0;
                for (int i = 0; i < n; i++) {
                    long out = fromStart[v][i] < NO_WAY ? fromStart[v][i] : 0;
                    for (int j = 0; j < n; j++) {
                        out = travel[v][i][j] < NO_WAY ? Math.max(out, travel[v][i][j]) : out;
                    }
                    most = Math.max(most, out + dur[v][i]);
                }
                sum += most * n;
                horizon = Math.max(horizon, ms(Math.max(0, vehicles.get(v).availableFrom())));
            }
            horizon += sum;
        }

        /** One circuit per vehicle through its depot, with the start, arc and endurance constraints. */
        void circuits() {
            start = new IntVar[n];
            for (int i = 0; i < n; i++) {
                start[i] = m.newIntVar(0, horizon, "start" + i);
            }
            visit = new BoolVar[vehicles.size()][n];
            unusedOf = new BoolVar[vehicles.size()];
            load = new LinearExprBuilder[vehicles.size()];
            for (int v = 0; v < vehicles.size(); v++) {
                CircuitConstraint c = m.addCircuit();
                // node 0 of the circuit is the depot; node i + 1 is task node i
                BoolVar unused = m.newBoolVar("unused" + v);
                unusedOf[v] = unused;
                c.addArc(0, 0, unused);
                load[v] = LinearExpr.newBuilder();
                for (int i = 0; i < n; i++) {
                    node(c, v, i);
                }
            }
        }

        private void node(CircuitConstraint c, int v, int i) {
            ProblemVehicle pv = vehicles.get(v);
            visit[v][i] = m.newBoolVar("visit" + v + "_" + i);
            if (!can[v][i]) {
                m.addEquality(visit[v][i], 0);
            }
            c.addArc(i + 1, i + 1, visit[v][i].not());
            // a vehicle that does a task leaves its depot (else its tasks could form a circuit of their own)
            m.addImplication(visit[v][i], unusedOf[v].not());
            BoolVar first = m.newBoolVar("first" + v + "_" + i);
            if (fromStart[v][i] >= NO_WAY) {
                m.addEquality(first, 0);
            }
            c.addArc(0, i + 1, first);
            arcs.put(v + ":s:" + i, first);
            m.addGreaterOrEqual(start[i], ms(Math.max(0, pv.availableFrom())) + Math.min(fromStart[v][i], horizon)).onlyEnforceIf(first);
            moves.addTerm(first, Math.min(fromStart[v][i], horizon));
            load[v].addTerm(first, Math.min(fromStart[v][i], horizon));
            load[v].addTerm(visit[v][i], dur[v][i]);
            BoolVar last = m.newBoolVar("last" + v + "_" + i);
            c.addArc(i + 1, 0, last);
            arcs.put(v + ":" + i + ":e", last);
            // its last task and the flight home end before its endurance does
            if (home[v][i] >= NO_WAY) {
                m.addEquality(last, 0);
            } else if (Double.isFinite(pv.enduranceEnd())) {
                long end = ms(pv.enduranceEnd()) + 1;
                m.addLessOrEqual(LinearExpr.newBuilder().add(start[i]).add(dur[v][i] + home[v][i]).build(), end).onlyEnforceIf(last);
            }
            for (int j = 0; j < n; j++) {
                if (i == j || nodes.get(i).task() == nodes.get(j).task() || tasks.get(nodes.get(i).task()).kind() == TaskKind.TRACK
                        || travel[v][i][j] >= NO_WAY) {
                    continue;   // one node of a task; nothing after a track; no way between them
                }
                BoolVar arc = m.newBoolVar("arc" + v + "_" + i + "_" + j);
                c.addArc(i + 1, j + 1, arc);
                arcs.put(v + ":" + i + ":" + j, arc);
                m.addGreaterOrEqual(LinearExpr.newBuilder().add(start[j]).addTerm(start[i], -1).build(), dur[v][i] + travel[v][i][j])
                        .onlyEnforceIf(arc);
                moves.addTerm(arc, travel[v][i][j]);
                load[v].addTerm(arc, travel[v][i][j]);
            }
        }

        /** Each task by one vehicle in one direction; its window; the makespan after its end; the objective. */
        void tasksOnce() {
            IntVar makespan = m.newIntVar(0, horizon, "makespan");
            for (int t = 0; t < tasks.size(); t++) {
                LinearExprBuilder once = LinearExpr.newBuilder();
                for (int i : nodesOf.get(t)) {
                    for (int v = 0; v < vehicles.size(); v++) {
                        once.add(visit[v][i]);
                    }
                }
                m.addEquality(once.build(), 1);
                ProblemTask k = tasks.get(t);
                for (int i : nodesOf.get(t)) {
                    BoolVar used = m.newBoolVar("used" + i);
                    LinearExprBuilder byAny = LinearExpr.newBuilder();
                    LinearExprBuilder end = LinearExpr.newBuilder().add(start[i]);
                    for (int v = 0; v < vehicles.size(); v++) {
                        byAny.add(visit[v][i]);
                        end.addTerm(visit[v][i], dur[v][i]);
                    }
                    m.addEquality(byAny.build(), used);
                    m.addGreaterOrEqual(start[i], ms(Math.max(0, k.earliest()))).onlyEnforceIf(used);
                    if (Double.isFinite(k.latest())) {
                        m.addLessOrEqual(end.build(), ms(k.latest()) + 1).onlyEnforceIf(used);
                    }
                    for (int v = 0; v < vehicles.size(); v++) {
                        m.addGreaterOrEqual(LinearExpr.newBuilder().add(makespan).addTerm(start[i], -1).build(), dur[v][i])
                                .onlyEnforceIf(visit[v][i]);
                    }
                }
            }
            for (int v = 0; v < vehicles.size(); v++) {
                // a vehicle's last end is at least when it is free plus everything it flies and does (waits only add):
                // a cut the solver's linear relaxation needs for the makespan's bound
                m.addGreaterOrEqual(LinearExpr.newBuilder().add(makespan).addTerm(load[v].build(), -1).build(),
                        ms(Math.max(0, vehicles.get(v).availableFrom()))).onlyEnforceIf(unusedOf[v].not());
            }
            m.minimize(LinearExpr.newBuilder().add(makespan).add(moves.build()).build());
        }

        /** The task order of each vehicle in a solution. */
        Map<String, List<Sequences.Step>> sequences(CpSolver solver) {
            Map<String, List<Sequences.Step>> seq = new LinkedHashMap<>();
            for (int v = 0; v < vehicles.size(); v++) {
                List<Sequences.Step> steps = new ArrayList<>();
                int at = -1;
                for (int k = 0; k <= n; k++) {
                    int next = -1;
                    for (int j = 0; j < n && next < 0; j++) {
                        BoolVar a = arcs.get(v + ":" + (at < 0 ? "s" : Integer.toString(at)) + ":" + j);
                        if (a != null && solver.booleanValue(a)) {
                            next = j;
                        }
                    }
                    if (next < 0) {
                        break;
                    }
                    steps.add(new Sequences.Step(tasks.get(nodes.get(next).task()).id(), nodes.get(next).reversed()));
                    at = next;
                }
                if (!steps.isEmpty()) {
                    seq.put(vehicles.get(v).id(), steps);
                }
            }
            return seq;
        }
    }

    /**
     * The whole solution {@code h} is, as a hint (every arc, visit and start): where the search
     * begins, so that its first solution is no worse than the embedded planner's.
     */
    private static void hintFrom(CpModel m, Plan h, PlanningProblem p, List<Node> nodes, Map<String, BoolVar> arcs, BoolVar[][] visit,
                                 BoolVar[] unused, IntVar[] start) {
        List<ProblemVehicle> vehicles = p.vehicles();
        java.util.Set<BoolVar> on = new java.util.HashSet<>();
        long[] starts = new long[nodes.size()];
        boolean[][] visits = new boolean[vehicles.size()][nodes.size()];
        for (int v = 0; v < vehicles.size(); v++) {
            int at = -1;
            for (PlanElement.TaskStep s : h.taskSteps(vehicles.get(v).id())) {
                int node = -1;
                for (int i = 0; i < nodes.size() && node < 0; i++) {
                    Node x = nodes.get(i);
                    if (p.tasks().get(x.task()).id().equals(s.taskId()) && x.from().distanceTo(s.from()) < 1e-6) {
                        node = i;
                    }
                }
                BoolVar a = node < 0 ? null : arcs.get(v + ":" + (at < 0 ? "s" : Integer.toString(at)) + ":" + node);
                if (a == null) {
                    return;   // a plan the model cannot express (it should not happen): no hint
                }
                on.add(a);
                visits[v][node] = true;
                starts[node] = (long) Math.floor(s.start() * 1000);
                at = node;
            }
            if (at >= 0) {
                on.add(arcs.get(v + ":" + at + ":e"));
            }
        }
        arcs.values().forEach(a -> m.addHint(a, on.contains(a) ? 1 : 0));
        for (int v = 0; v < vehicles.size(); v++) {
            boolean any = false;
            for (int i = 0; i < nodes.size(); i++) {
                m.addHint(visit[v][i], visits[v][i] ? 1 : 0);
                any |= visits[v][i];
            }
            m.addHint(unused[v], any ? 0 : 1);
        }
        for (int i = 0; i < nodes.size(); i++) {
            m.addHint(start[i], starts[i]);
        }
    }

    /** The time of a move between two places and headings (NaN: any) under the problem's travel model, seconds. */
    private static double move(PlanningProblem p, ProblemVehicle v, boolean turns, Point a, double ha, Point b, double hb) {
        double length = turns ? p.travel().distance(v, a, ha, b, hb) : p.travel().distance(a, b);
        return length / v.vOpt();
    }

    /** A move with no way (no path around the zones): its arc is left out. */
    private static final long NO_WAY = Long.MAX_VALUE / 4;

    /** Seconds as whole milliseconds, rounded down (the model relaxes by at most 1 ms a step); {@link #NO_WAY} for no way. */
    private static long ms(double seconds) {
        return Double.isFinite(seconds) ? (long) Math.floor(seconds * 1000) : NO_WAY;
    }
}
