package org.uavta.bench;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.uavta.record.RunRecord;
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

    /**
     * What one solved problem did to the tasks it was to keep ({@link PlanningProblem#keepWith}):
     * how many it planned, how many of those it gave another vehicle, and of those how many it
     * had to: their vehicle is no longer in the problem, or now ends its route with a track
     * (which takes it out of the rest). The rest it moved for the objective.
     */
    record Displaced(int kept, int moved, int gone, int tracking) {

        static final Displaced NONE = new Displaced(0, 0, 0, 0);

        static Displaced of(PlanningProblem p, Plan plan) {
            java.util.Map<String, String> now = new java.util.HashMap<>();
            java.util.Set<String> tracks = new java.util.HashSet<>();
            for (String vehicle : plan.routes().keySet()) {
                for (org.uavta.planning.PlanElement.TaskStep t : plan.taskSteps(vehicle)) {
                    now.put(t.taskId(), vehicle);
                    if (p.task(t.taskId()).map(k -> k.kind() == org.uavta.planning.TaskKind.TRACK).orElse(false)) {
                        tracks.add(vehicle);
                    }
                }
            }
            int kept = 0;
            int moved = 0;
            int gone = 0;
            int tracking = 0;
            for (java.util.Map.Entry<String, String> e : p.keepWith().entrySet()) {
                String v = now.get(e.getKey());
                if (v == null) {
                    continue;
                }
                kept++;
                if (!v.equals(e.getValue())) {
                    moved++;
                    if (p.vehicle(e.getValue()).isEmpty()) {
                        gone++;
                    } else if (tracks.contains(e.getValue())) {
                        tracking++;
                    }
                }
            }
            return new Displaced(kept, moved, gone, tracking);
        }

        Displaced plus(Displaced o) {
            return new Displaced(kept + o.kept, moved + o.moved, gone + o.gone, tracking + o.tracking);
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
        /** The same for the from-scratch search with a third of the iterations: how far the final is from the third anyway. */
        final List<Boolean> scratchInAThird = new ArrayList<>();
        /**
         * With {@code third}: per problem whose from-scratch final plans every task it can, the iterations
         * {@code used} and the from-scratch search each took to a plan within 1 % of that final (stopped
         * there: {@link SolveLimits#withTarget}; 0: the first plan; {@code used}'s is NaN when it never got
         * there), and the iterations of the whole from-scratch planning.
         */
        final List<double[]> toTarget = new ArrayList<>();
        /** What the solved problems did to the tasks they were to keep. */
        Displaced displaced = Displaced.NONE;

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
            if (o instanceof PlanningOutcome.Solved a) {
                synchronized (pairs) {
                    displaced = displaced.plus(Displaced.of(p, a.plan()));
                }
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
                    SolveLimits all = limits.withCancellation(org.uavta.planning.Cancellation.NEVER);
                    SolveLimits less = all.withIterations(Math.max(1, limits.maxIterations() / 3));
                    boolean reached = reaches(used.solve(p, less), b.plan());
                    boolean scratchReached = reaches(scratch.solve(plain, less), b.plan());
                    double[] times = null;
                    if (b.plan().unassigned().stream().noneMatch(u -> u.reason() == org.uavta.planning.Unassigned.Reason.CONFLICT)) {
                        SolveLimits to = all.withTarget(b.plan().thesisMetric() * 1.01);
                        PlanningOutcome w = used.solve(p, to);
                        PlanningOutcome f = scratch.solve(plain, to);
                        times = new double[]{reaches(w, b.plan()) ? iterations(w) : Double.NaN, iterations(f), limits.maxIterations()};
                    }
                    synchronized (pairs) {
                        inAThird.add(reached);
                        scratchInAThird.add(scratchReached);
                        if (times != null) {
                            toTarget.add(times);
                        }
                    }
                }
            }
            return o;
        }

        /** After how many iterations a solved outcome found its best plan. */
        private static double iterations(PlanningOutcome o) {
            return ((PlanningOutcome.Solved) o).bestIteration();
        }

        /** Whether {@code o} plans as many tasks as {@code fin} within 1 % of its metric. */
        private static boolean reaches(PlanningOutcome o, Plan fin) {
            return o instanceof PlanningOutcome.Solved t && t.plan().unassigned().size() <= fin.unassigned().size()
                    && t.plan().thesisMetric() <= fin.thesisMetric() * 1.01;
        }
    }

    /**
     * Prints the table of these variants for a scenario, each flown once per seed {@code seed ..
     * seed + seeds - 1} (each run's plans make its next problems, so runs of one variant differ
     * by more than their search's seed; the rows pool them); true when some variant meets both
     * targets over the pooled runs.
     *
     * @param iterations iteration budget of every planning
     */
    public static boolean table(Scenario s, List<Variant> variants, long iterations, long seed, int seeds, PrintWriter out) {
        return table(s.name(), List.of(s), variants, iterations, seed, seeds, out);
    }

    /**
     * The same over several operations, pooled ({@code title} names them): each variant flies
     * every one with every seed.
     */
    public static boolean table(String title, List<Scenario> operations, List<Variant> variants, long iterations, long seed, int seeds,
                                PrintWriter out) {
        if (seeds < 1) {
            throw new IllegalArgumentException("seeds (" + seeds + ") must be >= 1");
        }
        out.printf(Locale.ROOT, "replanning %s in virtual time, %d iterations per planning, %s; price: thesis metric over the"
                + " from-scratch plan of the same problem%n", title, iterations,
                seeds == 1 ? "seed " + seed : "seeds " + seed + "-" + (seed + seeds - 1) + " pooled");
        out.printf(Locale.ROOT, "| %-18s | %5s | %6s | %7s | %9s | %10s | %10s | %6s | %-6s |%n", "variant", "plans", "common", "moved",
                "shifted", "price mean", "price max", "covers", "target");
        out.printf(Locale.ROOT, "|%s|%s|%s|%s|%s|%s|%s|%s|%s|%n", "-".repeat(20), "-".repeat(7), "-".repeat(8), "-".repeat(9),
                "-".repeat(11), "-".repeat(12), "-".repeat(12), "-".repeat(8), "-".repeat(8));
        boolean met = false;
        List<String> thirds = new ArrayList<>();
        for (Variant v : variants) {
            Tally t = new Tally();
            for (Scenario s : operations) {
                for (long k = seed; k < seed + seeds; k++) {
                    t.add(s, v, iterations, k);
                }
            }
            double churn = t.common == 0 ? 0 : (double) t.moved / t.common;
            double mean = t.priced == 0 ? 0 : t.priceSum / t.priced;
            boolean ok = churn <= TARGET_CHURN && mean <= TARGET_PRICE && !t.worseCoverage;
            met |= ok;
            out.printf(Locale.ROOT, "| %-18s | %5d | %6d | %6.1f%% | %8.1f%% | %9.2f%% | %9.2f%% | %6s | %-6s |%n", v.name(), t.plans, t.common,
                    100.0 * churn, t.common == 0 ? 0 : 100.0 * t.shifted / t.common, 100 * mean, 100 * t.priceMax, "+" + t.coversMore,
                    ok ? "met" : t.worseCoverage ? "leaves" : "");
            if (t.displaced.kept() > 0) {
                Displaced d = t.displaced;
                thirds.add(String.format(Locale.ROOT, "%s: of %d tasks the solved problems were to keep, %d moved: %d because their"
                        + " vehicle was gone, %d because it took a tracking, %d for the objective", v.name(), d.kept(), d.moved(), d.gone(),
                        d.tracking(), d.moved() - d.gone() - d.tracking()));
            }
            if (t.thirds > 0) {
                thirds.add(String.format(Locale.ROOT, "%s with a third of the iterations: within 1 %% of the from-scratch final on %d of %d"
                        + " problems (target: all; from scratch with a third: %d)", v.name(), t.reached, t.thirds, t.scratchReached));
                thirds.add(timeToTarget(v.name(), t.toTarget));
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

    /**
     * The line on the time, in iterations (the same work each on a problem), to within 1 % of the
     * from-scratch final: on how many problems the variant got there within a third of the
     * from-scratch planning's iterations, on how many both searches had it with their first plan,
     * and the median over the others of the variant's iterations over the from-scratch search's.
     */
    static String timeToTarget(String name, List<double[]> times) {
        int never = 0;
        int atOnce = 0;
        List<Double> ratios = new ArrayList<>();
        int inAThird = 0;
        for (double[] t : times) {
            if (Double.isNaN(t[0])) {
                never++;
                continue;
            }
            if (t[0] <= t[2] / 3) {
                inAThird++;
            }
            if (t[1] == 0 && t[0] == 0) {
                atOnce++;
            } else {
                ratios.add(t[1] > 0 ? t[0] / t[1] : Double.POSITIVE_INFINITY);
            }
        }
        java.util.Collections.sort(ratios);
        String median = ratios.isEmpty() ? "-" : String.format(Locale.ROOT, "%.2f", ratios.size() % 2 == 1 ? ratios.get(ratios.size() / 2)
                : (ratios.get(ratios.size() / 2 - 1) + ratios.get(ratios.size() / 2)) / 2);
        return String.format(Locale.ROOT, "%s, iterations to within 1 %% of the from-scratch final (%d problems): within a third of"
                + " the from-scratch planning's on %d, never within the budget on %d; both with their first plan on %d; on the others,"
                + " median over the from-scratch search's own %s", name, times.size(), inAThird, never, atOnce, median);
    }

    /** What the runs of one variant add up to. */
    private static final class Tally {
        int plans;
        int common;
        int moved;
        int shifted;
        double priceSum;
        double priceMax;
        int priced;
        int coversMore;
        boolean worseCoverage;
        Displaced displaced = Displaced.NONE;
        int thirds;
        long reached;
        long scratchReached;
        final List<double[]> toTarget = new ArrayList<>();

        /** Flies the scenario once with this variant and seed and adds what it measured. */
        void add(Scenario s, Variant v, long iterations, long seed) {
            NativeBackend used = new NativeBackend(v.warmStart() ? NativeOptions.DEFAULT : NativeOptions.FROM_SCRATCH, System::nanoTime);
            // warm start alone (the same objective as from scratch): also with a third of the iterations
            Paired paired = new Paired(used, new NativeBackend(NativeOptions.FROM_SCRATCH, System::nanoTime), v.warmStart() && !v.stability().any());
            RunResult r = ScenarioRuns.of(s).seed(seed).iterations(iterations).backend(paired).stability(v.stability()).run();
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
            for (double[] p : paired.pairs) {
                worseCoverage |= p[2] > p[3];
                if (p[2] < p[3]) {
                    coversMore++;
                } else if (p[1] > 0 && p[2] == p[3]) {
                    double price = p[0] / p[1] - 1;
                    priceSum += price;
                    priceMax = Math.max(priceMax, price);
                    priced++;
                }
            }
            displaced = displaced.plus(paired.displaced);
            thirds += paired.inAThird.size();
            reached += paired.inAThird.stream().filter(b -> b).count();
            scratchReached += paired.scratchInAThird.stream().filter(b -> b).count();
            toTarget.addAll(paired.toTarget);
        }
    }
}
