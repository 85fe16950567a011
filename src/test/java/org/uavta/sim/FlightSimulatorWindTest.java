package org.uavta.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

import org.junit.jupiter.api.Test;
import org.uavta.control.SimulationListener;
import org.uavta.control.WayPointEvent;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Payload;
import org.uavta.model.Point;
import org.uavta.model.Vehicle;
import org.uavta.model.WayPoint;
import org.uavta.model.Wind;

/** The bundled simulator in wind: airspeed relative to the air, the crab that holds the course, quads against it, gusts repeated. */
class FlightSimulatorWindTest {

    private static final Vehicle WING = new Vehicle("W", Point.of(0, 0), 3600, 8, 15, 20, Payload.EMPTY);
    private static final Vehicle QUAD = new Vehicle("Q", Point.of(0, 0), 3600, 0, 10, 15, Payload.EMPTY);

    private static FlightSimulator sim(Vehicle v, Wind w, List<WayPointEvent> events) {
        FlightSimulator sim = new FlightSimulator(FlightSimulator.Config.DEFAULT);
        sim.setListener(new SimulationListener() {
            @Override
            public void vehicleRegistered(Vehicle description) {
            }

            @Override
            public void wayPointReached(WayPointEvent e) {
                events.add(e);
            }
        });
        sim.register(v);
        sim.spawn(v.id());
        sim.setWind(w);
        return sim;
    }

    private static void run(FlightSimulator sim, double seconds) {
        AbsoluteTime end = sim.now().plusSeconds(seconds);
        while (sim.now().isBefore(end)) {
            sim.step();
        }
    }

    @Test
    void aFixedWingCrabsIntoACrosswindAndHoldsItsCourse() {
        List<WayPointEvent> events = new ArrayList<>();
        FlightSimulator sim = sim(WING, Wind.of(6, 270), events);
        sim.setHeading("W", Math.PI / 2);
        // due north 1500 m, no time asked: at v_opt, the air moving east across the course
        sim.replaceFlightPlan("W", sim.now(), List.of(WayPoint.through(Point.of(0, 1500), 100, Optional.empty())));
        run(sim, 60);
        Point p = sim.position("W");
        assertThat(p.x()).as("held on the line against the drift").isCloseTo(0, within(5.0));
        assertThat(sim.heading("W")).as("heading west of north").isGreaterThan(Math.PI / 2 + 0.3);
        run(sim, 60);
        assertThat(events).anySatisfy(e -> assertThat(e.wayPoint().point()).isEqualTo(Point.of(0, 1500)));
        // with no time asked it makes v_opt over the ground (an airspeed of sqrt(15^2 + 6^2) = 16.2 m/s, within its v_max)
        double t = events.get(0).arrivedAt().millis() / 1000.0;
        assertThat(1500 / t).as("arrived at %.1f s", t).isCloseTo(15, within(0.3));
    }

    @Test
    void aFixedWingMakesItsTimeOverTheGroundUpwindAndAQuadAgainstAWindFasterThanItCannot() {
        List<WayPointEvent> events = new ArrayList<>();
        FlightSimulator sim = sim(WING, Wind.of(4, 90), events);
        sim.setHeading("W", 0);
        // 600 m east into 4 m/s, due at 11 m/s over the ground: v_opt 15 less the wind
        sim.replaceFlightPlan("W", sim.now(), List.of(WayPoint.through(Point.of(600, 0), 100, Optional.of(AbsoluteTime.ofMillis(54_545)))));
        run(sim, 70);
        assertThat(events).singleElement().satisfies(e -> assertThat(e.arrivedAt().millis() / 1000.0).isCloseTo(54.5, within(0.5)));
        List<WayPointEvent> quad = new ArrayList<>();
        FlightSimulator gale = sim(QUAD, Wind.of(16, 270), quad);
        gale.replaceFlightPlan("Q", gale.now(), List.of(WayPoint.through(Point.of(-300, 0), 100, Optional.empty())));
        run(gale, 60);
        assertThat(quad).as("a quad of 15 m/s makes no way into 16 m/s").isEmpty();
    }

    @Test
    void gustsPushTheVehiclesAboutTheSameWayInEveryRun() {
        List<Point> first = new ArrayList<>();
        for (int k = 0; k < 2; k++) {
            FlightSimulator sim = sim(QUAD, new Wind(3, 0, 1.5), new ArrayList<>());
            sim.replaceFlightPlan("Q", sim.now(), List.of(WayPoint.waitAt(Point.of(0, 0), 100, AbsoluteTime.ofMillis(60_000))));
            run(sim, 30);
            first.add(sim.position("Q"));
        }
        assertThat(first.get(0)).isEqualTo(first.get(1));
    }
}
