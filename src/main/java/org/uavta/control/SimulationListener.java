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
}
