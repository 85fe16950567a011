package org.uavta.planning.pddl;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.uavta.model.Point;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;

/**
 * Writes a plan of any backend as the action lines of a temporal PDDL plan of
 * {@code pddl/domain.pddl} ({@code 0.000: (move uav_1 s-uav_1 l3)  [31.904]}), so that a
 * plan validator such as VAL can check it against the PDDL problem.
 */
public final class PddlPlanWriter {

    private PddlPlanWriter() {
    }

    /**
     * The action lines of {@code plan}, ordered by start time; waits are left out.
     *
     * @throws IllegalArgumentException if the plan names a place or task the PDDL problem lacks
     */
    public static List<String> write(PddlProblem pddl, Plan plan) {
        PlanningProblem p = pddl.source();
        record Line(double start, String text) {
        }
        List<Line> lines = new ArrayList<>();
        for (Map.Entry<String, List<PlanElement>> r : plan.routes().entrySet()) {
            String v = pddl.names().vehicleName(r.getKey());
            for (PlanElement e : r.getValue()) {
                String action;
                if (e instanceof PlanElement.Move m) {
                    action = "move " + v + " " + loc(pddl, m.from()) + " " + loc(pddl, m.to());
                } else if (e instanceof PlanElement.TaskStep s) {
                    ProblemTask t = p.task(s.taskId()).orElseThrow(() -> new IllegalArgumentException("no task " + s.taskId()));
                    String tn = pddl.names().taskName(t.id());
                    action = switch (t.kind()) {
                        case FLIGHT -> "task-flight " + v + " " + tn + " " + loc(pddl, s.from()) + " " + loc(pddl, s.to());
                        case VISIT -> "task-visit " + v + " " + tn + " " + loc(pddl, s.from());
                        case TRACK -> "task-track " + v + " " + tn + " " + loc(pddl, s.from());
                    };
                } else {
                    continue;
                }
                lines.add(new Line(e.start(), String.format(Locale.ROOT, "%.3f: (%s)  [%.3f]", e.start(), action, e.duration())));
            }
        }
        lines.sort(Comparator.comparingDouble(Line::start));
        return lines.stream().map(Line::text).toList();
    }

    private static String loc(PddlProblem pddl, Point p) {
        return pddl.locationName(p).orElseThrow(() -> new IllegalArgumentException("the PDDL problem has no location at " + p));
    }
}
