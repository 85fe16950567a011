package org.uavta.model;

import java.util.Objects;
import java.util.Optional;

import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;

/**
 * A way-point of a vehicle's flight plan (thesis 7.4).
 *
 * @param point        where to fly
 * @param height       flight height, metres
 * @param expectedAt   when the plan expects the vehicle there (the simulator may fly faster, up to v_max, to keep it), if known
 * @param notBefore    stay (hover or loiter) until then before going on, if set
 * @param holdSeconds  then stay this long more (a visit); 0 for none
 * @param startsTask   the task that begins when the vehicle leaves this way-point (a flight's A, a visit's point), if any
 * @param endsTask     the task that ends when this way-point is done (a flight's B, a visit's point, a track's target), if any
 * @param tracking     whether it is part of tracking a target
 */
public record WayPoint(Point point, double height, Optional<AbsoluteTime> expectedAt, Optional<AbsoluteTime> notBefore,
                       double holdSeconds, Optional<String> startsTask, Optional<String> endsTask, boolean tracking) {

    public WayPoint {
        Objects.requireNonNull(point, "point");
        Objects.requireNonNull(expectedAt, "expectedAt");
        Objects.requireNonNull(notBefore, "notBefore");
        Objects.requireNonNull(startsTask, "startsTask");
        Objects.requireNonNull(endsTask, "endsTask");
        if (!(holdSeconds >= 0)) {
            throw new IllegalArgumentException("holdSeconds (" + holdSeconds + ") must be >= 0");
        }
    }

    /** A plain way-point to fly through. */
    public static WayPoint through(Point p, double height, Optional<AbsoluteTime> expectedAt) {
        return new WayPoint(p, height, expectedAt, Optional.empty(), 0, Optional.empty(), Optional.empty(), false);
    }

    /** A way-point to wait at until {@code until} (a loiter for a fixed-wing, a hover for a VTOL). */
    public static WayPoint waitAt(Point p, double height, AbsoluteTime until) {
        return new WayPoint(p, height, Optional.empty(), Optional.of(until), 0, Optional.empty(), Optional.empty(), false);
    }

    /** A way-point of a tracking: fly there and on, around the target. */
    public static WayPoint tracking(Point p, double height) {
        return new WayPoint(p, height, Optional.empty(), Optional.empty(), 0, Optional.empty(), Optional.empty(), true);
    }

    /** A visit: the task starts on arrival, the vehicle holds {@code holdSeconds}, and the task ends. */
    public static WayPoint visit(Point p, double height, double holdSeconds, String taskId) {
        return new WayPoint(p, height, Optional.empty(), Optional.empty(), holdSeconds, Optional.of(taskId), Optional.of(taskId), false);
    }

    /** The same way-point, ending {@code taskId} when it is reached (or nothing, for empty). */
    public WayPoint withEnd(Optional<String> taskId) {
        return new WayPoint(point, height, expectedAt, notBefore, holdSeconds, startsTask, taskId, tracking);
    }

    /** The same way-point at another place. */
    public WayPoint at(Point p) {
        return new WayPoint(p, height, expectedAt, notBefore, holdSeconds, startsTask, endsTask, tracking);
    }

    /** The same way-point at another height. */
    public WayPoint withHeight(double h) {
        return new WayPoint(point, h, expectedAt, notBefore, holdSeconds, startsTask, endsTask, tracking);
    }

    /** The same way-point with another hold, seconds. */
    public WayPoint withHoldSeconds(double seconds) {
        return new WayPoint(point, height, expectedAt, notBefore, seconds, startsTask, endsTask, tracking);
    }

    /** Whether the vehicle stays at this way-point for a while. */
    public boolean holds() {
        return notBefore.isPresent() || holdSeconds > 0;
    }

    /** The same way-point where task {@code taskId} starts, not left before {@code notBeforeTime} (the later of both, if it had one). */
    public WayPoint withStart(String taskId, Optional<AbsoluteTime> notBeforeTime) {
        return new WayPoint(point, height, expectedAt, laterOf(notBefore, notBeforeTime), holdSeconds, Optional.of(taskId), endsTask, tracking);
    }

    /**
     * The same way-point held {@code seconds} longer and not left before {@code notBeforeTime};
     * it starts {@code startTask} and ends {@code endTask} too (null: as before).
     */
    public WayPoint withHold(Optional<AbsoluteTime> notBeforeTime, double seconds, String startTask, String endTask) {
        return new WayPoint(point, height, expectedAt, laterOf(notBefore, notBeforeTime), holdSeconds + seconds,
                startTask != null ? Optional.of(startTask) : startsTask, endTask != null ? Optional.of(endTask) : endsTask, tracking);
    }

    private static Optional<AbsoluteTime> laterOf(Optional<AbsoluteTime> a, Optional<AbsoluteTime> b) {
        if (a.isEmpty()) {
            return b;
        }
        if (b.isEmpty()) {
            return a;
        }
        return Optional.of(a.get().isAfter(b.get()) ? a.get() : b.get());
    }
}
