package org.uavta.control;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.function.Function;

import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.PlanElement;
import org.uavta.planning.travel.Approach;
import org.uavta.planning.travel.FlyBy;
import org.uavta.model.WayPoint;

/**
 * A vehicle's plan elements as way-points (thesis 7.4): no two consecutive way-points at the
 * same place (except after a visit, whose way-point must end with the visit); a wait becomes
 * a hold (loiter or hover) until the next element starts; a flight is its start (the task
 * begins when the vehicle leaves it) and its end (the task ends on arrival); a visit is one
 * way-point held for its duration; a track is one way-point at the target.
 */
public final class WayPoints {

    private static final double SAME = 1e-6;
    /** Two flights this close in time (seconds) follow each other with no wait: a fly-by joins them. */
    private static final double GAP = 0.01;
    /** The largest turn between two way-points of a fly-by's arc, radians (10 degrees). */
    private static final double ARC_STEP = Math.toRadians(10);

    private WayPoints() {
    }

    /**
     * The points a move passes between its ends, for way-points that follow the planned path:
     * none for a straight move.
     */
    @FunctionalInterface
    public interface Curve {
        /** Straight moves: no point between the ends. */
        Curve STRAIGHT = (a, ha, b, hb) -> List.of();

        /**
         * Points strictly between {@code a} and {@code b} along the path from {@code a}, heading
         * {@code ha}, to {@code b}, heading {@code hb} (NaN: any), in order.
         */
        List<Point> between(Point a, double ha, Point b, double hb);

        /**
         * Whether it follows a fixed-wing's turns (then a flight's start way-point holds only where
         * the plan waits, not to lose the heading it arrives with); a path around no-fly zones alone does not.
         */
        default boolean turns() {
            return true;
        }

        /** How a fixed-wing waits for a flight ({@link Approach#NONE}: at the flight's start). */
        default Approach approach() {
            return Approach.NONE;
        }

        /**
         * The turn radius with which a fixed-wing flies by the corner between two flights that
         * meet ({@link FlyBy}); 0 for none (it flies over the corner and turns as it must).
         */
        default double flyByRadius() {
            return 0;
        }

        /** Whether the straight way from {@code a} to {@code b} is free to fly (no restricted airspace on it). */
        default boolean free(Point a, Point b) {
            return true;
        }
    }

    /**
     * The way-points the controller sends vehicle {@code v} for {@code plan}, made for {@code problem},
     * from where the problem starts it (around the zones; along the planned turns of a fixed-wing
     * when {@code turnAware}); the tasks' heights come from {@code model}.
     */
    public static List<WayPoint> forPlan(org.uavta.model.OperationModel model, org.uavta.planning.Plan plan,
                                         org.uavta.planning.PlanningProblem problem, String v, boolean turnAware) {
        Point from = problem.vehicle(v).map(org.uavta.planning.ProblemVehicle::start)
                .orElseThrow(() -> new IllegalArgumentException("the problem has no vehicle " + v));
        return new FlightPlans(model).of(plan, problem, v, from, turnAware);
    }

    /** The way-points of a route whose moves are straight; see {@link #of(List, Timeline, Point, double, Function, Function, Curve)}. */
    public static List<WayPoint> of(List<PlanElement> route, Timeline timeline, Point from, Function<String, Double> heightOf,
                                    Function<String, Boolean> isVisit) {
        return of(route, timeline, from, Double.NaN, heightOf, isVisit, Curve.STRAIGHT);
    }

