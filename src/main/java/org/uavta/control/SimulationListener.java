package org.uavta.control;

import org.uavta.model.Vehicle;

/**
 * What a simulator tells the controller. Called on the simulation thread, one call at a time.
 */
public interface SimulationListener {

    /** A vehicle was registered; it spawns later, so its position may not be final yet. */
    void vehicleRegistered(Vehicle description);

    /** A vehicle reached a way-point it holds at, or is done with a way-point. */
    void wayPointReached(WayPointEvent event);

    /**
     * A vehicle entered an active no-fly zone the simulator was told of
     * ({@link Simulator#setNoFlyZones}). Called once per entry. The default does nothing.
     */
    default void incursion(String vehicleId, String zoneId, org.uavta.model.AbsoluteTime at, org.uavta.model.Point where) {
    }

    /** The vehicle is gone (crashed, shot down, switched off): it will never be heard again unless it rejoins. */
    default void vehicleLost(String vehicleId, org.uavta.model.AbsoluteTime at) {
    }

    /**
     * Telemetry: the vehicle was heard from at {@code at}. A simulator with links calls it at
     * least once a second per vehicle whose link is up; the controller takes a vehicle it has
     * heard from before and then hears nothing from for its link timeout as lost until it is
     * heard again. A simulator that never calls it has no link losses.
     */
    default void heard(String vehicleId, org.uavta.model.AbsoluteTime at) {
    }
}
