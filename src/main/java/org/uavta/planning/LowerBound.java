package org.uavta.planning;

import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

import org.uavta.model.Point;

/**
 * A proven lower bound on the thesis' metric (makespan + move time) of every plan that does
 * every task of a problem: how far a plan is from optimal at most, whatever solver made it. The
 * proof is in {@code docs/bounds.md}; in short:
 *
 * <ul>
 *   <li><b>Move time.</b> In a plan every task is entered once, from its vehicle's start or from
 *   the end of the task before it on the same route, and each start or task end leads to at most
 *   one task (a track task to none: it ends its route). Choosing for each task its predecessor
 *   is an assignment; the cheapest assignment, each arc priced at the straight-line length over
 *   the cruise speed of the fastest vehicle that may fly both ends, is at most the plan's move
 *   time (a move is never shorter than the straight line; subtours only make the relaxation
 *   larger). Solved exactly by the Hungarian method.</li>
 *   <li><b>Makespan.</b> At least the latest of the tasks' earliest ends (each task on its best
 *   vehicle: available, flown there straight at cruise speed, not before its delay, done), and
 *   at least the {@code M} at which the vehicles' time after their availability,
 *   {@code sum_v max(0, M - available_v)}, holds all the work: every task's shortest duration
 *   plus the move time bound.</li>
 * </ul>
 *
 * <p>The bound is the sum of the two: the metric is their sum. A second bound shares the work
 * among the vehicles by their speeds: the metres to move (the same assignment, in metres), the
 * metres of the flights and the seconds of visits and tracks are split among the vehicles in a
 * linear program whose cost is the makespan plus each vehicle's metres moved over its speed,
 * with each vehicle's part done between its availability and the makespan; it is at most the
 * metric of any plan (whose own split is one of the program's solutions). The larger of the two
 * is returned. A plan that leaves tasks out is not bounded by it. Only for the thesis' metric.
 *
 * @param makespan the makespan bound, s
 * @param moveTime the move-time bound, s
 */
public record LowerBound(double makespan, double moveTime) {

    /** The bound on the metric. */
    public double value() {
        return makespan + moveTime;
    }

    /** How far {@code metric} may lie above the optimum, as a share of {@code metric}: {@code (metric - bound) / metric}. */
    public double gap(double metric) {
        return metric <= 0 ? 0 : Math.max(0, (metric - value()) / metric);
    }

    /** Whether a plan of this metric is proven optimal: it meets the bound (within 1e-6 relative). */
    public boolean proves(double metric) {
        return metric - value() <= 1e-6 * Math.max(1, Math.abs(metric));
    }

    /** For tables. */
    @Override
    public String toString() {
        return String.format(Locale.ROOT, "%.2f (makespan %.2f + move time %.2f)", value(), makespan, moveTime);
    }

    /**
     * The bound of a problem.
     *
     * @throws IllegalArgumentException if the problem is not judged by the thesis' metric, or has
     *                                  wind (a tailwind beats its straight lines at v_opt: it would be no bound)
     */
    public static LowerBound of(PlanningProblem p) {
        Objects.requireNonNull(p, "p");
        if (p.objective() != Objective.THESIS) {
            throw new IllegalArgumentException("a lower bound of the thesis' metric only, not of " + p.objective().name());
        }
        if (!p.wind().isCalm()) {
            throw new IllegalArgumentException("a lower bound of still air only, not in " + p.wind());
        }
        List<ProblemTask> tasks = p.tasks();
        List<ProblemVehicle> vehicles = p.vehicles();
        int n = tasks.size();
        if (n == 0) {
            return new LowerBound(0, 0);
        }
        double[][] cost = moveSeconds(tasks, vehicles);
        double move = Hungarian.minCost(cost);
        double earliestEnd = 0;
        double work = move;
        double flown = 0;
        double fixedTime = 0;
        for (ProblemTask t : tasks) {
            double end = Double.POSITIVE_INFINITY;
            double shortest = Double.POSITIVE_INFINITY;
            for (ProblemVehicle v : vehicles) {
                if (!t.capable(v)) {
                    continue;
                }
                double reach = Math.max(v.availableFrom() + straight(v.start(), entries(t)) / v.vOpt(), t.earliest());
                end = Math.min(end, reach + t.duration(v));
                shortest = Math.min(shortest, t.duration(v));
            }
            earliestEnd = Math.max(earliestEnd, end);
            work += shortest;
            if (t.kind() == TaskKind.FLIGHT) {
                flown += t.a().distanceTo(t.b());
            } else {
                fixedTime += t.kind() == TaskKind.VISIT ? t.visitDuration() : PlanningProblem.TRACK_DURATION;
            }
        }
        double[] available = vehicles.stream().mapToDouble(ProblemVehicle::availableFrom).sorted().toArray();
        LowerBound simple = new LowerBound(Math.max(earliestEnd, spread(available, work)), move);
        if (!Double.isFinite(simple.value())) {
            return simple;
        }
        double moveMetres = moveMetres(cost, tasks, vehicles);
        LowerBound shared = Sharing.bound(vehicles, moveMetres, flown, fixedTime, earliestEnd);
        return shared.value() > simple.value() ? shared : simple;
    }

