package org.uavta.scenario;

import java.util.Objects;

import org.uavta.model.Payload;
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
 * @param payload   what it carries
 * @param turnRateDegPerS how fast it turns when it cannot hover, degrees per second
 * @param jsbsim    the JSBSim aircraft that flies it under {@code --sim jsbsim} (a fixed-wing's; e.g. {@code c172x})
 */
public record UavType(String name, double vMin, double vOpt, double vMax, double endurance, Payload payload, double turnRateDegPerS,
                      java.util.Optional<String> jsbsim) {

    /** A type that names no JSBSim aircraft. */
    public UavType(String name, double vMin, double vOpt, double vMax, double endurance, Payload payload, double turnRateDegPerS) {
        this(name, vMin, vOpt, vMax, endurance, payload, turnRateDegPerS, java.util.Optional.empty());
    }

    /** A type that carries one visible-light camera (the thesis' types), at the default turn rate. */
    public UavType(String name, double vMin, double vOpt, double vMax, double endurance, Sensor camera) {
        this(name, vMin, vOpt, vMax, endurance, Payload.camera(camera), Vehicle.DEFAULT_TURN_RATE);
    }

    public UavType {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(payload, "payload");
        Objects.requireNonNull(jsbsim, "jsbsim");
        // the vehicle constructor holds the speed rules; build one to check them
        new Vehicle(name, Point.of(0, 0), endurance, vMin, vOpt, vMax, payload, turnRateDegPerS);
    }

    /** A vehicle of this type. */
    public Vehicle vehicle(String id, Point position, double tRem) {
        return new Vehicle(id, position, tRem, vMin, vOpt, vMax, payload, turnRateDegPerS);
    }
}
