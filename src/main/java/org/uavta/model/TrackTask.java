package org.uavta.model;

import java.util.Objects;

/**
 * Elementary tracking task {@code E_t = [x, y, v_min, v_max, t_deadline]} (thesis 3.5.3): a
 * vehicle with {@code vMin <= targetMinSpeed} and {@code vMax >= targetMaxSpeed} reaches the
 * target's last known position before the deadline and then tracks it, taking no other task.
 *
 * @param id             task id
 * @param missionId      owning mission
 * @param at             last known position of the target
 * @param targetMinSpeed estimated minimal speed of the target, m/s
 * @param targetMaxSpeed estimated maximal speed of the target, m/s
 * @param timeline       timeline of the window
 * @param window         window; its deadline is the tracking deadline
 * @param state          progress
 * @param requires       what the vehicle that takes it must carry ({@link Requirement#NONE}: any)
 */
public record TrackTask(String id, String missionId, Point at, double targetMinSpeed, double targetMaxSpeed,
                        Timeline timeline, TimeWindow window, TaskState state,
                        Requirement requires) implements Task {

    /** The task with no requirement on the vehicle's payload. */
    public TrackTask(String id, String missionId, Point at, double targetMinSpeed, double targetMaxSpeed,
                     Timeline timeline, TimeWindow window, TaskState state) {
        this(id, missionId, at, targetMinSpeed, targetMaxSpeed, timeline, window, state, Requirement.NONE);
    }

    public TrackTask {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(requires, "requires of task " + id);
        Objects.requireNonNull(missionId, "missionId of task " + id);
        Objects.requireNonNull(at, "at of task " + id);
        Objects.requireNonNull(timeline, "timeline of task " + id);
        Objects.requireNonNull(window, "window of task " + id);
        Objects.requireNonNull(state, "state of task " + id);
        if (!(targetMinSpeed >= 0) || !(targetMaxSpeed >= targetMinSpeed) || !Double.isFinite(targetMaxSpeed)) {
            throw new IllegalArgumentException("target speeds of task " + id + " must satisfy 0 <= vMin ("
                    + targetMinSpeed + ") <= vMax (" + targetMaxSpeed + ")");
        }
    }

    /** Whether {@code v} satisfies the speed constraints of this task. */
    public boolean canBeTrackedBy(Vehicle v) {
        return v.vMin() <= targetMinSpeed && v.vMax() >= targetMaxSpeed;
    }

    @Override
    public Point start() {
        return at;
    }

    @Override
    public TrackTask withState(TaskState newState) {
        return new TrackTask(id, missionId, at, targetMinSpeed, targetMaxSpeed, timeline, window, newState, requires);
    }

    @Override
    public TrackTask rebase(Timeline newTimeline) {
        return new TrackTask(id, missionId, at, targetMinSpeed, targetMaxSpeed, newTimeline,
                window.rebase(timeline, newTimeline), state, requires);
    }
}
