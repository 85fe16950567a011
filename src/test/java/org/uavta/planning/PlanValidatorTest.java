package org.uavta.planning;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.uavta.model.Point;
import org.uavta.model.Timeline;

/** Each rule of the validator against a plan worked out by hand. */
class PlanValidatorTest {

    // vehicle at (0, 0), 10 m/s; flight A(100, 0) -> B(200, 0) reversible, 10 s; visit at (200, 100) for 5 s, window [0, 60]
    private static final Point A = Point.of(100, 0);
    private static final Point B = Point.of(200, 0);
    private static final Point C = Point.of(200, 100);

    private static PlanningProblem problem(double availableFrom, double endurance) {
        return PlanningProblem.builder("hand", Timeline.SIMULATION)
                .vehicle(new ProblemVehicle("V", Point.of(0, 0), availableFrom, endurance, 0, 10, 12))
                .task(ProblemTask.flight("F", "M", A, B).asReversible())
                .task(ProblemTask.visit("W", "M", C, 5).withWindow(0, 60))
                .build();
    }

    private static Plan plan(PlanElement... els) {
        return new Plan(Timeline.SIMULATION, Map.of("V", List.of(els)), List.of());
    }

    private static Plan good() {
        return plan(new PlanElement.Move(Point.of(0, 0), A, 0, 10),
                new PlanElement.TaskStep("F", A, B, 10, 10),
                new PlanElement.Move(B, C, 20, 10),
                new PlanElement.Wait(C, 30, 2),
                new PlanElement.TaskStep("W", C, C, 32, 5));
    }

    private static List<Violation.Rule> rules(PlanningProblem p, Plan plan) {
        return PlanValidator.validate(p, plan).stream().map(Violation::rule).toList();
    }

    @Test
    void aCorrectPlanHasNoViolationAndTheHandComputedMetric() {
        assertThat(PlanValidator.validate(problem(0, 1000), good())).isEmpty();
        // makespan 37 s + moves 10 + 10 s
        assertThat(good().thesisMetric()).isEqualTo(57.0);
    }

    @Test
    void strictModeWantsEpsilonBetweenAVehiclesActions() {
        // good() runs move, flight and move back to back: two gaps of 0 s, the wait before the visit leaves 2 s
        assertThat(PlanValidator.validateStrict(problem(0, 1000), good(), 0.001)).extracting(Violation::rule)
                .containsExactly(Violation.Rule.EPSILON, Violation.Rule.EPSILON);
        Plan apart = plan(new PlanElement.Move(Point.of(0, 0), A, 0, 10),
                new PlanElement.Wait(A, 10, 0.001),
                new PlanElement.TaskStep("F", A, B, 10.001, 10),
                new PlanElement.Wait(B, 20.001, 0.001),
                new PlanElement.Move(B, C, 20.002, 10),
                new PlanElement.Wait(C, 30.002, 2),
                new PlanElement.TaskStep("W", C, C, 32.002, 5));
        assertThat(PlanValidator.validateStrict(problem(0, 1000), apart, 0.001)).isEmpty();
        assertThat(PlanValidator.validate(problem(0, 1000), good())).isEmpty();
    }

