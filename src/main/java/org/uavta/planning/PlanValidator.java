package org.uavta.planning;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.uavta.model.Point;

/**
 * An independent check of a plan against its problem, written apart from every backend (as
 * VAL checks the plans of PDDL planners). It returns every violation it finds as data.
 */
public final class PlanValidator {

    /** Tolerance on durations, seconds. */
    public static final double DURATION_TOLERANCE = 0.01;
    /** Tolerance on times (windows, order), seconds. */
    public static final double TIME_TOLERANCE = 0.01;
    /**
     * How far past a deadline (a task's window or a vehicle's endurance) a plan may end,
     * seconds. PDDL temporal planners separate a timed literal from an action that depends on
     * it by an epsilon (OPTIC: 0.001 s) and round durations to their printed precision, so a
     * window exactly as long as its task can never be met by them; the PDDL problem writer
     * closes every window this much later, and the validator accepts what that allows. The
     * embedded planner plans on the true windows. 0.05 s is fifty of OPTIC's epsilons, five
     * times the smallest slack with which OPTIC planned the thesis' search (four strips that
     * must start together), and small against the 15 s of t_rep.
     */
    public static final double WINDOW_SLACK = 0.05;
    /** Tolerance on places, metres. */
    public static final double PLACE_TOLERANCE = 1e-3;

    private PlanValidator() {
    }

    /**
     * Every violation of {@code plan} against {@code problem} in strict mode, VAL's rule for
     * PDDL plans added: an action of a vehicle (a move or task step; waits are no actions) must
     * start at least {@code epsilon} after the end of the vehicle's previous action, since it
     * depends on it ({@link Violation.Rule#EPSILON}). For plans read from a PDDL planner's output
     * or written as PDDL; the embedded planner's own plans run actions back to back.
     */
    public static List<Violation> validateStrict(PlanningProblem problem, Plan plan, double epsilon) {
        List<Violation> out = validate(problem, plan);
        for (Map.Entry<String, List<PlanElement>> r : plan.routes().entrySet()) {
            PlanElement previous = null;
            List<PlanElement> route = r.getValue();
            for (int i = 0; i < route.size(); i++) {
                PlanElement e = route.get(i);
                if (e instanceof PlanElement.Wait) {
                    continue;
                }
                if (previous != null && e.start() - previous.end() < epsilon - 1e-6) {
                    out.add(new Violation(Violation.Rule.EPSILON, r.getKey(), e instanceof PlanElement.TaskStep s ? s.taskId() : null,
                            String.format(Locale.ROOT, "%s starts at %.3f s, %.4f s after the previous action ends at %.3f s;"
                                    + " PDDL needs at least %.3f s", describe(i, e), e.start(), e.start() - previous.end(),
                                    previous.end(), epsilon)));
                }
                previous = e;
            }
        }
        return out;
    }

    /** Every violation of {@code plan} against {@code problem}; empty when the plan is valid. */
    public static List<Violation> validate(PlanningProblem problem, Plan plan) {
        List<Violation> out = new ArrayList<>();
        Map<String, Integer> done = new HashMap<>();
        for (Map.Entry<String, List<PlanElement>> r : plan.routes().entrySet()) {
            String vid = r.getKey();
            var vehicle = problem.vehicle(vid);
            if (vehicle.isEmpty()) {
                out.add(new Violation(Violation.Rule.UNKNOWN_ID, vid, null, "the problem has no vehicle " + vid));
                continue;
            }
            checkRoute(problem, vehicle.get(), r.getValue(), done, out);
        }
        for (Unassigned u : plan.unassigned()) {
            if (problem.task(u.taskId()).isEmpty()) {
                out.add(new Violation(Violation.Rule.UNKNOWN_ID, null, u.taskId(), "unassigned task " + u.taskId() + " is not in the problem"));
            } else if (done.containsKey(u.taskId())) {
                out.add(new Violation(Violation.Rule.COVERAGE, null, u.taskId(), "task is both planned and reported unassigned"));
            }
            done.merge(u.taskId(), 0, Integer::sum);
        }
        for (ProblemTask t : problem.tasks()) {
            int n = done.getOrDefault(t.id(), -1);
            if (n < 0) {
                out.add(new Violation(Violation.Rule.COVERAGE, null, t.id(), "task is neither planned nor reported unassigned"));
            } else if (n > 1) {
                out.add(new Violation(Violation.Rule.COVERAGE, null, t.id(), "task is done " + n + " times"));
            }
        }
        return out;
    }

