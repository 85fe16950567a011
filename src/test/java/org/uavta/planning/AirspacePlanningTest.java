package org.uavta.planning;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.lns.NativeBackend;
import org.uavta.planning.pddl.ProblemBuilder;
import org.uavta.planning.travel.Airspace;

/** Restricted airspace in planning: the left-out reasons, the planner, the validator and the PDDL writer. */
class AirspacePlanningTest {

    /** A wall from y = -100 to 100 at x in [40, 60], and a closed pocket: a box with a box-shaped hole made of four walls. */
    static final Airspace AIR = Airspace.of(List.of(
            Airspace.polygon(List.of(Point.of(40, -100), Point.of(60, -100), Point.of(60, 100), Point.of(40, 100))),
            Airspace.polygon(List.of(Point.of(300, 0), Point.of(400, 0), Point.of(400, 10), Point.of(300, 10))),
            Airspace.polygon(List.of(Point.of(300, 90), Point.of(400, 90), Point.of(400, 100), Point.of(300, 100))),
            Airspace.polygon(List.of(Point.of(300, 0), Point.of(310, 0), Point.of(310, 100), Point.of(300, 100))),
            Airspace.polygon(List.of(Point.of(390, 0), Point.of(400, 0), Point.of(400, 100), Point.of(390, 100)))), 0);

    static PlanningProblem problem() {
        return PlanningProblem.builder("zones", Timeline.SIMULATION)
                .travel(TravelModel.STRAIGHT_LINE.avoiding(AIR))
                .vehicle(new ProblemVehicle("V", Point.of(0, 0), 0, Double.POSITIVE_INFINITY, 0, 10, 12))
                .task(ProblemTask.visit("behind", "M", Point.of(100, 0), 1))
                .task(ProblemTask.visit("inside", "M", Point.of(50, 0), 1))
                .task(ProblemTask.flight("across", "M", Point.of(30, 150), Point.of(70, 50)))
                .task(ProblemTask.visit("pocket", "M", Point.of(350, 50), 1))
                .build();
    }

    @Test
    void tasksInsideACrossingOrOutOfReachAreLeftOutWithTheirReason() {
        Map<String, Unassigned.Reason> reasons = new java.util.HashMap<>();
        problem().leftOutByAirspace().forEach(u -> reasons.put(u.taskId(), u.reason()));
        assertThat(reasons).containsOnly(Map.entry("inside", Unassigned.Reason.IN_NO_FLY_ZONE),
                Map.entry("across", Unassigned.Reason.IN_NO_FLY_ZONE), Map.entry("pocket", Unassigned.Reason.NO_PATH));
    }

    /**
     * Each vehicle keeps its own clearance: a patrol segment 30 m beside a zone lies inside a
     * fixed-wing's (twice its 33.4 m turn radius) but outside a quad's (the scenario's 10 m):
     * the quad flies it, the fixed-wing may not, and a fleet of fixed-wings alone leaves it out.
     */
    @ParameterizedTest
    @ValueSource(strings = {"straight", "turn-aware"})
    void aTaskInsideOneVehiclesClearanceStaysPlannableForAnother(String travel) {
        TravelModel base = travel.equals("straight") ? TravelModel.STRAIGHT_LINE : TravelModel.TURN_AWARE;
        Airspace zone = Airspace.of(List.of(Airspace.polygon(List.of(Point.of(0, 0), Point.of(100, 0), Point.of(100, 100),
                Point.of(0, 100)))), 10);
        ProblemVehicle quad = new ProblemVehicle("QUAD", Point.of(-200, 200), 0, Double.POSITIVE_INFINITY, 0, 8, 10);
        ProblemVehicle wing = new ProblemVehicle("WING", Point.of(-200, -200), 0, Double.POSITIVE_INFINITY, 15, 20, 25,
                org.uavta.model.Payload.EMPTY, 33.4, 0);
        java.util.function.Function<List<ProblemVehicle>, PlanningProblem> problem = vs -> {
            PlanningProblem.Builder b = PlanningProblem.builder("clearance", Timeline.SIMULATION).travel(base.avoiding(zone))
                    .task(ProblemTask.flight("beside", "P", Point.of(130, 0), Point.of(130, 100)))
                    .task(ProblemTask.flight("far", "P", Point.of(-100, -100), Point.of(-100, -300)));
            vs.forEach(b::vehicle);
            return b.build();
        };
        PlanningProblem mixed = problem.apply(List.of(quad, wing));
        assertThat(mixed.leftOutByAirspace()).isEmpty();
        assertThat(mixed.airspaceAllows(quad, mixed.task("beside").orElseThrow())).isTrue();
        assertThat(mixed.airspaceAllows(wing, mixed.task("beside").orElseThrow())).isFalse();
        Plan plan = TestProblems.solvedAndValid(mixed, new NativeBackend().solve(mixed, SolveLimits.iterations(200, 1)));
        assertThat(plan.vehicleOf("beside")).contains("QUAD");
        assertThat(plan.unassigned()).isEmpty();
        // the validator holds each vehicle to its own clearance: the fixed-wing flying it fails
        Plan wingBeside = new Plan(mixed.timeline(), Map.of("WING", List.of(new PlanElement.TaskStep("beside", Point.of(130, 0),
                Point.of(130, 100), 0, 100 / 20.0))), List.of());
        assertThat(PlanValidator.validate(mixed, wingBeside)).anyMatch(v -> v.rule() == Violation.Rule.AIRSPACE);
        // the PDDL problem lets only the quad fly it
        String pddl = ProblemBuilder.build(mixed).text();
        assertThat(pddl).containsPattern("\\(can-do \\S*quad\\S* \\S*beside\\S*\\)").doesNotContainPattern("\\(can-do \\S*wing\\S* \\S*beside\\S*\\)");
        PlanningProblem wings = problem.apply(List.of(wing));
        assertThat(wings.leftOutByAirspace()).singleElement().satisfies(u -> {
            assertThat(u.taskId()).isEqualTo("beside");
            assertThat(u.reason()).isEqualTo(Unassigned.Reason.IN_NO_FLY_ZONE);
            assertThat(u.detail()).contains("for every vehicle");
        });
    }

