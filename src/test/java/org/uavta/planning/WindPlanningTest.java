package org.uavta.planning;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.uavta.model.Payload;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.model.Wind;
import org.uavta.planning.lns.NativeBackend;

/** Planning in a steady wind: the travel times, the planner's plans, what the validator says of still-air plans. */
class WindPlanningTest {

    private static final Wind WEST = Wind.of(6, 270);
    /** A fixed-wing at 20 m/s, turn radius 60 m; a quad at 10 m/s. */
    private static final ProblemVehicle WING = new ProblemVehicle("W", Point.of(0, 0), 0, Double.POSITIVE_INFINITY, 15, 20, 25,
            Payload.EMPTY, 60, 0);
    private static final ProblemVehicle QUAD = new ProblemVehicle("Q", Point.of(0, 0), 0, Double.POSITIVE_INFINITY, 0, 10, 12,
            Payload.EMPTY, 0, 0);

    @Test
    void inStillAirEveryTimeIsTheTravelModelsLengthAtVOptToTheBit() {
        Point b = Point.of(300, 400);
        for (TravelModel t : List.of(TravelModel.STRAIGHT_LINE, TravelModel.TURN_AWARE)) {
            assertThat(InWind.moveTime(t, Wind.CALM, WING, Point.of(0, 0), 0.3, b, 2.0))
                    .isEqualTo(t.distance(WING, Point.of(0, 0), 0.3, b, 2.0) / WING.vOpt());
        }
    }

    @Test
    void aStraightLegTakesItsLengthAtTheGroundSpeedOfItsCourse() {
        Point a = Point.of(0, 0);
        assertThat(InWind.moveTime(TravelModel.STRAIGHT_LINE, WEST, QUAD, a, Double.NaN, Point.of(160, 0), Double.NaN))
                .isCloseTo(10, within(1e-9));
        assertThat(InWind.moveTime(TravelModel.STRAIGHT_LINE, WEST, QUAD, a, Double.NaN, Point.of(-40, 0), Double.NaN))
                .isCloseTo(10, within(1e-9));
        // no way at all against a wind as fast as the quad
        assertThat(InWind.moveTime(TravelModel.STRAIGHT_LINE, Wind.of(10, 270), QUAD, a, Double.NaN, Point.of(-40, 0), Double.NaN))
                .isInfinite();
    }

    @Test
    void aFixedWingsPathOnItsOwnLineIsTheStraightLegAndATurnTakesLongerUpwind() {
        Point a = Point.of(0, 0);
        // poses on one line with the line's heading: the moving-target path is the straight leg
        assertThat(InWind.moveTime(TravelModel.TURN_AWARE, WEST, WING, a, Math.PI / 2, Point.of(0, 500), Math.PI / 2))
                .isCloseTo(500 / WEST.groundSpeed(20, Math.PI / 2), within(1e-4));
        // a U-turn: 500 m east heading east, then back heading west, against the wind or with it
        double still = InWind.moveTime(TravelModel.TURN_AWARE, Wind.CALM, WING, a, 0, Point.of(0, 200), Math.PI);
        double windy = InWind.moveTime(TravelModel.TURN_AWARE, WEST, WING, a, 0, Point.of(0, 200), Math.PI);
        assertThat(windy).isNotCloseTo(still, within(0.5));
        // what the aircraft flies in the air frame, carried by the wind, ends at the goal at that time
        double t = windy;
        Point goalInAir = Point.of(-WEST.x() * t, 200 - WEST.y() * t);
        assertThat(TravelModel.TURN_AWARE.distance(WING, a, WEST.heading(20, 0), goalInAir, WEST.heading(20, Math.PI)) / 20)
                .isCloseTo(t, within(1e-3));
    }

    @Test
    void theEmbeddedPlannersPlanInWindIsValidAndAStillAirPlanIsNot() {
        PlanningProblem windy = problem(WEST, TravelModel.TURN_AWARE);
        Plan plan = TestProblems.solvedAndValid(windy, new NativeBackend().solve(windy, SolveLimits.iterations(300, 1)));
        assertThat(plan.unassigned()).isEmpty();
        PlanningProblem still = problem(Wind.CALM, TravelModel.TURN_AWARE);
        Plan calm = TestProblems.solvedAndValid(still, new NativeBackend().solve(still, SolveLimits.iterations(300, 1)));
        assertThat(PlanValidator.validate(windy, calm)).isNotEmpty();
    }

