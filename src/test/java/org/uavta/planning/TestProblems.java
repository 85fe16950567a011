package org.uavta.planning;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;

import org.uavta.TestScenarios;
import org.uavta.scenario.ScenarioModels;

/** Planning problems of the thesis scenarios, and the validator as an assertion. */
public final class TestProblems {

    private TestProblems() {
    }

    /** The problems of the first planning of a scenario: after its first operator action, offset t_rep = 15 s later. */
    public static ProblemPair firstPlanning(String scenario) {
        return ScenarioModels.firstPlanning(TestScenarios.load(scenario), 15, Objective.THESIS, scenario);
    }

    /** Asserts the plan is valid for the problem, printing every violation otherwise. */
    public static void assertValid(PlanningProblem p, Plan plan) {
        List<Violation> v = PlanValidator.validate(p, plan);
        assertThat(v).as("violations of the plan for %s:\n%s", p.name(), PlanJson.write(plan)).isEmpty();
    }

    /** The plan of a solved outcome, validated; fails otherwise. */
    public static Plan solvedAndValid(PlanningProblem p, PlanningOutcome o) {
        assertThat(o).as("outcome for %s", p.name()).isInstanceOf(PlanningOutcome.Solved.class);
        Plan plan = ((PlanningOutcome.Solved) o).plan();
        assertValid(p, plan);
        return plan;
    }
}
