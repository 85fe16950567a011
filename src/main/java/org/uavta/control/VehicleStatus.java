package org.uavta.control;

import java.util.Objects;
import java.util.Optional;
import java.util.OptionalDouble;

/**
 * A vehicle as the controller sees it at one moment: what an operator's status line shows.
 *
 * @param vehicleId     the vehicle
 * @param state         one of {@code flying} (way-points to fly), {@code idle} (none: it holds where it is),
 *                      {@code tracking}, {@code held} (out of a zone just added, until the next plan),
 *                      {@code going home}, {@code out} (lost, silent, landed), {@code not registered}
 * @param why           why it is out (empty unless {@code out})
 * @param task          the task it executes, if any
 * @param enduranceLeft seconds of flight left (NaN when not registered)
 * @param reserve       the seconds of endurance it keeps in reserve (the flight home is planned to keep them)
 * @param heardAgo      seconds since it was last heard, if its simulator reports telemetry
 */
public record VehicleStatus(String vehicleId, String state, Optional<String> why, Optional<String> task, double enduranceLeft,
                            double reserve, OptionalDouble heardAgo) {

    public VehicleStatus {
        Objects.requireNonNull(vehicleId, "vehicleId");
        Objects.requireNonNull(state, "state");
        Objects.requireNonNull(why, "why");
        Objects.requireNonNull(task, "task");
        Objects.requireNonNull(heardAgo, "heardAgo");
    }
}