    /**
     * The least time to enter each task (rows) from each vehicle's start and each other task's end
     * (columns: the vehicles, then the tasks), straight and at the fastest capable vehicle's v_opt.
     */
    private static double[][] moveSeconds(List<ProblemTask> tasks, List<ProblemVehicle> vehicles) {
        int n = tasks.size();
        int m = vehicles.size();
        // columns: the vehicles' starts, then the tasks' ends; rows: the tasks to enter
        double[][] cost = new double[n][m + n];
        for (int t = 0; t < n; t++) {
            ProblemTask to = tasks.get(t);
            for (int v = 0; v < m; v++) {
                ProblemVehicle pv = vehicles.get(v);
                cost[t][v] = to.capable(pv) ? straight(pv.start(), entries(to)) / pv.vOpt() : Double.POSITIVE_INFINITY;
            }
            for (int u = 0; u < n; u++) {
                ProblemTask from = tasks.get(u);
                double best = Double.POSITIVE_INFINITY;
                if (u != t && from.kind() != TaskKind.TRACK) {
                    double d = straight(exits(from), entries(to));
                    for (ProblemVehicle pv : vehicles) {
                        if (from.capable(pv) && to.capable(pv)) {
                            best = Math.min(best, d / pv.vOpt());
                        }
                    }
                }
                cost[t][m + u] = best;
            }
        }
        return cost;
    }

    /**
     * The metres to move, whoever flies them: the least of the assignment of {@code cost}'s arcs
     * in metres, and of the same arcs as a tree (every task has one parent, a start or a task
     * before it, and no cycle can form); the larger of both bounds.
     */
    private static double moveMetres(double[][] cost, List<ProblemTask> tasks, List<ProblemVehicle> vehicles) {
        int n = tasks.size();
        int m = vehicles.size();
        // the metres to move, whoever flies them: the same assignment in metres
        double[][] metres = new double[n][m + n];
        for (int t = 0; t < n; t++) {
            for (int c = 0; c < m + n; c++) {
                double sec = cost[t][c];
                metres[t][c] = !Double.isFinite(sec) ? sec : c < m ? sec * vehicles.get(c).vOpt()
                        : straight(exits(tasks.get(c - m)), entries(tasks.get(t)));
            }
        }
        // in metres, also as a tree: every task has one parent (a start or a task before it) and no cycle can form
        double[] fromStart = new double[n];
        double[][] between = new double[n][n];
        for (int t = 0; t < n; t++) {
            fromStart[t] = Double.POSITIVE_INFINITY;
            for (int v = 0; v < m; v++) {
                fromStart[t] = Math.min(fromStart[t], metres[t][v]);
            }
            for (int u = 0; u < n; u++) {
                between[u][t] = metres[t][m + u];
            }
        }
        return Math.max(Hungarian.minCost(metres), Arborescence.minCost(fromStart, between));
    }

    /** The least M with {@code sum_v max(0, M - available_v) >= work} ({@code available} sorted). */
    static double spread(double[] available, double work) {
        if (available.length == 0 || !Double.isFinite(work)) {
            return work > 0 ? Double.POSITIVE_INFINITY : 0;
        }
        double sum = 0;
        for (int k = 0; k < available.length; k++) {
            sum += available[k];
            // with the first k+1 vehicles taking work: M = (work + their availability) / (k+1), if it lies before the next one's
            double mk = (work + sum) / (k + 1);
            if (k == available.length - 1 || mk <= available[k + 1]) {
                return Math.max(mk, available[0]);
            }
        }
        throw new AssertionError("unreachable");
    }

