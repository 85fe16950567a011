package org.uavta.planning;

import java.util.List;

import org.uavta.model.Point;
import org.uavta.planning.travel.Airspace;
import org.uavta.planning.travel.Dubins;
import org.uavta.planning.travel.FlyBy;

/**
 * The one source of the length of the paths vehicles fly between tasks (not of the flight of a
 * flight task, which is straight by definition). A path starts at a place with the heading the
 * vehicle has there, or with any heading ({@code NaN}: after a visit's loiter, a hover, or where
 * nothing is known), and ends at a place with the heading the next task needs ({@code NaN}: any).
 */
public interface TravelModel {

    /** Straight lines, whatever the headings: vehicles turn on the spot (the thesis' model). */
    TravelModel STRAIGHT_LINE = new TravelModel() {
        @Override
        public double distance(Point a, Point b) {
            return a.distanceTo(b);
        }

        @Override
        public String toString() {
            return "straight";
        }
    };

    /**
     * Turn-aware travel: a vehicle with a turn radius (a fixed-wing) flies the shortest path of
     * bounded curvature ({@link Dubins}) between the headings given; to a place of any heading (a
     * visit's loiter) the shortest to any heading; from a place of any heading (a loiter, a start
     * whose heading is not known) as if it faced away from where it goes, since the heading a
     * fixed-wing leaves a loiter with is where its hold happened to end. Two headings at one
     * point (two flights that meet at a corner) are joined by a fly-by turn ({@link FlyBy}),
     * which takes no time, up to {@link FlyBy#MAX_TURN}; a sharper turn flies the Dubins loop.
     * A vehicle without a turn radius (it can hover) flies straight.
     */
    TravelModel TURN_AWARE = new TravelModel() {
        @Override
        public double distance(Point a, Point b) {
            return a.distanceTo(b);
        }

        @Override
        public double distance(ProblemVehicle v, Point a, double headingA, Point b, double headingB) {
            double rho = v.turnRadius();
            if (rho <= 0 || a.distanceTo(b) < 1e-9 && (Double.isNaN(headingA) || Double.isNaN(headingB)
                    || FlyBy.flownBy(headingA, headingB))) {
                // hovering; or at the same point with any heading, or with a turn a fly-by takes in no time
                return a.distanceTo(b);
            }
            boolean freeB = Double.isNaN(headingB);
            if (Double.isNaN(headingA) && freeB) {
                // facing away from a point to reach with any heading: a turn onto the tangent through it and the
                // tangent, in closed form (what Dubins.toPoint gives here): d + rho (pi + 2 atan(rho / d))
                double d = a.distanceTo(b);
                return d + rho * (Math.PI + 2 * Math.atan(rho / d));
            }
            if (Double.isNaN(headingA)) {
                // leaving a loiter (or a start of unknown heading): the heading it leaves with is where the
                // hold happened to end, so plan for the worst, facing away from where it goes next
                headingA = a.headingTo(b) + Math.PI;
            }
            if (freeB) {
                return Dubins.toPoint(Dubins.Pose.of(a, headingA), b, rho);
            }
            return Dubins.length(Dubins.Pose.of(a, headingA), Dubins.Pose.of(b, headingB), rho);
        }

        @Override
        public boolean turnAware() {
            return true;
        }

        @Override
        public String toString() {
            return "turn-aware";
        }
    };

    /** Length in metres of the straight way from {@code a} to {@code b}; 0 iff a equals b. */
    double distance(Point a, Point b);

    /**
     * Length in metres of the path {@code v} flies from {@code a}, heading {@code headingA}, to
     * {@code b}, heading {@code headingB} (radians counter-clockwise from east; {@code NaN}: any).
     * The default ignores the headings.
     */
    default double distance(ProblemVehicle v, Point a, double headingA, Point b, double headingB) {
        return distance(a, b);
    }

    /** Whether headings matter: the planner then tells poses apart. */
    default boolean turnAware() {
        return false;
    }

    /**
     * The straight-way lengths ({@link #distance(Point, Point)}) between every two of
     * {@code points}, {@code +inf} where there is no way: a travel matrix.
     */
    default double[][] distances(List<Point> points) {
        int n = points.size();
        double[][] out = new double[n][n];
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                out[i][j] = i == j ? 0 : distance(points.get(i), points.get(j));
            }
        }
        return out;
    }

    /** The restricted airspace this model keeps out of ({@link Airspace#NONE} for none). */
    default Airspace airspace() {
        return Airspace.NONE;
    }

    /** The model beneath the airspace: this one when it avoids nothing. */
    /**
     * The restricted airspace vehicle {@code v} keeps out of: {@link #airspace()} grown to what
     * its turn needs ({@link Airspace#forTurnRadius}).
     */
    default Airspace airspace(ProblemVehicle v) {
        return airspace().forTurnRadius(v.turnRadius());
    }

    /**
     * This model with one airspace for every vehicle: {@link #airspace()} grown to the largest
     * clearance any of {@code vehicles} needs (for a planner that cannot tell vehicles' airspace
     * apart; its plans keep every vehicle's).
     */
    default TravelModel uniformFor(java.util.Collection<ProblemVehicle> vehicles) {
        double rho = vehicles.stream().mapToDouble(ProblemVehicle::turnRadius).max().orElse(0);
        return base().avoiding(airspace().forTurnRadius(rho));
    }

    default TravelModel base() {
        return this;
    }

    /** This model keeping out of {@code airspace} (this one itself when the airspace is empty). */
    default TravelModel avoiding(Airspace airspace) {
        return airspace.isEmpty() ? base() : new AvoidingTravel(base(), airspace);
    }
}