    @Test
    void underTurnAwareTravelTwoFlightsMeetAtACornerByAFlyByUpToItsSharpestTurn() {
        // a fixed-wing of radius 30 at 10 m/s: A -> B east, then B -> (200, 100) north (90 deg) or back west-north-west (150 deg)
        Point north = Point.of(200, 100);
        double a = Math.toRadians(150);
        Point sharp = Point.of(200 + 100 * Math.cos(a), 100 * Math.sin(a));
        PlanningProblem p = PlanningProblem.builder("corner", Timeline.SIMULATION).travel(TravelModel.TURN_AWARE)
                .vehicle(new ProblemVehicle("V", A, 0, Double.POSITIVE_INFINITY, 5, 10, 12, org.uavta.model.Payload.EMPTY, 30, 0))
                .task(ProblemTask.flight("F", "M", A, B)).task(ProblemTask.flight("G", "M", B, north)).task(ProblemTask.flight("H", "M", B, sharp))
                .build();
        Plan byFlyBy = new Plan(Timeline.SIMULATION, Map.of("V", List.of(new PlanElement.TaskStep("F", A, B, 0, 10),
                new PlanElement.TaskStep("G", B, north, 10, 10))), List.of(new Unassigned("H", Unassigned.Reason.CONFLICT, "")));
        assertThat(PlanValidator.validate(p, byFlyBy)).isEmpty();
        Plan tooSharp = new Plan(Timeline.SIMULATION, Map.of("V", List.of(new PlanElement.TaskStep("F", A, B, 0, 10),
                new PlanElement.TaskStep("H", B, sharp, 10, 10))), List.of(new Unassigned("G", Unassigned.Reason.CONFLICT, "")));
        assertThat(PlanValidator.validate(p, tooSharp)).singleElement().satisfies(v -> {
            assertThat(v.rule()).isEqualTo(Violation.Rule.DISCONTINUITY);
            assertThat(v.message()).contains("turns 150.0 deg").contains("a fly-by turns at most 120 deg");
        });
    }

    @Test
    void aChainOfMovesLastsAtLeastTheShortestPathWithAnyHeadingWhereTheyMeet() {
        // a fixed-wing at the origin heading east flies through (100, 0), then to the visit C: the heading at (100, 0) is the
        // planner's choice, so each move lasts at least its shortest path (100 m straight ahead; 141.4 m straight)
        Point via = Point.of(100, 0);
        PlanningProblem p = PlanningProblem.builder("chain", Timeline.SIMULATION).travel(TravelModel.TURN_AWARE)
                .vehicle(new ProblemVehicle("V", Point.of(0, 0), 0, Double.POSITIVE_INFINITY, 5, 10, 12, org.uavta.model.Payload.EMPTY, 30, 0))
                .task(ProblemTask.visit("W", "M", C, 5))
                .build();
        double diagonal = via.distanceTo(C) / 10;
        Plan chain = new Plan(Timeline.SIMULATION, Map.of("V", List.of(new PlanElement.Move(Point.of(0, 0), via, 0, 10),
                new PlanElement.Move(via, C, 10, diagonal + 3), new PlanElement.TaskStep("W", C, C, 13 + diagonal, 5))), List.of());
        assertThat(PlanValidator.validate(p, chain)).isEmpty();
        Plan tooFast = new Plan(Timeline.SIMULATION, Map.of("V", List.of(new PlanElement.Move(Point.of(0, 0), via, 0, 9),
                new PlanElement.Move(via, C, 9, diagonal), new PlanElement.TaskStep("W", C, C, 9 + diagonal, 5))), List.of());
        assertThat(PlanValidator.validate(p, tooFast)).singleElement().satisfies(v -> assertThat(v.message())
                .isEqualTo("element 0 (move) lasts 9.000 s; the shortest path between its ends takes 10.000 s"));
    }

    @Test
    void overlapAndDiscontinuity() {
        Plan p = plan(new PlanElement.Move(Point.of(0, 0), A, 0, 10),
                new PlanElement.TaskStep("F", A, B, 5, 10),
                new PlanElement.Move(B, C, 20, 10),
                new PlanElement.TaskStep("W", Point.of(200, 90), Point.of(200, 90), 30, 5));
        assertThat(rules(problem(0, 1000), p)).contains(Violation.Rule.OVERLAP, Violation.Rule.DISCONTINUITY, Violation.Rule.DIRECTION);
    }

    @Test
    void wrongDurationsAreFound() {
        Plan p = plan(new PlanElement.Move(Point.of(0, 0), A, 0, 9),
                new PlanElement.TaskStep("F", A, B, 10, 10),
                new PlanElement.Move(B, C, 20, 10),
                new PlanElement.TaskStep("W", C, C, 30, 4));
        assertThat(rules(problem(0, 1000), p)).containsExactly(Violation.Rule.DURATION, Violation.Rule.DURATION);
    }