    /** Where a task may be entered: its start, or either end of a reversible flight. */
    private static Point[] entries(ProblemTask t) {
        return t.reversible() ? new Point[]{t.a(), t.b()} : new Point[]{t.a()};
    }

    /** Where a task may be left: its end, or either end of a reversible flight. */
    private static Point[] exits(ProblemTask t) {
        return t.reversible() ? new Point[]{t.a(), t.b()} : new Point[]{t.b()};
    }

    private static double straight(Point from, Point[] to) {
        return straight(new Point[]{from}, to);
    }

    private static double straight(Point[] from, Point[] to) {
        double d = Double.POSITIVE_INFINITY;
        for (Point a : from) {
            for (Point b : to) {
                d = Math.min(d, a.distanceTo(b));
            }
        }
        return d;
    }

    /** The linear program that shares the work among the vehicles (commons-math3's simplex solver). */
    static final class Sharing {

        private Sharing() {
        }

        /**
         * The least makespan + move time when {@code moveMetres} (at least) of moves,
         * {@code flightMetres} of flights and {@code fixedSeconds} of visits and tracks are split
         * among the vehicles in any way, each vehicle's part flown at its cruise speed between its
         * availability and the makespan, the makespan at least {@code earliestEnd}. A vehicle that
         * takes no part need not be available before the makespan: one program per number of the
         * earliest vehicles that take part, the least of them.
         */
        static LowerBound bound(List<ProblemVehicle> vehicles, double moveMetres, double flightMetres, double fixedSeconds,
                                double earliestEnd) {
            List<ProblemVehicle> byAvailability = vehicles.stream()
                    .sorted(java.util.Comparator.comparingDouble(ProblemVehicle::availableFrom)).toList();
            LowerBound best = new LowerBound(Double.POSITIVE_INFINITY, 0);
            for (int k = 1; k <= byAvailability.size(); k++) {
                double lo = Math.max(earliestEnd, byAvailability.get(k - 1).availableFrom());
                double hi = k < byAvailability.size() ? byAvailability.get(k).availableFrom() : Double.POSITIVE_INFINITY;
                if (lo > hi) {
                    continue;
                }
                LowerBound b = solve(byAvailability.subList(0, k), moveMetres, flightMetres, fixedSeconds, lo, hi);
                if (b.value() < best.value()) {
                    best = b;
                }
            }
            return best;
        }

        /** Variables: M, then per vehicle its metres moved, metres of flights and seconds of visits. */
        private static LowerBound solve(List<ProblemVehicle> vs, double moveMetres, double flightMetres, double fixedSeconds,
                                        double lo, double hi) {
            int k = vs.size();
            int nv = 1 + 3 * k;
            double[] obj = new double[nv];
            obj[0] = 1;
            for (int v = 0; v < k; v++) {
                obj[1 + 3 * v] = 1 / vs.get(v).vOpt();
            }
            List<org.apache.commons.math3.optim.linear.LinearConstraint> cs = new java.util.ArrayList<>();
            double[] moved = new double[nv];
            double[] flights = new double[nv];
            double[] fixed = new double[nv];
            for (int v = 0; v < k; v++) {
                moved[1 + 3 * v] = 1;
                flights[2 + 3 * v] = 1;
                fixed[3 + 3 * v] = 1;
                double[] busy = new double[nv];
                busy[0] = -1;
                busy[1 + 3 * v] = 1 / vs.get(v).vOpt();
                busy[2 + 3 * v] = 1 / vs.get(v).vOpt();
                busy[3 + 3 * v] = 1;
                cs.add(new org.apache.commons.math3.optim.linear.LinearConstraint(busy,
                        org.apache.commons.math3.optim.linear.Relationship.LEQ, -vs.get(v).availableFrom()));
            }
            cs.add(new org.apache.commons.math3.optim.linear.LinearConstraint(moved,
                    org.apache.commons.math3.optim.linear.Relationship.GEQ, moveMetres));
            cs.add(new org.apache.commons.math3.optim.linear.LinearConstraint(flights,
                    org.apache.commons.math3.optim.linear.Relationship.EQ, flightMetres));
            cs.add(new org.apache.commons.math3.optim.linear.LinearConstraint(fixed,
                    org.apache.commons.math3.optim.linear.Relationship.EQ, fixedSeconds));
            double[] mOnly = new double[nv];
            mOnly[0] = 1;
            cs.add(new org.apache.commons.math3.optim.linear.LinearConstraint(mOnly,
                    org.apache.commons.math3.optim.linear.Relationship.GEQ, lo));
            if (Double.isFinite(hi)) {
                cs.add(new org.apache.commons.math3.optim.linear.LinearConstraint(mOnly,
                        org.apache.commons.math3.optim.linear.Relationship.LEQ, hi));
            }
            try {
                org.apache.commons.math3.optim.PointValuePair p = new org.apache.commons.math3.optim.linear.SimplexSolver(1e-9, 10, 1e-12)
                        .optimize(new org.apache.commons.math3.optim.MaxIter(10_000),
                                new org.apache.commons.math3.optim.linear.LinearObjectiveFunction(obj, 0),
                                new org.apache.commons.math3.optim.linear.LinearConstraintSet(cs),
                                org.apache.commons.math3.optim.nonlinear.scalar.GoalType.MINIMIZE,
                                new org.apache.commons.math3.optim.linear.NonNegativeConstraint(true));
                double mk = p.getPoint()[0];
                // a hair below the program's optimum: the solver's own rounding must not lift the bound above a plan
                double slack = 1e-7 * Math.max(1, p.getValue());
                return new LowerBound(mk - slack, p.getValue() - mk);
            } catch (org.apache.commons.math3.optim.linear.NoFeasibleSolutionException e) {
                return new LowerBound(Double.POSITIVE_INFINITY, 0);
            }
        }
    }

