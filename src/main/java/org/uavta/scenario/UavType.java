package org.uavta.scenario;

import java.util.Objects;

import org.uavta.model.Point;
import org.uavta.model.Sensor;
import org.uavta.model.Vehicle;

/**
 * A UAV type of the catalogue (thesis Table 8.1).
 *
 * @param name      type name, e.g. {@code fast}
 * @param vMin      minimal speed, m/s
 * @param vOpt      cruise speed, m/s
 * @param vMax      maximal speed, m/s
 * @param endurance flight time of a full vehicle, seconds
 * @param sensor    the sensor on board
 */
public record UavType(String name, double vMin, double vOpt, double vMax, double endurance, Sensor sensor) {

    public UavType {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(sensor, "sensor");
        // the vehicle constructor holds the speed rules; build one to check them
        new Vehicle(name, Point.of(0, 0), endurance, vMin, vOpt, vMax, sensor);
    }

    /** A vehicle of this type. */
    public Vehicle vehicle(String id, Point position, double tRem) {
        return new Vehicle(id, position, tRem, vMin, vOpt, vMax, sensor);
    }
}