    @Test
    void availabilityAndEndurance() {
        assertThat(rules(problem(5, 1000), good())).containsExactly(Violation.Rule.BEFORE_AVAILABLE);
        assertThat(rules(problem(0, 36), good())).containsExactly(Violation.Rule.ENDURANCE);
    }

    @Test
    void windowsAndReversalOfAOneWayFlight() {
        PlanningProblem p = PlanningProblem.builder("hand", Timeline.SIMULATION)
                .vehicle(new ProblemVehicle("V", Point.of(0, 0), 0, Double.POSITIVE_INFINITY, 0, 10, 12))
                .task(ProblemTask.flight("F", "M", A, B).withWindow(25, 30))
                .build();
        Plan backwards = plan(new PlanElement.Move(Point.of(0, 0), B, 0, 20), new PlanElement.TaskStep("F", B, A, 20, 10));
        // B -> A is not allowed, and it starts at 20 s before its delay of 25 s (it ends at 30 s, on the deadline)
        assertThat(rules(p, backwards)).containsExactlyInAnyOrder(Violation.Rule.DIRECTION, Violation.Rule.WINDOW);
    }

    @Test
    void coverageCountsEveryTaskOnce() {
        Plan missing = plan(new PlanElement.Move(Point.of(0, 0), A, 0, 10), new PlanElement.TaskStep("F", A, B, 10, 10));
        assertThat(PlanValidator.validate(problem(0, 1000), missing)).singleElement()
                .satisfies(v -> assertThat(v.taskId()).isEqualTo("W"));
        Plan reported = new Plan(Timeline.SIMULATION, missing.routes(),
                List.of(new Unassigned("W", Unassigned.Reason.CONFLICT, "")));
        assertThat(PlanValidator.validate(problem(0, 1000), reported)).isEmpty();
        Plan twice = plan(new PlanElement.Move(Point.of(0, 0), A, 0, 10), new PlanElement.TaskStep("F", A, B, 10, 10),
                new PlanElement.TaskStep("F", B, A, 20, 10), new PlanElement.Move(A, C, 30, Math.hypot(100, 100) / 10),
                new PlanElement.TaskStep("W", C, C, 50, 5));
        assertThat(rules(problem(0, 1000), twice)).containsExactly(Violation.Rule.COVERAGE);
    }

    @Test
    void trackOnlyByACapableVehicleAndLast() {
        PlanningProblem p = PlanningProblem.builder("hand", Timeline.SIMULATION)
                .vehicle(new ProblemVehicle("V", Point.of(0, 0), 0, Double.POSITIVE_INFINITY, 5, 10, 12))
                .task(ProblemTask.track("T", "K", A, 4, 11).withWindow(0, 100).withPriority(10))
                .task(ProblemTask.visit("W", "M", C, 5).withWindow(0, 60))
                .build();
        Plan plan = plan(new PlanElement.Move(Point.of(0, 0), A, 0, 10), new PlanElement.TaskStep("T", A, A, 10, 1),
                new PlanElement.Move(A, C, 11, Math.hypot(100, 100) / 10), new PlanElement.TaskStep("W", C, C, 30, 5));
        // vMin 5 > target 4: not capable; and two elements follow the track
        assertThat(rules(p, plan)).containsExactly(Violation.Rule.TRACK, Violation.Rule.TRACK, Violation.Rule.TRACK);
    }

    @Test
    void unknownIds() {
        Plan p = new Plan(Timeline.SIMULATION, Map.of("X", List.of(new PlanElement.TaskStep("Q", A, A, 0, 1))), List.of());
        assertThat(rules(problem(0, 100), p)).contains(Violation.Rule.UNKNOWN_ID, Violation.Rule.COVERAGE);
    }
}
