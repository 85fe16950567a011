package org.uavta.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.OptionalDouble;

import org.uavta.planning.Plan;
import org.uavta.planning.PlanValidator;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemPair;
import org.uavta.planning.Violation;
import org.uavta.planning.pddl.LpgBackend;
import org.uavta.planning.pddl.OpticBackend;
import org.uavta.planning.pddl.OpticTranscript;
import org.uavta.planning.pddl.PddlBackend;
import org.uavta.planning.pddl.PddlPlanReader;
import org.uavta.planning.pddl.PddlValidator;
import org.uavta.planning.pddl.PddlProblem;
import org.uavta.planning.pddl.ProblemBuilder;
import org.uavta.scenario.Scenario;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code uavta validate SCENARIO PLAN}: a hand-run PDDL planner's plan against the problem {@code uavta pddl} wrote. */
@Command(name = "validate", mixinStandardHelpOptions = true,
        description = {"Check the output of a PDDL planner run by hand on the files of `uavta pddl` (an OPTIC transcript,"
                + " an LPG-td plan file, or plain plan lines) against the same problem, with the independent plan validator;"
                + " print the plan's metric and every rule it breaks.",
                "Exit 0 when the plan is valid, 1 when it breaks its problem, 2 on bad input (no plan in the file, a line"
                        + " that cannot be read)."})
final class ValidateCommand extends ScenarioCommand {

    @Parameters(index = "1", paramLabel = "PLAN",
            description = "the planner's output: OPTIC's transcript (its last plan counts), LPG-td's plan file, or action lines")
    Path planFile;

    @Option(names = "--problem", paramLabel = "VARIANT", defaultValue = "interrupting",
            description = "the problem the plan solves: interrupting (problem-interrupting.pddl) or non-interrupting"
                    + " (default: ${DEFAULT-VALUE})")
    String problem;

    @Option(names = "--epsilon", paramLabel = "SECONDS", defaultValue = "0.001",
            description = {"the least time between two actions of a vehicle that depend on each other, and the tolerance of VAL's"
                    + " rules (VAL's -t): OPTIC keeps 0.001 s (default: ${DEFAULT-VALUE}); LPG-td separates its actions by"
                    + " 0.0001-0.0003 s, so check its plans with 0.0001"})
    double epsilon;

    @Mixin
    TRepOption tRep;

    @Mixin
    TravelOption travel;

    @Override
    public Integer call() {
        PrintWriter out = out();
        PrintWriter err = err();
        if (!(epsilon > 0) || epsilon > 1) {
            err.println("--epsilon: value " + epsilon + " s must be > 0 and <= 1");
            return Main.EXIT_BAD_INPUT;
        }
        if (!problem.equals("interrupting") && !problem.equals("non-interrupting")) {
            err.println("--problem: value '" + problem + "' is neither interrupting nor non-interrupting");
            return Main.EXIT_BAD_INPUT;
        }
        Optional<Scenario> s = scenario(tRep);
        if (s.isEmpty()) {
            return Main.EXIT_BAD_INPUT;
        }
        List<String> lines;
        try {
            lines = Files.readAllLines(planFile, StandardCharsets.UTF_8);
        } catch (IOException e) {
            err.println(planFile + ": cannot read: " + e.getMessage());
            return Main.EXIT_BAD_INPUT;
        }
        // the same problem as `uavta pddl` writes, so that the plan's names are the files' names
        Checked c;
        try {
            c = check(s.get(), travel.travel);
        } catch (org.uavta.planning.pddl.PddlTooLargeException e) {
            err.println(scenarioFile + ": " + e.getMessage());
            return Main.EXIT_BAD_INPUT;
        }
        OpticTranscript transcript = OpticTranscript.parse(lines);
        Extracted plan = extract(transcript, OpticBackend.whole(c.pddl()), lines);
        if (plan.actions().isEmpty()) {
            String why = transcript.criticalError().map(l -> "OPTIC stopped on an error: " + l.trim())
                    .or(() -> transcript.unsolvable().map(l -> "OPTIC found no plan: " + l.trim()))
                    .orElse("neither an OPTIC plan ('; Plan found with metric' and its action lines) nor action lines such as"
                            + " '0.000: (move uav_1 s-uav_1 l3)  [31.904]'");
            err.println(planFile + ": no plan in it: " + why);
            return Main.EXIT_BAD_INPUT;
        }
        c = c.read(plan.actions(), epsilon);
        if ((c.unreadable().isPresent() || c.movesMismeasured()) && fitsTheOtherTravel(s.get(), plan, err)) {
            return Main.EXIT_BAD_INPUT;
        }
        if (c.unreadable().isPresent()) {
            PddlPlanReader.Unreadable u = c.unreadable().get();
            int at = lineNumber(lines, u.line());
            err.println(planFile + (at > 0 ? ":" + at : "") + ": cannot read '" + u.line().trim() + "': " + u.why()
                    + " (is it a plan of the problem `uavta pddl " + scenarioFile + "` writes?)");
            return Main.EXIT_BAD_INPUT;
        }
        List<Violation> violations = c.violations();
        describe(out, s.get(), c, plan);
        // VAL's reading of the same texts: the domain, the problem as written, the action lines
        PddlValidator.Verdict val = PddlValidator.validate(PddlBackend.domain(), c.pddl().text(), plan.actions(), epsilon);
        out.println("PDDL semantics (VAL's rules, epsilon " + epsilon + " s): " + (val.valid()
                ? String.format(Locale.ROOT, "valid, final value %.3f", val.finalValue().getAsDouble()) : val.reason()));
        if (violations.isEmpty() && val.valid()) {
            out.println("valid");
            out.flush();
            return 0;
        }
        for (Violation v : violations) {
            out.println("  " + v);
        }
        out.printf(Locale.ROOT, "invalid: %d violation(s)%s%n", violations.size(), val.valid() ? "" : ", and the PDDL semantics reject it");
        out.flush();
        return Main.EXIT_FAILED;
    }

