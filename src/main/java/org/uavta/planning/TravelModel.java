package org.uavta.planning;

import org.uavta.model.Point;

/**
 * The one source of distances between places for moves (not for the straight flight of a
 * flight task, which is straight by definition). Straight lines now; a model that routes
 * around no-fly zones plugs in here.
 */
@FunctionalInterface
public interface TravelModel {

    /** Straight-line distances. */
    TravelModel STRAIGHT_LINE = Point::distanceTo;

    /** Length in metres of the path a vehicle flies from {@code a} to {@code b}; 0 iff a equals b. */
    double distance(Point a, Point b);
}