    private static void checkRoute(PlanningProblem problem, ProblemVehicle v, List<PlanElement> route,
                                   Map<String, Integer> done, List<Violation> out) {
        Point at = v.start();
        // the vehicle's heading where it is: a turn-aware travel model measures moves between headings
        double heading = v.turnRadius() > 0 ? v.startHeading() : Double.NaN;
        double lastEnd = Double.NEGATIVE_INFINITY;
        boolean tracking = false;
        for (int i = 0; i < route.size(); i++) {
            PlanElement e = route.get(i);
            String what = describe(i, e);
            if (tracking) {
                out.add(new Violation(Violation.Rule.TRACK, v.id(), null, what + " follows a track task"));
            }
            if (e.start() < lastEnd - TIME_TOLERANCE) {
                out.add(new Violation(Violation.Rule.OVERLAP, v.id(), null,
                        String.format(Locale.ROOT, "%s starts at %.3f s before the previous element ends at %.3f s", what, e.start(), lastEnd)));
            }
            if (e.from().distanceTo(at) > PLACE_TOLERANCE) {
                out.add(new Violation(Violation.Rule.DISCONTINUITY, v.id(), null,
                        what + " starts at " + e.from() + " but the vehicle is at " + at));
            }
            boolean acts = !(e instanceof PlanElement.Wait);
            if (acts && e.start() < v.availableFrom() - TIME_TOLERANCE) {
                out.add(new Violation(Violation.Rule.BEFORE_AVAILABLE, v.id(), null,
                        String.format(Locale.ROOT, "%s starts at %.3f s; the vehicle is available from %.3f s", what, e.start(), v.availableFrom())));
            }
            if (acts && e.end() > v.enduranceEnd() + WINDOW_SLACK) {
                out.add(new Violation(Violation.Rule.ENDURANCE, v.id(), null,
                        String.format(Locale.ROOT, "%s ends at %.3f s; the endurance runs out at %.3f s", what, e.end(), v.enduranceEnd())));
            }
            checkAirspace(problem, v, e, what, out);
            if (e instanceof PlanElement.Move m && chained(route, i)) {
                checkChainedMove(problem, v, route, i, what, out);
            } else if (e instanceof PlanElement.Move m) {
                checkDuration(out, v, null, what, m.duration(), moveSeconds(problem, v, route, i));
            } else if (e instanceof PlanElement.TaskStep s) {
                checkJoin(problem, v, s, heading, what, out);
                tracking = checkTask(problem, v, s, what, done, out);
            }
            lastEnd = Math.max(lastEnd, e.end());
            at = e.to();
            heading = keepsHeading(e) ? heading : headingAfter(problem, e);
        }
        // with a home, the flight home from where the route ends must end before the endurance does
        if (v.home().isPresent() && !route.isEmpty() && Double.isFinite(v.enduranceEnd())) {
            double end = route.stream().filter(x -> !(x instanceof PlanElement.Wait)).mapToDouble(PlanElement::end).max().orElse(lastEnd);
            double back = problem.moveTime(v, at, heading, v.home().get(), Double.NaN);
            if (end + back > v.enduranceEnd() + WINDOW_SLACK) {
                out.add(new Violation(Violation.Rule.ENDURANCE, v.id(), null, String.format(Locale.ROOT,
                        "the route ends at %.3f s at %s; flying home to %s takes %.3f s more, past the endurance at %.3f s",
                        end, at, v.home().get(), back, v.enduranceEnd())));
            }
        }
    }

