package org.uavta.bench.peers;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import com.google.ortools.linearsolver.MPConstraint;
import com.google.ortools.linearsolver.MPObjective;
import com.google.ortools.linearsolver.MPSolver;
import com.google.ortools.linearsolver.MPVariable;

/**
 * The restricted master of one node of {@link RouteExact}'s search, solved by column generation:
 * GLOP's duals price every subset the node allows ({@link #price}); columns with negative
 * reduced cost join the pool and the master until none is left, the Lagrangian bound closes the
 * node, or the deadline passes. Then the node is integral (an incumbent, or a bound only), or it
 * branches on the vehicle and task whose assignment is nearest one half.
 */
final class NodeLp {

    /** The cost of leaving a task uncovered: far above any plan's metric, so only an infeasible node pays it. */
    private static final double ARTIFICIAL = 1e6;
    /** Columns kept per vehicle and pricing. */
    private static final int COLUMNS = 12;

    private final RouteExact.Search s;
    private final SubsetRoutes r;
    private final RouteExact.Node node;
    private final MPSolver lp = MPSolver.createSolver("GLOP");
    private final MPConstraint[] cover;
    private final MPConstraint[] convexity;
    private final MPConstraint[] span;
    private final MPVariable[] artificial;
    private final List<RouteExact.Column> columns = new ArrayList<>();
    private final List<MPVariable> vars = new ArrayList<>();
    private final java.util.Set<Long> inLp = new java.util.HashSet<>();
    private double bound;

    NodeLp(RouteExact.Search s, RouteExact.Node node) {
        this.s = s;
        this.r = s.r;
        this.node = node;
        this.bound = node.bound();
        MPObjective obj = lp.objective();
        obj.setMinimization();
        MPVariable makespan = lp.makeNumVar(0, Double.POSITIVE_INFINITY, "M");
        obj.setCoefficient(makespan, 1);
        cover = new MPConstraint[r.n];
        artificial = new MPVariable[r.n];
        for (int t = 0; t < r.n; t++) {
            cover[t] = lp.makeConstraint(1, 1, "cover" + t);
            artificial[t] = lp.makeNumVar(0, 1, "a" + t);
            obj.setCoefficient(artificial[t], ARTIFICIAL);
            cover[t].setCoefficient(artificial[t], 1);
        }
        convexity = new MPConstraint[r.nv];
        span = new MPConstraint[r.nv];
        for (int v = 0; v < r.nv; v++) {
            convexity[v] = lp.makeConstraint(Double.NEGATIVE_INFINITY, 1, "one" + v);
            span[v] = lp.makeConstraint(0, Double.POSITIVE_INFINITY, "span" + v);
            span[v].setCoefficient(makespan, 1);
        }
        for (RouteExact.Column c : s.pool) {
            if (allows(c.vehicle(), c.set())) {
                enter(c);
            }
        }
    }

    private boolean allows(int v, int set) {
        return (set & node.forbidden()[v]) == 0 && (set & node.required()[v]) == node.required()[v];
    }

    private void enter(RouteExact.Column c) {
        MPVariable x = lp.makeNumVar(0, Double.POSITIVE_INFINITY, "x" + columns.size());
        lp.objective().setCoefficient(x, c.move());
        for (int t = c.set(); t != 0; t &= t - 1) {
            cover[Integer.numberOfTrailingZeros(t)].setCoefficient(x, 1);
        }
        convexity[c.vehicle()].setCoefficient(x, 1);
        span[c.vehicle()].setCoefficient(x, -c.end());
        columns.add(c);
        vars.add(x);
        inLp.add(c.key());
    }

    /** Column generation, then the node's verdict: closed, integral, or two children. */
    void solve() {
        try {
            generate();
        } finally {
            lp.delete();
        }
    }

