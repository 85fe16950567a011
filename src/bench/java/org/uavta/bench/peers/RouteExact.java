package org.uavta.bench.peers;

import java.time.Duration;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.PriorityQueue;
import java.util.Set;

import com.google.ortools.Loader;
import org.uavta.bench.ExactSolver;
import org.uavta.planning.Objective;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.PlanValidator;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.Sequences;

/**
 * Branch-and-price over routes: the thesis' metric (makespan + move time) as a set partitioning
 * over each vehicle's routes, whose linear relaxation knows that a route is a path (the circuit
 * model's does not), priced exactly by the subset tables of {@link SubsetRoutes}.
 *
 * <p>The master: minimise {@code M + sum_r move_r x_r} with every task in one chosen route, at
 * most one route per vehicle, and {@code M >= sum_{r of v} end_r x_r} for each vehicle (its one
 * route's end: when it is free, plus its moves and tasks). A route's reduced cost is
 * {@code (1 + mu_v) move_r + mu_v (free_v + work_r) - pi(S_r) - sigma_v}, found by scanning every
 * subset the node allows; its least value gives a Lagrangian bound at every pricing, so a node
 * can be closed before its relaxation converges. Branching fixes a task on or off a vehicle, the
 * fractional assignment nearest one half first; nodes are taken best bound first. The linear
 * programs are OR-Tools' GLOP. Start: the hint's routes (its metric the incumbent) and every
 * single-task route.
 *
 * <p>It is exact where the tables are ({@link SubsetRoutes#unsupported}): no time windows that
 * could bind, still air, no turns. Endurance and homes are left out of the routes: a relaxation,
 * so the bound stands; an optimum that breaks them is not a plan (every plan is validated) and
 * its value is kept as a bound only. Values are proven to within {@code 1e-5} relative (the
 * tables are floats).
 */
public final class RouteExact implements ExactSolver {

    /** Relative tolerance of the proofs. */
    static final double TOLERANCE = 1e-5;

    /** A vehicle's route through a set of tasks: its move time and the end of its last task, seconds. */
    record Column(int vehicle, int set, double move, double end) {
        long key() {
            return ((long) vehicle << 32) | (set & 0xFFFFFFFFL);
        }
    }

    /** A node of the search: tasks each vehicle must and must not do, and the bound it inherits. */
    record Node(int[] required, int[] forbidden, double bound) {
    }

    /** For the service loader. */
    public RouteExact() {
    }

    @Override
    public String name() {
        return "routes";
    }

    @Override
    public Optional<String> unsupported(PlanningProblem p) {
        if (p.objective() != Objective.THESIS) {
            return Optional.of("the objective " + p.objective().name());
        }
        Runtime rt = Runtime.getRuntime();
        long heap = rt.maxMemory() - (rt.totalMemory() - rt.freeMemory()) - (256L << 20);
        return SubsetRoutes.unsupported(p, heap);
    }

    @Override
    public Result solve(PlanningProblem p, Optional<Plan> hint, Duration budget, int threads) {
        Optional<String> no = unsupported(p);
        if (no.isPresent()) {
            throw new IllegalArgumentException("the route model does not take this problem: " + no.get());
        }
        long t0 = System.nanoTime();
        long deadline = t0 + budget.toNanos();
        try (Workers workers = new Workers(threads)) {
            Optional<SubsetRoutes> tables = SubsetRoutes.of(p, deadline, workers);
            if (tables.isEmpty()) {
                return new Result("UNKNOWN", hint, Double.NEGATIVE_INFINITY, (System.nanoTime() - t0) / 1e9);
            }
            Loader.loadNativeLibraries();
            Search s = new Search(p, tables.get(), deadline, workers);
            hint.ifPresent(s::start);
            s.run();
            return s.result((System.nanoTime() - t0) / 1e9);
        }
    }

