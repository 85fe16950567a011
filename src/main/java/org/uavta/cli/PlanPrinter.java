package org.uavta.cli;

import java.io.PrintWriter;
import java.util.List;
import java.util.Locale;

import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.Planner;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.Unassigned;
import org.uavta.planning.Variant;

/** Human-readable plans and planning results. */
final class PlanPrinter {

    private PlanPrinter() {
    }

    static void print(PrintWriter out, PlanningProblem problem, Plan plan) {
        for (var v : problem.vehicles()) {
            List<PlanElement> route = plan.route(v.id());
            long tasks = route.stream().filter(e -> e instanceof PlanElement.TaskStep).count();
            double busy = route.stream().filter(e -> !(e instanceof PlanElement.Wait)).mapToDouble(PlanElement::duration).sum();
            out.printf(Locale.ROOT, "%s: %d tasks, busy %.1f s%n", v.id(), tasks, busy);
            for (PlanElement e : route) {
                String what = e instanceof PlanElement.TaskStep t ? "task " + t.taskId() : e instanceof PlanElement.Move ? "move" : "wait";
                out.printf(Locale.ROOT, "  %8.2f %8.2f  %-22s %s -> %s%n", e.start(), e.duration(), what, e.from(), e.to());
            }
        }
        out.printf(Locale.ROOT, "metric (makespan + move time): %.2f = %.2f + %.2f%n", plan.thesisMetric(), plan.makespan(), plan.moveTime());
        if (!problem.objective().name().equals("makespan+move-time")) {
            out.printf(Locale.ROOT, "objective %s: %.2f%n", problem.objective().name(), plan.cost(problem));
        }
        if (plan.unassigned().isEmpty()) {
            out.println("unassigned: none");
        } else {
            for (Unassigned u : plan.unassigned()) {
                out.println("unassigned: " + u.taskId() + " (" + u.reason() + "): " + u.detail());
            }
        }
    }

    static String describe(PlanningOutcome o) {
        if (o instanceof PlanningOutcome.Solved s) {
            return String.format(Locale.ROOT, "solved, metric %.2f, %s, first plan after %d ms, best after %d ms",
                    s.metric(), s.finished() ? "search ended" : "stopped at its limit",
                    s.firstPlanAfter().toMillis(), s.bestPlanAfter().toMillis());
        }
        if (o instanceof PlanningOutcome.Unsolvable u) {
            return "unsolvable: " + u.reason();
        }
        if (o instanceof PlanningOutcome.TimedOut) {
            return "timed out before any plan";
        }
        if (o instanceof PlanningOutcome.Crashed c) {
            return "crashed with exit status " + c.exitStatus() + (c.stderrTail().isEmpty() ? ""
                    : ": " + String.join(" | ", c.stderrTail().subList(Math.max(0, c.stderrTail().size() - 3), c.stderrTail().size())));
        }
        if (o instanceof PlanningOutcome.NotInstalled n) {
            return "not installed: " + n.pathTried();
        }
        if (o instanceof PlanningOutcome.Refused f) {
            return "refused: " + f.reason();
        }
        PlanningOutcome.UnreadableOutput u = (PlanningOutcome.UnreadableOutput) o;
        return "unreadable output: " + u.why() + ": " + u.line();
    }

    static void summary(PrintWriter out, Planner.Result r) {
        if (r.problems().identical()) {
            out.println("variants: identical (nothing executes at the offset): " + describe(r.interrupting()));
        } else {
            out.println("interrupting:     " + describe(r.interrupting()));
            out.println("non-interrupting: " + describe(r.nonInterrupting()));
        }
        out.printf(Locale.ROOT, "kept: %s, planning took %d ms%n",
                r.chosen().map(Variant::name).map(s -> s.toLowerCase(Locale.ROOT)).orElse("nothing"), r.planningTime().toMillis());
    }
}
