package org.uavta.scenario;

import java.util.Objects;

import org.uavta.model.Vehicle;

/**
 * A vehicle of a scenario's fleet.
 *
 * @param type    name of its UAV type
 * @param vehicle the vehicle at its starting position
 * @param home    where it goes home to (lands): its starting position unless the scenario says
 * @param jsbsim  the JSBSim aircraft its type names (flown under {@code --sim jsbsim}), if any
 */
public record FleetEntry(String type, Vehicle vehicle, org.uavta.model.Point home, java.util.Optional<String> jsbsim) {

    public FleetEntry {
        Objects.requireNonNull(type, "type");
        Objects.requireNonNull(vehicle, "vehicle");
        Objects.requireNonNull(home, "home");
        Objects.requireNonNull(jsbsim, "jsbsim");
    }

    /** A vehicle whose type names no JSBSim aircraft. */
    public FleetEntry(String type, Vehicle vehicle, org.uavta.model.Point home) {
        this(type, vehicle, home, java.util.Optional.empty());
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
