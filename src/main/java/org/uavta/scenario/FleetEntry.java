package org.uavta.scenario;

import java.util.Objects;

import org.uavta.model.Vehicle;

/**
 * A vehicle of a scenario's fleet.
 *
 * @param type    name of its UAV type
 * @param vehicle the vehicle at its starting position
 */
public record FleetEntry(String type, Vehicle vehicle) {

    public FleetEntry {
        Objects.requireNonNull(type, "type");
        Objects.requireNonNull(vehicle, "vehicle");
    }

    /** The vehicle's id. */
    public String id() {
        return vehicle.id();
    }
}
