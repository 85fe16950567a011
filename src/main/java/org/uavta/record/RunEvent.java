package org.uavta.record;

import com.fasterxml.jackson.annotation.JsonTypeInfo;
import org.uavta.model.AbsoluteTime;

/**
 * Something that happened during a run, with its absolute time. Its JSON ({@link RunEventJson})
 * names its record in {@code type}.
 */
@JsonTypeInfo(use = JsonTypeInfo.Id.SIMPLE_NAME, include = JsonTypeInfo.As.PROPERTY, property = "type")
public sealed interface RunEvent permits RunEvent.VehicleRegistered, RunEvent.MissionAdded, RunEvent.MissionEnded,
        RunEvent.ReplanningStarted, RunEvent.PlanApplied, RunEvent.PlanDiscarded, RunEvent.TaskStarted,
        RunEvent.TaskCompleted, RunEvent.TaskAbandoned, RunEvent.TrackingStarted, RunEvent.TasksMissed, RunEvent.TasksLeftOut,
        RunEvent.ZoneAdded, RunEvent.ZoneEnded, RunEvent.WindChanged, RunEvent.MissionClipped, RunEvent.VehicleHeld, RunEvent.WayPointMoved,
        RunEvent.Incursion, RunEvent.VehicleLost, RunEvent.VehicleSentHome, RunEvent.VehicleLanded, RunEvent.VehicleRejoined,
        RunEvent.LinkRestored, RunEvent.TrackingHandedOver, RunEvent.PromisesBroken {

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
        /** The reason of a plan whose replanning a newer one cancelled (routine: replanning goes on). */
        public static final String SUPERSEDED = "a newer replanning started; this one was cancelled";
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

    /** A no-fly zone became known to the operation, active from {@code from} until {@code until} (null: for ever). */
    record ZoneAdded(AbsoluteTime at, String zoneId, AbsoluteTime from, AbsoluteTime until) implements RunEvent {
    }

    /** The wind plans are made for changed: {@code speed} m/s from {@code fromDeg} degrees, gusts of {@code gust} m/s. */
    record WindChanged(AbsoluteTime at, double speed, double fromDeg, double gust) implements RunEvent {
    }

    /** The operator ended a no-fly zone, or its interval ran out. */
    record ZoneEnded(AbsoluteTime at, String zoneId) implements RunEvent {
    }

    /** A mission's coverage was clipped to what may be flown; {@code notes} say what was left out. */
    record MissionClipped(AbsoluteTime at, String missionId, java.util.List<String> notes) implements RunEvent {
        public MissionClipped {
            notes = java.util.List.copyOf(notes);
        }
    }

    /**
     * A vehicle's way ahead crossed a no-fly zone just added: the controller stopped its flight
     * plan and holds it at {@code where} (outside the zone) until the next plan.
     */
    record VehicleHeld(AbsoluteTime at, String vehicleId, String zoneId, org.uavta.model.Point where) implements RunEvent {
    }

    /**
     * A way-point the controller was about to send lay inside restricted airspace (a tracking
     * way-point near a zone, a plan made before the zone): it was sent moved out to {@code to}.
     */
    record WayPointMoved(AbsoluteTime at, String vehicleId, org.uavta.model.Point from, org.uavta.model.Point to) implements RunEvent {
    }

    /** The simulator saw a vehicle enter an active no-fly zone. */
    record Incursion(AbsoluteTime at, String vehicleId, String zoneId, org.uavta.model.Point where) implements RunEvent {
    }

    /**
     * A vehicle is out of the operation: lost, or its link lost (nothing heard for the link
     * timeout). {@code returned} are the tasks it was executing or was planned to do, back in the
     * next problem; {@code why} says what happened.
     */
    record VehicleLost(AbsoluteTime at, String vehicleId, String why, java.util.List<String> returned) implements RunEvent {
        public VehicleLost {
            returned = java.util.List.copyOf(returned);
        }
    }

    /** The controller sent a vehicle home (its endurance, or it lands); it takes no more tasks. */
    record VehicleSentHome(AbsoluteTime at, String vehicleId, String why, org.uavta.model.Point home,
                           java.util.List<String> returned) implements RunEvent {
        public VehicleSentHome {
            returned = java.util.List.copyOf(returned);
        }
    }

    /** A vehicle sent home reached it and landed. */
    record VehicleLanded(AbsoluteTime at, String vehicleId, org.uavta.model.Point where) implements RunEvent {
    }

    /** A lost or landed vehicle registered again. */
    record VehicleRejoined(AbsoluteTime at, String vehicleId, org.uavta.model.Point where) implements RunEvent {
    }

    /** A vehicle taken as lost for its silence was heard again. */
    record LinkRestored(AbsoluteTime at, String vehicleId, double silentSeconds) implements RunEvent {
    }

    /** The vehicle tracking for a mission is gone: a new track task takes the tracking up again. */
    record TrackingHandedOver(AbsoluteTime at, String missionId, String fromVehicle, String newTaskId) implements RunEvent {
    }

    /**
     * No plan of replanning {@code generation} kept the promised ends of these tasks (see
     * the controller's {@code commitSeconds}): the plan applied was made without promises, and
     * promises these tasks anew.
     */
    record PromisesBroken(AbsoluteTime at, long generation, java.util.List<String> taskIds) implements RunEvent {
        public PromisesBroken {
            taskIds = java.util.List.copyOf(taskIds);
        }
    }
}
