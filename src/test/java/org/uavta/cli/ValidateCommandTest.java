package org.uavta.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.TestScenarios;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TestProblems;
import org.uavta.planning.lns.NativeBackend;
import org.uavta.planning.pddl.PddlPlanWriter;
import org.uavta.planning.pddl.ProblemBuilder;

/** {@code uavta validate}: plans written as PDDL plan lines, as OPTIC transcripts, broken ones and files without a plan. */
class ValidateCommandTest {

    @TempDir
    Path dir;

    private static final String MAPPING = TestScenarios.path("mapping").toString();

    /** The embedded planner's plan of the mapping scenario's interrupting problem, as PDDL action lines. */
    private static List<String> mappingPlanLines(double[] metric) {
        PlanningProblem p = TestProblems.firstPlanning("mapping").interrupting();
        Plan plan = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(300, 1)));
        PddlPlanWriter.Written w = PddlPlanWriter.written(ProblemBuilder.build(p), plan);
        metric[0] = w.metric();
        return w.lines();
    }

    /** {@code uavta validate} on the mapping scenario's problems under the thesis' straight lines, as the plans here were made. */
    private static CommandLineTest.Run validateStraight(String... args) {
        List<String> all = new ArrayList<>(List.of("validate", MAPPING));
        all.addAll(List.of(args));
        all.addAll(List.of("--travel", "straight"));
        return CommandLineTest.run(all.toArray(String[]::new));
    }

    private Path write(String name, List<String> lines) throws Exception {
        Path f = dir.resolve(name);
        Files.write(f, lines);
        return f;
    }

    @Test
    void planLinesOfAValidPlanAreValidWithTheirMetric() throws Exception {
        double[] metric = new double[1];
        List<String> lines = new ArrayList<>(List.of("; MetricValue 1.0", ";", ""));
        lines.addAll(mappingPlanLines(metric));
        CommandLineTest.Run r = validateStraight(write("plan", lines).toString());
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.out()).contains(lines.size() - 3 + " action lines against the interrupting problem of mapping")
                .contains(String.format(Locale.ROOT, "metric (makespan + move time): %.2f, 12 of 12 tasks planned; the planner said 1.00",
                        metric[0]))
                .endsWith("valid" + System.lineSeparator());
    }

    @Test
    void anOpticTranscriptCountsItsLastPlan() throws Exception {
        double[] metric = new double[1];
        List<String> plan = mappingPlanLines(metric);
        List<String> t = new ArrayList<>(List.of("Number of literals: 24", "; Plan found with metric 999.000", "; Time 0.00"));
        t.add(plan.get(0).replace("0.000:", "0.500:")); // a first, worse plan that is cut short
        t.add("");
        t.add(String.format(Locale.ROOT, "; Plan found with metric %.3f", metric[0]));
        t.addAll(plan);
        t.add("");
        t.add(";;;; Solution Found");
        t.add(String.format(Locale.ROOT, "; Cost: %.3f", metric[0]));
        t.addAll(plan);
        CommandLineTest.Run r = validateStraight(write("optic.txt", t).toString());
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.out()).contains("OPTIC's plan 2 of 2 (its final solution)").contains("valid");
    }

    @Test
    void aPlanThatBreaksItsProblemListsTheViolationsAndExitsOne() throws Exception {
        List<String> lines = new ArrayList<>(mappingPlanLines(new double[1]));
        lines.remove(lines.size() - 1); // the last action: a task left undone
        CommandLineTest.Run r = validateStraight(write("short", lines).toString());
        assertThat(r.code()).isEqualTo(Main.EXIT_FAILED);
        assertThat(r.out()).contains("11 of 12 tasks planned").contains("COVERAGE").contains("invalid: ");
    }

    @Test
    void theOtherProblemIsChosenByFlagAndABadValueIsRefused() throws Exception {
        Path f = write("plan", mappingPlanLines(new double[1]));
        CommandLineTest.Run r = validateStraight(f.toString(), "--problem", "non-interrupting");
        // before the first plan nothing is executing, so both problems of the first planning are the same
        assertThat(r.code()).as(r.out() + r.err()).isZero();
        assertThat(r.out()).contains("against the non-interrupting problem");
        CommandLineTest.Run bad = validateStraight(f.toString(), "--problem", "both");
        assertThat(bad.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(bad.err()).contains("--problem: value 'both' is neither interrupting nor non-interrupting");
    }

    @Test
    void aLineThatIsNotAnActionIsNamedWithItsLineNumber() throws Exception {
        List<String> lines = new ArrayList<>(mappingPlanLines(new double[1]));
        lines.add(1, "0.000: (fly uav_1 nowhere)  [1.000]");
        Path f = write("garbled", lines);
        CommandLineTest.Run r = validateStraight(f.toString());
        assertThat(r.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(r.err()).startsWith(f + ":2: cannot read '0.000: (fly uav_1 nowhere)  [1.000]': ");
    }

    @Test
    void aFileWithoutAPlanSaysWhy() throws Exception {
        Path unsolvable = write("unsolvable.txt", List.of("Number of literals: 24", ";; Problem Unsolvable", "Problem Unsolvable"));
        CommandLineTest.Run r = validateStraight(unsolvable.toString());
        assertThat(r.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(r.err()).contains(unsolvable + ": no plan in it: OPTIC found no plan: ;; Problem Unsolvable");
        Path empty = write("empty.txt", List.of("hello"));
        assertThat(validateStraight(empty.toString()).err()).contains("no plan in it: neither an OPTIC plan");
        CommandLineTest.Run missing = validateStraight(dir.resolve("nope").toString());
        assertThat(missing.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(missing.err()).contains("nope: cannot read");
    }

    @Test
    void aTranscriptOfTheOtherTravelModelIsNamedAsSuch() {
        // OPTIC's transcript of the mapping problem written under straight lines, read under the default turn-aware travel
        String transcript = TestScenarios.fixtures().resolve("optic-project/mapping.optic.txt").toString();
        CommandLineTest.Run r = CommandLineTest.run("validate", MAPPING, transcript);
        assertThat(r.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(r.err()).contains("mapping.optic.txt: the moves' durations fit straight travel, not turn-aware: pass --travel straight");
        CommandLineTest.Run straight = validateStraight(transcript);
        assertThat(straight.code()).as(straight.err()).isZero();
        assertThat(straight.out()).contains("PDDL semantics (VAL's rules, epsilon 0.001 s): valid, final value 167.588");
    }

    @Test
    void aPlanWithoutEpsilonBetweenDependentActionsIsInvalidInBothReadings() throws Exception {
        // the plan as the embedded planner made it, each action where the one before ends
        PlanningProblem p = TestProblems.firstPlanning("mapping").interrupting();
        Plan plan = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(300, 1)));
        List<String> lines = new ArrayList<>();
        plan.routes().forEach((v, route) -> route.stream().filter(e -> !(e instanceof org.uavta.planning.PlanElement.Wait)).forEach(e -> {
            String one = PddlPlanWriter.write(ProblemBuilder.build(p), new Plan(plan.timeline(), java.util.Map.of(v, List.of(e)), List.of()))
                    .get(0);
            lines.add(String.format(Locale.ROOT, "%.3f:", e.start()) + one.substring(one.indexOf(':') + 1));
        }));
        CommandLineTest.Run r = validateStraight(write("zero-separated.plan", lines).toString());
        assertThat(r.code()).isEqualTo(Main.EXIT_FAILED);
        assertThat(r.out()).contains("EPSILON").contains("PDDL semantics (VAL's rules, epsilon 0.001 s): Plan failed to execute:")
                .contains("has an unsatisfied precondition");
    }

    @Test
    void planPrintsPddlLinesThatReadBackIntoAValidPlanWithTheSameMetric() throws Exception {
        for (String travel : List.of("straight", "turn-aware")) {
            // (under turn-aware travel the patrol's short first period cannot be flown whole: plan exits 1)
            for (String scenario : List.of("mapping", "search", travel.equals("straight") ? "patrol" : "measurement")) {
                CommandLineTest.Run r = CommandLineTest.run("plan", TestScenarios.path(scenario).toString(), "--pddl", "--planner",
                        "native", "--iterations", "300", "--threads", "1", "--travel", travel);
                assertThat(r.code()).as(r.err()).isZero();
                List<String> lines = r.out().lines().toList();
                assertThat(lines.get(0)).startsWith("; " + scenario + ": plan of problem-interrupting.pddl (uavta pddl), by native, metric ");
                double printed = Double.parseDouble(lines.get(0).replaceAll(".*, metric ([0-9.]+) .*", "$1"));
                List<String> actions = lines.subList(1, lines.size());
                assertThat(actions).allMatch(org.uavta.planning.pddl.PddlPlanReader::isAction);
                TRepOption tRep = new TRepOption();
                tRep.seconds = 15;
                TravelOption model = new TravelOption();
                model.travel = new PlannerOptions.TravelConverter().convert(travel);
                PlanningProblem p = ScenarioCommand.firstPlanningForPddl(TestScenarios.load(scenario), tRep, model).interrupting();
                var read = org.uavta.planning.pddl.PddlPlanReader.read(ProblemBuilder.build(p), actions);
                assertThat(read).isInstanceOf(org.uavta.planning.pddl.PddlPlanReader.Read.class);
                Plan plan = ((org.uavta.planning.pddl.PddlPlanReader.Read) read).plan();
                TestProblems.assertValidStrict(p, plan);
                assertThat(plan.thesisMetric()).as(scenario).isCloseTo(printed, org.assertj.core.api.Assertions.within(0.01));
                // and `uavta validate` says the same of the file, under the same travel model
                CommandLineTest.Run v = CommandLineTest.run("validate", TestScenarios.path(scenario).toString(),
                        write(scenario + "-" + travel + ".plan", lines).toString(), "--travel", travel);
                assertThat(v.code()).as(v.out() + v.err()).isZero();
            }
        }
        // a turn-aware plan names poses a straight-line problem lacks: validate says so, it does not crash
        CommandLineTest.Run r = CommandLineTest.run("plan", TestScenarios.path("mapping").toString(), "--pddl", "--planner", "native",
                "--iterations", "300", "--threads", "1", "--travel", "turn-aware");
        List<String> lines = r.out().lines().toList();
        CommandLineTest.Run v = CommandLineTest.run("validate", TestScenarios.path("mapping").toString(),
                write("mapping-poses.plan", lines).toString(), "--travel", "straight");
        assertThat(v.code()).as(v.out() + v.err()).isNotZero();
    }
}