    /**
     * How long the move {@code route.get(i)} of vehicle {@code v} takes under the problem's
     * travel model, in seconds: from the heading the element before leaves with (the vehicle's
     * own at the route's start) to the heading of the next task (after waits): what this
     * validator expects of every move.
     */
    private static double moveSeconds(PlanningProblem problem, ProblemVehicle v, List<PlanElement> route, int i) {
        PlanElement.Move m = (PlanElement.Move) route.get(i);
        return problem.moveTime(v, m.from(), headingBefore(problem, v, route, i), m.to(), headingOfNextTask(problem, route, i + 1));
    }

    /**
     * The heading the vehicle has when element {@code i} starts: what the element before leaves
     * it with (waits too short to loiter aside), its own at the route's start.
     */
    private static double headingBefore(PlanningProblem problem, ProblemVehicle v, List<PlanElement> route, int i) {
        int k = i - 1;
        while (k >= 0 && keepsHeading(route.get(k))) {
            k--;
        }
        return k < 0 ? (v.turnRadius() > 0 ? v.startHeading() : Double.NaN) : headingAfter(problem, route.get(k));
    }

    /**
     * A task step that follows a flight with no move between them (the vehicle is at its start
     * with the flight's heading): a fixed-wing under turn-aware travel takes the new heading by a
     * fly-by turn, in no time, only up to {@link org.uavta.planning.travel.FlyBy#MAX_TURN}; a
     * sharper turn needs the move the travel model measures.
     */
    private static void checkJoin(PlanningProblem problem, ProblemVehicle v, PlanElement.TaskStep s, double heading, String what,
                                  List<Violation> out) {
        double entry = headingAfter(problem, s);
        if (!problem.travel().turnAware() || v.turnRadius() <= 0 || Double.isNaN(heading) || Double.isNaN(entry)) {
            return;
        }
        double need = problem.moveTime(v, s.from(), heading, s.from(), entry);
        if (need > DURATION_TOLERANCE) {
            out.add(new Violation(Violation.Rule.DISCONTINUITY, v.id(), s.taskId(), String.format(Locale.ROOT,
                    "%s turns %.1f deg at %s right after a flight, with no move: a fly-by turns at most %.0f deg, the loop takes %.3f s",
                    what, Math.toDegrees(org.uavta.planning.travel.FlyBy.turn(heading, entry)), s.from(),
                    Math.toDegrees(org.uavta.planning.travel.FlyBy.MAX_TURN), need)));
        }
    }

    /**
     * Whether move {@code i} follows or leads to another move (waits between them aside): a PDDL
     * planner may fly through a location on its way, a pose whose heading the plan does not hold.
     */
    private static boolean chained(List<PlanElement> route, int i) {
        for (int step : new int[]{-1, 1}) {
            for (int k = i + step; k >= 0 && k < route.size(); k += step) {
                PlanElement e = route.get(k);
                if (e instanceof PlanElement.Move) {
                    return true;
                }
                if (!(e instanceof PlanElement.Wait)) {
                    break;
                }
            }
        }
        return false;
    }

    /**
     * A move of a chain of moves: the heading at the point where one move hands over to the next
     * is the planner's choice and not in the plan, so a move must last at least the shortest path
     * with any heading there (its lower bound) under the travel model; it may be longer.
     */
    private static void checkChainedMove(PlanningProblem problem, ProblemVehicle v, List<PlanElement> route, int i, String what,
                                         List<Violation> out) {
        PlanElement.Move m = (PlanElement.Move) route.get(i);
        double from = headingBefore(problem, v, route, i);
        double to = headingOfNextTask(problem, route, i + 1);
        double least = shortest(problem, v, m.from(), from, m.to(), to) / v.vOpt();
        if (m.duration() < least - DURATION_TOLERANCE) {
            out.add(new Violation(Violation.Rule.DURATION, v.id(), null, String.format(Locale.ROOT,
                    "%s lasts %.3f s; the shortest path between its ends takes %.3f s", what, m.duration(), least)));
        }
    }

