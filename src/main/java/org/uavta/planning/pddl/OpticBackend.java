package org.uavta.planning.pddl;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.function.LongSupplier;
import java.util.function.Predicate;

import org.uavta.planning.PlanValidator;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.SolveLimits;

/**
 * OPTIC (thesis 5.3.4), run as {@code solve.sh CPU MEM optic-clp domain problem}; its anytime
 * transcript is read and the last complete plan kept, also when the deadline or the CPU limit
 * ends it.
 */
public final class OpticBackend extends PddlBackend {

    /** OPTIC at {@code binary} with a 4 GB memory limit and a 1 s grace period. */
    public OpticBackend(Optional<PlannerLocator.Location> binary) {
        this(binary, 4_000_000L, Duration.ofSeconds(1), System::nanoTime);
    }

    /** OPTIC with explicit limits and clock. */
    public OpticBackend(Optional<PlannerLocator.Location> binary, long memoryKib, Duration grace, LongSupplier clock) {
        super(binary, memoryKib, grace, clock);
    }

    @Override
    public String name() {
        return "optic";
    }

    @Override
    protected List<String> arguments(Path domain, Path problem, SolveLimits limits) {
        return List.of(domain.toString(), problem.toString());
    }

    @Override
    protected PlanningOutcome interpret(PddlProblem problem, PlannerProcess.Result run, Path workDir, Duration elapsed) {
        List<String> lines = new ArrayList<>(run.stdout());
        lines.addAll(run.stderrTail());
        PlanningOutcome o = decide(name(), problem, OpticTranscript.parse(lines), run.exitStatus(), run.timedOut(), run.stderrTail(),
                lines, elapsed);
        if (o instanceof PlanningOutcome.Solved s) {
            // when the plans came, from the time stamps of the lines that announce them
            java.util.function.Predicate<String> found = l -> l.trim().startsWith("; Plan found with metric");
            return new PlanningOutcome.Solved(s.backend(), s.elapsed(), s.plan(), s.metric(), s.finished(),
                    run.firstLine(found).orElse(elapsed), run.lastLine(found).orElse(elapsed), s.plansFound());
        }
        return o;
    }

    /** What an OPTIC run amounts to, before its plan is read against the problem. */
    public sealed interface Verdict permits HasPlan, NoPlan {
    }

    /** A plan was found; {@code finished} when OPTIC ended its search by itself. */
    public record HasPlan(OpticTranscript.Candidate plan, int plansFound, boolean finished) implements Verdict {
    }

    /** No plan: why, as the kind of outcome and the lines that show it. */
    public record NoPlan(Kind kind, int exitStatus, List<String> lines) implements Verdict {
        /** The kinds of run without a plan. */
        public enum Kind {
            /** OPTIC says no plan exists. */
            UNSOLVABLE,
            /** A limit ended it first. */
            TIMED_OUT,
            /** It failed, or rejected its input. */
            CRASHED
        }

        public NoPlan {
            lines = List.copyOf(lines);
        }
    }

    /**
     * The verdict of a transcript whose trailing plan block is not checked (it never counts):
     * {@link #classify(OpticTranscript, Predicate, int, boolean, List)}.
     */
    public static Verdict classify(OpticTranscript t, int exit, boolean timedOut, List<String> allLines) {
        return classify(t, c -> false, exit, timedOut, allLines);
    }

    /**
     * The verdict of a transcript: the text decides, the exit status only where the text is
     * silent. A trailing plan block counts when {@code whole} accepts it ({@link #whole}).
     */
    public static Verdict classify(OpticTranscript t, Predicate<OpticTranscript.Candidate> whole, int exit, boolean timedOut,
                                   List<String> allLines) {
        Optional<OpticTranscript.Candidate> best = t.best(whole);
        if (best.isPresent()) {
            return new HasPlan(best.get(), t.plansFound(whole), t.finalSolution() && !timedOut);
        }
        if (t.criticalError().isPresent()) {
            return new NoPlan(NoPlan.Kind.CRASHED, exit, tail(allLines, t.criticalError().get()));
        }
        if (t.unsolvable().isPresent()) {
            return new NoPlan(NoPlan.Kind.UNSOLVABLE, exit, List.of(t.unsolvable().get()));
        }
        if (timedOut || exit == 137 || exit == 152) {
            return new NoPlan(NoPlan.Kind.TIMED_OUT, exit, List.of());
        }
        return new NoPlan(NoPlan.Kind.CRASHED, exit, tail(allLines, null));
    }

    /**
     * Whether a plan block is whole for {@code problem}: every line is an action of it and the
     * plan it makes passes the plan validator (so it plans every task). A block cut in the
     * middle of a line, or one that stops before its last tasks, is not.
     */
    public static Predicate<OpticTranscript.Candidate> whole(PddlProblem problem) {
        return c -> PddlPlanReader.read(problem, c.actions()) instanceof PddlPlanReader.Read r
                && PlanValidator.validate(problem.source(), r.plan()).isEmpty();
    }

    static PlanningOutcome decide(String backend, PddlProblem problem, OpticTranscript t, int exit, boolean timedOut,
                                  List<String> stderrTail, List<String> allLines, Duration elapsed) {
        Verdict v = classify(t, whole(problem), exit, timedOut, allLines);
        if (v instanceof HasPlan h) {
            PddlPlanReader.Reading r = PddlPlanReader.read(problem, h.plan().actions());
            if (r instanceof PddlPlanReader.Unreadable u) {
                return new PlanningOutcome.UnreadableOutput(backend, elapsed, u.line(), u.why());
            }
            return new PlanningOutcome.Solved(backend, elapsed, ((PddlPlanReader.Read) r).plan(), h.plan().metric(),
                    h.finished(), elapsed, elapsed, h.plansFound());
        }
        NoPlan n = (NoPlan) v;
        return switch (n.kind()) {
            case UNSOLVABLE -> new PlanningOutcome.Unsolvable(backend, elapsed, n.lines().get(0));
            case TIMED_OUT -> new PlanningOutcome.TimedOut(backend, elapsed);
            case CRASHED -> new PlanningOutcome.Crashed(backend, elapsed, exit, n.lines());
        };
    }

    private static List<String> tail(List<String> lines, String must) {
        List<String> out = new ArrayList<>(lines.subList(Math.max(0, lines.size() - 10), lines.size()));
        if (must != null) {
            out.remove(must);
            out.add(0, must);
        }
        return out;
    }
}
