package org.uavta.control;

import org.uavta.model.Point;
import org.uavta.model.Vehicle;
import org.uavta.planning.travel.Airspace;

/** How long a vehicle takes to fly home, as it will fly it: what the controller's failsafe sends it home by. */
final class HomeFlight {

    /** The share added to the estimate ({@link #seconds}). */
    static final double MARGIN = 0.10;
    /** The seconds added after it. */
    static final double MARGIN_S = 1.0;

    private HomeFlight() {
    }

    /**
     * The flight of {@code v} from {@code at} home to {@code h}, s: the shortest path around the
     * zones of {@code air} and, for a fixed-wing, a turn from the worst heading (facing away:
     * {@code d + rho (pi + 2 atan(rho / d))}), at v_opt, plus {@link #MARGIN} of that and
     * {@link #MARGIN_S} for leaving a loiter and the simulator's or autopilot's way of flying it.
     * In wind the way is flown at the ground speed of the course home (the turn at the airspeed,
     * less the wind); {@code +inf} when the wind leaves no way home.
     */
    static double seconds(Vehicle v, Point at, Point h, Airspace air, org.uavta.model.Wind wind) {
        double d = air.distance(at, h).orElse(at.distanceTo(h));
        double rho = v.turnRadius();
        double turn = rho > 0 && d > 1e-9 ? rho * (Math.PI + 2 * Math.atan(rho / d)) : 0;
        if (wind.isCalm()) {
            return (d + turn) / v.vOpt() * (1 + MARGIN) + MARGIN_S;
        }
        double g = d > 1e-9 ? wind.groundSpeed(v.vOpt(), at.headingTo(h)) : v.vOpt();
        double slowest = v.vOpt() - wind.speed();
        if (Double.isNaN(g) || turn > 0 && slowest <= 0) {
            return Double.POSITIVE_INFINITY;
        }
        return (d / g + (turn > 0 ? turn / slowest : 0)) * (1 + MARGIN) + MARGIN_S;
    }
}
