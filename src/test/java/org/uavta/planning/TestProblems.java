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

    /**
     * Asserts a plan of a PDDL planner (or one to be printed as PDDL) is valid in strict mode
     * (dependent actions epsilon apart) and, written as PDDL action lines, under VAL's rules
     * against the domain and the problem text, with the metric the writer gives it.
     */
    public static void assertValidStrict(PlanningProblem p, Plan plan) {
        org.uavta.planning.pddl.PddlProblem pddl = org.uavta.planning.pddl.ProblemBuilder.build(p);
        org.uavta.planning.pddl.PddlPlanWriter.Written w = org.uavta.planning.pddl.PddlPlanWriter.written(pddl, plan);
        var r = org.uavta.planning.pddl.PddlPlanReader.read(pddl, w.lines());
        assertThat(r).as("%s read back", p.name()).isInstanceOf(org.uavta.planning.pddl.PddlPlanReader.Read.class);
        Plan back = ((org.uavta.planning.pddl.PddlPlanReader.Read) r).plan();
        java.util.Set<String> left = new java.util.HashSet<>();
        plan.unassigned().forEach(u -> left.add(u.taskId()));
        // the PDDL lines say nothing of the tasks the plan left out
        List<Violation> v = PlanValidator.validateStrict(p, back, org.uavta.planning.pddl.PddlValidator.EPSILON).stream()
                .filter(x -> !(x.rule() == Violation.Rule.COVERAGE && left.contains(x.taskId()))).toList();
        assertThat(v).as("strict violations of the plan for %s:\n%s", p.name(), String.join("\n", w.lines())).isEmpty();
        if (plan.unassigned().isEmpty()) {
            var verdict = org.uavta.planning.pddl.PddlValidator.validate(org.uavta.planning.pddl.PddlBackend.domain(), pddl.text(),
                    w.lines(), org.uavta.planning.pddl.PddlValidator.EPSILON);
            assertThat(verdict.valid()).as("VAL's rules on the plan for %s: %s\n%s", p.name(), verdict.reason(),
                    String.join("\n", w.lines())).isTrue();
            assertThat(verdict.finalValue().getAsDouble()).as("final value of %s", p.name())
                    .isCloseTo(w.metric(), org.assertj.core.api.Assertions.within(0.002));
        }
    }

    /** The plan of a solved outcome, validated; fails otherwise. */
    public static Plan solvedAndValid(PlanningProblem p, PlanningOutcome o) {
        assertThat(o).as("outcome for %s", p.name()).isInstanceOf(PlanningOutcome.Solved.class);
        Plan plan = ((PlanningOutcome.Solved) o).plan();
        assertValid(p, plan);
        return plan;
    }
}
