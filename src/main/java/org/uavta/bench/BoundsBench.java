package org.uavta.bench;

import java.io.PrintWriter;
import java.time.Duration;
import java.util.List;
import java.util.Locale;
import java.util.Optional;

import org.uavta.planning.LowerBound;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanValidator;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.lns.NativeBackend;

/**
 * How far from optimal: per instance, the best metric known (the best any solver found, the
 * embedded planner's of this run, or the exact solver's if lower), the proven lower bound of the
 * linear relaxation ({@link LowerBound}), and, with exact solvers built in ({@link ExactSolver},
 * profile {@code peers}), the proven optimum or the best bound after their budgets (each that
 * takes the instance in turn, until one proves it), seeded with the embedded planner's plan; the
 * gap of the embedded planner's plan to the best bound, and whether it is proven optimal. Every
 * plan is validated; a bound above a valid plan fails the table.
 */
public final class BoundsBench {

    /** The instances the table is about: the thesis' scenarios (also under turn-aware travel), the grids and a generated instance. */
    public static final List<String> INSTANCES = List.of("mapping", "tracking", "search", "patrol", "replan", "mapping-turns",
            "tracking-turns", "search-turns", "patrol-turns", "grid-25", "grid-36", "grid-49", "grid-64", "grid-81", "gen-200-10");

    private BoundsBench() {
    }

    /**
     * Prints the table; the embedded planner runs each instance with {@code limits}, the exact
     * solver (if given) with {@code exactBudget} from its plan.
     *
     * @return false if a plan broke a rule or a bound exceeded a valid plan's metric (the bound would be wrong)
     */
    public static boolean table(List<BenchInstance> instances, SolveLimits limits, List<ExactSolver> exact, Duration exactBudget,
                                PrintWriter out) {
        String head = "| %-14s | %5s | %4s | %10s | %10s | %10s | %-40s | %8s | %7s | %-7s |%n";
        out.printf(Locale.ROOT, head, "instance", "tasks", "uavs", "best known", "this run", "LP bound",
                exact.isEmpty() ? "exact (not built in)" : "exact optimum / bound", "exact s", "gap", "optimal");
        out.printf(Locale.ROOT, "|%s|%s|%s|%s|%s|%s|%s|%s|%s|%s|%n", "-".repeat(16), "-".repeat(7), "-".repeat(6), "-".repeat(12),
                "-".repeat(12), "-".repeat(12), "-".repeat(42), "-".repeat(10), "-".repeat(9), "-".repeat(9));
        boolean ok = true;
        for (BenchInstance in : instances) {
            long t0 = System.nanoTime();
            LowerBound lb = LowerBound.of(in.problem());
            double boundMs = (System.nanoTime() - t0) / 1e6;
            double run = Double.NaN;
            Optional<Plan> runPlan = Optional.empty();
            PlanningOutcome o = new NativeBackend().solve(in.problem(), limits);
            if (o instanceof PlanningOutcome.Solved s && s.plan().unassigned().isEmpty()) {
                if (!PlanValidator.validate(in.problem(), s.plan()).isEmpty()) {
                    out.println("INVALID plan on " + in.name());
                    ok = false;
                } else {
                    run = s.plan().thesisMetric();
                    runPlan = Optional.of(s.plan());
                }
            }
            double best = Math.min(in.bestKnown().orElse(Double.POSITIVE_INFINITY), Double.isNaN(run) ? Double.POSITIVE_INFINITY : run);
            double bound = lb.value();
            String exactCell = "-";
            String exactSecs = "-";
            boolean optimal = Double.isFinite(best) && lb.proves(best);
            Optional<Exact> x = exact(in, runPlan, exact, exactBudget, limits.threads(), out);
            if (x.isPresent()) {
                Exact e = x.get();
                exactSecs = String.format(Locale.ROOT, "%.1f", e.seconds());
                best = Math.min(best, e.plan());
                if (Double.isFinite(e.bound())) {
                    bound = Math.max(bound, Math.min(e.bound(), e.plan()));
                }
                optimal = optimal || e.optimal() && e.plan() <= best + 1e-6;
                exactCell = e.cell();
            }
            boolean have = Double.isFinite(best);
            // the exact optimum is rounded down to whole milliseconds per step: a valid plan may lie a little below
            double slack = 1e-6 * Math.max(1, best) + 0.001 * in.problem().tasks().size();
            if (have && bound > best + slack) {
                out.println("BOUND ABOVE A VALID PLAN on " + in.name() + ": " + bound + " > " + best);
                ok = false;
            }
            double gap = Double.isNaN(run) ? Double.NaN : run <= 0 ? 0 : Math.max(0, (run - bound) / run);
            out.printf(Locale.ROOT, "| %-14s | %5d | %4d | %10s | %10s | %10.2f | %-40s | %8s | %7s | %-7s |%n", in.name(),
                    in.problem().tasks().size(), in.problem().vehicles().size(),
                    have ? String.format(Locale.ROOT, "%.2f", best) : "-",
                    Double.isNaN(run) ? "-" : String.format(Locale.ROOT, "%.2f", run), lb.value(), exactCell, exactSecs,
                    Double.isNaN(gap) ? "-" : String.format(Locale.ROOT, "%.2f %%", 100 * gap),
                    optimal ? (Double.isNaN(run) || run > best + slack ? "best" : "yes") : "no");
            out.flush();
            if (boundMs > 1000) {
                out.printf(Locale.ROOT, "  (LP bound of %s took %.0f ms)%n", in.name(), boundMs);
            }
        }
        return ok;
    }

