package org.uavta.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.function.UnaryOperator;

import org.junit.jupiter.api.Test;
import org.uavta.control.SimulationListener;
import org.uavta.control.Simulator;
import org.uavta.model.WayPoint;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;
import org.uavta.model.Vehicle;
import org.uavta.testkit.SimulatorContract;

/** The bundled simulator against the simulator contract, and the contract against simulators that break it. */
class FlightSimulatorContractTest {

    private static SimulatorContract.Harness harness(FlightSimulator.Config config, UnaryOperator<Simulator> wrap) {
        return harness(() -> new FlightSimulator(config), wrap);
    }

    /** The harness of a bundled simulator {@code make} creates, seen through {@code wrap}. */
    static SimulatorContract.Harness harness(java.util.function.Supplier<FlightSimulator> make, UnaryOperator<Simulator> wrap) {
        return new SimulatorContract.Harness() {
            private FlightSimulator sim;

            @Override
            public Simulator start(SimulationListener listener) {
                sim = make.get();
                sim.setListener(listener);
                return wrap.apply(sim);
            }

            @Override
            public void add(Vehicle vehicle) {
                sim.register(vehicle);
                sim.spawn(vehicle.id());
            }

            @Override
            public void advance(double seconds) {
                AbsoluteTime end = sim.now().plusSeconds(seconds);
                while (sim.now().isBefore(end)) {
                    sim.step();
                }
            }
        };
    }

    @Test
    void theBundledSimulatorConforms() {
        SimulatorContract.assertConforms(() -> harness(FlightSimulator.Config.DEFAULT, UnaryOperator.identity()));
    }

    @Test
    void itConformsWithShortStepsAndAwayFromTheOrigin() {
        FlightSimulator.Config fine = new FlightSimulator.Config(50, 60, 5, 25, -1024, 1024, -643, 643);
        List<Vehicle> elsewhere = SimulatorContract.DEFAULT_VEHICLES.stream().map(v -> v.at(Point.of(-700, 400))).toList();
        assertThat(SimulatorContract.check(() -> harness(fine, UnaryOperator.identity()), elsewhere,
                SimulatorContract.Tolerance.DEFAULT)).isEmpty();
    }

    /** Passes every call on, except what a subclass changes. */
    private static class Delegating implements Simulator {
        final Simulator d;

        Delegating(Simulator d) {
            this.d = d;
        }

        @Override
        public AbsoluteTime now() {
            return d.now();
        }

        @Override
        public Point position(String vehicleId) {
            return d.position(vehicleId);
        }

        @Override
        public void replaceFlightPlan(String vehicleId, AbsoluteTime from, List<WayPoint> wayPoints) {
            d.replaceFlightPlan(vehicleId, from, wayPoints);
        }

        @Override
        public void appendWayPoints(String vehicleId, List<WayPoint> wayPoints) {
            d.appendWayPoints(vehicleId, wayPoints);
        }
    }

    private static List<String> failedChecks(UnaryOperator<Simulator> wrap) {
        return SimulatorContract.check(() -> harness(FlightSimulator.Config.DEFAULT, wrap)).stream()
                .map(SimulatorContract.Failure::check).distinct().toList();
    }

    @Test
    void aSimulatorThatReplacesAtOnceFailsTheReplacementCheckOnly() {
        List<String> failed = failedChecks(s -> new Delegating(s) {
            @Override
            public void replaceFlightPlan(String vehicleId, AbsoluteTime from, List<WayPoint> wayPoints) {
                d.replaceFlightPlan(vehicleId, d.now(), wayPoints);
            }
        });
        assertThat(failed).containsExactly("replaces a plan only from its time");
    }

    @Test
    void aSimulatorThatIgnoresHoldsFailsTheHoldCheckOnly() {
        UnaryOperator<List<WayPoint>> noHolds = wps -> wps.stream().map(w -> w.withHoldSeconds(0)).toList();
        List<String> failed = failedChecks(s -> new Delegating(s) {
            @Override
            public void replaceFlightPlan(String vehicleId, AbsoluteTime from, List<WayPoint> wayPoints) {
                d.replaceFlightPlan(vehicleId, from, noHolds.apply(wayPoints));
            }

            @Override
            public void appendWayPoints(String vehicleId, List<WayPoint> wayPoints) {
                d.appendWayPoints(vehicleId, noHolds.apply(wayPoints));
            }
        });
        assertThat(failed).containsExactly("holds for holdSeconds");
    }

    @Test
    void aSimulatorThatLosesWhatIsAppendedToAPendingReplacementFailsThatCheckOnly() {
        List<String> failed = failedChecks(s -> new Delegating(s) {
            private AbsoluteTime due = AbsoluteTime.ZERO;

            @Override
            public void replaceFlightPlan(String vehicleId, AbsoluteTime from, List<WayPoint> wayPoints) {
                due = from;
                d.replaceFlightPlan(vehicleId, from, wayPoints);
            }

            @Override
            public void appendWayPoints(String vehicleId, List<WayPoint> wayPoints) {
                if (due.isAfter(d.now())) {
                    return; // the bug: appended to the plan the replacement is about to drop
                }
                d.appendWayPoints(vehicleId, wayPoints);
            }
        });
        assertThat(failed).containsExactly("appends after a pending replacement");
    }

    @Test
    void aFailureNamesTheCheckTheVehicleAndWhatHappened() {
        List<SimulatorContract.Failure> failures = SimulatorContract.check(() -> harness(FlightSimulator.Config.DEFAULT,
                s -> new Delegating(s) {
                    @Override
                    public Point position(String vehicleId) {
                        Point p = d.position(vehicleId);
                        return Point.of(p.x() + 100, p.y());
                    }
                }));
        assertThat(failures).isNotEmpty();
        assertThat(failures.get(0).toString()).startsWith("registers the vehicle [hover]: right after it was added: the vehicle is at");
        assertThat(SimulatorContract.checks()).hasSize(10).contains("registers the vehicle", "waits until notBefore");
    }
}
