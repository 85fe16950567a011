package org.uavta.planning;

import java.util.Objects;

import org.uavta.model.Point;
import org.uavta.model.Requirement;

/**
 * An open elementary task as one planning problem sees it, in plan-relative seconds.
 *
 * @param id             task id (as in the operation model)
 * @param missionId      its mission
 * @param kind           flight, visit or track
 * @param a              flight start A, or the point of a visit or track
 * @param b              flight end B; equal to {@code a} for a visit or track
 * @param reversible     whether a flight may be flown B to A
 * @param visitDuration  duration of a visit in seconds (0 for other kinds)
 * @param earliest       earliest start, may be negative (no constraint before the plan starts)
 * @param latest         latest end, {@code Double.POSITIVE_INFINITY} for none
 * @param targetMinSpeed track only: target's minimal speed
 * @param targetMaxSpeed track only: target's maximal speed
 * @param priority       weight for objectives that weigh completion times, &gt; 0
 * @param requires       what the vehicle must carry
 */
public record ProblemTask(String id, String missionId, TaskKind kind, Point a, Point b, boolean reversible,
                          double visitDuration, double earliest, double latest, double targetMinSpeed,
                          double targetMaxSpeed, double priority, Requirement requires) {

    /** A task with no requirement on the payload. */
    public ProblemTask(String id, String missionId, TaskKind kind, Point a, Point b, boolean reversible, double visitDuration,
                       double earliest, double latest, double targetMinSpeed, double targetMaxSpeed, double priority) {
        this(id, missionId, kind, a, b, reversible, visitDuration, earliest, latest, targetMinSpeed, targetMaxSpeed, priority,
                Requirement.NONE);
    }

    public ProblemTask {
        Objects.requireNonNull(requires, "requires of task " + id);
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(missionId, "missionId of task " + id);
        Objects.requireNonNull(kind, "kind of task " + id);
        Objects.requireNonNull(a, "a of task " + id);
        Objects.requireNonNull(b, "b of task " + id);
        if (kind == TaskKind.FLIGHT && a.equals(b)) {
            throw new IllegalArgumentException("flight task " + id + " has A = B");
        }
        if (kind != TaskKind.FLIGHT && !a.equals(b)) {
            throw new IllegalArgumentException(kind + " task " + id + " must have a = b");
        }
        if (kind == TaskKind.VISIT && !(visitDuration > 0)) {
            throw new IllegalArgumentException("visit task " + id + " needs a duration > 0, got " + visitDuration);
        }
        if (Double.isNaN(earliest) || Double.isNaN(latest) || earliest == Double.POSITIVE_INFINITY) {
            throw new IllegalArgumentException("window of task " + id + " is not a number");
        }
        if (!(priority > 0)) {
            throw new IllegalArgumentException("priority (" + priority + ") of task " + id + " must be > 0");
        }
    }

    /** Duration of the task itself when done by {@code v}: flight length / vOpt, the visit duration, or {@link PlanningProblem#TRACK_DURATION}. */
    public double duration(ProblemVehicle v) {
        return switch (kind) {
            case FLIGHT -> a.distanceTo(b) / v.vOpt();
            case VISIT -> visitDuration;
            case TRACK -> PlanningProblem.TRACK_DURATION;
        };
    }

    /** Whether {@code v} may do this task at all: it carries what the task requires, and covers a track's speed range. */
    public boolean capable(ProblemVehicle v) {
        return speedCapable(v) && requires.metBy(v.payload());
    }

    /** Whether {@code v}'s speed range covers a track task's target (true for other kinds). */
    public boolean speedCapable(ProblemVehicle v) {
        return kind != TaskKind.TRACK || (v.vMin() <= targetMinSpeed && v.vMax() >= targetMaxSpeed);
    }

    /** {@link #capable(ProblemVehicle)} in {@code wind}: a track's speed range over the ground ({@link #speedCapable(ProblemVehicle, org.uavta.model.Wind)}). */
    public boolean capable(ProblemVehicle v, org.uavta.model.Wind wind) {
        return speedCapable(v, wind) && requires.metBy(v.payload());
    }

    /**
     * Whether {@code v} can follow a track task's target over the ground in {@code wind}, whichever
     * way the target goes: at a target speed u the airspeed needed lies between |u - w| and u + w,
     * so the fastest target needs {@code vMax >= targetMax + w} and the slowest, for a vehicle that
     * cannot hover, {@code vMin <= targetMin - w} (true for other kinds).
     */
    public boolean speedCapable(ProblemVehicle v, org.uavta.model.Wind wind) {
        if (wind.isCalm()) {
            return speedCapable(v);
        }
        return kind != TaskKind.TRACK || (v.vMin() <= 0 || v.vMin() + wind.speed() <= targetMinSpeed)
                && v.vMax() - wind.speed() >= targetMaxSpeed;
    }

    /** The same task with a requirement on the payload. */
    public ProblemTask withRequirement(Requirement r) {
        return new ProblemTask(id, missionId, kind, a, b, reversible, visitDuration, earliest, latest, targetMinSpeed, targetMaxSpeed,
                priority, r);
    }

    /** Whether a deadline is set. */
    public boolean hasDeadline() {
        return latest != Double.POSITIVE_INFINITY;
    }

    /**
     * A flight A to B, one way, with no window and priority 1; {@link #asReversible()},
     * {@link #withWindow} and {@link #withPriority} give the rest.
     */
    public static ProblemTask flight(String id, String missionId, Point a, Point b) {
        return new ProblemTask(id, missionId, TaskKind.FLIGHT, a, b, false, 0, 0, Double.POSITIVE_INFINITY, 0, 0, 1);
    }

    /** A visit of {@code seconds} at a point, with no window and priority 1. */
    public static ProblemTask visit(String id, String missionId, Point at, double seconds) {
        return new ProblemTask(id, missionId, TaskKind.VISIT, at, at, false, seconds, 0, Double.POSITIVE_INFINITY, 0, 0, 1);
    }

    /** A track task at a target moving at {@code minSpeed}-{@code maxSpeed} m/s, with no window and priority 1. */
    public static ProblemTask track(String id, String missionId, Point at, double minSpeed, double maxSpeed) {
        return new ProblemTask(id, missionId, TaskKind.TRACK, at, at, false, 0, 0, Double.POSITIVE_INFINITY, minSpeed, maxSpeed, 1);
    }

    /** The same task with the window [earliest, latest] (plan-relative seconds; latest may be infinite). */
    public ProblemTask withWindow(double earliestStart, double latestEnd) {
        return new ProblemTask(id, missionId, kind, a, b, reversible, visitDuration, earliestStart, latestEnd, targetMinSpeed,
                targetMaxSpeed, priority, requires);
    }

    /** The same flight, which may also be flown B to A. */
    public ProblemTask asReversible() {
        return withReversible(true);
    }

    /** The same flight, reversible or not. */
    public ProblemTask withReversible(boolean r) {
        if (r && kind != TaskKind.FLIGHT) {
            throw new IllegalArgumentException(kind + " task " + id + " cannot be reversible");
        }
        return new ProblemTask(id, missionId, kind, a, b, r, visitDuration, earliest, latest, targetMinSpeed, targetMaxSpeed, priority,
                requires);
    }

    /** The same task moved by (dx, dy) metres. */
    public ProblemTask movedBy(double dx, double dy) {
        return new ProblemTask(id, missionId, kind, Point.of(a.x() + dx, a.y() + dy), Point.of(b.x() + dx, b.y() + dy), reversible,
                visitDuration, earliest, latest, targetMinSpeed, targetMaxSpeed, priority, requires);
    }

    /** The same task with another priority (&gt; 0). */
    public ProblemTask withPriority(double p) {
        return new ProblemTask(id, missionId, kind, a, b, reversible, visitDuration, earliest, latest, targetMinSpeed, targetMaxSpeed, p,
                requires);
    }
}
