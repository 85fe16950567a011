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
 * @param noFlyClearance        how far every path keeps from a no-fly zone, metres; a fixed-wing keeps at least
 *                              twice its own turn radius (see {@link #clearanceFor(Vehicle)})
 * @param enduranceReserve      the share of a vehicle's endurance (when it registers) it keeps for the way home:
 *                              plans leave it out, and the controller sends a vehicle home when its remaining
 *                              endurance falls to the flight home plus this reserve; in [0, 1)
 * @param maxZones              most no-fly zones an operation may declare or add (the airspace's visibility graph grows
 *                              with the cube of the zones: 100 plan in about 2.5 s, 1000 in more than 2 minutes)
 * @param maxEvents             most events a scenario may hold
 * @param maxVertices           most points of one polygon or route (a mission's area, a patrol's route, a zone)
 */
public record Constants(double flightLength, double planAheadLimit, int maxTasksPerMission, int maxTasksPerOperation,
                        double noFlyClearance, double enduranceReserve, int maxZones, int maxEvents, int maxVertices) {

    /** Default {@link #maxZones()}. */
    public static final int MAX_ZONES = 100;
    /** Default {@link #maxEvents()}. */
    public static final int MAX_EVENTS = 10_000;
    /** Default {@link #maxVertices()}: a mapping of this many vertices decomposes in about 1 s. */
    public static final int MAX_VERTICES = 100_000;

    /** The constants with the default limits of zones, events and vertices. */
    public Constants(double flightLength, double planAheadLimit, int maxTasksPerMission, int maxTasksPerOperation,
                     double noFlyClearance, double enduranceReserve) {
        this(flightLength, planAheadLimit, maxTasksPerMission, maxTasksPerOperation, noFlyClearance, enduranceReserve, MAX_ZONES,
                MAX_EVENTS, MAX_VERTICES);
    }

    /** Default {@link #enduranceReserve()}: a tenth of the endurance, as a rule of thumb of battery reserves. */
    public static final double ENDURANCE_RESERVE = 0.10;

    /**
     * Default {@link #noFlyClearance()}: 20 m, four times the bundled simulator's capture radius, so a
     * vehicle that turns at a zone's corner way-point as it reaches it stays out.
     */
    public static final double NO_FLY_CLEARANCE = 20.0;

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

    /** The constants with the default no-fly clearance and endurance reserve. */
    public Constants(double flightLength, double planAheadLimit, int maxTasksPerMission, int maxTasksPerOperation) {
        this(flightLength, planAheadLimit, maxTasksPerMission, maxTasksPerOperation, NO_FLY_CLEARANCE, ENDURANCE_RESERVE);
    }

    /**
     * The clearance one vehicle's paths keep from no-fly zones: the constant and, for a
     * fixed-wing, at least twice its turn radius: one that turns at a zone's corner swings out by
     * up to its radius, and the bundled simulator counts a way-point passed within two turn radii
     * as reached. A hovering vehicle keeps the constant.
     */
    public double clearanceFor(Vehicle v) {
        return Math.max(noFlyClearance, 2 * v.turnRadius());
    }

    /**
     * The least clearance of this fleet ({@link #clearanceFor(Vehicle)}; the constant for none): the
     * restricted airspace the missions are cut to and every task must lie outside of; a task
     * within a larger clearance is flown by the vehicles whose clearance allows it.
     */
    public double clearanceFor(java.util.Collection<Vehicle> fleet) {
        return fleet.stream().mapToDouble(this::clearanceFor).min().orElse(noFlyClearance);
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
        if (!(noFlyClearance >= 0) || !Double.isFinite(noFlyClearance)) {
            throw new IllegalArgumentException("noFlyClearance (" + noFlyClearance + ") must be >= 0 m");
        }
        if (!(enduranceReserve >= 0) || !(enduranceReserve < 1)) {
            throw new IllegalArgumentException("enduranceReserve (" + enduranceReserve + ") must be in [0, 1)");
        }
        if (maxZones < 0 || maxEvents < 0 || maxVertices < 3) {
            throw new IllegalArgumentException("maxZones (" + maxZones + ") and maxEvents (" + maxEvents + ") must be >= 0, maxVertices ("
                    + maxVertices + ") >= 3");
        }
    }
}