    @Test
    void aFlightNoVehicleCanMakeWayOnIsLeftOutForTheWind() {
        // 18 m/s from the east, the quad flies 10: it makes no way east, so neither the flight east nor the visit beyond it
        PlanningProblem p = PlanningProblem.builder("gale", Timeline.SIMULATION).wind(Wind.of(18, 90)).vehicle(QUAD)
                .task(ProblemTask.flight("F", "M", Point.of(400, 0), Point.of(600, 0)).withReversible(false))
                .task(ProblemTask.visit("V", "M", Point.of(300, 0), 5)).build();
        Plan plan = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(100, 1)));
        assertThat(plan.unassigned()).extracting(Unassigned::reason).containsOnly(Unassigned.Reason.WIND);
        assertThat(plan.unassigned()).first().extracting(Unassigned::detail).asString().contains("18.0 m/s from 90 deg");
    }

    @Test
    void aTrackersSpeedRangeMustCoverTheTargetsOverTheGroundWhicheverWayItGoes() {
        ProblemTask target = ProblemTask.track("T", "M", Point.of(300, 0), 12, 18);
        ProblemVehicle wing = new ProblemVehicle("W", Point.of(0, 0), 0, Double.POSITIVE_INFINITY, 5, 15, 20, Payload.EMPTY, 20, 0);
        ProblemVehicle quad = new ProblemVehicle("Q", Point.of(0, 0), 0, Double.POSITIVE_INFINITY, 0, 15, 25, Payload.EMPTY, 0, 0);
        assertThat(target.capable(wing, Wind.CALM)).isTrue();
        // 18 m/s into 4.5 m/s takes 22.5 m/s of airspeed; 12 m/s downwind 7.5: the wing reaches the first only in still air
        assertThat(target.capable(wing, Wind.of(4.5, 90))).isFalse();
        assertThat(target.capable(wing, Wind.of(2, 90))).isTrue();
        assertThat(target.capable(quad, Wind.of(4.5, 90))).isTrue();
        PlanningProblem p = PlanningProblem.builder("follow", Timeline.SIMULATION).wind(Wind.of(4.5, 90)).vehicle(wing).task(target).build();
        Plan plan = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(50, 1)));
        assertThat(plan.unassigned()).singleElement().satisfies(u -> {
            assertThat(u.reason()).isEqualTo(Unassigned.Reason.NO_CAPABLE_VEHICLE);
            assertThat(u.detail()).contains("over the ground in the wind (4.5 m/s from 90 deg)").contains("vMax >= 22.5");
        });
        // a plan that gives it to the wing anyway is refused by the validator
        Plan forced = new Plan(Timeline.SIMULATION, java.util.Map.of("W", List.of(new PlanElement.Move(Point.of(0, 0), Point.of(300, 0), 0,
                p.moveTime(wing, Point.of(0, 0), 0, Point.of(300, 0), Double.NaN)), new PlanElement.TaskStep("T", Point.of(300, 0),
                Point.of(300, 0), p.moveTime(wing, Point.of(0, 0), 0, Point.of(300, 0), Double.NaN), 1))), List.of());
        assertThat(PlanValidator.validate(p, forced)).extracting(Violation::rule).contains(Violation.Rule.TRACK);
    }

    private static PlanningProblem problem(Wind w, TravelModel t) {
        PlanningProblem.Builder b = PlanningProblem.builder("strips", Timeline.SIMULATION).travel(t).wind(w).vehicle(WING).vehicle(QUAD);
        for (int i = 0; i < 4; i++) {
            b.task(ProblemTask.flight("F" + i, "M", Point.of(100, 100 + 120 * i), Point.of(900, 100 + 120 * i)));
        }
        b.task(ProblemTask.visit("V", "M", Point.of(-200, 300), 10));
        return b.build();
    }
}
