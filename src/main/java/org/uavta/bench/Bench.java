package org.uavta.bench;

import java.io.PrintWriter;
import java.util.ArrayList;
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
                if (b instanceof PeerBackend pb && !pb.canExpress(in.problem())) {
                    mine.add(new BenchRow(in.name(), in.problem().tasks().size(), in.problem().vehicles().size(), b.name(),
                            "cannot express", Double.NaN, Double.NaN, Double.NaN, 0, 0, in.bestKnown().orElse(Double.NaN)));
                    continue;
                }
                PlanningOutcome o = b.solve(in.problem(), limits);
                BenchRow r;
                if (o instanceof PlanningOutcome.Solved s) {
                    int violations = PlanValidator.validate(in.problem(), s.plan()).size();
                    r = new BenchRow(in.name(), in.problem().tasks().size(), in.problem().vehicles().size(), b.name(),
                            s.finished() ? "solved" : "solved (limit)", s.firstPlanAfter().toNanos() / 1e9,
                            s.bestPlanAfter().toNanos() / 1e9, s.plan().thesisMetric(), s.plan().unassigned().size(), violations,
                            in.bestKnown().orElse(Double.NaN));
                } else {
                    String what = o.getClass().getSimpleName();
                    if (o instanceof PlanningOutcome.Crashed c) {
                        what = "crashed (" + c.exitStatus() + ")";
                    }
                    r = new BenchRow(in.name(), in.problem().tasks().size(), in.problem().vehicles().size(), b.name(), what,
                            Double.NaN, Double.NaN, Double.NaN, 0, 0, in.bestKnown().orElse(Double.NaN));
                }
                mine.add(r);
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

    private static void header(PrintWriter out) {
        out.printf(Locale.ROOT, "| %-12s | %5s | %4s | %-7s | %-15s | %9s | %9s | %10s | %10s | %-9s |%n",
                "instance", "tasks", "uavs", "backend", "outcome", "first [s]", "final [s]", "metric", "best", "ratio");
        out.printf(Locale.ROOT, "|%s|%s|%s|%s|%s|%s|%s|%s|%s|%s|%n", "-".repeat(14), "-".repeat(7), "-".repeat(6), "-".repeat(9),
                "-".repeat(17), "-".repeat(11), "-".repeat(11), "-".repeat(12), "-".repeat(12), "-".repeat(11));
    }

    private static void row(PrintWriter out, BenchRow r, boolean known) {
        String ratio = Double.isNaN(r.metric()) || Double.isNaN(r.bestKnown()) ? "-"
                : String.format(Locale.ROOT, "%.4f%s", r.ratio(), known ? "" : "*");
        String metric = Double.isNaN(r.metric()) ? "-" : String.format(Locale.ROOT, "%.2f", r.metric());
        if (r.unassigned() > 0) {
            metric += " (" + r.unassigned() + " left)";
        }
        if (r.violations() > 0) {
            metric += " INVALID";
        }
        out.printf(Locale.ROOT, "| %-12s | %5d | %4d | %-7s | %-15s | %9s | %9s | %10s | %10s | %-9s |%n", r.instance(), r.tasks(),
                r.vehicles(), r.backend(), r.outcome(), secs(r.firstPlanS()), secs(r.finalPlanS()), metric,
                Double.isNaN(r.bestKnown()) ? "-" : String.format(Locale.ROOT, "%.2f", r.bestKnown()), ratio);
    }

    private static String secs(double s) {
        return Double.isNaN(s) ? "-" : String.format(Locale.ROOT, "%.3f", s);
    }
}
