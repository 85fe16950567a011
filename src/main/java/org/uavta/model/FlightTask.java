package org.uavta.model;

import java.util.Objects;

/**
 * Elementary flight task {@code E_f = [A, B, h, t_delay, t_deadline, reverse]} (thesis 3.5.1):
 * fly a straight line from A to B at height h inside the window, or from B to A when
 * {@code reversible}.
 *
 * @param id         task id
 * @param missionId  owning mission
 * @param a          start point A
 * @param b          end point B, distinct from A
 * @param height     flight height in metres
 * @param reversible whether B to A also completes it
 * @param timeline   timeline of the window
 * @param window     window of the whole flight
 * @param state      progress
 * @param requires       what the vehicle that takes it must carry ({@link Requirement#NONE}: any)
 */
public record FlightTask(String id, String missionId, Point a, Point b, double height, boolean reversible,
                         Timeline timeline, TimeWindow window, TaskState state,
                         Requirement requires) implements Task {

    /** The task with no requirement on the vehicle's payload. */
    public FlightTask(String id, String missionId, Point a, Point b, double height, boolean reversible,
                      Timeline timeline, TimeWindow window, TaskState state) {
        this(id, missionId, a, b, height, reversible, timeline, window, state, Requirement.NONE);
    }

    public FlightTask {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(requires, "requires of task " + id);
        Objects.requireNonNull(missionId, "missionId of task " + id);
        Objects.requireNonNull(a, "a of task " + id);
        Objects.requireNonNull(b, "b of task " + id);
        Objects.requireNonNull(timeline, "timeline of task " + id);
        Objects.requireNonNull(window, "window of task " + id);
        Objects.requireNonNull(state, "state of task " + id);
        if (a.distanceTo(b) <= 0) {
            throw new IllegalArgumentException("flight task " + id + " has A = B = " + a);
        }
        if (!(height >= 0) || !Double.isFinite(height)) {
            throw new IllegalArgumentException("height (" + height + ") of task " + id + " must be >= 0");
        }
    }

    /** Length of the flight in metres. */
    public double length() {
        return a.distanceTo(b);
    }

    @Override
    public Point start() {
        return a;
    }

    @Override
    public FlightTask withState(TaskState newState) {
        return new FlightTask(id, missionId, a, b, height, reversible, timeline, window, newState, requires);
    }

    @Override
    public FlightTask rebase(Timeline newTimeline) {
        return new FlightTask(id, missionId, a, b, height, reversible, newTimeline,
                window.rebase(timeline, newTimeline), state, requires);
    }
}