    /** The assignment problem: each row to a column of its own, at the least total cost (rows &le; columns). */
    static final class Hungarian {

        private Hungarian() {
        }

        /**
         * The least cost of giving every row a distinct column ({@code +inf} entries are
         * forbidden; {@code +inf} if no assignment avoids them). Shortest augmenting paths with
         * potentials, O(rows^2 columns).
         */
        static double minCost(double[][] a) {
            int n = a.length;
            int m = a[0].length;
            if (n > m) {
                throw new IllegalArgumentException("rows (" + n + ") > columns (" + m + ")");
            }
            // a forbidden entry costs more than any assignment of allowed ones
            double big = 1;
            for (double[] row : a) {
                for (double x : row) {
                    if (Double.isFinite(x)) {
                        big += Math.abs(x);
                    }
                }
            }
            double forbidden = big * 4;
            double[] u = new double[n + 1];
            double[] v = new double[m + 1];
            int[] rowOf = new int[m + 1];
            int[] way = new int[m + 1];
            for (int i = 1; i <= n; i++) {
                rowOf[0] = i;
                int j0 = 0;
                double[] minv = new double[m + 1];
                Arrays.fill(minv, Double.POSITIVE_INFINITY);
                boolean[] used = new boolean[m + 1];
                do {
                    used[j0] = true;
                    int i0 = rowOf[j0];
                    double delta = Double.POSITIVE_INFINITY;
                    int j1 = 0;
                    for (int j = 1; j <= m; j++) {
                        if (!used[j]) {
                            double c = a[i0 - 1][j - 1];
                            double cur = (Double.isFinite(c) ? c : forbidden) - u[i0] - v[j];
                            if (cur < minv[j]) {
                                minv[j] = cur;
                                way[j] = j0;
                            }
                            if (minv[j] < delta) {
                                delta = minv[j];
                                j1 = j;
                            }
                        }
                    }
                    for (int j = 0; j <= m; j++) {
                        if (used[j]) {
                            u[rowOf[j]] += delta;
                            v[j] -= delta;
                        } else {
                            minv[j] -= delta;
                        }
                    }
                    j0 = j1;
                } while (rowOf[j0] != 0);
                do {
                    int j1 = way[j0];
                    rowOf[j0] = rowOf[j1];
                    j0 = j1;
                } while (j0 != 0);
            }
            double total = 0;
            for (int j = 1; j <= m; j++) {
                if (rowOf[j] != 0) {
                    double c = a[rowOf[j] - 1][j - 1];
                    if (!Double.isFinite(c)) {
                        return Double.POSITIVE_INFINITY;
                    }
                    total += c;
                }
            }
            return total;
        }
    }
}
