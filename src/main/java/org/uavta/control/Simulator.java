package org.uavta.control;

import java.util.List;

import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;
import org.uavta.model.WayPoint;

/**
 * What the controller needs from a simulator (or a real fleet), as the thesis needed it
 * from AgentFly (6.4). A user implements it to embed the system in their own simulator.
 *
 * <p>Threads: the simulator calls its {@link SimulationListener} from its own simulation
 * thread, one call at a time; the controller calls the methods below from that same thread
 * (from inside a listener call or from {@link Controller#tick}). None of them may block for
 * long: planning runs on the controller's planner threads, never on the simulation thread.
 */
public interface Simulator {

    /** Current time on the simulation's timeline. */
    AbsoluteTime now();

    /** Current position of a vehicle; an {@link IllegalArgumentException} for a vehicle it does not know. */
    Point position(String vehicleId);

    /**
     * Replaces a vehicle's flight plan from {@code from} on: until then the vehicle goes on
     * with what it is doing (the unchangeable part), from then on it flies {@code wayPoints}
     * in order, starting from wherever it is. A {@code from} in the past means at once. After
     * the last way-point the vehicle holds where it is (loiter or hover).
     */
    void replaceFlightPlan(String vehicleId, AbsoluteTime from, List<WayPoint> wayPoints);

    /**
     * Appends way-points to the end of a vehicle's flight plan (the wait loop, auto-tracking);
     * while a replacement is still due, to the end of the replacement.
     * The testkit's {@code SimulatorContract} checks an implementation against this port.
     */
    void appendWayPoints(String vehicleId, List<WayPoint> wayPoints);

    /**
     * The no-fly zones of the operation, each with its active interval (a geofence upload): all
     * of them, each call replacing the last. A simulator that can tells its listener of every
     * entry into an active zone ({@link SimulationListener#incursion}). The default ignores them.
     */
    default void setNoFlyZones(List<org.uavta.model.NoFlyZone> zones) {
    }

    /**
     * The air the vehicles fly in from now on (a simulator's weather, not a command): a
     * simulator that can flies them in it. The default ignores it.
     */
    default void setWind(org.uavta.model.Wind wind) {
    }

    /** The vehicle lands where it is (at its home, when the controller sent it there) and leaves the operation. The default does nothing. */
    default void land(String vehicleId) {
    }
}
