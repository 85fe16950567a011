package org.uavta.bench;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.DoubleSummaryStatistics;
import java.util.List;
import java.util.Locale;

import org.uavta.planning.PlanValidator;
import org.uavta.planning.PlanningBackend;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.SolveLimits;

/** Runs instances on backends side by side and prints the table. */
public final class Bench {

    private Bench() {
    }

    /**
     * Solves every instance with every backend, validating every plan, and prints one row per
     * pair as it comes. Ratio is to the best known metric, or else to the best metric of this run.
     */
    public static List<BenchRow> run(List<BenchInstance> instances, List<PlanningBackend> backends, SolveLimits limits, PrintWriter out) {
        List<BenchRow> rows = new ArrayList<>();
        header(out);
        for (BenchInstance in : instances) {
            List<BenchRow> mine = new ArrayList<>();
            for (PlanningBackend b : backends) {
                mine.add(measure(in, b, limits));
            }
            double best = in.bestKnown().orElse(mine.stream().filter(r -> r.unassigned() == 0 && r.violations() == 0)
                    .mapToDouble(BenchRow::metric).filter(d -> !Double.isNaN(d)).min().orElse(Double.NaN));
            for (BenchRow r : mine) {
                BenchRow withBest = new BenchRow(r.instance(), r.tasks(), r.vehicles(), r.backend(), r.outcome(), r.firstPlanS(),
                        r.finalPlanS(), r.metric(), r.unassigned(), r.violations(), best);
                row(out, withBest, in.bestKnown().isPresent());
                rows.add(withBest);
            }
            out.flush();
        }
        return rows;
    }

    /**
     * One backend on one instance: solved, validated, timed; "cannot express" for a peer that
     * cannot model it. The row's ratio is to the best known metric, NaN when none is known.
     */
    public static BenchRow measure(BenchInstance in, PlanningBackend b, SolveLimits limits) {
        int tasks = in.problem().tasks().size();
        int vehicles = in.problem().vehicles().size();
        double known = in.bestKnown().orElse(Double.NaN);
        if (b instanceof PeerBackend pb && !pb.canExpress(in.problem())) {
            return new BenchRow(in.name(), tasks, vehicles, b.name(), "cannot express", Double.NaN, Double.NaN, Double.NaN, 0, 0, known);
        }
        PlanningOutcome o = b instanceof PeerBackend ? PeerBackend.solveOutsideZones(b, in.problem(), limits) : b.solve(in.problem(), limits);
        if (o instanceof PlanningOutcome.Solved s) {
            int violations = PlanValidator.validate(in.problem(), s.plan()).size();
            return new BenchRow(in.name(), tasks, vehicles, b.name(), s.finished() ? "solved" : "solved (limit)",
                    s.firstPlanAfter().toNanos() / 1e9, s.bestPlanAfter().toNanos() / 1e9, s.plan().thesisMetric(),
                    s.plan().unassigned().size(), violations, known);
        }
        String what = o.getClass().getSimpleName();
        if (o instanceof PlanningOutcome.Crashed c) {
            what = "crashed (" + c.exitStatus() + ")";
        }
        return new BenchRow(in.name(), tasks, vehicles, b.name(), what, Double.NaN, Double.NaN, Double.NaN, 0, 0, known);
    }

    /**
     * Solves every instance with every backend once per seed ({@code limits}' seed and the
     * {@code seeds - 1} after it) and prints the spread: how many runs gave a complete valid
     * plan, the mean, lowest and highest metric of those, and the mean and longest time to the
     * final plan. Runs on the wall clock do not repeat; this is how far they vary.
     */
    public static void spread(List<BenchInstance> instances, List<PlanningBackend> backends, SolveLimits limits, int seeds,
                              PrintWriter out) {
        out.printf(Locale.ROOT, "| %-17s | %-7s | %5s | %10s | %10s | %10s | %9s | %9s |%n",
                "instance", "backend", "valid", "mean", "min", "max", "final [s]", "max [s]");
        out.printf(Locale.ROOT, "|%s|%s|%s|%s|%s|%s|%s|%s|%n", "-".repeat(19), "-".repeat(9), "-".repeat(7), "-".repeat(12),
                "-".repeat(12), "-".repeat(12), "-".repeat(11), "-".repeat(11));
        for (BenchInstance in : instances) {
            for (PlanningBackend b : backends) {
                DoubleSummaryStatistics metric = new DoubleSummaryStatistics();
                DoubleSummaryStatistics time = new DoubleSummaryStatistics();
                for (int k = 0; k < seeds; k++) {
                    BenchRow r = measure(in, b, limits.withSeed(limits.seed() + k));
                    if (!Double.isNaN(r.metric()) && r.unassigned() == 0 && r.violations() == 0) {
                        metric.accept(r.metric());
                        time.accept(r.finalPlanS());
                    }
                }
                boolean any = metric.getCount() > 0;
                out.printf(Locale.ROOT, "| %-17s | %-7s | %2d/%-2d | %10s | %10s | %10s | %9s | %9s |%n", in.name(), b.name(),
                        metric.getCount(), seeds, any ? fmt(metric.getAverage()) : "-", any ? fmt(metric.getMin()) : "-",
                        any ? fmt(metric.getMax()) : "-", any ? secs(time.getAverage()) : "-", any ? secs(time.getMax()) : "-");
                out.flush();
            }
        }
    }

    private static String fmt(double metric) {
        return String.format(Locale.ROOT, "%.2f", metric);
    }

    private static void header(PrintWriter out) {
        out.printf(Locale.ROOT, "| %-17s | %5s | %4s | %-7s | %-15s | %9s | %9s | %10s | %10s | %-9s |%n",
                "instance", "tasks", "uavs", "backend", "outcome", "first [s]", "final [s]", "metric", "best", "ratio");
        out.printf(Locale.ROOT, "|%s|%s|%s|%s|%s|%s|%s|%s|%s|%s|%n", "-".repeat(19), "-".repeat(7), "-".repeat(6), "-".repeat(9),
                "-".repeat(17), "-".repeat(11), "-".repeat(11), "-".repeat(12), "-".repeat(12), "-".repeat(11));
    }

    private static void row(PrintWriter out, BenchRow r, boolean known) {
        // no ratio for a plan that leaves tasks out or breaks a rule: it is not comparable
        String ratio = Double.isNaN(r.metric()) || Double.isNaN(r.bestKnown()) || r.unassigned() > 0 || r.violations() > 0 ? "-"
                : String.format(Locale.ROOT, "%.4f%s", r.ratio(), known ? "" : "*");
        String metric = Double.isNaN(r.metric()) ? "-" : String.format(Locale.ROOT, "%.2f", r.metric());
        if (r.unassigned() > 0) {
            metric += " (" + r.unassigned() + " left)";
        }
        if (r.violations() > 0) {
            metric += " INVALID";
        }
        out.printf(Locale.ROOT, "| %-17s | %5d | %4d | %-7s | %-15s | %9s | %9s | %10s | %10s | %-9s |%n", r.instance(), r.tasks(),
                r.vehicles(), r.backend(), r.outcome(), secs(r.firstPlanS()), secs(r.finalPlanS()), metric,
                Double.isNaN(r.bestKnown()) ? "-" : String.format(Locale.ROOT, "%.2f", r.bestKnown()), ratio);
    }

    private static String secs(double s) {
        return Double.isNaN(s) ? "-" : String.format(Locale.ROOT, "%.3f", s);
    }
}
