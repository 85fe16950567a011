package org.uavta.cli;

import java.io.PrintWriter;
import java.util.Locale;

import org.uavta.report.RunSummary;

/** The summary of a run as text. */
final class Summaries {

    private Summaries() {
    }

    static void print(PrintWriter o, RunSummary s) {
        o.printf(Locale.ROOT, "%s: run ended at %.1f s%n", s.scenario(), s.endMs() / 1000.0);
        o.println("missions:");
        for (RunSummary.MissionLine m : s.missions()) {
            String how = m.endedMs().isPresent() ? (m.ok() ? "ENDED: " : "ENDED, FAILED: ") + m.note()
                    : m.ok() ? "done" + m.completedMs().map(x -> String.format(Locale.ROOT, " at %.1f s", x / 1000.0)).orElse("")
                    : "FAILED: " + m.note();
            o.printf(Locale.ROOT, "  %-6s %-11s %3d / %-3d tasks  %s%s%n", m.id(), m.kind(), m.done(), m.tasks(), how,
                    m.requires().equals("none") ? "" : "  (requires " + m.requires() + ")");
        }
        o.println("UAVs:");
        for (RunSummary.VehicleLine v : s.vehicles()) {
            o.printf(Locale.ROOT, "  %-6s %-7s %3d %-5s  %7.0f m flown  busy %6.1f s  carries %s%n", v.id(), v.type(), v.tasks(),
                    v.tasks() == 1 ? "task" : "tasks",
                    v.distanceM(), v.busyS(), v.payload());
        }
        if (!s.fleet().isEmpty()) {
            o.println("fleet:");
            for (RunSummary.FleetLine f : s.fleet()) {
                o.printf(Locale.ROOT, "  %6.1f s  %-6s %s%n", f.atMs() / 1000.0, f.vehicle(), f.what());
            }
        }
        if (!s.winds().isEmpty()) {
            o.println("wind:");
            for (RunSummary.WindLine w : s.winds()) {
                o.printf(Locale.ROOT, "  %6.1f s  %s%n", w.atMs() / 1000.0, new org.uavta.model.Wind(w.speed(), w.fromDeg(), w.gust()));
            }
        }
        o.println("drift (completion minus planned end):");
        for (org.uavta.report.Drift d : s.drift()) {
            o.printf(Locale.ROOT, "  %-10s %4d completions  median %6.1f s  p90 %6.1f s  max %6.1f s%n", d.type(), d.completions(),
                    d.medianS(), d.p90S(), d.maxS());
        }
        o.println("replannings:");
        for (RunSummary.ReplanningLine l : s.replannings()) {
            o.printf(Locale.ROOT, "  #%-3d at %6.1f s  %-7s kept %-16s interrupting %8s  non-interrupting %8s  %5d ms  %s%s%n",
                    l.generation(), l.atMs() / 1000.0, l.backend(), l.variant(), cost(l.costInterrupting()),
                    cost(l.costNonInterrupting()), l.planningMs(),
                    l.applied() ? "applied" : l.superseded() ? "superseded, cancelled" : "no plan",
                    (l.unassigned() > 0 ? ", " + l.unassigned() + (l.unassigned() == 1 ? " task" : " tasks") + " left out" : "")
                            + (l.churn().common() > 0 ? String.format(Locale.ROOT, "; of %d tasks in the plan before, %d moved, %d shifted",
                            l.churn().common(), l.churn().moved(), l.churn().shifted()) : ""));
        }
    }

    private static String cost(double v) {
        return Double.isNaN(v) ? "-" : String.format(Locale.ROOT, "%.2f", v);
    }
}
