package org.uavta.model;

import java.util.Objects;

/**
 * Elementary visit task {@code E_v = [x, y, h, t_duration, t_delay, t_deadline]} (thesis
 * 3.5.2): loiter (hover or circle) at a point for a duration inside the window.
 *
 * @param id        task id
 * @param missionId owning mission
 * @param at        the point
 * @param height    height in metres
 * @param duration  seconds to stay, &gt; 0
 * @param timeline  timeline of the window
 * @param window    window of the whole visit
 * @param state     progress
 * @param requires       what the vehicle that takes it must carry ({@link Requirement#NONE}: any)
 */
public record VisitTask(String id, String missionId, Point at, double height, double duration,
                        Timeline timeline, TimeWindow window, TaskState state,
                        Requirement requires) implements Task {

    /** The task with no requirement on the vehicle's payload. */
    public VisitTask(String id, String missionId, Point at, double height, double duration,
                     Timeline timeline, TimeWindow window, TaskState state) {
        this(id, missionId, at, height, duration, timeline, window, state, Requirement.NONE);
    }

    public VisitTask {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(requires, "requires of task " + id);
        Objects.requireNonNull(missionId, "missionId of task " + id);
        Objects.requireNonNull(at, "at of task " + id);
        Objects.requireNonNull(timeline, "timeline of task " + id);
        Objects.requireNonNull(window, "window of task " + id);
        Objects.requireNonNull(state, "state of task " + id);
        if (!(duration > 0) || !Double.isFinite(duration)) {
            throw new IllegalArgumentException("duration (" + duration + ") of task " + id + " must be > 0");
        }
    }

    @Override
    public Point start() {
        return at;
    }

    @Override
    public VisitTask withState(TaskState newState) {
        return new VisitTask(id, missionId, at, height, duration, timeline, window, newState, requires);
    }

    @Override
    public VisitTask rebase(Timeline newTimeline) {
        return new VisitTask(id, missionId, at, height, duration, newTimeline, window.rebase(timeline, newTimeline), state, requires);
    }
}
