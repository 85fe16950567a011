package org.uavta.planning.travel;

import java.util.Optional;
import java.util.function.BiPredicate;

import org.uavta.model.Point;

/**
 * How a fixed-wing waits for a flight: it cannot wait at the flight's start and keep the
 * flight's heading, so it loiters on the flight's line {@link #metres} behind the start and
 * leaves the loiter {@link #seconds} before the flight starts, to come in along the line (a
 * holding pattern's inbound leg). The controller's way-points fly it; the problem of the next
 * replanning puts a vehicle where it then is.
 *
 * @param metres  how far behind the start it loiters; 0: it waits at the start
 * @param seconds how long before the flight it leaves the loiter: the longest way in (a half
 *                turn and the leg) at v_max, so that it is on time whatever heading the loiter
 *                ends with
 */
public record Approach(double metres, double seconds) {

    /** Waiting at the start itself: a vehicle that hovers, or travel without turns. */
    public static final Approach NONE = new Approach(0, 0);

    /** The loiter is this many turn radii behind the start. */
    static final double RADII = 4;

    /**
     * A wait is flown behind the start when it lasts this many times {@link #seconds}: long
     * enough to turn away, fly back there and come in again.
     */
    static final double WAITS = 2.0;

    /** The approach of a fixed-wing of turn radius {@code rho} and top speed {@code vMax}; {@link #NONE} for {@code rho} 0. */
    public static Approach of(double rho, double vMax) {
        return rho > 0 ? new Approach(RADII * rho, (RADII + Math.PI) * rho / vMax) : NONE;
    }

    /**
     * Whether a loiter at {@code a} and the way from it to {@code b} keep out of {@code air}: the
     * way crosses no zone and {@code a} lies outside the zones grown by their clearance (at least
     * twice the widest turn radius: room for the loiter around it).
     */
    public static BiPredicate<Point, Point> clearOf(Airspace air) {
        return (a, b) -> !air.blocked(a, b) && !air.inside(a);
    }

    /**
     * Where the vehicle loiters for a wait of {@code waitSeconds} before a flight that starts at
     * {@code start} heading {@code heading}: empty to wait at the start (no approach, a wait too
     * short to fly one, or a way in that {@code free} refuses, e.g. through restricted airspace).
     */
    public Optional<Point> behind(Point start, double heading, double waitSeconds, BiPredicate<Point, Point> free) {
        if (metres <= 0 || waitSeconds < WAITS * seconds) {
            return Optional.empty();
        }
        Point p = Point.of(start.x() - metres * Math.cos(heading), start.y() - metres * Math.sin(heading));
        return free.test(p, start) ? Optional.of(p) : Optional.empty();
    }
}
