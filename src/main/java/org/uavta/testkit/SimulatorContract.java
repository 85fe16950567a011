package org.uavta.testkit;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import java.util.function.BooleanSupplier;
import java.util.function.Supplier;

import org.uavta.control.SimulationListener;
import org.uavta.control.Simulator;
import org.uavta.model.WayPoint;
import org.uavta.control.WayPointEvent;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;
import org.uavta.model.Sensor;
import org.uavta.model.Vehicle;

/**
 * Checks that a {@link Simulator} behaves as the {@link org.uavta.control.Controller} relies
 * on: way-points flown in order at a vehicle's speeds, holds kept, a replaced flight plan
 * taking over at its time and not before, appended way-points flown after the rest, and
 * events that say what happened when. Run it on your own simulator before you attach the
 * controller to it:
 * <pre>{@code
 * SimulatorContract.assertConforms(() -> new SimulatorContract.Harness() { ... });
 * }</pre>
 * Every check gets a fresh harness (so a fresh simulator) and one vehicle, once for a vehicle
 * that can hover and once for a fixed-wing, or for the vehicles given. A failure names the
 * check, the vehicle, and what was expected against what happened.
 */
public final class SimulatorContract {

    /**
     * What the checks need beyond the {@link Simulator} port: the part of a simulator's life
     * its owner runs (creating it, adding vehicles, letting time pass).
     */
    public interface Harness {

        /** Creates the simulator under test, at any time, telling {@code listener} of registrations and way-points. */
        Simulator start(SimulationListener listener);

        /** Adds a vehicle at its position, holding there until it gets way-points; the listener hears of it. */
        void add(Vehicle vehicle);

        /** Lets simulated time pass by at least {@code seconds}, delivering the events of that time. */
        void advance(double seconds);
    }

    /**
     * How close is close enough.
     *
     * @param metres  a vehicle counts as at a point this close (a fixed-wing loiters around it)
     * @param seconds slack on times (a simulation step, the time to come within reach)
     */
    public record Tolerance(double metres, double seconds) {

        /** 35 m and 1 s: a loiter circle of 25 m and a reach radius of 5 m, steps of up to 1 s. */
        public static final Tolerance DEFAULT = new Tolerance(35, 1);

        public Tolerance {
            if (!(metres > 0) || !(seconds > 0)) {
                throw new IllegalArgumentException("tolerances must be > 0: " + metres + " m, " + seconds + " s");
            }
        }
    }

    /** One check that did not hold. */
    public record Failure(String check, String vehicle, String message) {

        @Override
        public String toString() {
            return check + " [" + vehicle + "]: " + message;
        }
    }

    private static final Sensor CAMERA = new Sensor(70, 70, 480, 640, 30);

    /** The vehicles the checks fly by default: one that hovers (v_min = 0) and a fixed-wing. */
    public static final List<Vehicle> DEFAULT_VEHICLES = List.of(
            new Vehicle("hover", Point.of(0, 0), 3600, 0, 10, 15, CAMERA),
            new Vehicle("fixed-wing", Point.of(0, 0), 3600, 8, 15, 20, CAMERA));

    private final Supplier<Harness> harnesses;
    private final List<Vehicle> vehicles;
    private final Tolerance tol;

    private SimulatorContract(Supplier<Harness> harnesses, List<Vehicle> vehicles, Tolerance tol) {
        this.harnesses = Objects.requireNonNull(harnesses, "harnesses");
        this.vehicles = List.copyOf(vehicles);
        this.tol = Objects.requireNonNull(tol, "tolerance");
        if (this.vehicles.isEmpty()) {
            throw new IllegalArgumentException("no vehicles to check with");
        }
    }

    /** Runs every check with the default vehicles and tolerances; returns what failed (empty: it conforms). */
    public static List<Failure> check(Supplier<Harness> harnesses) {
        return check(harnesses, DEFAULT_VEHICLES, Tolerance.DEFAULT);
    }

