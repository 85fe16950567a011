package org.uavta.planning;

import java.util.List;
import java.util.Objects;

import org.uavta.model.Point;
import org.uavta.planning.travel.Airspace;

/**
 * A travel model that keeps out of restricted airspace: a move whose straight way is free is
 * measured by the model beneath (straight, or a fixed-wing's turns); one the zones block is the
 * shortest path around them ({@link Airspace#distance}), infinite where there is none. Under
 * turn-aware travel the path around the zones is measured by its straight pieces, a lower bound
 * on what a fixed-wing flies at its corners; the clearance (at least twice the largest turn
 * radius, {@link org.uavta.model.Constants#clearanceFor}) keeps its swing outside the zones.
 */
final class AvoidingTravel implements TravelModel {

    private final TravelModel base;
    private final Airspace airspace;

    AvoidingTravel(TravelModel base, Airspace airspace) {
        this.base = Objects.requireNonNull(base, "base");
        this.airspace = Objects.requireNonNull(airspace, "airspace");
    }

    @Override
    public double distance(Point a, Point b) {
        if (!airspace.blocked(a, b)) {
            return base.distance(a, b);
        }
        return airspace.distance(a, b).orElse(Double.POSITIVE_INFINITY);
    }

    @Override
    public double distance(ProblemVehicle v, Point a, double headingA, Point b, double headingB) {
        // each vehicle keeps its own clearance: a fixed-wing's turn needs more than a quad's hover
        Airspace own = airspace(v);
        if (!own.blocked(a, b)) {
            return base.distance(v, a, headingA, b, headingB);
        }
        return own.distance(a, b).orElse(Double.POSITIVE_INFINITY);
    }

    @Override
    public double[][] distances(List<Point> points) {
        return base == STRAIGHT_LINE ? airspace.distances(points) : TravelModel.super.distances(points);
    }

    @Override
    public boolean turnAware() {
        return base.turnAware();
    }

    @Override
    public Airspace airspace() {
        return airspace;
    }

    @Override
    public TravelModel base() {
        return base;
    }

    @Override
    public String toString() {
        return base + " avoiding " + airspace;
    }
}
