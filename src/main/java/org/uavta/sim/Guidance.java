package org.uavta.sim;

import java.util.Iterator;

import org.uavta.model.Point;
import org.uavta.model.WayPoint;

/** The bundled simulator's guidance of a fixed-wing: which course to fly, to a way-point or on a loiter. */
final class Guidance {

    /**
     * How far ahead along its legs an aircraft of the dynamics steers, in its turn radii (at least
     * 100 m): measured on the JSBSim scenarios, 0.5 weaves and 2.0 cuts the planned turns (docs/jsbsim.md).
     */
    static final double LOOKAHEAD = 1.3;

    /**
     * The height a fixed-wing appears at and flies until a way-point gives it one, metres. Plans
     * are two-dimensional (a climb is not planned), so that an aircraft of the dynamics starts at
     * about the height the JSBSim scenarios fly at.
     */
    static final double DEFAULT_HEIGHT = 300;

    private Guidance() {
    }

    /** The heading turned toward {@code desired} by at most {@code max} radians, the short way round. */
    static double turned(double heading, double desired, double max) {
        double diff = Math.atan2(Math.sin(desired - heading), Math.cos(desired - heading));
        return heading + Math.max(-max, Math.min(max, diff));
    }

    /**
     * Loiter: the tangent of a circle of radius {@code radius} around {@code c}, pulled back to
     * the circle in proportion to how far off it the vehicle at {@code (x, y)} is; its heading
     * when it is at the centre.
     */
    static double loiter(Point c, double x, double y, double heading, double radius) {
        double rx = x - c.x();
        double ry = y - c.y();
        double r = Math.hypot(rx, ry);
        if (r < 1e-6) {
            return heading;
        }
        double radial = Math.atan2(ry, rx);
        double correction = Math.max(-1, Math.min(1, (r - radius) / radius)) * (Math.PI / 2);
        return radial + Math.PI / 2 + correction;
    }

    /**
     * The course for an aircraft of the dynamics at {@code (x, y)}: toward a carrot {@code look}
     * metres ahead of it along the legs it is to fly, from its projection onto the leg from
     * {@code from} to the first of {@code plan}, on through the way-points after (to a hold at
     * most), as an autopilot's L1 guidance does; so that it flies the line rather than weaving
     * onto each near way-point.
     */
    static double carrot(Point from, Iterable<WayPoint> plan, double x, double y, double look) {
        Iterator<WayPoint> next = plan.iterator();
        Point legEnd = next.next().point();
        double lx = legEnd.x() - from.x();
        double ly = legEnd.y() - from.y();
        double len = Math.hypot(lx, ly);
        if (len < 1e-6) {
            return Math.atan2(legEnd.y() - y, legEnd.x() - x);
        }
        double along = Math.max(0, Math.min(len, ((x - from.x()) * lx + (y - from.y()) * ly) / len));
        Point at = Point.of(from.x() + along * lx / len, from.y() + along * ly / len);
        double left = look;
        while (true) {
            double rest = at.distanceTo(legEnd);
            if (left <= rest) {
                double f = left / rest;
                return Math.atan2(at.y() + f * (legEnd.y() - at.y()) - y, at.x() + f * (legEnd.x() - at.x()) - x);
            }
            left -= rest;
            at = legEnd;
            WayPoint w = next.hasNext() ? next.next() : null;
            if (w == null || w.holds()) {
                Point end = w == null ? legEnd : w.point();
                return Math.atan2(end.y() - y, end.x() - x);
            }
            legEnd = w.point();
        }
    }
}
