package org.uavta.model;

/**
 * A mission cannot be decomposed yet because the operation has no vehicle whose sensor fixes
 * its geometry (a mapping's or a search's swath width). The model keeps the mission and
 * decomposes it once a vehicle is there; it is no error of the mission.
 */
public final class NoVehicleException extends IllegalArgumentException {

    /** The exception for a mission, with why it waits. */
    public NoVehicleException(String message) {
        super(message);
    }
}