    /**
     * The way-points of a route.
     *
     * @param route       the elements, in time order
     * @param timeline    the plan's timeline
     * @param from        where the vehicle is when the route begins
     * @param fromHeading its heading there (NaN: unknown)
     * @param heightOf    the flight height of a task, by id
     * @param isVisit     whether a task id is a visit
     * @param curve       the points a move passes between its ends (a fixed-wing's turns), each a way-point
     *                    whose expected time is proportional to its distance along the move
     */
    public static List<WayPoint> of(List<PlanElement> route, Timeline timeline, Point from, double fromHeading,
                                    Function<String, Double> heightOf, Function<String, Boolean> isVisit, Curve curve) {
        List<WayPoint> out = new ArrayList<>();
        Point at = from;
        double heading = fromHeading;
        double height = 100;
        // the wait before this element was flown behind the flight's start (Curve#approach)
        boolean approached = false;
        for (int k = 0; k < route.size(); k++) {
            PlanElement e = route.get(k);
            AbsoluteTime start = timeline.toAbsolute(org.uavta.model.PlanTime.ofSeconds(e.start()));
            AbsoluteTime end = timeline.toAbsolute(org.uavta.model.PlanTime.ofSeconds(e.end()));
            if (e instanceof PlanElement.Wait && e.duration() <= GAP) {
                continue;   // the epsilon a PDDL planner leaves between two actions: no hold
            }
            if (e instanceof PlanElement.Move m && m.duration() <= GAP && m.from().distanceTo(m.to()) <= SAME) {
                continue;   // a move of no length and an epsilon of time (a fly-by turn read from PDDL): the flights' way-points join them
            }
            if (e instanceof PlanElement.Move m) {
                moveWayPoints(out, m, curve.between(m.from(), heading, m.to(), PlanElement.nextTaskHeading(route, k + 1)), height, timeline);
                at = m.to();
                heading = Double.NaN;
            } else if (e instanceof PlanElement.Wait w) {
                Optional<Point> behind = behindFlight(route, k, curve, isVisit);
                if (behind.isPresent()) {
                    holdAt(out, at, behind.get(), height, Optional.of(end.plusSeconds(-curve.approach().seconds())), 0, null, null);
                    approached = true;
                } else {
                    holdAt(out, at, w.at(), height, Optional.of(end), 0, null, null);
                }
                at = w.at();
                heading = Double.NaN;
            } else {
                PlanElement.TaskStep s = (PlanElement.TaskStep) e;
                height = heightOf.apply(s.taskId());
                if (Boolean.TRUE.equals(isVisit.apply(s.taskId()))) {
                    holdAt(out, at, s.from(), height, Optional.of(start), s.duration(), s.taskId(), s.taskId());
                } else if (s.from().distanceTo(s.to()) <= SAME) {
                    trackWayPoint(out, s, height, end);
                } else {
                    // a fixed-wing that follows its planned turns reaches a flight's start with the flight's heading;
                    // told to hold there it would loiter and lose that heading: it holds only where the plan waits
                    boolean waits = k > 0 && route.get(k - 1) instanceof PlanElement.Wait w0 && w0.duration() > GAP;
                    Optional<AbsoluteTime> notBefore = curve != Curve.STRAIGHT && curve.turns() && !waits && k > 0 ? Optional.empty()
                            : Optional.of(start);
                    Optional<FlyBy> flyBy = flyBy(route, k, curve, out);
                    if (flyBy.isPresent()) {
                        flyByWayPoints(out, flyBy.get(), (PlanElement.TaskStep) route.get(previousAction(route, k)), s, timeline,
                                heightOf);
                    } else if (approached) {
                        // in from the loiter behind it, along the flight's line, timed to pass the start when the flight starts
                        out.add(new WayPoint(s.from(), height, Optional.of(start), Optional.empty(), 0, Optional.of(s.taskId()),
                                Optional.empty(), false));
                    } else {
                        holdAt(out, at, s.from(), height, notBefore, 0, s.taskId(), null);
                    }
                    out.add(WayPoint.through(s.to(), height, Optional.of(end)).withEnd(Optional.of(s.taskId())));
                }
                approached = false;
                at = s.to();
                heading = Boolean.TRUE.equals(isVisit.apply(s.taskId())) || s.from().distanceTo(s.to()) <= SAME ? Double.NaN
                        : s.from().headingTo(s.to());
            }
        }
        return out;
    }

    /** The way-points of a move: the points its curve passes (each due in proportion to the distance along it), then its end. */
    private static void moveWayPoints(List<WayPoint> out, PlanElement.Move m, List<Point> mid, double height, Timeline timeline) {
        double total = 0;
        Point prev = m.from();
        for (Point p : mid) {
            total += prev.distanceTo(p);
            prev = p;
        }
        total += prev.distanceTo(m.to());
        double walked = 0;
        prev = m.from();
        for (Point p : mid) {
            walked += prev.distanceTo(p);
            prev = p;
            AbsoluteTime due = timeline.toAbsolute(org.uavta.model.PlanTime.ofSeconds(m.start() + m.duration() * walked / total));
            out.add(WayPoint.through(p, height, Optional.of(due)));
        }
        out.add(WayPoint.through(m.to(), height, Optional.of(timeline.toAbsolute(org.uavta.model.PlanTime.ofSeconds(m.end())))));
    }

    /** A track: one way-point at the target (the last one, if it is there already); the task ends on arrival. */
    private static void trackWayPoint(List<WayPoint> out, PlanElement.TaskStep s, double height, AbsoluteTime end) {
        WayPoint last = out.isEmpty() ? null : out.get(out.size() - 1);
        if (last != null && last.point().distanceTo(s.from()) <= SAME) {
            out.set(out.size() - 1, last.withHeight(height).withEnd(Optional.of(s.taskId())));
        } else {
            out.add(WayPoint.through(s.from(), height, Optional.of(end)).withEnd(Optional.of(s.taskId())));
        }
    }