    /** Runs every check with each of {@code vehicles} (each at its own position); returns what failed. */
    public static List<Failure> check(Supplier<Harness> harnesses, List<Vehicle> vehicles, Tolerance tolerance) {
        return new SimulatorContract(harnesses, vehicles, tolerance).run();
    }

    /** Runs every check with the defaults and throws an {@link AssertionError} that lists every failure. */
    public static void assertConforms(Supplier<Harness> harnesses) {
        List<Failure> failures = check(harnesses);
        if (!failures.isEmpty()) {
            StringBuilder sb = new StringBuilder("the simulator breaks " + failures.size() + " check(s) of the contract:");
            for (Failure f : failures) {
                sb.append("\n  ").append(f);
            }
            throw new AssertionError(sb.toString());
        }
    }

    /** The names of the checks, in the order they run. */
    public static List<String> checks() {
        return CHECKS.stream().map(Check::name).toList();
    }

    private record Check(String name, Body body) {
    }

    @FunctionalInterface
    private interface Body {
        void run(Run r);
    }

    private static final List<Check> CHECKS = List.of(
            new Check("registers the vehicle", SimulatorContract::registers),
            new Check("flies way-points in order", SimulatorContract::fliesInOrder),
            new Check("keeps to the vehicle's speeds", SimulatorContract::keepsSpeeds),
            new Check("waits until notBefore", SimulatorContract::waitsUntil),
            new Check("holds for holdSeconds", SimulatorContract::holdsFor),
            new Check("stays after the last way-point", SimulatorContract::staysAtEnd),
            new Check("replaces a plan at once when from is past", SimulatorContract::replacesAtOnce),
            new Check("replaces a plan only from its time", SimulatorContract::replacesLater),
            new Check("appends after the rest of the plan", SimulatorContract::appends),
            new Check("appends after a pending replacement", SimulatorContract::appendsAfterReplacement));

    private List<Failure> run() {
        List<Failure> out = new ArrayList<>();
        for (Check c : CHECKS) {
            for (Vehicle v : vehicles) {
                try {
                    c.body().run(new Run(harnesses.get(), v, tol));
                } catch (AssertionError | RuntimeException e) {
                    String msg = e instanceof AssertionError ? e.getMessage() : e.getClass().getSimpleName() + ": " + e.getMessage();
                    out.add(new Failure(c.name(), v.id(), msg));
                }
            }
        }
        return out;
    }

    /** One check's simulator, vehicle and the events it heard, with helpers. */
    private static final class Run implements SimulationListener {
        final Harness harness;
        final Simulator sim;
        final Vehicle v;
        final Tolerance tol;
        final List<Vehicle> registered = new ArrayList<>();
        final List<WayPointEvent> events = new ArrayList<>();
        /** The simulator's time when each event was delivered. */
        final List<AbsoluteTime> heardAt = new ArrayList<>();

        Run(Harness harness, Vehicle v, Tolerance tol) {
            this.harness = Objects.requireNonNull(harness, "the harness supplier gave null");
            this.v = v;
            this.tol = tol;
            this.sim = Objects.requireNonNull(harness.start(this), "Harness.start gave no simulator");
            harness.add(v);
        }

        @Override
        public void vehicleRegistered(Vehicle description) {
            registered.add(description);
        }

        @Override
        public void wayPointReached(WayPointEvent event) {
            events.add(event);
            heardAt.add(sim.now());
        }

        /** A point {@code dx, dy} metres from the vehicle's start. */
        Point at(double dx, double dy) {
            return Point.of(v.position().x() + dx, v.position().y() + dy);
        }

        /** Seconds the vehicle surely needs at most for {@code metres}: twice the time at v_opt, plus room for turns. */
        double generous(double metres) {
            return 2 * metres / v.vOpt() + 30;
        }

