package org.uavta.sim;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

import org.uavta.control.SimulationListener;
import org.uavta.control.Simulator;
import org.uavta.model.WayPoint;
import org.uavta.control.WayPointEvent;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;
import org.uavta.model.Vehicle;

/**
 * A deterministic 2D flight simulator. Time advances in fixed steps of {@link Config#stepMillis()}
 * by {@link #step()}; vehicles are stepped in registration order and way-point events are
 * delivered after every vehicle has moved, in that order. Nothing here is random.
 *
 * <p>Kinematics: a vehicle flies toward its current way-point at v_opt, or at the speed that
 * brings it there at the way-point's expected time, kept in [v_min, v_max]. A fixed-wing
 * (v_min &gt; 0) turns at most {@link Config#turnRateDegPerS()}; a VTOL (v_min = 0) turns at
 * once. A way-point is reached within {@link Config#acceptRadius()} metres, or when a
 * fixed-wing passes it within two turn radii; a fixed-wing flying through a task's start or
 * end reaches it only when it passes it (or is within half a step of it). Holding is a hover for a VTOL and a loiter
 * circle of {@link Config#loiterRadius()} metres at v_min for a fixed-wing (AgentFly could not
 * hover, thesis 7.4).
 */
public final class FlightSimulator implements Simulator {

    /**
     * Settings.
     *
     * @param stepMillis      length of a step, ms
     * @param turnRateDegPerS fixed-wing turn rate, degrees per second
     * @param acceptRadius    a way-point is reached this close, metres
     * @param loiterRadius    radius of a fixed-wing's loiter circle, metres
     * @param xMin            world west edge: the map's extent; vehicles may fly past it (the thesis' own ME1
     *                        grid reaches y = -650, 7 m past the south edge), which {@link #outside} tells
     * @param xMax            world east edge
     * @param yMin            world south edge
     * @param yMax            world north edge
     */
    public record Config(long stepMillis, double turnRateDegPerS, double acceptRadius, double loiterRadius,
                         double xMin, double xMax, double yMin, double yMax) {

        /** 100 ms steps, 60 deg/s, 5 m, 25 m, the thesis' world. */
        public static final Config DEFAULT = new Config(100, 60, 5, 25, -1024, 1024, -643, 643);

        public Config {
            if (stepMillis < 1 || !(turnRateDegPerS > 0) || !(acceptRadius > 0) || !(loiterRadius > 0)) {
                throw new IllegalArgumentException("bad simulator settings: step " + stepMillis + " ms, turn rate "
                        + turnRateDegPerS + ", accept radius " + acceptRadius + ", loiter radius " + loiterRadius);
            }
        }
    }

    private final Config config;
    private final FixedWingDynamics dynamics;
    private final Map<String, Body> bodies = new LinkedHashMap<>();
    private AbsoluteTime now;
    private SimulationListener listener;
    private Fences fences = new Fences(List.of());
    private final Air air = new Air();

    /** A simulator starting at time 0. */
    public FlightSimulator(Config config) {
        this(config, AbsoluteTime.ZERO);
    }

    /** A simulator whose clock starts at {@code start} (a run resumed from its journal). */
    public FlightSimulator(Config config, AbsoluteTime start) {
        this(config, start, null);
    }

    /**
     * A simulator whose fixed-wings {@code dynamics} flies (those it {@link FixedWingDynamics#flies}; null:
     * all kinematic). The caller closes the dynamics.
     */
    public FlightSimulator(Config config, AbsoluteTime start, FixedWingDynamics dynamics) {
        this.config = Objects.requireNonNull(config, "config");
        this.now = Objects.requireNonNull(start, "start");
        this.dynamics = dynamics;
    }

    /** The listener told of registrations and way-points (the controller). */
    public void setListener(SimulationListener l) {
        this.listener = Objects.requireNonNull(l, "listener");
    }

    /** Registers a vehicle; it appears at its position when {@link #spawn} is called. */
    public void register(Vehicle v) {
        if (bodies.containsKey(v.id())) {
            throw new IllegalArgumentException("vehicle " + v.id() + " is registered already");
        }
        bodies.put(v.id(), new Body(v, config, dynamics != null && dynamics.flies(v)));
        listener.vehicleRegistered(v);
    }

