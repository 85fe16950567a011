package org.uavta.bench;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.uavta.control.RunRecord;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanningBackend;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.Stability;
import org.uavta.planning.lns.NativeBackend;
import org.uavta.planning.lns.NativeOptions;
import org.uavta.report.Churn;
import org.uavta.scenario.Scenario;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/**
 * Replanning that keeps what works, measured: a scenario flown in virtual time with each way of
 * replanning (from scratch, warm start, a stability weight, both), the churn between consecutive
 * applied plans, and the price in the thesis' metric. The price is measured on the same
 * problems: every problem the run solves is solved a second time from scratch without the
 * stability term, with the same iteration budget, and the two plans' thesis metrics compared.
 */
public final class ReplanBench {

    /** The targets: churn at most this share of the tasks two consecutive plans hold, at most this metric price. */
    public static final double TARGET_CHURN = 0.05;
    public static final double TARGET_PRICE = 0.01;

    /**
     * One way of replanning.
     *
     * @param name      for the table
     * @param warmStart the embedded planner starts from the plan being flown
     * @param stability what the replanning keeps of the plan being flown
     */
    public record Variant(String name, boolean warmStart, Stability stability) {

        /** A variant that charges {@code weight} s per task moved within {@code horizon} s. */
        public Variant(String name, boolean warmStart, double weight, double horizon) {
            this(name, warmStart, Stability.moves(weight, horizon));
        }
    }

    /** The variants of the table. */
    public static final List<Variant> VARIANTS = List.of(new Variant("from scratch", false, 0, 60), new Variant("warm start", true, 0, 60),
            new Variant("warm + 1 / 900 s", true, 1, 900), new Variant("warm + 2 / 900 s", true, 2, 900),
            new Variant("warm + 5 / 900 s", true, 5, 900),
            new Variant("warm + 1 + 0.5 %", true, Stability.moves(1, 900).withPrice(0.005)),
            new Variant("warm + 1 + shift 1", true, Stability.moves(1, 900).withShift(1, Stability.SHIFT_AFTER_S)));

    /** The variants of the 50-UAV table: the ones that bear on the targets. */
    public static final List<Variant> LARGE = List.of(VARIANTS.get(0), VARIANTS.get(1), VARIANTS.get(2), VARIANTS.get(3));

    private ReplanBench() {
    }

    /** operation-16 three times side by side, 2 100 m apart, with two more fast UAVs: 50 in all. */
    public static Scenario operation50(Scenario operation16) {
        return TiledOperation.of(operation16, "operation-50", 3, 2100, 50);
    }

    /** A backend that solves each problem as told and, aside, from scratch without the stability term, keeping both metrics. */
    static final class Paired implements PlanningBackend {
        final PlanningBackend used;
        final PlanningBackend scratch;
        final boolean third;
        final List<double[]> pairs = new ArrayList<>();
        /** With {@code third}: per problem, whether {@code used} with a third of the iterations came within 1 % of the from-scratch final. */
        final List<Boolean> inAThird = new ArrayList<>();

        Paired(PlanningBackend used, PlanningBackend scratch) {
            this(used, scratch, false);
        }

        Paired(PlanningBackend used, PlanningBackend scratch, boolean third) {
            this.used = used;
            this.scratch = scratch;
            this.third = third;
        }

        @Override
        public String name() {
            return used.name();
        }

        @Override
        public PlanningOutcome solve(PlanningProblem p, SolveLimits limits) {
            PlanningOutcome o = used.solve(p, limits);
            if (limits.cancellation().isCancelled()) {
                // superseded: its search was cut short, nothing to compare
                return o;
            }
            PlanningProblem plain = p.toBuilder().stability(Stability.NONE, java.util.Map.of(), java.util.Map.of())
                    .initialRoutes(java.util.Map.of()).build();
            PlanningOutcome s = scratch.solve(plain, limits.withCancellation(org.uavta.planning.Cancellation.NEVER));
            if (o instanceof PlanningOutcome.Solved a && s instanceof PlanningOutcome.Solved b && !p.tasks().isEmpty()
                    && !limits.cancellation().isCancelled()) {
                synchronized (pairs) {
                    pairs.add(new double[]{a.plan().thesisMetric(), b.plan().thesisMetric(), a.plan().unassigned().size(),
                            b.plan().unassigned().size()});
                }
                if (third && limits.maxIterations() < Long.MAX_VALUE) {
                    // the same search with a third of the iterations: does it reach the from-scratch final (within 1 %)?
                    SolveLimits less = new SolveLimits(limits.wallClock(), Math.max(1, limits.maxIterations() / 3), limits.stallIterations(),
                            limits.seed(), limits.threads());
                    PlanningOutcome c = used.solve(p, less);
                    boolean reached = c instanceof PlanningOutcome.Solved t && t.plan().unassigned().size() <= b.plan().unassigned().size()
                            && t.plan().thesisMetric() <= b.plan().thesisMetric() * 1.01;
                    synchronized (pairs) {
                        inAThird.add(reached);
                    }
                }
            }
            return o;
        }
    }

