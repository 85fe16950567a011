package org.uavta.control;

import java.util.Objects;

import org.uavta.model.AbsoluteTime;
import org.uavta.model.WayPoint;

/**
 * A vehicle reached a way-point ({@link Phase#ARRIVED}, only for a way-point it holds at)
 * or is done with it: it arrived, held as long as the way-point asked, and leaves
 * ({@link Phase#DONE}).
 *
 * @param phase      arrived (hold way-points only) or done
 * @param vehicleId  the vehicle
 * @param wayPoint   the way-point
 * @param arrivedAt  when it came within reach
 * @param holdStart  when its hold begins: {@code max(arrivedAt, notBefore)}
 * @param doneAt     when it left (for {@link Phase#ARRIVED}: when it will leave, if nothing changes)
 */
public record WayPointEvent(Phase phase, String vehicleId, WayPoint wayPoint, AbsoluteTime arrivedAt, AbsoluteTime holdStart,
                            AbsoluteTime doneAt) {

    /** Which moment. */
    public enum Phase {
        /** The vehicle came within reach of a way-point it holds at. */
        ARRIVED,
        /** The vehicle leaves the way-point. */
        DONE
    }

    public WayPointEvent {
        Objects.requireNonNull(phase, "phase");
        Objects.requireNonNull(vehicleId, "vehicleId");
        Objects.requireNonNull(wayPoint, "wayPoint");
        Objects.requireNonNull(arrivedAt, "arrivedAt");
        Objects.requireNonNull(holdStart, "holdStart");
        Objects.requireNonNull(doneAt, "doneAt");
    }
}