    /**
     * A plan that does not read, or whose moves do not fit, under {@code --travel}: whether it is
     * of the problem written under the other travel model (said, with the flag to pass).
     */
    private boolean fitsTheOtherTravel(Scenario s, Extracted plan, PrintWriter err) {
        org.uavta.planning.TravelModel other = travel.travel.turnAware() ? org.uavta.planning.TravelModel.STRAIGHT_LINE
                : org.uavta.planning.TravelModel.TURN_AWARE;
        Optional<Checked> alt = Optional.empty();
        try {
            alt = Optional.of(check(s, other).read(plan.actions(), epsilon));
        } catch (org.uavta.planning.pddl.PddlTooLargeException ignored) {
            // no other reading to offer
        }
        if (alt.isPresent() && alt.get().unreadable().isEmpty() && !alt.get().movesMismeasured()) {
            err.println(planFile + ": the moves' durations fit " + other + " travel, not " + travel.travel
                    + ": pass --travel " + other + " (the plan is of the problem `uavta pddl --travel " + other + "` writes)");
            return true;
        }
        return false;
    }

    /** What was checked against what, and the plan's metric. */
    private void describe(PrintWriter out, Scenario s, Checked c, Extracted plan) {
        PlanningProblem p = c.pddl().source();
        Plan read = c.plan().orElseThrow();
        out.printf(Locale.ROOT, "%s: %s against the %s problem of %s (%d tasks, %d vehicles, %s travel)%n", planFile, plan.what(),
                problem, s.name(), p.tasks().size(), p.vehicles().size(), travel.travel);
        long planned = p.tasks().stream().filter(t -> read.vehicleOf(t.id()).isPresent()).count();
        out.printf(Locale.ROOT, "metric (makespan + move time): %.2f, %d of %d tasks planned%s%n", read.thesisMetric(), planned,
                p.tasks().size(), plan.claimed().isPresent() ? String.format(Locale.ROOT, "; the planner said %.2f", plan.claimed().getAsDouble()) : "");
    }

    /**
     * The problem of a scenario under one travel model, as written for a PDDL planner, and once
     * read, what the plan gives against it.
     */
    private record Checked(PddlProblem pddl, Optional<PddlPlanReader.Unreadable> unreadable, Optional<Plan> plan,
                           List<Violation> violations) {

        Checked read(List<String> actions, double epsilon) {
            PddlPlanReader.Reading r = PddlPlanReader.read(pddl, actions);
            if (r instanceof PddlPlanReader.Unreadable u) {
                return new Checked(pddl, Optional.of(u), Optional.empty(), List.of());
            }
            Plan plan = ((PddlPlanReader.Read) r).plan();
            return new Checked(pddl, Optional.empty(), Optional.of(plan), PlanValidator.validateStrict(pddl.source(), plan, epsilon));
        }

        /** Whether some move lasts other than the travel model measures it. */
        boolean movesMismeasured() {
            return violations.stream().anyMatch(v -> v.rule() == Violation.Rule.DURATION && v.taskId() == null);
        }
    }

    private Checked check(Scenario s, org.uavta.planning.TravelModel travelModel) {
        ProblemPair pair = firstPlanningForPddl(s, tRep, travelModel);
        PlanningProblem p = problem.equals("interrupting") ? pair.interrupting() : pair.nonInterrupting();
        return new Checked(ProblemBuilder.build(p), Optional.empty(), Optional.empty(), List.of());
    }

    /** The action lines of a planner's output, what they are, and the metric the planner gave them if it did. */
    record Extracted(List<String> actions, String what, OptionalDouble claimed) {
    }

    /**
     * The plan of {@code lines}: OPTIC's last one when {@code t}, their reading as a transcript,
     * has one (a trailing block when {@code whole} accepts it, as {@link OpticBackend} does),
     * else the action lines.
     */
    static Extracted extract(OpticTranscript t, java.util.function.Predicate<OpticTranscript.Candidate> whole, List<String> lines) {
        Optional<OpticTranscript.Candidate> found = t.best(whole);
        if (found.isPresent()) {
            OpticTranscript.Candidate best = found.get();
            int n = t.plansFound(whole);
            return new Extracted(best.actions(), "OPTIC's plan " + n + " of " + n
                    + (t.finalSolution() ? " (its final solution)" : ""), OptionalDouble.of(best.metric()));
        }
        if (t.trailing().isPresent() && t.plans().isEmpty()) {
            // OPTIC's only plan is cut or incomplete: read its lines so that the reader or validator says why
            OpticTranscript.Candidate cut = t.trailing().get();
            return new Extracted(cut.actions(), "OPTIC's unfinished plan 1 (the transcript ends inside it)",
                    OptionalDouble.of(cut.metric()));
        }
        if (lines.stream().noneMatch(PddlPlanReader::isAction)) {
            return new Extracted(List.of(), "no plan", OptionalDouble.empty());
        }
        // every other line that is not a comment must be an action line: the reader names the first that is not
        LpgBackend.PlanFile file = LpgBackend.parsePlanFile(lines);
        return new Extracted(file.actions(), file.actions().size() + " action lines", file.metric());
    }

    private static int lineNumber(List<String> lines, String line) {
        for (int i = 0; i < lines.size(); i++) {
            if (lines.get(i).trim().equals(line.trim())) {
                return i + 1;
            }
        }
        return 0;
    }
}