    /**
     * Prints the table for a scenario; true when some variant meets both targets.
     *
     * @param iterations iteration budget of every planning
     */
    public static boolean table(Scenario s, long iterations, long seed, PrintWriter out) {
        return table(s, VARIANTS, iterations, seed, out);
    }

    /**
     * Prints the table of these variants for a scenario; true when some variant meets both targets.
     *
     * @param iterations iteration budget of every planning
     */
    public static boolean table(Scenario s, List<Variant> variants, long iterations, long seed, PrintWriter out) {
        out.printf(Locale.ROOT, "replanning %s in virtual time, %d iterations per planning, seed %d; price: thesis metric over the"
                + " from-scratch plan of the same problem%n", s.name(), iterations, seed);
        out.printf(Locale.ROOT, "| %-18s | %5s | %6s | %7s | %9s | %10s | %10s | %6s | %-6s |%n", "variant", "plans", "common", "moved",
                "shifted", "price mean", "price max", "covers", "target");
        out.printf(Locale.ROOT, "|%s|%s|%s|%s|%s|%s|%s|%s|%s|%n", "-".repeat(20), "-".repeat(7), "-".repeat(8), "-".repeat(9),
                "-".repeat(11), "-".repeat(12), "-".repeat(12), "-".repeat(8), "-".repeat(8));
        boolean met = false;
        List<String> thirds = new ArrayList<>();
        for (Variant v : variants) {
            NativeBackend used = new NativeBackend(NativeOptions.DEFAULT.toBuilder().warmStart(v.warmStart()).build(), System::nanoTime);
            // warm start alone (the same objective as from scratch): also with a third of the iterations
            Paired paired = new Paired(used, new NativeBackend(), v.warmStart() && !v.stability().any());
            RunResult r = ScenarioRuns.of(s).seed(seed).iterations(iterations).backend(paired).stability(v.stability()).run();
            int common = 0;
            int moved = 0;
            int shifted = 0;
            int plans = 0;
            Plan before = null;
            for (RunRecord.Replanning rp : r.record().replannings()) {
                if (!rp.applied() || rp.plan().isEmpty()) {
                    continue;
                }
                plans++;
                if (before != null) {
                    Churn c = Churn.between(before, rp.plan().get());
                    common += c.common();
                    moved += c.moved();
                    shifted += c.shifted();
                }
                before = rp.plan().get();
            }
            // the price compares plans of the same tasks only: a plan that leaves fewer out plans more and
            // costs more for it (the search ranks it better whatever its metric); one that leaves more out
            // fails the variant
            double sum = 0;
            double max = 0;
            int n = 0;
            int coversMore = 0;
            boolean worseCoverage = false;
            for (double[] p : paired.pairs) {
                worseCoverage |= p[2] > p[3];
                if (p[2] < p[3]) {
                    coversMore++;
                } else if (p[1] > 0 && p[2] == p[3]) {
                    double price = p[0] / p[1] - 1;
                    sum += price;
                    max = Math.max(max, price);
                    n++;
                }
            }
            double churn = common == 0 ? 0 : (double) moved / common;
            double mean = n == 0 ? 0 : sum / n;
            boolean ok = churn <= TARGET_CHURN && mean <= TARGET_PRICE && !worseCoverage;
            met |= ok;
            out.printf(Locale.ROOT, "| %-18s | %5d | %6d | %6.1f%% | %8.1f%% | %9.2f%% | %9.2f%% | %6s | %-6s |%n", v.name(), plans, common,
                    100.0 * churn, common == 0 ? 0 : 100.0 * shifted / common, 100 * mean, 100 * max, "+" + coversMore,
                    ok ? "met" : worseCoverage ? "leaves" : "");
            if (!paired.inAThird.isEmpty()) {
                long reached = paired.inAThird.stream().filter(b -> b).count();
                thirds.add(String.format(Locale.ROOT, "%s with a third of the iterations: within 1 %% of the from-scratch final on %d of %d"
                        + " problems (target: all)", v.name(), reached, paired.inAThird.size()));
            }
            out.flush();
        }
        out.printf(Locale.ROOT, "target: moved <= %.0f %% of the tasks two consecutive plans hold, mean price <= %.0f %%,"
                + " no problem with more tasks left out than from scratch%n", 100 * TARGET_CHURN, 100 * TARGET_PRICE);
        out.println("covers: problems whose plan leaves fewer tasks out than from scratch (their price is not compared:"
                + " they plan more)");
        thirds.forEach(out::println);
        return met;
    }
}
