package org.uavta.planning.travel;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.uavta.model.Point;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.TravelModel;

/** The fly-by turn's geometry against values worked out by hand, and its place in the travel model. */
class FlyByTest {

    @Test
    void aRightAngleLeavesAndJoinsOneRadiusFromTheCorner() {
        // east along y = 0 to (100, 0), then north: a left turn of 90 degrees, radius 20
        FlyBy f = FlyBy.of(Point.of(0, 0), Point.of(100, 0), Point.of(100, 100), 20).orElseThrow();
        assertThat(f.turn()).isCloseTo(Math.PI / 2, within(1e-12));
        assertThat(f.left()).isTrue();
        assertThat(f.lead()).isCloseTo(20, within(1e-9));
        assertThat(f.entry().distanceTo(Point.of(80, 0))).isLessThan(1e-9);
        assertThat(f.exit().distanceTo(Point.of(100, 20))).isLessThan(1e-9);
        // r / cos 45 - r = 20 (sqrt 2 - 1)
        assertThat(f.cut()).isCloseTo(20 * (Math.sqrt(2) - 1), within(1e-9));
        assertThat(f.arcLength()).isCloseTo(10 * Math.PI, within(1e-9));
        List<Point> arc = f.arc(Math.toRadians(10));
        assertThat(arc.get(0).distanceTo(f.entry())).isLessThan(1e-9);
        assertThat(arc.get(arc.size() - 1).distanceTo(f.exit())).isLessThan(1e-9);
        // every point on the circle about (80, 20); the middle one on the bisector, cut metres inside the corner
        assertThat(arc).allSatisfy(p -> assertThat(p.distanceTo(Point.of(80, 20))).isCloseTo(20, within(1e-9)));
        assertThat(arc.get(arc.size() / 2).distanceTo(Point.of(100, 0))).isCloseTo(f.cut(), within(1e-9));
    }

    @Test
    void aRightTurnOnShortLegsIsTighter() {
        // south then west: a right turn; legs of 10 m, radius 20: the lead is cut to 5 m, the radius to 5 m
        FlyBy f = FlyBy.of(Point.of(0, 10), Point.of(0, 0), Point.of(-10, 0), 20).orElseThrow();
        assertThat(f.left()).isFalse();
        assertThat(f.lead()).isCloseTo(5, within(1e-9));
        assertThat(f.radius()).isCloseTo(5, within(1e-9));
        assertThat(f.exit().distanceTo(Point.of(-5, 0))).isLessThan(1e-9);
    }

    @Test
    void straightOnAndSharpTurnsAreNoFlyBy() {
        assertThat(FlyBy.of(Point.of(0, 0), Point.of(100, 0), Point.of(200, 0), 20)).isEmpty();
        // 150 degrees
        double a = Math.toRadians(150);
        assertThat(FlyBy.of(Point.of(0, 0), Point.of(100, 0), Point.of(100 + 50 * Math.cos(a), 50 * Math.sin(a)), 20)).isEmpty();
        assertThat(FlyBy.flownBy(0, Math.toRadians(120))).isTrue();
        assertThat(FlyBy.flownBy(0, Math.toRadians(121))).isFalse();
    }

    @Test
    void theTravelModelJoinsTwoFlightsAtACornerInNoTimeUpToTheSharpestFlyBy() {
        ProblemVehicle wing = new ProblemVehicle("W", Point.of(0, 0), 0, Double.POSITIVE_INFINITY, 10, 30, 35,
                org.uavta.model.Payload.EMPTY, 33.4, 0);
        Point c = Point.of(100, 0);
        assertThat(TravelModel.TURN_AWARE.distance(wing, c, 0, c, Math.toRadians(90))).isZero();
        assertThat(TravelModel.TURN_AWARE.distance(wing, c, 0, c, Math.toRadians(-120))).isZero();
        // a U-turn at one point is a Dubins loop: more than a full circle's half
        assertThat(TravelModel.TURN_AWARE.distance(wing, c, 0, c, Math.PI)).isGreaterThan(Math.PI * wing.turnRadius());
    }
}
