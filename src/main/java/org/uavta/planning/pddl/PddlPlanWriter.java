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
 *
 * <p>PDDL 2.1 needs an epsilon between happenings that depend on each other: an action that
 * needs what the one before it ends (the vehicle's place, its availability) starts at least
 * {@link PddlValidator#EPSILON} later. The embedded planner plans them back to back, so each
 * action of a vehicle is written no earlier than epsilon after the end of its previous one, as
 * printed; a wait before it absorbs the shift. The times are printed with three decimals and
 * rounded up, so no printed gap falls below epsilon.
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
        return written(pddl, plan).lines();
    }

    /**
     * The action lines of {@code plan} ({@link #write}) and the value of the PDDL metric,
     * {@code (+ (total-time) (move-time))}, of the plan as written: the plan's own metric plus
     * what the epsilon separation added to its makespan.
     *
     * @param lines  the action lines, by start time
     * @param metric the metric of the written plan
     */
    public record Written(List<String> lines, double metric) {
    }

    /** The plan as written, with its metric (see {@link Written}). */
    public static Written written(PddlProblem pddl, Plan plan) {
        PlanningProblem p = pddl.source();
        record Line(double start, String text) {
        }
        List<Line> lines = new ArrayList<>();
        long lastEnd = 0;
        double moveTime = 0;
        boolean turns = p.travel().turnAware();
        for (Map.Entry<String, List<PlanElement>> r : plan.routes().entrySet()) {
            String v = pddl.names().vehicleName(r.getKey());
            ProblemVehicle vehicle = p.vehicle(r.getKey()).orElseThrow(() -> new IllegalArgumentException("no vehicle " + r.getKey()));
            List<PlanElement> route = r.getValue();
            // under turn-aware travel the locations are poses: the heading the vehicle has where it is
            double heading = turns && vehicle.turnRadius() > 0 ? vehicle.startHeading() : Double.NaN;
            // the end of the vehicle's previous action as written, in thousandths of a second (none: no previous)
            long previousEnd = Long.MIN_VALUE;
            // the vehicle's location after its previous action (null: none yet)
            String here = null;
            for (int i = 0; i < route.size(); i++) {
                PlanElement e = route.get(i);
                record Action(String text, double start, double duration, boolean move) {
                }
                List<Action> actions = new ArrayList<>(2);
                if (e instanceof PlanElement.Move m) {
                    String to = loc(pddl, m.to(), entryHeading(p, route, i + 1));
                    actions.add(new Action("move " + v + " " + loc(pddl, m.from(), heading) + " " + to, e.start(), e.duration(), true));
                    heading = entryHeading(p, route, i + 1);
                    here = to;
                } else if (e instanceof PlanElement.TaskStep s) {
                    ProblemTask t = p.task(s.taskId()).orElseThrow(() -> new IllegalArgumentException("no task " + s.taskId()));
                    String tn = pddl.names().taskName(t.id());
                    double h = direction(p, s);
                    String from = loc(pddl, s.from(), h);
                    if (here != null && !here.equals(from)) {
                        // the same point with another heading (a fly-by turn between two flights): a move of the problem's own length
                        double length = Math.max(p.wind().isCalm() ? p.travel().distance(vehicle, s.from(), heading, s.from(), h)
                                : p.moveTime(vehicle, s.from(), heading, s.from(), h) * vehicle.vOpt(), ProblemBuilder.shortest(vehicle));
                        actions.add(new Action("move " + v + " " + here + " " + from, e.start(), length / vehicle.vOpt(), true));
                    }
                    String to = t.kind() == TaskKind.FLIGHT ? loc(pddl, s.to(), h) : from;
                    actions.add(new Action(switch (t.kind()) {
                        case FLIGHT -> "task-flight " + v + " " + tn + " " + from + " " + to;
                        case VISIT -> "task-visit " + v + " " + tn + " " + from;
                        case TRACK -> "task-track " + v + " " + tn + " " + from;
                    }, e.start(), e.duration(), false));
                    heading = h;
                    here = to;
                } else {
                    // a wait: the vehicle stays at its location
                    continue;
                }
                for (Action a : actions) {
                    long start = Math.max(up(a.start()), previousEnd == Long.MIN_VALUE ? Long.MIN_VALUE : previousEnd + SEPARATION);
                    long duration = Math.round(a.duration() * 1000);
                    previousEnd = start + duration;
                    lastEnd = Math.max(lastEnd, previousEnd);
                    if (a.move()) {
                        moveTime += duration / 1000.0;
                    }
                    lines.add(new Line(start / 1000.0, String.format(Locale.ROOT, "%.3f: (%s)  [%.3f]", start / 1000.0, a.text(),
                            duration / 1000.0)));
                }
            }
        }
        lines.sort(Comparator.comparingDouble(Line::start));
        return new Written(lines.stream().map(Line::text).toList(), lastEnd / 1000.0 + moveTime);
    }

    /** {@link PddlValidator#EPSILON} in thousandths of a second, the precision plans are printed with. */
    private static final long SEPARATION = Math.round(PddlValidator.EPSILON * 1000);

    /** Seconds in thousandths, rounded up (a time within a millionth below a thousandth is that thousandth). */
    private static long up(double seconds) {
        return (long) Math.ceil(seconds * 1000 - 1e-3);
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
