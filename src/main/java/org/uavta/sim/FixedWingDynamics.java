package org.uavta.sim;

import org.uavta.model.Vehicle;

/**
 * How a fixed-wing of the bundled simulator moves through one step: its guidance (the
 * simulator's way-point following, loiter and tracking) commands a course, an airspeed and a
 * height; the dynamics say where that takes it. The simulator's own kinematics (a turn rate,
 * no inertia) are the default; {@link JsbsimDynamics} flies a 6-DOF JSBSim model instead.
 * Hovering vehicles always move kinematically.
 */
public interface FixedWingDynamics extends AutoCloseable {

    /**
     * A fixed-wing's state in the local frame.
     *
     * @param heading radians counter-clockwise from east: the direction it moves over the ground
     * @param speed   over the ground, m/s
     */
    record State(double x, double y, double heading, double speed) {
    }

    /** Whether these dynamics fly {@code v} (else the simulator's kinematics do). */
    boolean flies(Vehicle v);

    /** Vehicle {@code v} starts to fly from state {@code s} at {@code height} metres. */
    void start(Vehicle v, State s, double height);

    /**
     * Where the vehicle is after {@code dt} seconds from {@code s}, commanded to fly the course
     * {@code course} (radians counter-clockwise from east) at {@code speed} m/s and {@code height} metres.
     */
    State step(String vehicleId, State s, double course, double speed, double height, double dt);

    /** The vehicle no longer flies (lost, landed, or replaced by a rejoin). */
    void stop(String vehicleId);

    /** The wind every aircraft flies in from now on (the default: none, for dynamics that cannot). */
    default void setWind(org.uavta.model.Wind wind) {
    }

    /** Ends whatever the dynamics run (a process). */
    @Override
    void close();
}