    /** The direction the vehicle flies in, radians counter-clockwise from east. */
    public double heading(String vehicleId) {
        return body(vehicleId).heading;
    }

    /** The vehicle's speed over the ground, m/s. */
    public double speed(String vehicleId) {
        return body(vehicleId).speed;
    }

    /** Turns a registered vehicle to {@code heading} (radians counter-clockwise from east): where a restart finds it heading. */
    public void setHeading(String vehicleId, double heading) {
        if (!Double.isFinite(heading)) {
            throw new IllegalArgumentException("heading (" + heading + ") of " + vehicleId + " must be finite");
        }
        body(vehicleId).heading = heading;
    }

    /** The vehicle is lost at once: it stops, and the listener is told. */
    public void lose(String id) {
        Body b = body(id);
        if (!b.gone) {
            b.gone = true;
            stopExternal(b);
            listener.vehicleLost(id, now);
        }
    }

    /**
     * The vehicle's link is down for {@code seconds} from now: it flies on with the way-points it
     * has, nothing is heard from it, and way-points sent to it are lost.
     */
    public void cutLink(String id, double seconds) {
        body(id).linkDownUntil = now.plusSeconds(seconds);
    }

    /** Whether the vehicle's link is down now. */
    public boolean linkDown(String id) {
        Body b = body(id);
        return b.linkDownUntil != null && now.isBefore(b.linkDownUntil);
    }

    /** Whether the vehicle is lost or has landed. */
    public boolean gone(String id) {
        return body(id).gone;
    }

    /**
     * A vehicle that was lost or has landed joins again, as described (its position, its
     * endurance): it is spawned at once and registers with the listener again.
     *
     * @throws IllegalArgumentException if the vehicle is unknown or still flying
     */
    public void rejoin(Vehicle v) {
        Body old = body(v.id());
        if (!old.gone) {
            throw new IllegalArgumentException("vehicle " + v.id() + " is still flying; only a lost or landed vehicle rejoins");
        }
        Body b = new Body(v, config, dynamics != null && dynamics.flies(v));
        b.spawned = true;
        bodies.put(v.id(), b);
        startExternal(b);
        listener.vehicleRegistered(v);
    }

    @Override
    public void land(String vehicleId) {
        Body b = body(vehicleId);
        if (!b.gone) {
            b.gone = true;
            stopExternal(b);
        }
    }

    /** Spawns a registered vehicle: it starts to fly (holding where it is until it gets way-points). */
    public void spawn(String id) {
        Body b = body(id);
        if (!b.spawned) {
            b.spawned = true;
            startExternal(b);
        }
    }

    private void startExternal(Body b) {
        if (b.external) {
            dynamics.start(b.spec, b.state(), b.height);
        }
    }

    private void stopExternal(Body b) {
        if (b.external && b.spawned) {
            dynamics.stop(b.spec.id());
        }
    }

    /** A fixed-wing flies a step toward the course {@code desired} at its speed: kinematically, or by its dynamics. */
    private void fly(Body b, double desired, double dt) {
        double heading = air.headingFor(b.speed, desired);
        if (b.external) {
            b.set(dynamics.step(b.spec.id(), b.state(), heading, b.speed, b.height, dt));
            return;
        }
        b.heading = Guidance.turned(b.heading, heading, b.turnRate() * dt);
        b.x += b.speed * dt * Math.cos(b.heading) + air.x() * dt;
        b.y += b.speed * dt * Math.sin(b.heading) + air.y() * dt;
    }

    /**
     * The air from now on: fixed-wings fly at their airspeed relative to it, crabbing on their
     * course (the steady part; gusts push them about), quads make their ground speed against it.
     */
    @Override
    public void setWind(org.uavta.model.Wind wind) {
        air.set(Objects.requireNonNull(wind, "wind"));
        if (dynamics != null) {
            dynamics.setWind(wind);
        }
    }

    /** The ids of the registered vehicles, in registration order. */
    public List<String> vehicles() {
        return List.copyOf(bodies.keySet());
    }

    /** Whether the vehicle has spawned. */
    public boolean spawned(String id) {
        return body(id).spawned;
    }