    /** The shortest path {@code v} flies from {@code a} to {@code b} with the headings given, NaN: the best one. */
    private static double shortest(PlanningProblem problem, ProblemVehicle v, Point a, double ha, Point b, double hb) {
        TravelModel t = problem.travel();
        double rho = v.turnRadius();
        if (!t.turnAware() || rho <= 0 || t.airspace(v).blocked(a, b) || a.distanceTo(b) < 1e-9) {
            return t.distance(v, a, ha, b, hb);
        }
        if (Double.isNaN(ha) && Double.isNaN(hb)) {
            return a.distanceTo(b);
        }
        if (Double.isNaN(hb)) {
            return org.uavta.planning.travel.Dubins.toPoint(org.uavta.planning.travel.Dubins.Pose.of(a, ha), b, rho);
        }
        if (Double.isNaN(ha)) {
            // the path into a pose from a free heading is the reverse of the path out of the pose turned round
            return org.uavta.planning.travel.Dubins.toPoint(org.uavta.planning.travel.Dubins.Pose.of(b, hb + Math.PI), a, rho);
        }
        return t.distance(v, a, ha, b, hb);
    }

    /**
     * Whether the vehicle leaves the element with the heading it came with: a wait no longer
     * than {@link #TIME_TOLERANCE}, the gap a PDDL planner leaves between dependent actions
     * (epsilon), too short to loiter.
     */
    private static boolean keepsHeading(PlanElement e) {
        return e instanceof PlanElement.Wait && e.duration() <= TIME_TOLERANCE;
    }

    /**
     * The heading a vehicle leaves an element with: a flight's direction; NaN (any) after a
     * visit, a track, a wait (a loiter or hover) or a move (which only ever leads to a task).
     */
    private static double headingAfter(PlanningProblem problem, PlanElement e) {
        if (e instanceof PlanElement.TaskStep s && problem.task(s.taskId()).filter(t -> t.kind() == TaskKind.FLIGHT).isPresent()
                && s.from().distanceTo(s.to()) > 0) {
            return s.from().headingTo(s.to());
        }
        return Double.NaN;
    }

    /** The heading the next task of the route (after waits) starts with: a flight's direction, NaN for any. */
    private static double headingOfNextTask(PlanningProblem problem, List<PlanElement> route, int from) {
        for (int k = from; k < route.size(); k++) {
            PlanElement e = route.get(k);
            if (e instanceof PlanElement.TaskStep) {
                return headingAfter(problem, e);
            }
            if (!(e instanceof PlanElement.Wait)) {
                return Double.NaN;
            }
        }
        return Double.NaN;
    }

