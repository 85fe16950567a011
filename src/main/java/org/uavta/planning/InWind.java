package org.uavta.planning;

import java.util.List;
import java.util.Optional;

import org.uavta.model.Point;
import org.uavta.model.Wind;
import org.uavta.planning.travel.Airspace;
import org.uavta.planning.travel.FlyBy;

/**
 * Travel times in a steady wind, for every consumer of the travel model (the planners, the
 * validator, the PDDL encoding, the way-points): the one place where wind meets the paths.
 * <ul>
 *   <li>A straight leg (a hovering vehicle, the thesis' straight model, a flight task) is flown
 *       at the ground speed its course gives at v_opt ({@link Wind#groundSpeed}); a path
 *       around no-fly zones is its legs so flown.</li>
 *   <li>A fixed-wing under turn-aware travel flies a path of bounded curvature in the air (its
 *       turns at its turn radius relative to the air), which the wind carries over the ground
 *       (a trochoid): the time is the T that solves {@code T = L(b - w T) / v}, L the length
 *       of the Dubins path in the air frame from the start pose to the goal pose moved against
 *       the wind by {@code w T} (the moving-target construction of McGee and Hedrick), with
 *       every heading the crab heading of its ground course. On a straight line this is the
 *       straight leg's time.</li>
 *   <li>A course that cannot be flown (crosswind or headwind at least v_opt) takes forever:
 *       {@code +inf}, which every planner treats as no way.</li>
 * </ul>
 * In still air each time is the travel model's length at v_opt, to the bit.
 */
public final class InWind {

    private InWind() {
    }

    /** Seconds {@code v} needs from {@code a} (ground heading {@code ha}, NaN: any) to {@code b} ({@code hb}) under {@code travel}. */
    public static double moveTime(TravelModel travel, Wind w, ProblemVehicle v, Point a, double ha, Point b, double hb) {
        if (w.isCalm()) {
            return travel.distance(v, a, ha, b, hb) / v.vOpt();
        }
        if (a.distanceTo(b) < 1e-9 && (Double.isNaN(ha) || Double.isNaN(hb) || FlyBy.flownBy(ha, hb) || v.turnRadius() <= 0
                || !travel.turnAware())) {
            return 0;
        }
        Airspace own = travel.airspace(v);
        if (!own.isEmpty() && own.blocked(a, b)) {
            Optional<List<Point>> path = own.path(a, b);
            return path.map(ps -> polyline(w, v.vOpt(), ps)).orElse(Double.POSITIVE_INFINITY);
        }
        if (!travel.turnAware() || v.turnRadius() <= 0) {
            return straight(w, v.vOpt(), a, b);
        }
        return turning(travel.base(), w, v, a, ha, b, hb);
    }

    /** Seconds of a straight leg from {@code a} to {@code b} at airspeed {@code speed}; +inf if its course cannot be flown. */
    public static double straight(Wind w, double speed, Point a, Point b) {
        double d = a.distanceTo(b);
        if (d < 1e-9) {
            return 0;
        }
        double g = w.groundSpeed(speed, a.headingTo(b));
        return Double.isNaN(g) ? Double.POSITIVE_INFINITY : d / g;
    }

    private static double polyline(Wind w, double speed, List<Point> ps) {
        double t = 0;
        for (int i = 1; i < ps.size(); i++) {
            t += straight(w, speed, ps.get(i - 1), ps.get(i));
        }
        return t;
    }

    /** The moving-target time of a fixed-wing; +inf if a heading's course cannot be flown. */
    private static double turning(TravelModel base, Wind w, ProblemVehicle v, Point a, double ha, Point b, double hb) {
        double speed = v.vOpt();
        double ax = Double.isNaN(ha) ? Double.NaN : airHeading(w, speed, ha);
        double bx = Double.isNaN(hb) ? Double.NaN : airHeading(w, speed, hb);
        if (!Double.isNaN(ha) && Double.isNaN(ax) || !Double.isNaN(hb) && Double.isNaN(bx)) {
            return Double.POSITIVE_INFINITY;
        }
        // the gap between the air path's time and T; positive until T is enough
        java.util.function.DoubleUnaryOperator gap = t -> base.distance(v, a, ax, moved(b, w, t), bx) / speed - t;
        double lo = 0;
        double hi = Math.max(1e-3, a.distanceTo(b) / speed);
        // the gap falls at least at rate 1 - |w| / v once T exceeds the air path: double until it is below zero
        for (int i = 0; i < 60 && gap.applyAsDouble(hi) > 0; i++) {
            lo = hi;
            hi *= 2;
        }
        if (gap.applyAsDouble(hi) > 0) {
            return Double.POSITIVE_INFINITY;
        }
        for (int i = 0; i < 50 && hi - lo > 1e-6; i++) {
            double mid = (lo + hi) / 2;
            if (gap.applyAsDouble(mid) > 0) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return hi;
    }

    /** Where goal {@code b} lies in the frame of the air after {@code t} seconds: moved against the wind. */
    private static Point moved(Point b, Wind w, double t) {
        return Point.of(b.x() - w.x() * t, b.y() - w.y() * t);
    }

    /** The crab heading of ground course {@code chi} at {@code speed}; NaN if that course cannot be flown. */
    private static double airHeading(Wind w, double speed, double chi) {
        return Double.isNaN(w.groundSpeed(speed, chi)) ? Double.NaN : w.heading(speed, chi);
    }

    /**
     * The ground track of the move {@link #moveTime} times for a fixed-wing under turn-aware
     * travel: the air-frame path of bounded curvature carried by the wind (each point of it
     * {@code s} metres along moved by {@code w s / v}), at points at most {@code step} metres
     * apart along the air path, its ends included; empty where the move has no such path (a
     * course it cannot fly, or headings not known).
     */
    public static List<Point> groundTrack(TravelModel travel, Wind w, ProblemVehicle v, Point a, double ha, Point b, double hb,
                                          double step) {
        double t = moveTime(travel, w, v, a, ha, b, hb);
        double speed = v.vOpt();
        if (!Double.isFinite(t) || Double.isNaN(ha) || v.turnRadius() <= 0) {
            return List.of();
        }
        double ax = airHeading(w, speed, ha);
        double bx = Double.isNaN(hb) ? Double.NaN : airHeading(w, speed, hb);
        org.uavta.planning.travel.Dubins.Path air = org.uavta.planning.travel.Dubins.between(a, ax, moved(b, w, t), bx, v.turnRadius());
        int n = Math.max(1, (int) Math.ceil(air.length() / step));
        List<Point> out = new java.util.ArrayList<>(n + 1);
        for (int i = 0; i <= n; i++) {
            double s = air.length() * i / n;
            Point p = air.at(s).point();
            out.add(Point.of(p.x() + w.x() * s / speed, p.y() + w.y() * s / speed));
        }
        return out;
    }

    /** Seconds {@code v} flies flight task {@code t} (straight, at v_opt over the ground of its course); its own duration otherwise. */
    public static double taskTime(Wind w, ProblemTask t, ProblemVehicle v, boolean reversed) {
        if (w.isCalm() || t.kind() != TaskKind.FLIGHT) {
            return t.duration(v);
        }
        return reversed ? straight(w, v.vOpt(), t.b(), t.a()) : straight(w, v.vOpt(), t.a(), t.b());
    }
}
