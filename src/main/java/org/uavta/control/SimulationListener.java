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
}
