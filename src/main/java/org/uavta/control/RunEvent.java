package org.uavta.control;

import org.uavta.model.AbsoluteTime;

/** Something that happened during a run, with its absolute time. */
public sealed interface RunEvent permits RunEvent.VehicleRegistered, RunEvent.MissionAdded, RunEvent.MissionEnded,
        RunEvent.ReplanningStarted, RunEvent.PlanApplied, RunEvent.PlanDiscarded, RunEvent.TaskStarted,
        RunEvent.TaskCompleted, RunEvent.TaskAbandoned, RunEvent.TrackingStarted, RunEvent.TasksMissed, RunEvent.TasksLeftOut {

    /** When. */
    AbsoluteTime at();

    /** A vehicle registered. */
    record VehicleRegistered(AbsoluteTime at, String vehicleId) implements RunEvent {
    }

    /** The operator added a mission. */
    record MissionAdded(AbsoluteTime at, String missionId, String kind, int tasks) implements RunEvent {
    }

    /** The operator ended a mission; its open tasks were dropped. */
    record MissionEnded(AbsoluteTime at, String missionId, java.util.List<String> droppedTaskIds) implements RunEvent {
        public MissionEnded {
            droppedTaskIds = java.util.List.copyOf(droppedTaskIds);
        }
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

    /** A vehicle completed a task; {@code late} when after its deadline. */
    record TaskCompleted(AbsoluteTime at, String taskId, String vehicleId, boolean late) implements RunEvent {
    }

    /**
     * An applied plan took a task a vehicle was executing from it without planning it again:
     * the task is open again (or missed, when its window has closed), and {@code why} is the
     * plan's reason.
     */
    record TaskAbandoned(AbsoluteTime at, String taskId, String vehicleId, String why) implements RunEvent {
    }

    /** A vehicle reached its target and tracks it. */
    record TrackingStarted(AbsoluteTime at, String missionId, String vehicleId) implements RunEvent {
    }

    /** Open tasks were given up: their window closed before a vehicle did them. */
    record TasksMissed(AbsoluteTime at, java.util.List<String> taskIds, String why) implements RunEvent {
        public TasksMissed {
            taskIds = java.util.List.copyOf(taskIds);
        }
    }

    /** The run ended with these tasks not done and their windows open, each with the reason. */
    record TasksLeftOut(AbsoluteTime at, java.util.Map<String, String> reasons) implements RunEvent {
        public TasksLeftOut {
            reasons = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(reasons));
        }
    }
}