        /** Advances in steps of at most one second until {@code done} holds or {@code seconds} have passed. */
        void runUntil(double seconds, BooleanSupplier done) {
            AbsoluteTime end = sim.now().plusSeconds(seconds);
            while (!done.getAsBoolean() && sim.now().isBefore(end)) {
                AbsoluteTime before = sim.now();
                harness.advance(Math.min(1.0, end.secondsSince(sim.now())));
                if (!sim.now().isAfter(before)) {
                    throw fail("Harness.advance did not move the simulator's time on from %s", before);
                }
            }
        }

        Optional<WayPointEvent> done(WayPoint wp) {
            return events.stream().filter(e -> e.phase() == WayPointEvent.Phase.DONE && e.wayPoint().equals(wp)).findFirst();
        }

        Optional<WayPointEvent> arrived(WayPoint wp) {
            return events.stream().filter(e -> e.phase() == WayPointEvent.Phase.ARRIVED && e.wayPoint().equals(wp)).findFirst();
        }

        WayPointEvent awaitDone(WayPoint wp, double seconds) {
            runUntil(seconds, () -> done(wp).isPresent());
            return done(wp).orElseThrow(() -> fail("no DONE event for the way-point at %s within %.0f s (vehicle at %s)",
                    wp.point(), seconds, sim.position(v.id())));
        }

        void near(Point p, String what) {
            Point is = sim.position(v.id());
            if (is.distanceTo(p) > tol.metres()) {
                throw fail("%s: the vehicle is at %s, %.1f m from %s (tolerance %.0f m)", what, is, is.distanceTo(p), p, tol.metres());
            }
        }

        /** Every event's times are ordered and none lies after the moment it was delivered. */
        void consistentTimes() {
            for (int i = 0; i < events.size(); i++) {
                WayPointEvent e = events.get(i);
                AbsoluteTime heard = heardAt.get(i);
                if (e.holdStart().isBefore(e.arrivedAt())) {
                    throw fail("event %s: holdStart %s is before arrivedAt %s", e.phase(), e.holdStart(), e.arrivedAt());
                }
                if (e.doneAt().isBefore(e.holdStart())) {
                    throw fail("event %s: doneAt %s is before holdStart %s", e.phase(), e.doneAt(), e.holdStart());
                }
                if (e.arrivedAt().secondsSince(heard) > tol.seconds()) {
                    throw fail("event %s arrived at %s, but was delivered at %s, before that", e.phase(), e.arrivedAt(), heard);
                }
                if (e.phase() == WayPointEvent.Phase.DONE && e.doneAt().secondsSince(heard) > tol.seconds()) {
                    throw fail("DONE event with doneAt %s was delivered at %s, before that", e.doneAt(), heard);
                }
                if (!e.vehicleId().equals(v.id())) {
                    throw fail("an event names vehicle %s; the only vehicle is %s", e.vehicleId(), v.id());
                }
            }
        }
    }

    private static AssertionError fail(String fmt, Object... args) {
        return new AssertionError(String.format(Locale.ROOT, fmt, args));
    }

    private static WayPoint through(Point p) {
        return WayPoint.through(p, 100, Optional.empty());
    }

    // ---------------------------------------------------------------- the checks

    private static void registers(Run r) {
        if (r.registered.size() != 1 || !r.registered.get(0).id().equals(r.v.id())) {
            throw fail("expected one vehicleRegistered call for %s, heard %s", r.v.id(),
                    r.registered.stream().map(Vehicle::id).toList());
        }
        r.near(r.v.position(), "right after it was added");
        try {
            r.sim.position("no-such-vehicle");
        } catch (IllegalArgumentException expected) {
            return;
        }
        throw fail("position(\"no-such-vehicle\") should throw IllegalArgumentException");
    }

    private static void fliesInOrder(Run r) {
        List<WayPoint> wps = List.of(through(r.at(300, 0)), through(r.at(300, 300)), through(r.at(0, 300)));
        r.sim.replaceFlightPlan(r.v.id(), r.sim.now(), wps);
        r.awaitDone(wps.get(2), r.generous(900));
        List<WayPoint> order = r.events.stream().filter(e -> e.phase() == WayPointEvent.Phase.DONE).map(WayPointEvent::wayPoint).toList();
        if (!order.equals(wps)) {
            throw fail("DONE events for %s; expected each of %s once, in that order",
                    order.stream().map(WayPoint::point).toList(), wps.stream().map(WayPoint::point).toList());
        }
        if (r.events.stream().anyMatch(e -> e.phase() == WayPointEvent.Phase.ARRIVED)) {
            throw fail("ARRIVED events for way-points that do not hold (only DONE is expected)");
        }
        r.consistentTimes();
    }

