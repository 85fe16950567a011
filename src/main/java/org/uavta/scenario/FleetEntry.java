package org.uavta.scenario;

import java.util.Objects;

import org.uavta.model.Vehicle;

/**
 * A vehicle of a scenario's fleet.
 *
 * @param type    name of its UAV type
 * @param vehicle the vehicle at its starting position
 * @param home    where it goes home to (lands): its starting position unless the scenario says
 */
public record FleetEntry(String type, Vehicle vehicle, org.uavta.model.Point home) {

    public FleetEntry {
        Objects.requireNonNull(type, "type");
        Objects.requireNonNull(vehicle, "vehicle");
        Objects.requireNonNull(home, "home");
    }

    /** A vehicle that goes home to where it starts. */
    public FleetEntry(String type, Vehicle vehicle) {
        this(type, vehicle, vehicle.position());
    }

    /** The vehicle's id. */
    public String id() {
        return vehicle.id();
    }
}
