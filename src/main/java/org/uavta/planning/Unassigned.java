package org.uavta.planning;

import java.util.Objects;

/**
 * A task a plan leaves out, and why.
 *
 * @param taskId the task
 * @param reason why no vehicle does it
 * @param detail the numbers behind the reason
 */
public record Unassigned(String taskId, Reason reason, String detail) {

    /** Why a task is left out. */
    public enum Reason {
        /** No vehicle meets its constraints (the speed range of a track task). */
        NO_CAPABLE_VEHICLE,
        /** No capable vehicle can do it inside its window, even with nothing else to do. */
        WINDOW_UNREACHABLE,
        /** No capable vehicle can do it before its endurance runs out, even with nothing else to do. */
        ENDURANCE,
        /** Each capable vehicle could do it alone, but not together with the tasks it was given. */
        CONFLICT,
        /** Its place lies inside a no-fly zone (or its clearance), or its own flight crosses one. */
        IN_NO_FLY_ZONE,
        /** No path outside the no-fly zones reaches it from any vehicle. */
        NO_PATH,
        /** The wind leaves no capable vehicle a way to fly it or to get there (a course it cannot make way on at v_opt). */
        WIND
    }

    public Unassigned {
        Objects.requireNonNull(taskId, "taskId");
        Objects.requireNonNull(reason, "reason");
        Objects.requireNonNull(detail, "detail");
    }
}