    private static void keepsSpeeds(Run r) {
        double d = 600;
        WayPoint wp = through(r.at(d, 0));
        AbsoluteTime t0 = r.sim.now();
        r.sim.replaceFlightPlan(r.v.id(), t0, List.of(wp));
        WayPointEvent e = r.awaitDone(wp, r.generous(d));
        double took = e.arrivedAt().secondsSince(t0);
        // reached within the reach tolerance: the distance flown is at least d - tolerance
        double fastest = (d - r.tol.metres()) / r.v.vMax();
        if (took < fastest - r.tol.seconds()) {
            throw fail("reached a way-point %.0f m away after %.2f s; at v_max %.1f m/s it takes at least %.2f s",
                    d, took, r.v.vMax(), fastest);
        }
    }

    private static void waitsUntil(Run r) {
        AbsoluteTime until = r.sim.now().plusSeconds(r.generous(200) + 30);
        WayPoint wp = WayPoint.waitAt(r.at(200, 0), 100, until);
        r.sim.replaceFlightPlan(r.v.id(), r.sim.now(), List.of(wp));
        r.runUntil(r.generous(200), () -> r.arrived(wp).isPresent());
        WayPointEvent a = r.arrived(wp).orElseThrow(() -> fail("no ARRIVED event for a way-point with notBefore %s", until));
        if (Math.abs(a.holdStart().secondsSince(until)) > r.tol.seconds()) {
            throw fail("ARRIVED (at %s, before notBefore %s) gives holdStart %s; expected notBefore", a.arrivedAt(), until, a.holdStart());
        }
        double before = until.secondsSince(r.sim.now());
        r.runUntil(before - 5, () -> r.done(wp).isPresent());
        if (r.done(wp).isPresent()) {
            throw fail("DONE at %s, before notBefore %s", r.done(wp).get().doneAt(), until);
        }
        r.near(wp.point(), "while waiting");
        WayPointEvent d = r.awaitDone(wp, 10 + r.tol.seconds());
        if (d.doneAt().isBefore(until) || d.doneAt().secondsSince(until) > r.tol.seconds()) {
            throw fail("DONE at %s; expected at notBefore %s (tolerance %.1f s)", d.doneAt(), until, r.tol.seconds());
        }
        r.consistentTimes();
    }

    private static void holdsFor(Run r) {
        double hold = 8;
        WayPoint wp = WayPoint.visit(r.at(0, 200), 100, hold, "visit");
        r.sim.replaceFlightPlan(r.v.id(), r.sim.now(), List.of(wp));
        WayPointEvent d = r.awaitDone(wp, r.generous(200) + hold);
        if (r.arrived(wp).isEmpty()) {
            throw fail("no ARRIVED event before the DONE of a way-point that holds %.0f s", hold);
        }
        double held = d.doneAt().secondsSince(d.holdStart());
        if (Math.abs(held - hold) > r.tol.seconds()) {
            throw fail("held %.2f s (holdStart %s, doneAt %s); expected holdSeconds = %.0f", held, d.holdStart(), d.doneAt(), hold);
        }
        if (Math.abs(d.holdStart().secondsSince(d.arrivedAt())) > r.tol.seconds()) {
            throw fail("without notBefore the hold should start on arrival (%s), not at %s", d.arrivedAt(), d.holdStart());
        }
        r.consistentTimes();
    }