    private static boolean checkTask(PlanningProblem problem, ProblemVehicle v, PlanElement.TaskStep s, String what,
                                     Map<String, Integer> done, List<Violation> out) {
        var task = problem.task(s.taskId());
        if (task.isEmpty()) {
            out.add(new Violation(Violation.Rule.UNKNOWN_ID, v.id(), s.taskId(), what + ": the problem has no task " + s.taskId()));
            return false;
        }
        ProblemTask t = task.get();
        done.merge(t.id(), 1, Integer::sum);
        boolean forward = s.from().distanceTo(t.a()) <= PLACE_TOLERANCE && s.to().distanceTo(t.b()) <= PLACE_TOLERANCE;
        boolean backward = s.from().distanceTo(t.b()) <= PLACE_TOLERANCE && s.to().distanceTo(t.a()) <= PLACE_TOLERANCE;
        if (!forward && !(backward && t.reversible())) {
            out.add(new Violation(Violation.Rule.DIRECTION, v.id(), t.id(), what + " goes " + s.from() + " -> " + s.to()
                    + "; the task allows " + t.a() + " -> " + t.b() + (t.reversible() ? " and back" : " only")));
        }
        checkDuration(out, v, t.id(), what, s.duration(), problem.taskTime(t, v, !forward));
        if (s.start() < t.earliest() - TIME_TOLERANCE) {
            out.add(new Violation(Violation.Rule.WINDOW, v.id(), t.id(),
                    String.format(Locale.ROOT, "%s starts at %.3f s before its delay %.3f s", what, s.start(), t.earliest())));
        }
        if (s.end() > t.latest() + WINDOW_SLACK) {
            out.add(new Violation(Violation.Rule.WINDOW, v.id(), t.id(),
                    String.format(Locale.ROOT, "%s ends at %.3f s after its deadline %.3f s", what, s.end(), t.latest())));
        }
        if (!t.requires().metBy(v.payload())) {
            out.add(new Violation(Violation.Rule.CAPABILITY, v.id(), t.id(), what + " requires " + t.requires().describe()
                    + "; the vehicle carries " + v.payload().describe()));
        }
        if (t.kind() == TaskKind.TRACK) {
            if (!t.speedCapable(v, problem.wind())) {
                out.add(new Violation(Violation.Rule.TRACK, v.id(), t.id(), String.format(Locale.ROOT,
                        "vehicle speeds [%.1f, %.1f] m/s do not cover the target's [%.1f, %.1f] m/s%s",
                        v.vMin(), v.vMax(), t.targetMinSpeed(), t.targetMaxSpeed(),
                        problem.wind().isCalm() ? "" : " over the ground in the wind (" + problem.wind() + ")")));
            }
            return true;
        }
        return false;
    }

    /**
     * Restricted airspace, checked by JTS's relate rather than the planners' own segment test: a
     * move is flown along the shortest path around the zones, every piece of which must stay out
     * of their interiors; a task or wait must not lie in one, nor a flight cross one.
     */
    private static void checkAirspace(PlanningProblem problem, ProblemVehicle v, PlanElement e, String what, List<Violation> out) {
        if (problem.travel().airspace().isEmpty()) {
            return;
        }
        // the vehicle's own airspace: the zones grown by what its turn needs
        org.uavta.planning.travel.Airspace air = problem.travel().airspace(v);
        if (air.isEmpty()) {
            return;
        }
        if (e instanceof PlanElement.Move m) {
            var path = air.path(m.from(), m.to());
            if (path.isEmpty()) {
                out.add(new Violation(Violation.Rule.AIRSPACE, v.id(), null, what + ": no path outside the no-fly zones joins "
                        + m.from() + " to " + m.to()));
                return;
            }
            List<Point> ps = path.get();
            for (int k = 0; k + 1 < ps.size(); k++) {
                if (air.blockedByRelate(ps.get(k), ps.get(k + 1))) {
                    out.add(new Violation(Violation.Rule.AIRSPACE, v.id(), null, what + ": its leg " + ps.get(k) + " -> " + ps.get(k + 1)
                            + " enters a no-fly zone"));
                }
            }
            return;
        }
        String task = e instanceof PlanElement.TaskStep s ? s.taskId() : null;
        if (air.blockedByRelate(e.from(), e.to())) {
            out.add(new Violation(Violation.Rule.AIRSPACE, v.id(), task, what + " at " + e.from()
                    + (e.from().equals(e.to()) ? "" : " -> " + e.to()) + " enters a no-fly zone"));
        }
    }

    private static void checkDuration(List<Violation> out, ProblemVehicle v, String taskId, String what, double actual, double expected) {
        if (Math.abs(actual - expected) > DURATION_TOLERANCE) {
            out.add(new Violation(Violation.Rule.DURATION, v.id(), taskId,
                    String.format(Locale.ROOT, "%s lasts %.3f s; it should last %.3f s", what, actual, expected)));
        }
    }

    private static String describe(int i, PlanElement e) {
        String kind = e instanceof PlanElement.TaskStep t ? "task " + t.taskId()
                : e instanceof PlanElement.Move ? "move" : "wait";
        return "element " + i + " (" + kind + ")";
    }
}