    @Test
    void theEmbeddedPlannerFliesAroundTheWallAndLeavesTheRestOut() {
        PlanningProblem p = problem();
        Plan plan = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(200, 1)));
        assertThat(plan.vehicleOf("behind")).contains("V");
        assertThat(plan.unassigned()).extracting(Unassigned::taskId).containsExactlyInAnyOrder("inside", "across", "pocket");
        PlanElement.Move m = (PlanElement.Move) plan.route("V").get(0);
        // (0,0) -> (40,100) -> (60,100) -> (100,0): over the wall's end
        double around = 2 * Math.hypot(40, 100) + 20;
        assertThat(m.duration()).isCloseTo(around / 10, within(1e-6));
    }

    @Test
    void theValidatorRejectsAStraightMoveThroughAZoneAndATaskInsideOne() {
        PlanningProblem p = problem();
        Plan straight = new Plan(p.timeline(), Map.of("V", List.of(
                new PlanElement.Move(Point.of(0, 0), Point.of(50, 0), 0, 5),
                new PlanElement.TaskStep("inside", Point.of(50, 0), Point.of(50, 0), 5, 1),
                new PlanElement.Move(Point.of(50, 0), Point.of(100, 0), 6, 5),
                new PlanElement.TaskStep("behind", Point.of(100, 0), Point.of(100, 0), 11, 1))),
                List.of(new Unassigned("across", Unassigned.Reason.CONFLICT, ""), new Unassigned("pocket", Unassigned.Reason.CONFLICT, "")));
        List<Violation> v = PlanValidator.validate(p, straight);
        assertThat(v).extracting(Violation::rule).contains(Violation.Rule.AIRSPACE, Violation.Rule.DURATION);
        assertThat(v.stream().filter(x -> x.rule() == Violation.Rule.AIRSPACE).map(Violation::taskId)).contains("inside");
    }

    @Test
    void thePddlProblemsDistanceIsTheLengthOfThePathAroundTheZones() {
        PlanningProblem p = PlanningProblem.builder("pddl-zones", Timeline.SIMULATION)
                .travel(TravelModel.STRAIGHT_LINE.avoiding(AIR))
                .vehicle(new ProblemVehicle("V", Point.of(0, 0), 0, Double.POSITIVE_INFINITY, 0, 10, 12))
                .task(ProblemTask.visit("behind", "M", Point.of(100, 0), 1))
                .task(ProblemTask.visit("pocket", "M", Point.of(350, 50), 1))
                .build();
        String text = ProblemBuilder.build(p).text();
        double around = 2 * Math.hypot(40, 100) + 20;
        assertThat(text).contains(String.format(java.util.Locale.ROOT, "%.3f", around));
        assertThat(text).doesNotContain("Infinity");
        assertThat(ProblemBuilder.build(p).left()).extracting(Unassigned::taskId).containsExactly("pocket");
    }

    @Test
    void withoutZonesNothingIsLeftOutAndTheTravelModelIsUnchanged() {
        assertThat(TravelModel.STRAIGHT_LINE.avoiding(Airspace.NONE)).isSameAs(TravelModel.STRAIGHT_LINE);
        PlanningProblem p = PlanningProblem.builder("free", Timeline.SIMULATION)
                .vehicle(new ProblemVehicle("V", Point.of(0, 0), 0, Double.POSITIVE_INFINITY, 0, 10, 12))
                .task(ProblemTask.visit("a", "M", Point.of(50, 0), 1)).build();
        assertThat(p.leftOutByAirspace()).isEmpty();
        assertThat(p.withoutLeftOutByAirspace()).isSameAs(p);
    }
}