    /** Whether a point lies outside the world's edges. */
    public boolean outside(Point p) {
        return p.x() < config.xMin() || p.x() > config.xMax() || p.y() < config.yMin() || p.y() > config.yMax();
    }

    /** The way-points a vehicle still has to fly. */
    public List<WayPoint> flightPlan(String id) {
        return List.copyOf(body(id).plan);
    }

    @Override
    public AbsoluteTime now() {
        return now;
    }

    @Override
    public Point position(String vehicleId) {
        Body b = body(vehicleId);
        return Point.of(b.x, b.y);
    }

    @Override
    public void replaceFlightPlan(String vehicleId, AbsoluteTime from, List<WayPoint> wayPoints) {
        Body b = body(vehicleId);
        if (b.gone || linkDown(vehicleId)) {
            return;
        }
        if (!from.isAfter(now)) {
            replace(b, wayPoints);
        } else {
            b.replaceFrom = from;
            b.replacement = new ArrayList<>(wayPoints);
        }
    }

    @Override
    public void appendWayPoints(String vehicleId, List<WayPoint> wayPoints) {
        Body b = body(vehicleId);
        if (b.gone || linkDown(vehicleId)) {
            return;
        }
        if (b.replacement != null) {
            b.replacement.addAll(wayPoints);
        } else {
            b.plan.addAll(wayPoints);
        }
    }

    /** Every step the simulator tells its listener of each vehicle that has entered an active zone. */
    @Override
    public void setNoFlyZones(List<org.uavta.model.NoFlyZone> zones) {
        this.fences = new Fences(zones);
    }

    private void replace(Body b, List<WayPoint> wps) {
        b.plan.clear();
        b.plan.addAll(wps);
        b.legFrom = Point.of(b.x, b.y);
        b.replaceFrom = null;
        b.replacement = null;
        b.arrivedAt = null;
        b.holdStart = null;
        b.holdEnd = null;
    }

    private Body body(String id) {
        Body b = bodies.get(id);
        if (b == null) {
            throw new IllegalArgumentException("no vehicle " + id);
        }
        return b;
    }

    /** Advances time by one step and delivers the way-point events of the step. */
    public void step() {
        double dt = config.stepMillis() / 1000.0;
        air.step(dt);
        AbsoluteTime next = now.plusMillis(config.stepMillis());
        List<WayPointEvent> events = new ArrayList<>();
        for (Map.Entry<String, Body> e : bodies.entrySet()) {
            Body b = e.getValue();
            if (!b.spawned || b.gone) {
                continue;
            }
            if (b.replaceFrom != null && !b.replaceFrom.isAfter(now)) {
                replace(b, b.replacement);
            }
            move(e.getKey(), b, dt, next, events);
        }
        List<Fences.Entry> entries = new ArrayList<>();
        List<String> heard = new ArrayList<>();
        for (Map.Entry<String, Body> e : bodies.entrySet()) {
            Body b = e.getValue();
            if (b.spawned && !b.gone) {
                fences.check(e.getKey(), Point.of(b.x, b.y), b.inZones, next, entries);
                if (b.linkDownUntil == null || !next.isBefore(b.linkDownUntil)) {
                    b.linkDownUntil = null;
                    heard.add(e.getKey());
                }
            }
        }
        now = next;
        for (WayPointEvent ev : events) {
            // what a vehicle whose link is down does is not heard
            if (heard.contains(ev.vehicleId())) {
                listener.wayPointReached(ev);
            }
        }
        for (String id : heard) {
            listener.heard(id, next);
        }
        for (Fences.Entry en : entries) {
            listener.incursion(en.vehicleId(), en.zoneId(), next, en.where());
        }
    }

