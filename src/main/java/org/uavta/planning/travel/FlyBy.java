package org.uavta.planning.travel;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

import org.uavta.model.Point;

/**
 * A fly-by turn: how a fixed-wing joins two legs that meet at a corner, the way an autopilot
 * flies a way-point it is not told to pass over. It leaves the inbound leg {@link #lead()}
 * metres before the corner, flies a circular arc of radius {@link #radius()} tangent to both
 * legs, and joins the outbound leg as far after it; the arc passes {@link #cut()} metres inside
 * the corner. The arc is shorter than the two leads it replaces, and the vehicle flies it
 * slower (at {@code v * turn / (2 tan(turn / 2))}, at least 0.6 v for the largest turn), so it
 * passes the corner's bisector when the plan says it is at the corner and rejoins the outbound
 * leg on time: in the travel model a fly-by takes no time.
 *
 * <p>Turns up to {@link #MAX_TURN} are flown by; a sharper one is no fly-by (the travel model
 * charges the loop a Dubins path takes). On legs shorter than two leads the lead is cut to half
 * the shorter leg and the arc is tighter than the vehicle's radius, which its slower speed
 * allows down to about half that radius.
 *
 * @param corner the point where the legs meet
 * @param turn   the change of heading, radians in (0, {@link #MAX_TURN}]
 * @param left   whether it turns left (counter-clockwise)
 * @param radius the arc's radius, metres
 * @param lead   the distance from the corner at which the arc leaves and joins the legs, metres
 * @param in     the inbound leg's direction, radians counter-clockwise from east
 */
public record FlyBy(Point corner, double turn, boolean left, double radius, double lead, double in) {

    /** The sharpest turn flown by, radians (120 degrees). */
    public static final double MAX_TURN = Math.toRadians(120);

    /** Turns smaller than this (radians) are no turn: the legs are one straight line. */
    public static final double NO_TURN = 1e-6;

    /** The change of heading from {@code headingIn} to {@code headingOut}, radians in [0, pi]. */
    public static double turn(double headingIn, double headingOut) {
        return Math.abs(Math.IEEEremainder(headingOut - headingIn, 2 * Math.PI));
    }

    /** Whether a fixed-wing flies from heading {@code headingIn} to {@code headingOut} at one point by a fly-by turn. */
    public static boolean flownBy(double headingIn, double headingOut) {
        return turn(headingIn, headingOut) <= MAX_TURN + 1e-9;
    }

    /**
     * The fly-by of a vehicle of turn radius {@code rho} from the leg {@code from} to
     * {@code corner} onto the leg {@code corner} to {@code to}; empty when the legs are one
     * straight line, either is of zero length, or the turn is sharper than {@link #MAX_TURN}.
     */
    public static Optional<FlyBy> of(Point from, Point corner, Point to, double rho) {
        double l1 = from.distanceTo(corner);
        double l2 = corner.distanceTo(to);
        if (!(rho > 0) || l1 < 1e-9 || l2 < 1e-9) {
            return Optional.empty();
        }
        double h1 = from.headingTo(corner);
        double h2 = corner.headingTo(to);
        double turn = turn(h1, h2);
        if (turn < NO_TURN || turn > MAX_TURN + 1e-9) {
            return Optional.empty();
        }
        double tan = Math.tan(turn / 2);
        double lead = Math.min(rho * tan, Math.min(l1, l2) / 2);
        boolean left = Math.IEEEremainder(h2 - h1, 2 * Math.PI) > 0;
        return Optional.of(new FlyBy(corner, turn, left, lead / tan, lead, h1));
    }

    /** Where the arc leaves the inbound leg. */
    public Point entry() {
        return Point.of(corner.x() - lead * Math.cos(in), corner.y() - lead * Math.sin(in));
    }

    /** Where the arc joins the outbound leg. */
    public Point exit() {
        double out = in + (left ? turn : -turn);
        return Point.of(corner.x() + lead * Math.cos(out), corner.y() + lead * Math.sin(out));
    }

    /** How far inside the corner the arc passes, metres: what a fly-by leaves unflown of the legs' ends. */
    public double cut() {
        return radius / Math.cos(turn / 2) - radius;
    }

    /** The arc's length, metres. */
    public double arcLength() {
        return radius * turn;
    }

    /**
     * Points along the arc from {@link #entry()} to {@link #exit()}, both included, at most
     * {@code maxStep} radians of turn apart; the arc's midpoint, on the corner's bisector, is
     * one of them (index {@code size / 2}).
     */
    public List<Point> arc(double maxStep) {
        int half = Math.max(1, (int) Math.ceil(turn / 2 / maxStep));
        double side = left ? 1 : -1;
        Point e = entry();
        // the centre lies beside the inbound leg, on the side it turns to
        double cx = e.x() - side * radius * Math.sin(in);
        double cy = e.y() + side * radius * Math.cos(in);
        double phi0 = Math.atan2(e.y() - cy, e.x() - cx);
        List<Point> out = new ArrayList<>(2 * half + 1);
        for (int k = 0; k <= 2 * half; k++) {
            double phi = phi0 + side * turn * k / (2 * half);
            out.add(Point.of(cx + radius * Math.cos(phi), cy + radius * Math.sin(phi)));
        }
        return out;
    }
}
