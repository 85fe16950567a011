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
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.TaskKind;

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
        boolean turns = p.travel().turnAware();
        for (Map.Entry<String, List<PlanElement>> r : plan.routes().entrySet()) {
            String v = pddl.names().vehicleName(r.getKey());
            ProblemVehicle vehicle = p.vehicle(r.getKey()).orElseThrow(() -> new IllegalArgumentException("no vehicle " + r.getKey()));
            List<PlanElement> route = r.getValue();
            // under turn-aware travel the locations are poses: the heading the vehicle has where it is
            double heading = turns && vehicle.turnRadius() > 0 ? vehicle.startHeading() : Double.NaN;
            for (int i = 0; i < route.size(); i++) {
                PlanElement e = route.get(i);
                String action;
                if (e instanceof PlanElement.Move m) {
                    action = "move " + v + " " + loc(pddl, m.from(), heading) + " " + loc(pddl, m.to(), entryHeading(p, route, i + 1));
                    heading = entryHeading(p, route, i + 1);
                } else if (e instanceof PlanElement.TaskStep s) {
                    ProblemTask t = p.task(s.taskId()).orElseThrow(() -> new IllegalArgumentException("no task " + s.taskId()));
                    String tn = pddl.names().taskName(t.id());
                    double h = direction(p, s);
                    action = switch (t.kind()) {
                        case FLIGHT -> "task-flight " + v + " " + tn + " " + loc(pddl, s.from(), h) + " " + loc(pddl, s.to(), h);
                        case VISIT -> "task-visit " + v + " " + tn + " " + loc(pddl, s.from(), h);
                        case TRACK -> "task-track " + v + " " + tn + " " + loc(pddl, s.from(), h);
                    };
                    heading = h;
                } else {
                    // a wait: the vehicle stays at its location
                    continue;
                }
                lines.add(new Line(e.start(), String.format(Locale.ROOT, "%.3f: (%s)  [%.3f]", e.start(), action, e.duration())));
            }
        }
        lines.sort(Comparator.comparingDouble(Line::start));
        return lines.stream().map(Line::text).toList();
    }

    /** The heading of a task step's location under turn-aware travel: a flight's direction, NaN for anything else. */
    private static double direction(PlanningProblem p, PlanElement.TaskStep s) {
        boolean flight = p.task(s.taskId()).filter(t -> t.kind() == TaskKind.FLIGHT).isPresent();
        return p.travel().turnAware() && flight && s.from().distanceTo(s.to()) > 0 ? s.from().headingTo(s.to()) : Double.NaN;
    }

    /** The heading of the next task step's location from element {@code from} on (after waits), NaN for none. */
    private static double entryHeading(PlanningProblem p, List<PlanElement> route, int from) {
        return p.travel().turnAware() ? PlanElement.nextTaskHeading(route, from) : Double.NaN;
    }

    /**
     * The location of a pose; for any heading ({@code NaN}: between two moves, where the plan
     * says nothing of the heading) the first location at the point if none has any heading.
     */
    private static String loc(PddlProblem pddl, Point p, double heading) {
        return pddl.locationName(p, heading).or(() -> Double.isNaN(heading) ? pddl.locationName(p) : java.util.Optional.empty())
                .orElseThrow(() -> new IllegalArgumentException("the PDDL problem has no location at " + p
                        + (Double.isNaN(heading) ? "" : String.format(Locale.ROOT, " heading %.4f rad", heading))));
    }
}
