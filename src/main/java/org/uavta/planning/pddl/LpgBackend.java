package org.uavta.planning.pddl;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.function.LongSupplier;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.SolveLimits;

/**
 * LPG-td 1.4 (thesis 5.3.2), run as {@code solve.sh CPU MEM lpg -o domain -f problem -n N
 * -seed S -out plan}. It writes each solution to {@code plan_K.SOL} and the best to
 * {@code plan}; when the deadline ends it (it may search for ever for a better plan) the
 * files written so far are the answer. It crashes on some problems with windows, and on
 * unsolvable ones, rather than saying so: those are {@link PlanningOutcome.Crashed}.
 */
public final class LpgBackend extends PddlBackend {

    private static final Pattern METRIC = Pattern.compile("^;\\s*MetricValue\\s+(-?[0-9.]+)\\s*$");
    private static final Pattern SOLUTION = Pattern.compile("^plan_(\\d+)\\.SOL$");

    private final int solutions;

    /** LPG-td at {@code binary}, asked for 3 solutions, 4 GB, 1 s grace. */
    public LpgBackend(Optional<PlannerLocator.Location> binary) {
        this(binary, 3, 4_000_000L, Duration.ofSeconds(1), System::nanoTime);
    }

    /** LPG-td with explicit settings. */
    public LpgBackend(Optional<PlannerLocator.Location> binary, int solutions, long memoryKib, Duration grace, LongSupplier clock) {
        super(binary, memoryKib, grace, clock);
        if (solutions < 1) {
            throw new IllegalArgumentException("solutions (" + solutions + ") must be >= 1");
        }
        this.solutions = solutions;
    }

    @Override
    public String name() {
        return "lpg";
    }

    @Override
    protected List<String> arguments(Path domain, Path problem, SolveLimits limits) {
        return List.of("-o", domain.toString(), "-f", problem.toString(), "-n", Integer.toString(solutions),
                "-seed", Long.toString(Math.floorMod(limits.seed(), 1_000_000L) + 1), "-out", "plan");
    }

    @Override
    protected PlanningOutcome interpret(PddlProblem problem, PlannerProcess.Result run, Path workDir, Duration elapsed) {
        Optional<Path> file = planFile(workDir);
        if (file.isEmpty()) {
            if (run.timedOut()) {
                return new PlanningOutcome.TimedOut(name(), elapsed);
            }
            List<String> tail = new ArrayList<>(run.stdout().subList(Math.max(0, run.stdout().size() - 5), run.stdout().size()));
            tail.addAll(run.stderrTail());
            if (run.exitStatus() == 0) {
                return new PlanningOutcome.Unsolvable(name(), elapsed, "LPG-td ended without a plan");
            }
            return new PlanningOutcome.Crashed(name(), elapsed, run.exitStatus(), tail);
        }
        List<String> lines;
        try {
            lines = Files.readAllLines(file.get());
        } catch (IOException e) {
            return new PlanningOutcome.UnreadableOutput(name(), elapsed, file.get().toString(), e.getMessage());
        }
        PlanningOutcome o = readPlanFile(name(), problem, lines, run.exitStatus() == 0 && !run.timedOut(), elapsed, countSolutions(workDir));
        if (o instanceof PlanningOutcome.Solved s) {
            // LPG-td prints "Solution number: K" when it writes its K-th plan
            java.util.function.Predicate<String> found = l -> l.trim().startsWith("Solution number:");
            return new PlanningOutcome.Solved(s.backend(), s.elapsed(), s.plan(), s.metric(), s.finished(),
                    run.firstLine(found).orElse(elapsed), run.lastLine(found).orElse(elapsed), s.plansFound());
        }
        return o;
    }

    /**
     * What an LPG-td plan file holds: every line that is neither empty nor a comment (the action
     * lines, trimmed) and the metric of its {@code ; MetricValue} header, if it has one.
     */
    public record PlanFile(List<String> actions, OptionalDouble metric) {
        public PlanFile {
            actions = List.copyOf(actions);
        }
    }

    /** Splits an LPG-td plan file into its action lines and its metric. */
    public static PlanFile parsePlanFile(List<String> lines) {
        OptionalDouble metric = OptionalDouble.empty();
        List<String> actions = new ArrayList<>();
        for (String l : lines) {
            String t = l.trim();
            if (t.isEmpty()) {
                continue;
            }
            Matcher m = METRIC.matcher(t);
            if (m.matches()) {
                metric = OptionalDouble.of(Double.parseDouble(m.group(1)));
            } else if (!t.startsWith(";")) {
                actions.add(t);
            }
        }
        return new PlanFile(actions, metric);
    }

    /** Reads an LPG-td plan file: the {@code ; MetricValue} header and the action lines. */
    static PlanningOutcome readPlanFile(String backend, PddlProblem problem, List<String> lines, boolean finished,
                                        Duration elapsed, int found) {
        PlanFile file = parsePlanFile(lines);
        PddlPlanReader.Reading r = PddlPlanReader.read(problem, file.actions());
        if (r instanceof PddlPlanReader.Unreadable u) {
            return new PlanningOutcome.UnreadableOutput(backend, elapsed, u.line(), u.why());
        }
        var plan = ((PddlPlanReader.Read) r).plan();
        return new PlanningOutcome.Solved(backend, elapsed, plan, file.metric().orElse(plan.thesisMetric()),
                finished, elapsed, elapsed, Math.max(1, found));
    }

    /** {@code plan} if it is there, else the newest {@code plan_K.SOL}. */
    static Optional<Path> planFile(Path dir) {
        Path best = dir.resolve("plan");
        if (Files.isRegularFile(best)) {
            return Optional.of(best);
        }
        Path newest = null;
        int k = -1;
        try (Stream<Path> s = Files.list(dir)) {
            for (Path p : (Iterable<Path>) s::iterator) {
                Matcher m = SOLUTION.matcher(p.getFileName().toString());
                if (m.matches() && Integer.parseInt(m.group(1)) > k) {
                    k = Integer.parseInt(m.group(1));
                    newest = p;
                }
            }
        } catch (IOException e) {
            return Optional.empty();
        }
        return Optional.ofNullable(newest);
    }

    private static int countSolutions(Path dir) {
        try (Stream<Path> s = Files.list(dir)) {
            return (int) s.filter(p -> SOLUTION.matcher(p.getFileName().toString()).matches()).count();
        } catch (IOException e) {
            return 0;
        }
    }
}
