package org.uavta.model;

/**
 * Constants of an operation (thesis 6.1, 7.1), and the limits that keep bad input from
 * exhausting time and memory.
 *
 * @param flightLength          target length of a mapping flight task in metres ({@code FLIGHT_LENGTH}, 200 in the thesis)
 * @param planAheadLimit        how far ahead patrol periods are generated, seconds ({@code PLAN_AHEAD_LIMIT})
 * @param maxTasksPerMission    most elementary tasks one mission may decompose into (a patrol: those of
 *                              the periods within {@code planAheadLimit})
 * @param maxTasksPerOperation  most tasks the operation may hold at once
 */
public record Constants(double flightLength, double planAheadLimit, int maxTasksPerMission, int maxTasksPerOperation) {

    /** Default {@link #maxTasksPerMission()}: five times the largest generated bench instance of one mission. */
    public static final int MAX_TASKS_PER_MISSION = 5_000;
    /** Default {@link #maxTasksPerOperation()}. */
    public static final int MAX_TASKS_PER_OPERATION = 20_000;

    /** The thesis' values: 200 m flights, periods 150 s ahead; the default limits. */
    public static final Constants DEFAULT = new Constants(200.0, 150.0);

    /** The constants with the default limits. */
    public Constants(double flightLength, double planAheadLimit) {
        this(flightLength, planAheadLimit, MAX_TASKS_PER_MISSION, MAX_TASKS_PER_OPERATION);
    }

    public Constants {
        if (!(flightLength > 0) || !Double.isFinite(flightLength)) {
            throw new IllegalArgumentException("flightLength (" + flightLength + ") must be > 0 m");
        }
        if (!(planAheadLimit > 0) || !Double.isFinite(planAheadLimit)) {
            throw new IllegalArgumentException("planAheadLimit (" + planAheadLimit + ") must be > 0 s");
        }
        if (maxTasksPerMission < 1) {
            throw new IllegalArgumentException("maxTasksPerMission (" + maxTasksPerMission + ") must be >= 1");
        }
        if (maxTasksPerOperation < maxTasksPerMission) {
            throw new IllegalArgumentException("maxTasksPerOperation (" + maxTasksPerOperation + ") must be >= maxTasksPerMission ("
                    + maxTasksPerMission + ")");
        }
    }
}