    private void generate() {
        double tol = s.tolerance();
        while (true) {
            if (System.nanoTime() > s.deadline) {
                s.interrupted = Math.min(s.interrupted, bound);
                return;
            }
            MPSolver.ResultStatus status = lp.solve();
            if (status != MPSolver.ResultStatus.OPTIMAL) {
                lp.reset();   // GLOP's numerics (seen: ABNORMAL after many columns): once more from scratch
                status = lp.solve();
            }
            if (status != MPSolver.ResultStatus.OPTIMAL) {
                s.interrupted = Math.min(s.interrupted, bound);   // the node stays open: its inherited bound counts
                return;
            }
            double z = lp.objective().value();
            List<RouteExact.Column> priced = new ArrayList<>();
            double lagrange = price(priced, 1e-6 * Math.max(1, Math.abs(z)));
            bound = Math.max(bound, lagrange);
            if (bound >= s.upper - tol) {
                return;
            }
            // converged: no route prices below -1e-6 of the master's value (the bound is the Lagrangian one, not z)
            priced.removeIf(c -> inLp.contains(c.key()));
            if (priced.isEmpty()) {
                break;
            }
            for (RouteExact.Column c : priced) {
                if (s.pooled.add(c.key())) {
                    s.pool.add(c);
                }
                enter(c);
            }
        }
        if (bound >= s.upper - tol) {
            return;
        }
        verdict(bound);
    }

    /**
     * The columns of negative reduced cost (the most negative few per vehicle) into {@code out};
     * returns the Lagrangian bound of the node under these duals ({@code -inf} if they are not usable).
     */
    private double price(List<RouteExact.Column> out, double epsilon) {
        double[] pi = new double[r.n];
        double bound = 0;
        for (int t = 0; t < r.n; t++) {
            pi[t] = cover[t].dualValue();
            bound += pi[t] + Math.min(0, ARTIFICIAL - pi[t]);
        }
        double mus = 0;
        for (int v = 0; v < r.nv; v++) {
            double mu = Math.max(0, span[v].dualValue());
            double sigma = Math.min(0, convexity[v].dualValue());
            mus += mu;
            double least = scan(v, pi, mu, sigma, epsilon, out);
            bound += Math.min(0, least + sigma);
        }
        return mus <= 1 + 1e-9 ? bound : Double.NEGATIVE_INFINITY;
    }

    /**
     * Every subset vehicle {@code v} may take at this node, in Gray-code order (one task in or out
     * a step), split among the search's threads; adds the most negative few to {@code out} and
     * returns the least reduced cost.
     */
    private double scan(int v, double[] pi, double mu, double sigma, double epsilon, List<RouteExact.Column> out) {
        int required = node.required()[v];
        int allowed = s.capable[v] & ~node.forbidden()[v];
        if ((required & ~allowed) != 0) {
            return Double.POSITIVE_INFINITY;
        }
        int free = allowed & ~required;
        int[] bits = new int[Integer.bitCount(free)];
        for (int f = free, i = 0; f != 0; f &= f - 1) {
            bits[i++] = Integer.numberOfTrailingZeros(f);
        }
        double[] prize = new double[r.n];
        for (int t = 0; t < r.n; t++) {
            prize[t] = pi[t] - mu * r.duration[v][t];
        }
        Pricing pricing = new Pricing(r.metres[v], bits, prize, required, (1 + mu) / r.speed[v], mu * r.free[v] - sigma, -epsilon);
        long steps = 1L << bits.length;
        int parts = steps < 1 << 16 ? 1 : s.workers.threads;
        List<java.util.concurrent.Callable<Pricing.Part>> ranges = new ArrayList<>();
        for (int i = 0; i < parts; i++) {
            long from = steps * i / parts;
            long to = steps * (i + 1) / parts;
            ranges.add(() -> pricing.range(from, to));
        }
        double least = Double.POSITIVE_INFINITY;
        int[] keep = new int[COLUMNS];
        double[] keepRc = new double[COLUMNS];
        int kept = 0;
        for (Pricing.Part part : s.workers.all(ranges)) {
            least = Math.min(least, part.least());
            for (int i = 0; i < part.kept(); i++) {
                kept = keepBest(keep, keepRc, kept, part.sets()[i], part.costs()[i]);
            }
        }
        for (int i = 0; i < kept; i++) {
            out.add(s.column(v, keep[i]));
        }
        return least;
    }

