package org.uavta.planning.pddl;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.uavta.TestScenarios;
import org.uavta.planning.Objective;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemPair;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TestProblems;
import org.uavta.planning.TravelModel;
import org.uavta.planning.lns.NativeBackend;
import org.uavta.scenario.ScenarioModels;

/**
 * What {@code uavta plan --pddl} prints, for every bundled scenario under both travel models:
 * the embedded planner's plan of each problem of the first replanning, written as PDDL action
 * lines, passes the strict validator and VAL's rules against the problem {@code uavta pddl}
 * writes, with the metric the writer states.
 */
class PddlOutputTest {

    static Stream<Arguments> scenarios() throws java.io.IOException {
        List<Arguments> out = new ArrayList<>();
        try (Stream<java.nio.file.Path> files = java.nio.file.Files.list(TestScenarios.path("mapping").getParent())) {
            for (String name : files.map(f -> f.getFileName().toString()).filter(f -> f.endsWith(".json") && !f.endsWith("-types.json"))
                    .map(f -> f.substring(0, f.length() - 5)).sorted().toList()) {
                out.add(Arguments.of(name, TravelModel.TURN_AWARE));
                out.add(Arguments.of(name, TravelModel.STRAIGHT_LINE));
            }
        }
        assertThat(out).hasSizeGreaterThanOrEqualTo(30);
        return out.stream();
    }

    @ParameterizedTest(name = "{0} {1}")
    @MethodSource("scenarios")
    void everyPrintedPlanPassesTheStrictValidator(String scenario, TravelModel travel) {
        ProblemPair pair = ScenarioModels.firstPlanning(TestScenarios.load(scenario), 15, Objective.THESIS, travel, scenario + "-1");
        for (PlanningProblem p : List.of(pair.interrupting(), pair.nonInterrupting())) {
            try {
                ProblemBuilder.build(p);
            } catch (PddlTooLargeException e) {
                Assumptions.abort(scenario + ": " + e.getMessage());
            }
            Plan plan = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(200, 1)));
            TestProblems.assertValidStrict(p, plan);
        }
    }
}
