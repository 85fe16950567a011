package org.uavta.model;

/**
 * An elementary task (thesis 3.5): the unit of work that is allocated to one vehicle. Each
 * knows the mission it belongs to, its state, and its window on its own {@link Timeline}.
 */
public sealed interface Task permits FlightTask, VisitTask, TrackTask {

    /** Unique id within the operation. */
    String id();

    /** Id of the mission this task belongs to. */
    String missionId();

    /** Progress of the task. */
    TaskState state();

    /** The timeline on which {@link #window()} is expressed. */
    Timeline timeline();

    /** When the task may be done, on {@link #timeline()}. */
    TimeWindow window();

    /** What the vehicle that takes it must carry. */
    Requirement requires();

    /** Where the vehicle must be to begin the task (for a reversible flight: point A). */
    Point start();

    /** The same task in another state. */
    Task withState(TaskState newState);

    /** The same task with its window moved to {@code newTimeline} (same instants). */
    Task rebase(Timeline newTimeline);

    /** Whether it may still be done: pending or executing. */
    default boolean isOpen() {
        return state().isOpen();
    }
}