    /** The branch-and-price search over one problem's tables. */
    static final class Search {
        final PlanningProblem p;
        final SubsetRoutes r;
        final long deadline;
        final List<Column> pool = new ArrayList<>();
        final Set<Long> pooled = new HashSet<>();
        final PriorityQueue<Node> open = new PriorityQueue<>((a, b) -> Double.compare(a.bound(), b.bound()));
        final int[] capable;
        double upper = Double.POSITIVE_INFINITY;
        Optional<Plan> best = Optional.empty();
        /** The least bound of a node closed because its relaxed optimum broke a rule the routes leave out. */
        double relaxedOnly = Double.POSITIVE_INFINITY;
        /** The bound of a node the deadline interrupted. */
        double interrupted = Double.POSITIVE_INFINITY;
        final Workers workers;

        Search(PlanningProblem p, SubsetRoutes r, long deadline, Workers workers) {
            this.p = p;
            this.r = r;
            this.deadline = deadline;
            this.workers = workers;
            capable = new int[r.nv];
            for (int v = 0; v < r.nv; v++) {
                for (int t = 0; t < r.n; t++) {
                    if (r.can[v][t]) {
                        capable[v] |= 1 << t;
                        add(v, 1 << t);
                    }
                }
            }
            open.add(new Node(new int[r.nv], new int[r.nv], Double.NEGATIVE_INFINITY));
        }

        /** The hint's routes as columns, its metric the incumbent if it is a valid plan of every task. */
        void start(Plan h) {
            for (int v = 0; v < r.nv; v++) {
                int set = 0;
                for (PlanElement.TaskStep st : h.taskSteps(r.vehicles.get(v).id())) {
                    set |= 1 << index(st.taskId());
                }
                if (set != 0) {
                    add(v, set);
                }
            }
            if (h.unassigned().isEmpty() && PlanValidator.validate(p, h).isEmpty()) {
                upper = h.thesisMetric();
                best = Optional.of(h);
            }
        }

        private int index(String task) {
            for (int t = 0; t < r.n; t++) {
                if (r.tasks.get(t).id().equals(task)) {
                    return t;
                }
            }
            throw new IllegalArgumentException("the hint has a task the problem has not: " + task);
        }

        Column column(int v, int set) {
            double work = 0;
            for (int s = set; s != 0; s &= s - 1) {
                work += r.duration[v][Integer.numberOfTrailingZeros(s)];
            }
            double move = r.metres(v, set) / r.speed[v];
            return new Column(v, set, move, r.free[v] + move + work);
        }

        private void add(int v, int set) {
            Column c = column(v, set);
            if (Double.isFinite(c.move()) && pooled.add(c.key())) {
                pool.add(c);
            }
        }

        double tolerance() {
            return TOLERANCE * Math.max(1, Double.isFinite(upper) ? upper : 1);
        }

        void run() {
            while (!open.isEmpty() && System.nanoTime() < deadline) {
                Node node = open.poll();
                if (node.bound() >= upper - tolerance()) {
                    continue;
                }
                new NodeLp(this, node).solve();
            }
        }

        /** The plan of one route per vehicle, if valid and better than the incumbent; else the node's value is a bound only. */
        void integral(Map<Integer, Integer> routes, double value) {
            Map<String, List<Sequences.Step>> seq = new LinkedHashMap<>();
            routes.forEach((v, set) -> seq.put(r.vehicles.get(v).id(), r.order(v, set)));
            Plan plan = Sequences.toPlan(p, seq, List.of());
            if (!PlanValidator.validate(p, plan).isEmpty()) {
                relaxedOnly = Math.min(relaxedOnly, value);
            } else if (plan.thesisMetric() < upper) {
                upper = plan.thesisMetric();
                best = Optional.of(plan);
            }
        }

        Result result(double seconds) {
            double bound = Math.min(upper, Math.min(relaxedOnly, interrupted));
            for (Node n : open) {
                bound = Math.min(bound, n.bound());
            }
            bound -= tolerance();
            boolean done = open.isEmpty() && !Double.isFinite(interrupted);
            String status = best.isEmpty() ? (done && !Double.isFinite(relaxedOnly) ? "INFEASIBLE" : "UNKNOWN")
                    : done && upper <= bound + 2 * tolerance() ? "OPTIMAL" : "FEASIBLE";
            return new Result(status, best, bound, seconds);
        }
    }
}
