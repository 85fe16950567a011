package org.uavta.control;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Optional;

import org.junit.jupiter.api.Test;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.PlanElement;
import org.uavta.model.WayPoint;

/** The way-points of two flights that meet at a corner: a fly-by arc timed to the plan, or the corner itself. */
class WayPointsFlyByTest {

    private static final Point A = Point.of(0, 0);
    private static final Point B = Point.of(100, 0);
    private static final Point C = Point.of(100, 100);

    /** A fixed-wing's curve: straight moves, fly-by turns of radius 20. */
    private static WayPoints.Curve wing(double radius) {
        return new WayPoints.Curve() {
            @Override
            public List<Point> between(Point a, double ha, Point b, double hb) {
                return List.of();
            }

            @Override
            public double flyByRadius() {
                return radius;
            }
        };
    }

    private static List<WayPoint> of(List<PlanElement> route, WayPoints.Curve curve) {
        return WayPoints.of(route, Timeline.SIMULATION, A, 0, id -> 100.0, id -> false, curve);
    }

    @Test
    void aFixedWingFliesByTheCornerOnTheArcTimedToThePlan() {
        // F: A -> B in 10 s, G: B -> C in 10 s, 10 m/s; the arc leaves F 20 m (2 s) before B and joins G 2 s after it
        List<PlanElement> route = List.of(new PlanElement.TaskStep("F", A, B, 0, 10), new PlanElement.TaskStep("G", B, C, 10, 10));
        List<WayPoint> wps = of(route, wing(20));
        assertThat(wps.get(0).point()).isEqualTo(A);
        assertThat(wps.get(0).startsTask()).contains("F");
        assertThat(wps.get(1).point().distanceTo(Point.of(80, 0))).isLessThan(1e-9);
        assertThat(wps.get(1).expectedAt().orElseThrow().millis()).isEqualTo(8_000);
        WayPoint mid = wps.stream().filter(w -> w.endsTask().equals(Optional.of("F"))).findFirst().orElseThrow();
        assertThat(mid.startsTask()).contains("G");
        assertThat(mid.expectedAt().orElseThrow().millis()).isEqualTo(10_000);
        // on the bisector, 20 (sqrt 2 - 1) m inside the corner, with no hold: the vehicle flies on
        assertThat(mid.point().distanceTo(B)).isCloseTo(20 * (Math.sqrt(2) - 1), within(1e-6));
        assertThat(mid.holds()).isFalse();
        WayPoint joins = wps.get(wps.size() - 2);
        assertThat(joins.point().distanceTo(Point.of(100, 20))).isLessThan(1e-9);
        assertThat(joins.expectedAt().orElseThrow().millis()).isEqualTo(12_000);
        assertThat(wps.get(wps.size() - 1).point()).isEqualTo(C);
        assertThat(wps.get(wps.size() - 1).endsTask()).contains("G");
        assertThat(wps.stream().filter(w -> w.point().distanceTo(B) < 1e-6)).as("no way-point on the corner itself").isEmpty();
    }

    @Test
    void aWaitBetweenTheFlightsOrAVehicleThatHoversFliesOverTheCorner() {
        List<PlanElement> waits = List.of(new PlanElement.TaskStep("F", A, B, 0, 10), new PlanElement.Wait(B, 10, 5),
                new PlanElement.TaskStep("G", B, C, 15, 10));
        assertThat(of(waits, wing(20))).anyMatch(w -> w.point().equals(B) && w.endsTask().equals(Optional.of("F")));
        List<PlanElement> direct = List.of(new PlanElement.TaskStep("F", A, B, 0, 10), new PlanElement.TaskStep("G", B, C, 10, 10));
        List<WayPoint> hover = of(direct, wing(0));
        assertThat(hover).extracting(WayPoint::point).containsExactly(A, B, C);
        assertThat(hover.get(1).endsTask()).contains("F");
        assertThat(hover.get(1).startsTask()).contains("G");
    }
}