    /** One vehicle's reduced costs over the subsets of its free tasks, with its required ones. */
    private record Pricing(float[] metres, int[] bits, double[] prize, int required, double perMetre, double fixed, double below) {

        /** The least reduced cost of a range of the Gray-code order, and its most negative few. */
        record Part(double least, int[] sets, double[] costs, int kept) {
        }

        Part range(long from, long to) {
            long gray = from ^ (from >>> 1);
            int set = required;
            for (int i = 0; i < bits.length; i++) {
                if ((gray & (1L << i)) != 0) {
                    set |= 1 << bits[i];
                }
            }
            double gain = 0;
            for (int s2 = set; s2 != 0; s2 &= s2 - 1) {
                gain += prize[Integer.numberOfTrailingZeros(s2)];
            }
            int[] keep = new int[COLUMNS];
            double[] keepRc = new double[COLUMNS];
            int kept = 0;
            double least = Double.POSITIVE_INFINITY;
            for (long g = from; g < to; g++) {
                if (g > from) {
                    int t = bits[Long.numberOfTrailingZeros(g)];
                    set ^= 1 << t;
                    gain += (set & (1 << t)) != 0 ? prize[t] : -prize[t];
                }
                if (set == 0) {
                    continue;
                }
                double rc = perMetre * metres[set] + fixed - gain;
                if (rc < least) {
                    least = rc;
                }
                if (rc < below) {
                    kept = keepBest(keep, keepRc, kept, set, rc);
                }
            }
            return new Part(least, keep, keepRc, kept);
        }
    }

    /** Keeps the {@link #COLUMNS} most negative sets seen. */
    private static int keepBest(int[] keep, double[] rc, int kept, int set, double value) {
        if (kept < keep.length) {
            keep[kept] = set;
            rc[kept] = value;
            return kept + 1;
        }
        int worst = 0;
        for (int i = 1; i < kept; i++) {
            if (rc[i] > rc[worst]) {
                worst = i;
            }
        }
        if (value < rc[worst]) {
            keep[worst] = set;
            rc[worst] = value;
        }
        return kept;
    }

    /** An integral solution becomes a plan; a fractional one branches on the assignment nearest one half. */
    private void verdict(double value) {
        double[][] share = new double[r.nv][r.n];
        Map<Integer, Integer> routes = new LinkedHashMap<>();
        boolean integral = true;
        boolean uncovered = false;
        for (int t = 0; t < r.n; t++) {
            uncovered |= artificial[t].solutionValue() > 1e-6;
        }
        for (int i = 0; i < columns.size(); i++) {
            double x = vars.get(i).solutionValue();
            RouteExact.Column c = columns.get(i);
            if (x > 1e-6 && x < 1 - 1e-6) {
                integral = false;
            }
            if (x > 0.5) {
                routes.put(c.vehicle(), c.set());
            }
            for (int t = c.set(); t != 0; t &= t - 1) {
                share[c.vehicle()][Integer.numberOfTrailingZeros(t)] += x;
            }
        }
        if (integral && !uncovered) {
            s.integral(routes, value);
            return;
        }
        int bv = -1;
        int bt = -1;
        double nearest = 0;
        for (int v = 0; v < r.nv; v++) {
            for (int t = 0; t < r.n; t++) {
                double f = Math.min(share[v][t], 1 - share[v][t]);
                if (f > nearest + 1e-9) {
                    nearest = f;
                    bv = v;
                    bt = t;
                }
            }
        }
        if (bv < 0) {
            if (!uncovered) {
                s.integral(routes, value);   // fractional only among equal routes: any one of them
            }
            return;   // else no route of the node covers some task: no plan
        }
        branch(bv, bt, value);
    }

    private void branch(int v, int t, double value) {
        int[] req = node.required().clone();
        int[] forb = node.forbidden().clone();
        req[v] |= 1 << t;
        for (int w = 0; w < r.nv; w++) {
            if (w != v) {
                forb[w] |= 1 << t;
            }
        }
        s.open.add(new RouteExact.Node(req, forb, value));
        int[] forb2 = node.forbidden().clone();
        forb2[v] |= 1 << t;
        s.open.add(new RouteExact.Node(node.required().clone(), forb2, value));
    }
}
