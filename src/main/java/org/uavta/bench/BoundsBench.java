package org.uavta.bench;

import java.io.PrintWriter;
import java.util.List;
import java.util.Locale;

import org.uavta.planning.LowerBound;
import org.uavta.planning.PlanValidator;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.lns.NativeBackend;

/**
 * How far from optimal: per instance, the best metric known (the best any solver found, or the
 * embedded planner's of this run if lower), the proven lower bound ({@link LowerBound}) with its
 * two parts, the gap between them, and whether the best is proven optimal.
 */
public final class BoundsBench {

    /** The instances the table is about: the grids and the thesis' scenarios. */
    public static final List<String> INSTANCES = List.of("grid-25", "grid-36", "grid-49", "grid-64", "grid-81", "mapping", "patrol", "replan");

    private BoundsBench() {
    }

    /**
     * Prints the table; the embedded planner runs each instance with {@code limits}, every plan validated.
     *
     * @return false if a plan broke a rule or the bound exceeded a valid plan's metric (the bound would be wrong)
     */
    public static boolean table(List<BenchInstance> instances, SolveLimits limits, PrintWriter out) {
        out.printf(Locale.ROOT, "| %-11s | %5s | %4s | %10s | %10s | %10s | %13s | %13s | %7s | %-7s |%n", "instance", "tasks", "uavs",
                "best known", "this run", "bound", "makespan LB", "move time LB", "gap", "optimal");
        out.printf(Locale.ROOT, "|%s|%s|%s|%s|%s|%s|%s|%s|%s|%s|%n", "-".repeat(13), "-".repeat(7), "-".repeat(6), "-".repeat(12),
                "-".repeat(12), "-".repeat(12), "-".repeat(15), "-".repeat(15), "-".repeat(9), "-".repeat(9));
        boolean ok = true;
        for (BenchInstance in : instances) {
            long t0 = System.nanoTime();
            LowerBound lb = LowerBound.of(in.problem());
            double boundMs = (System.nanoTime() - t0) / 1e6;
            double run = Double.NaN;
            PlanningOutcome o = new NativeBackend().solve(in.problem(), limits);
            if (o instanceof PlanningOutcome.Solved s && s.plan().unassigned().isEmpty()) {
                if (!PlanValidator.validate(in.problem(), s.plan()).isEmpty()) {
                    out.println("INVALID plan on " + in.name());
                    ok = false;
                } else {
                    run = s.plan().thesisMetric();
                }
            }
            double best = Math.min(in.bestKnown().orElse(Double.POSITIVE_INFINITY), Double.isNaN(run) ? Double.POSITIVE_INFINITY : run);
            boolean have = Double.isFinite(best);
            if (have && lb.value() > best + 1e-6 * best) {
                out.println("BOUND ABOVE A VALID PLAN on " + in.name() + ": " + lb + " > " + best);
                ok = false;
            }
            out.printf(Locale.ROOT, "| %-11s | %5d | %4d | %10s | %10s | %10.2f | %13.2f | %13.2f | %7s | %-7s |%n", in.name(),
                    in.problem().tasks().size(), in.problem().vehicles().size(),
                    in.bestKnown().isPresent() ? String.format(Locale.ROOT, "%.2f", in.bestKnown().getAsDouble()) : "-",
                    Double.isNaN(run) ? "-" : String.format(Locale.ROOT, "%.2f", run), lb.value(), lb.makespan(), lb.moveTime(),
                    have ? String.format(Locale.ROOT, "%.2f %%", 100 * lb.gap(best)) : "-", have && lb.proves(best) ? "yes" : "no");
            out.flush();
            if (boundMs > 1000) {
                out.printf(Locale.ROOT, "  (bound of %s took %.0f ms)%n", in.name(), boundMs);
            }
        }
        return ok;
    }
}
