package org.uavta.planning.pddl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.io.IOException;
import java.nio.file.Files;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.uavta.TestScenarios;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.PlanValidator;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.TestProblems;

/**
 * OPTIC's transcripts of this project's own problems ({@code fixtures/optic-project/}) read
 * against the problems {@code uavta pddl} writes now: each plan is valid with its metric, the
 * search is planned once windows have their slack, and a plan at the very end of a run killed
 * by its CPU limit is kept when it is whole.
 */
class OpticProjectTranscriptsTest {

    private static List<String> transcript(String name) throws IOException {
        return Files.readAllLines(TestScenarios.fixtures().resolve("optic-project/" + name + ".optic.txt"));
    }

    private static PddlProblem problem(String scenario) {
        return ProblemBuilder.build(TestProblems.firstPlanning(scenario).interrupting());
    }

    private static PlanningOutcome decide(PddlProblem p, List<String> lines, int exit) {
        return OpticBackend.decide("optic", p, OpticTranscript.parse(lines), exit, false, List.of(), lines, Duration.ZERO);
    }

    @ParameterizedTest
    @CsvSource({"tracking, 0, 1, 33.68", "mapping, 137, 3, 167.588", "measurement, 137, 1, 580.17", "patrol, 137, 7, 118.27",
            "search-slack, 124, 2, 203.667"})
    void everyTranscriptIsAValidPlanOfTodaysProblem(String name, int exit, int plans, double metric) throws IOException {
        String scenario = name.replace("-slack", "");
        PddlProblem p = problem(scenario);
        PlanningOutcome o = decide(p, transcript(name), exit);
        assertThat(o).as(name).isInstanceOf(PlanningOutcome.Solved.class);
        PlanningOutcome.Solved s = (PlanningOutcome.Solved) o;
        TestProblems.assertValidStrict(p.source(), s.plan());
        assertThat(s.plan().unassigned()).isEmpty();
        assertThat(s.plansFound()).isEqualTo(plans);
        if (metric > 0) {
            assertThat(s.plan().thesisMetric()).isCloseTo(metric, within(0.02));
        }
    }

    @Test
    void theSearchProblemGivesEveryWindowTheSlackAPddlPlannerNeeds() throws IOException {
        String old = Files.readString(TestScenarios.fixtures().resolve("optic-project/search.problem.pddl"));
        String now = problem("search").text();
        // the strips' windows close at 75.667, exactly when the flights that must start at 49.000 end
        assertThat(old).contains("(at 75.667 (not (t-flight");
        assertThat(now).doesNotContain("(at 75.667 (not").contains("(at 75.717 (not (t-flight");
        assertThat(PlanValidator.WINDOW_SLACK).isEqualTo(0.05);
        // without the slack OPTIC found no plan; with it all four strips start at 49.001
        assertThat(decide(problem("search"), transcript("search"), 1)).isInstanceOfSatisfying(PlanningOutcome.Unsolvable.class,
                u -> assertThat(u.toString()).contains(";; Problem unsolvable!"));
        PlanningOutcome.Solved s = (PlanningOutcome.Solved) decide(problem("search"), transcript("search-slack"), 124);
        assertThat(s.plan().routes().values().stream().flatMap(List::stream)
                .filter(e -> e instanceof PlanElement.TaskStep)).hasSize(4)
                .allSatisfy(e -> assertThat(e.start()).isEqualTo(49.001));
    }

    @Test
    void aValidatorRejectsAPlanThatUsesMoreThanTheSlack() throws IOException {
        PlanningProblem p = TestProblems.firstPlanning("search").interrupting();
        Plan plan = ((PlanningOutcome.Solved) decide(problem("search"), transcript("search-slack"), 124)).plan();
        assertThat(PlanValidator.validate(p, plan)).isEmpty();
        // every strip 0.1 s later: it ends 0.1 s after its window, twice the slack
        java.util.Map<String, List<PlanElement>> shifted = new java.util.LinkedHashMap<>();
        plan.routes().forEach((v, els) -> shifted.put(v, els.stream().map(e -> e instanceof PlanElement.TaskStep s
                ? (PlanElement) new PlanElement.TaskStep(s.taskId(), s.from(), s.to(), s.start() + 0.1, s.duration()) : e).toList()));
        Plan late = new Plan(plan.timeline(), shifted, plan.unassigned());
        assertThat(PlanValidator.validate(p, late)).extracting(v -> v.rule().name()).contains("WINDOW");
    }

    @Test
    void aPlanAtTheEndOfAKilledRunIsKeptOnlyWhenItIsWhole() throws IOException {
        List<String> lines = transcript("mapping");
        PddlProblem p = problem("mapping");
        OpticTranscript t = OpticTranscript.parse(lines);
        assertThat(t.plans()).extracting(OpticTranscript.Candidate::metric).containsExactly(178.895, 177.457);
        assertThat(t.trailing()).map(OpticTranscript.Candidate::metric).contains(167.588);
        assertThat(((PlanningOutcome.Solved) decide(p, lines, 137)).metric()).isEqualTo(167.588);

        // the last line cut in the middle: the third plan is not whole, the second counts
        List<String> cut = new ArrayList<>(lines);
        String last = cut.remove(cut.size() - 1);
        cut.add(last.substring(0, last.indexOf('[')));
        PlanningOutcome.Solved c = (PlanningOutcome.Solved) decide(p, cut, 137);
        assertThat(c.metric()).isEqualTo(177.457);
        assertThat(c.plansFound()).isEqualTo(2);

        // the last line missing altogether: the third plan misses a task
        List<String> missing = new ArrayList<>(lines.subList(0, lines.size() - 1));
        assertThat(((PlanningOutcome.Solved) decide(p, missing, 137)).metric()).isEqualTo(177.457);
    }
}
