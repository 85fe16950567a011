package org.uavta.sim;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.List;

import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;
import org.uavta.model.Vehicle;
import org.uavta.model.WayPoint;

/** One vehicle as the bundled simulator flies it: where it is, its plan, its faults. */
final class Body {
    private final FlightSimulator.Config config;
    final Vehicle spec;
    /** Flown by the simulator's {@link FixedWingDynamics} rather than its kinematics. */
    final boolean external;
    /** The height it was last told to fly at, metres. */
    double height = Guidance.DEFAULT_HEIGHT;
    /** Where the leg to its next way-point began (the way-point before, or where a new plan found it); null: none yet. */
    Point legFrom;
    double x;
    double y;
    double heading;
    double speed;
    boolean spawned;
    final Deque<WayPoint> plan = new ArrayDeque<>();
    AbsoluteTime replaceFrom;
    List<WayPoint> replacement;
    AbsoluteTime arrivedAt;
    AbsoluteTime holdStart;
    AbsoluteTime holdEnd;
    /** Where the vehicle holds since its flight plan ran out (null while it has way-points). */
    Point idleAt;
    /** The no-fly zones it is inside. */
    final java.util.Set<String> inZones = new java.util.HashSet<>();
    /** Lost or landed: it no longer flies, is never heard, and takes no command. */
    boolean gone;
    /** Its link is down until then (null: up): nothing is heard from it, and commands to it are lost. */
    AbsoluteTime linkDownUntil;

    Body(Vehicle v, FlightSimulator.Config config, boolean external) {
        this.config = config;
        spec = v;
        this.external = external;
        x = v.position().x();
        y = v.position().y();
        speed = v.canHover() ? 0 : v.vMin();
    }

    double turnRate() {
        return Math.toRadians(config.turnRateDegPerS());
    }

    double turnRadius() {
        if (external) {
            return spec.turnRadius();
        }
        return spec.canHover() ? 0 : Math.max(speed, spec.vMin()) / turnRate();
    }

    /**
     * How close it comes to a way-point to have reached it: the simulator's radius; for an
     * aircraft of its dynamics, a third of its turn radius at the least (as an autopilot's
     * way-point radius: a point inside its turn circle is never passed).
     */
    double acceptRadius() {
        return external ? Math.max(config.acceptRadius(), turnRadius() / 3) : config.acceptRadius();
    }

    /** The circle it loiters on: the simulator's; for an aircraft of its dynamics, its own turn at v_min and a tenth. */
    double loiterRadius() {
        return external ? Math.max(config.loiterRadius(), 1.1 * spec.vMin() / Math.toRadians(spec.turnRateDegPerS()))
                : config.loiterRadius();
    }

    FixedWingDynamics.State state() {
        return new FixedWingDynamics.State(x, y, heading, speed);
    }

    void set(FixedWingDynamics.State st) {
        x = st.x();
        y = st.y();
        heading = st.heading();
        speed = st.speed();
    }
}
