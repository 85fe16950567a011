package org.uavta.planning;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.uavta.model.Payload;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.lns.NativeBackend;
import org.uavta.planning.pddl.ProblemBuilder;

/** A vehicle with a home keeps the flight home inside its endurance: planner, validator, PDDL. */
class HomeReturnTest {

    /** Home at the origin, 100 s of endurance at 10 m/s; a visit 400 m out (40 s there, 40 s back) and one 600 m out. */
    static PlanningProblem problem() {
        ProblemVehicle v = new ProblemVehicle("V", Point.of(0, 0), 0, 100, 0, 10, 12, Payload.EMPTY, 0, Double.NaN).withHome(Point.of(0, 0));
        return PlanningProblem.builder("home", Timeline.SIMULATION).vehicle(v)
                .task(ProblemTask.visit("near", "M", Point.of(400, 0), 5))
                .task(ProblemTask.visit("far", "M", Point.of(600, 0), 5))
                .build();
    }

    @Test
    void theEmbeddedPlannerLeavesOutWhatItCouldNotComeHomeFrom() {
        PlanningProblem p = problem();
        Plan plan = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(200, 1)));
        assertThat(plan.vehicleOf("near")).contains("V");
        // 60 s out, 5 s there, 60 s back: past 100 s; without a home it would fit (65 s)
        assertThat(plan.unassigned()).singleElement().matches(u -> u.taskId().equals("far") && u.reason() == Unassigned.Reason.ENDURANCE);
    }

    @Test
    void theValidatorRejectsARouteThatCannotComeHome() {
        PlanningProblem p = problem();
        Plan far = new Plan(p.timeline(), Map.of("V", List.of(
                new PlanElement.Move(Point.of(0, 0), Point.of(600, 0), 0, 60),
                new PlanElement.TaskStep("far", Point.of(600, 0), Point.of(600, 0), 60, 5))),
                List.of(new Unassigned("near", Unassigned.Reason.CONFLICT, "")));
        assertThat(PlanValidator.validate(p, far)).singleElement().matches(x -> x.rule() == Violation.Rule.ENDURANCE
                && x.message().contains("flying home"));
    }

    @Test
    void thePddlEnduranceLiteralLeavesTimeToFlyHomeFromTheFarthestPlace() {
        String text = ProblemBuilder.build(problem()).text();
        // 100 s less 60 s from the farthest task, plus the window slack
        assertThat(text).contains("(at 40.050 (not (has-endurance");
    }
}