    private void move(String id, Body b, double dt, AbsoluteTime next, List<WayPointEvent> events) {
        WayPoint wp = b.plan.peekFirst();
        if (wp == null) {
            // out of way-points: hold where the plan ran out (a fixed-wing circles that point)
            if (b.idleAt == null) {
                b.idleAt = Point.of(b.x, b.y);
            }
            hold(b, b.idleAt, dt);
            return;
        }
        b.idleAt = null;
        if (b.arrivedAt == null) {
            flyTo(b, wp, dt);
            double d = Math.hypot(wp.point().x() - b.x, wp.point().y() - b.y);
            double bearing = Math.atan2(wp.point().y() - b.y, wp.point().x() - b.x);
            // over the ground a turn in wind is wider by what the wind carries it: a way-point inside that is passed too
            double radius = b.turnRadius() + (air.wind().isCalm() ? 0 : air.wind().speed() / b.turnRate());
            boolean passed = !b.spec.canHover() && d <= 2 * radius && Math.cos(bearing - b.heading) < 0;
            // a fixed-wing flying through the start or end of a task reaches it when it passes it, not a few metres
            // short: a flight begins no earlier than its window and a formation starts together
            boolean exact = !b.spec.canHover() && !wp.holds() && (wp.startsTask().isPresent() || wp.endsTask().isPresent()) && !wp.tracking();
            if (exact ? passed || d <= b.speed * dt / 2 : d <= b.acceptRadius() || passed) {
                b.arrivedAt = next;
                if (!wp.holds()) {
                    events.add(new WayPointEvent(WayPointEvent.Phase.DONE, id, wp, next, next, next));
                    b.plan.pollFirst();
                    b.legFrom = wp.point();
                    b.arrivedAt = null;
                    return;
                }
                AbsoluteTime start = wp.notBefore().filter(t -> t.isAfter(next)).orElse(next);
                b.holdStart = start;
                b.holdEnd = start.plusSeconds(wp.holdSeconds());
                events.add(new WayPointEvent(WayPointEvent.Phase.ARRIVED, id, wp, next, start, b.holdEnd));
            }
            return;
        }
        hold(b, wp.point(), dt);
        if (!next.isBefore(b.holdEnd)) {
            events.add(new WayPointEvent(WayPointEvent.Phase.DONE, id, wp, b.arrivedAt, b.holdStart, next));
            b.plan.pollFirst();
            b.legFrom = wp.point();
            b.arrivedAt = null;
            b.holdStart = null;
            b.holdEnd = null;
        }
    }

    private void flyTo(Body b, WayPoint wp, double dt) {
        double dx = wp.point().x() - b.x;
        double dy = wp.point().y() - b.y;
        double d = Math.hypot(dx, dy);
        double desiredSpeed = b.spec.vOpt();
        if (wp.expectedAt().isPresent()) {
            double left = wp.expectedAt().get().secondsSince(now);
            desiredSpeed = left <= dt ? b.spec.vMax() : d / left;
        }
        double bearing = Math.atan2(dy, dx);
        // the speed asked for is over the ground (v_opt without a time: flying v_opt in the air there instead
        // made the wind scenario's drift worse, 55.9 s at the worst): the airspeed that makes it on this course
        b.speed = Math.max(b.spec.vMin(), Math.min(b.spec.vMax(), air.airspeedFor(desiredSpeed, bearing)));
        if (b.spec.canHover()) {
            b.heading = bearing;
            double stepLen = Math.min(air.groundSpeed(b.speed, bearing) * dt, d);
            b.x += stepLen * Math.cos(bearing) + (air.x() - air.wind().x()) * dt;
            b.y += stepLen * Math.sin(bearing) + (air.y() - air.wind().y()) * dt;
        } else {
            b.height = wp.height();
            fly(b, b.external && b.legFrom != null
                    ? Guidance.carrot(b.legFrom, b.plan, b.x, b.y, Math.max(100, Guidance.LOOKAHEAD * b.turnRadius()))
                    : bearing, dt);
        }
    }

    private void hold(Body b, Point c, double dt) {
        if (b.spec.canHover()) {
            double d = Math.hypot(c.x() - b.x, c.y() - b.y);
            if (d > 1e-9) {
                double stepLen = Math.min(b.spec.vOpt() * dt, d);
                double bearing = Math.atan2(c.y() - b.y, c.x() - b.x);
                b.x += stepLen * Math.cos(bearing);
                b.y += stepLen * Math.sin(bearing);
                b.speed = stepLen / dt;
            } else {
                b.speed = 0;
            }
            return;
        }
        b.speed = b.spec.vMin();
        fly(b, Guidance.loiter(c, b.x, b.y, b.heading, b.loiterRadius()), dt);
    }
}