    private static void staysAtEnd(Run r) {
        WayPoint wp = through(r.at(-250, 0));
        r.sim.replaceFlightPlan(r.v.id(), r.sim.now(), List.of(wp));
        r.awaitDone(wp, r.generous(250));
        for (int i = 0; i < 6; i++) {
            r.runUntil(10, () -> false);
            r.near(wp.point(), "after the last way-point");
        }
    }

    private static void replacesAtOnce(Run r) {
        WayPoint far = through(r.at(5000, 0));
        r.sim.replaceFlightPlan(r.v.id(), r.sim.now(), List.of(far));
        r.runUntil(5, () -> false);
        WayPoint other = through(r.at(0, -200));
        r.sim.replaceFlightPlan(r.v.id(), r.sim.now().plusSeconds(-1), List.of(other));
        r.awaitDone(other, r.generous(300));
        if (r.done(far).isPresent()) {
            throw fail("the replaced way-point at %s was still reported done", far.point());
        }
    }

    private static void replacesLater(Run r) {
        WayPoint first = through(r.at(150, 0));
        WayPoint dropped = through(r.at(3000, 0));
        r.sim.replaceFlightPlan(r.v.id(), r.sim.now(), List.of(first, dropped));
        r.awaitDone(first, r.generous(150));
        AbsoluteTime from = r.sim.now().plusSeconds(20);
        WayPoint next = through(r.at(150, 200));
        r.sim.replaceFlightPlan(r.v.id(), from, List.of(next));
        // until `from` the vehicle goes on with its old plan, toward the way-point to be dropped
        double before = r.sim.position(r.v.id()).distanceTo(dropped.point());
        r.runUntil(10, () -> false);
        double after = r.sim.position(r.v.id()).distanceTo(dropped.point());
        double expected = 0.5 * r.v.vOpt() * 10;
        if (before - after < expected) {
            throw fail("in the 10 s before a replacement due at %s the vehicle came %.1f m closer to the way-point of its "
                    + "current plan; expected at least %.1f m (it must keep its plan until then)", from, before - after, expected);
        }
        WayPointEvent d = r.awaitDone(next, r.generous(600));
        if (d.arrivedAt().isBefore(from)) {
            throw fail("reached the replacement's way-point at %s, before the replacement's time %s", d.arrivedAt(), from);
        }
        if (r.done(dropped).isPresent()) {
            throw fail("the way-point the replacement dropped (%s) was reported done", dropped.point());
        }
    }

    private static void appends(Run r) {
        WayPoint a = through(r.at(200, 0));
        WayPoint b = through(r.at(200, 200));
        r.sim.replaceFlightPlan(r.v.id(), r.sim.now(), List.of(a));
        r.sim.appendWayPoints(r.v.id(), List.of(b));
        r.awaitDone(b, r.generous(400));
        List<WayPoint> order = r.events.stream().filter(e -> e.phase() == WayPointEvent.Phase.DONE).map(WayPointEvent::wayPoint).toList();
        if (!order.equals(List.of(a, b))) {
            throw fail("DONE events for %s; expected %s then the appended %s", order.stream().map(WayPoint::point).toList(),
                    a.point(), b.point());
        }
    }

    private static void appendsAfterReplacement(Run r) {
        WayPoint old = through(r.at(3000, 0));
        r.sim.replaceFlightPlan(r.v.id(), r.sim.now(), List.of(old));
        WayPoint a = through(r.at(0, 200));
        WayPoint b = through(r.at(-200, 200));
        r.sim.replaceFlightPlan(r.v.id(), r.sim.now().plusSeconds(5), List.of(a));
        r.sim.appendWayPoints(r.v.id(), List.of(b));
        r.awaitDone(b, r.generous(800));
        List<WayPoint> order = r.events.stream().filter(e -> e.phase() == WayPointEvent.Phase.DONE).map(WayPointEvent::wayPoint).toList();
        if (!order.equals(List.of(a, b))) {
            throw fail("after a replacement due later and then an append: DONE events for %s; expected the replacement's %s, "
                    + "then the appended %s", order.stream().map(WayPoint::point).toList(), a.point(), b.point());
        }
    }
}
