package org.uavta.control;

import org.uavta.model.AbsoluteTime;

/** Something that happened during a run, with its absolute time. */
public sealed interface RunEvent permits RunEvent.VehicleRegistered, RunEvent.MissionAdded, RunEvent.MissionEnded,
        RunEvent.ReplanningStarted, RunEvent.PlanApplied, RunEvent.PlanDiscarded, RunEvent.TaskStarted,
        RunEvent.TaskCompleted, RunEvent.TrackingStarted, RunEvent.TasksDropped {

    /** When. */
    AbsoluteTime at();

    /** A vehicle registered. */
    record VehicleRegistered(AbsoluteTime at, String vehicleId) implements RunEvent {
    }

    /** The operator added a mission. */
    record MissionAdded(AbsoluteTime at, String missionId, String kind, int tasks) implements RunEvent {
    }

    /** The operator ended a mission. */
    record MissionEnded(AbsoluteTime at, String missionId, int openTasksDropped) implements RunEvent {
    }

    /** A replanning started; its plan starts at {@code offset}. */
    record ReplanningStarted(AbsoluteTime at, long generation, AbsoluteTime offset, String reason) implements RunEvent {
    }

    /** A plan was applied to the vehicles. */
    record PlanApplied(AbsoluteTime at, long generation, String variant) implements RunEvent {
    }

    /** A plan arrived after a newer replanning had started, or without a plan; not applied. */
    record PlanDiscarded(AbsoluteTime at, long generation, String why) implements RunEvent {
    }

    /** A vehicle began a task. */
    record TaskStarted(AbsoluteTime at, String taskId, String vehicleId) implements RunEvent {
    }

    /** A vehicle completed a task. */
    record TaskCompleted(AbsoluteTime at, String taskId, String vehicleId) implements RunEvent {
    }

    /** A vehicle reached its target and tracks it. */
    record TrackingStarted(AbsoluteTime at, String missionId, String vehicleId) implements RunEvent {
    }

    /** Open tasks were given up: their window passed before anyone did them. */
    record TasksDropped(AbsoluteTime at, java.util.List<String> taskIds, String why) implements RunEvent {
    }
}