    /** The exact solvers' best on one instance: its cell, seconds, best valid plan's metric (inf: none), best bound. */
    private record Exact(String cell, double seconds, double plan, double bound, boolean optimal) {
    }

    /**
     * Each exact solver that takes the instance, in turn, until one proves its plan optimal; the
     * best valid plan and the best bound of them (empty: none takes it).
     */
    private static Optional<Exact> exact(BenchInstance in, Optional<Plan> runPlan, List<ExactSolver> solvers, Duration budget, int threads,
                                         PrintWriter out) {
        String cell = null;
        double seconds = 0;
        double plan = Double.POSITIVE_INFINITY;
        double bound = Double.NEGATIVE_INFINITY;
        for (ExactSolver solver : solvers) {
            Optional<String> no = solver.unsupported(in.problem());
            if (no.isPresent()) {
                out.println("  (" + solver.name() + " leaves out " + in.name() + ": " + no.get() + ")");
                continue;
            }
            ExactSolver.Result r = solver.solve(in.problem(), runPlan, budget, threads);
            seconds += r.seconds();
            double mine = Double.POSITIVE_INFINITY;
            if (r.plan().isPresent()) {
                if (PlanValidator.validate(in.problem(), r.plan().get()).isEmpty()) {
                    mine = r.plan().get().thesisMetric();
                } else {
                    out.println("  (the " + solver.name() + " plan of " + in.name() + " breaks a rule by the model's rounding: not counted)");
                }
            }
            plan = Math.min(plan, mine);
            boolean optimal = r.optimal() && Double.isFinite(mine);
            if (optimal || cell == null || r.bound() > bound) {
                cell = optimal ? String.format(Locale.ROOT, "= %.2f %s", mine, solver.name())
                        : String.format(Locale.ROOT, "%s%s (%s %s)",
                        Double.isFinite(r.bound()) ? String.format(Locale.ROOT, ">= %.2f", r.bound()) : "no bound",
                        Double.isFinite(mine) ? String.format(Locale.ROOT, ", plan %.2f", mine) : "", solver.name(),
                        r.status().toLowerCase(Locale.ROOT));
            }
            bound = Math.max(bound, r.bound());
            if (optimal) {
                return Optional.of(new Exact(cell, seconds, plan, bound, true));
            }
        }
        return cell == null ? Optional.empty() : Optional.of(new Exact(cell, seconds, plan, bound, false));
    }
}