    /** The index of the element before {@code k}, waits and moves of no length of (almost) no time skipped; -1 for none. */
    private static int previousAction(List<PlanElement> route, int k) {
        int j = k - 1;
        while (j >= 0 && (route.get(j) instanceof PlanElement.Wait w && w.duration() <= GAP
                || route.get(j) instanceof PlanElement.Move m && m.duration() <= GAP && m.from().distanceTo(m.to()) <= SAME)) {
            j--;
        }
        return j;
    }

    /**
     * The fly-by turn onto flight {@code k} from the flight just before it, when they meet at its
     * start with no time between them and the last way-point is that flight's end.
     */
    private static Optional<FlyBy> flyBy(List<PlanElement> route, int k, Curve curve, List<WayPoint> out) {
        int j = previousAction(route, k);
        if (curve.flyByRadius() <= 0 || j < 0 || !(route.get(j) instanceof PlanElement.TaskStep f) || out.isEmpty()) {
            return Optional.empty();
        }
        PlanElement.TaskStep s = (PlanElement.TaskStep) route.get(k);
        WayPoint last = out.get(out.size() - 1);
        boolean joined = f.to().distanceTo(s.from()) <= SAME && f.from().distanceTo(f.to()) > SAME && s.start() - f.end() <= GAP
                && last.endsTask().equals(Optional.of(f.taskId())) && last.point().distanceTo(s.from()) <= SAME && !last.holds();
        return joined ? FlyBy.of(f.from(), s.from(), s.to(), curve.flyByRadius()) : Optional.empty();
    }

    /**
     * Replaces the corner way-point that ends flight {@code f} by the fly-by's arc onto flight
     * {@code s}: timed to leave {@code f}'s line when the plan is a lead short of the corner, to
     * cross the bisector (where {@code f} ends and {@code s} begins) when the plan is at the
     * corner, and to join {@code s}'s line a lead after it.
     */
    private static void flyByWayPoints(List<WayPoint> out, FlyBy fb, PlanElement.TaskStep f, PlanElement.TaskStep s, Timeline timeline,
                                       Function<String, Double> heightOf) {
        out.remove(out.size() - 1);
        double in = f.end() - fb.lead() / f.from().distanceTo(f.to()) * f.duration();
        double leave = s.start() + fb.lead() / s.from().distanceTo(s.to()) * s.duration();
        List<Point> arc = fb.arc(ARC_STEP);
        int mid = arc.size() / 2;
        for (int i = 0; i < arc.size(); i++) {
            AbsoluteTime due = timeline.toAbsolute(org.uavta.model.PlanTime.ofSeconds(in + (leave - in) * i / (arc.size() - 1)));
            double h = heightOf.apply(i <= mid ? f.taskId() : s.taskId());
            WayPoint wp = WayPoint.through(arc.get(i), h, Optional.of(due));
            out.add(i == mid ? new WayPoint(arc.get(i), h, Optional.of(due), Optional.empty(), 0, Optional.of(s.taskId()),
                    Optional.of(f.taskId()), false) : wp);
        }
    }

    /**
     * Where a fixed-wing waits instead of wait {@code k} at a flight's start ({@link Approach#behind});
     * empty to wait where the plan says.
     */
    private static Optional<Point> behindFlight(List<PlanElement> route, int k, Curve curve, Function<String, Boolean> isVisit) {
        double wait = route.get(k).duration();
        return PlanElement.flightAfterWait(route, k).filter(f -> !Boolean.TRUE.equals(isVisit.apply(f.taskId())))
                .flatMap(f -> curve.approach().behind(f.from(), f.from().headingTo(f.to()), wait, curve::free));
    }

    /** Holds at {@code p}: on the last way-point if it is there, else on a new one. */
    private static void holdAt(List<WayPoint> out, Point at, Point p, double height, Optional<AbsoluteTime> notBefore,
                               double seconds, String startTask, String endTask) {
        WayPoint last = out.isEmpty() ? null : out.get(out.size() - 1);
        // a visit's way-point is not held longer: its end is when its own hold ends
        boolean visit = last != null && last.startsTask().isPresent() && last.startsTask().equals(last.endsTask());
        if (last != null && last.point().distanceTo(p) <= SAME && !visit) {
            out.set(out.size() - 1, last.withHold(notBefore, seconds, startTask, endTask));
            return;
        }
        out.add(WayPoint.through(p, height, Optional.empty()).withHold(notBefore, seconds, startTask, endTask));
    }
}
