package org.uavta.bench;

import java.io.PrintWriter;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.uavta.planning.PlanValidator;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TravelModel;
import org.uavta.planning.lns.NativeBackend;

/**
 * What turn-aware travel costs the embedded planner: each instance solved under straight lines
 * and under turn-aware travel, side by side, with the same iteration budget on one thread, so
 * that both searches do the same work. Printed per instance: the metric under each model, the
 * time to the first plan (of the warm-up run, when the turn-aware lengths are computed for the
 * first time), and the time to the final plan (the search's end), the median of
 * {@link #REPEATS} runs after it, the two models alternating (the time of one search on this
 * machine moves by a third between runs; alternating, both see the same machine). The target
 * is a time to the final plan at most {@link #TARGET} times the straight one's.
 */
public final class TurnsBench {

    /** The instances of the table: the thesis' grids and the generated ones. */
    public static final List<String> INSTANCES = List.of("grid-25", "grid-36", "grid-49", "grid-64", "grid-81", "gen-200-10",
            "gen-500-20", "gen-1000-50");

    /** Iterations per instance: the grids' and gen-200-10's 3000, more for the larger ones (as the docs' determinism checks). */
    static final Map<String, Long> ITERATIONS = Map.of("gen-500-20", 5000L, "gen-1000-50", 20000L);

    /** Timed runs per instance and model, after one warm-up run each; the median counts. */
    static final int REPEATS = 5;

    /** The target: turn-aware time to the final plan over the straight one's. */
    public static final double TARGET = 1.3;

    private TurnsBench() {
    }

    /**
     * Prints the table; false when an instance misses the target or a plan is invalid.
     *
     * @param instances the instances, as loaded (straight-line travel, maybe around zones)
     */
    public static boolean table(List<BenchInstance> instances, long seed, PrintWriter out) {
        out.printf(Locale.ROOT, "turn-aware travel in the embedded planner: same iterations, 1 thread, seed %d; target: time to the"
                + " final plan <= %.1f x straight%n", seed, TARGET);
        out.printf(Locale.ROOT, "| %-11s | %5s | %10s | %10s | %10s | %9s | %9s | %9s | %9s | %6s |%n", "instance", "tasks",
                "iterations", "straight", "turn-aware", "first [s]", "turns [s]", "final [s]", "turns [s]", "ratio");
        out.println("|-------------|-------|------------|------------|------------|-----------|-----------|-----------|-----------|--------|");
        boolean met = true;
        NativeBackend nb = new NativeBackend();
        for (BenchInstance in : instances) {
            long n = ITERATIONS.getOrDefault(in.name(), 3000L);
            SolveLimits limits = SolveLimits.iterations(n, seed);
            PlanningProblem straight = in.problem();
            PlanningProblem turns = straight.toBuilder().travel(TravelModel.TURN_AWARE.avoiding(straight.travel().airspace())).build();
            // a warm-up pair, then REPEATS alternating pairs: the median search time of each model (the plans repeat exactly)
            PlanningOutcome.Solved a = solvedAndValid(nb, straight, limits, out);
            PlanningOutcome.Solved b = solvedAndValid(nb, turns, limits, out);
            if (a == null || b == null) {
                met = false;
                continue;
            }
            // the two models alternate within each repeat: both see the machine as it is then
            double[][] wall = new double[2][REPEATS];
            for (int r = 0; r < REPEATS; r++) {
                wall[0][r] = seconds(nb.solve(straight, limits).elapsed());
                wall[1][r] = seconds(nb.solve(turns, limits).elapsed());
            }
            double finalA = median(wall[0]);
            double finalB = median(wall[1]);
            double ratio = finalB / finalA;
            boolean ok = ratio <= TARGET;
            met &= ok;
            out.printf(Locale.ROOT, "| %-11s | %5d | %10d | %10.2f | %10.2f | %9.3f | %9.3f | %9.3f | %9.3f | %5.2f%s |%n", in.name(),
                    straight.tasks().size(), n, a.plan().thesisMetric(), b.plan().thesisMetric(), seconds(a.firstPlanAfter()),
                    seconds(b.firstPlanAfter()), finalA, finalB, ratio, ok ? " " : "!");
            out.flush();
        }
        out.println(met ? "target met on every instance" : "target missed where marked !");
        return met;
    }

    private static PlanningOutcome.Solved solvedAndValid(NativeBackend nb, PlanningProblem p, SolveLimits limits, PrintWriter out) {
        PlanningOutcome o = nb.solve(p, limits);
        if (!(o instanceof PlanningOutcome.Solved s)) {
            out.println(p.name() + " (" + p.travel() + "): " + o);
            return null;
        }
        var v = PlanValidator.validate(p, s.plan());
        if (!v.isEmpty()) {
            out.println(p.name() + " (" + p.travel() + "): INVALID plan: " + v.get(0));
            return null;
        }
        return s;
    }

    private static double median(double[] v) {
        double[] c = v.clone();
        java.util.Arrays.sort(c);
        return c[c.length / 2];
    }

    private static double seconds(java.time.Duration d) {
        return d.toNanos() / 1e9;
    }
}
