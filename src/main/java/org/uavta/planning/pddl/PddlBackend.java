package org.uavta.planning.pddl;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Optional;
import java.util.function.LongSupplier;
import java.util.stream.Stream;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanningBackend;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.SolveLimits;

/**
 * What the PDDL backends share: write the domain, the problem and the {@code solve.sh}
 * wrapper into a fresh folder, run the planner through the wrapper under
 * {@link PlannerProcess}, read what it left, and remove the folder.
 */
public abstract class PddlBackend implements PlanningBackend {

    private static final Logger LOG = LoggerFactory.getLogger(PddlBackend.class);

    /** Where the planner binary is, or empty if none is configured or found. */
    protected final Optional<PlannerLocator.Location> binary;
    /** Virtual memory limit of the planner, KiB ({@code ulimit -v}). */
    protected final long memoryKib;
    /** Grace between SIGTERM and SIGKILL at the deadline. */
    protected final Duration grace;
    /** Monotonic clock. */
    protected final LongSupplier clock;

    protected PddlBackend(Optional<PlannerLocator.Location> binary, long memoryKib, Duration grace, LongSupplier clock) {
        this.binary = binary;
        this.memoryKib = memoryKib;
        this.grace = grace;
        this.clock = clock;
    }

    /** The PDDL domain bundled with the project. */
    public static String domain() {
        return resource("/pddl/domain.pddl");
    }

    static String resource(String name) {
        try (InputStream in = PddlBackend.class.getResourceAsStream(name)) {
            if (in == null) {
                throw new IllegalStateException(name + " is missing from the class path");
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The planner's arguments after the binary, for these files. */
    protected abstract List<String> arguments(Path domain, Path problem, SolveLimits limits);

    /** The outcome of a finished run. */
    protected abstract PlanningOutcome interpret(PddlProblem problem, PlannerProcess.Result run, Path workDir, Duration elapsed);

    @Override
    public PlanningOutcome solve(PlanningProblem problem, SolveLimits limits) {
        long t0 = clock.getAsLong();
        PddlProblem pddl;
        try {
            pddl = ProblemBuilder.build(problem);
        } catch (PddlTooLargeException e) {
            return new PlanningOutcome.Refused(name(), Duration.ofNanos(clock.getAsLong() - t0), e.getMessage());
        }
        if (pddl.source().tasks().size() == pddl.left().size()) {
            Plan empty = new Plan(problem.timeline(), java.util.Map.of(), pddl.left());
            return new PlanningOutcome.Solved(name(), Duration.ZERO, empty, 0.0, true, Duration.ZERO, Duration.ZERO, 1);
        }
        if (binary.isEmpty() || !binary.get().found()) {
            String tried = binary.map(b -> b.path() + " (from " + b.how() + ")").orElse("nothing configured, not on the PATH");
            return new PlanningOutcome.NotInstalled(name(), Duration.ofNanos(clock.getAsLong() - t0), tried);
        }
        Path dir = null;
        try {
            dir = Files.createTempDirectory("uavta-" + name() + "-");
            Path domain = dir.resolve("domain.pddl");
            Path prob = dir.resolve("problem.pddl");
            Path wrapper = dir.resolve("solve.sh");
            Files.writeString(domain, domain());
            Files.writeString(prob, pddl.text());
            Files.writeString(wrapper, resource("/pddl/solve.sh"));
            long cpu = Math.max(1, (long) Math.ceil(limits.wallClock().toMillis() / 1000.0) + 1);
            List<String> cmd = new ArrayList<>(List.of("bash", wrapper.toString(), Long.toString(cpu), Long.toString(memoryKib),
                    binary.get().path().toString()));
            cmd.addAll(arguments(domain, prob, limits));
            LOG.debug("{}: running {}", problem.name(), cmd);
            PlannerProcess.Result run = PlannerProcess.run(cmd, dir, limits.wallClock(), grace, clock,
                    limits.cancellation()::isCancelled);
            if (run.startError() != null) {
                return new PlanningOutcome.Crashed(name(), run.elapsed(), -1, List.of(run.startError()));
            }
            return interpret(pddl, run, dir, Duration.ofNanos(clock.getAsLong() - t0));
        } catch (IOException e) {
            return new PlanningOutcome.Crashed(name(), Duration.ofNanos(clock.getAsLong() - t0), -1,
                    List.of("cannot prepare the planner's files: " + e.getMessage()));
        } finally {
            if (dir != null) {
                deleteQuietly(dir);
            }
        }
    }

    /**
     * Writes the domain and the problem for a user to run by hand; returns the problem file.
     *
     * @throws PddlTooLargeException before writing anything, for a problem too large for PDDL
     */
    public static Path writeFiles(PlanningProblem problem, Path dir, String problemFileName) throws IOException {
        String text = ProblemBuilder.build(problem).text();
        Files.createDirectories(dir);
        Files.writeString(dir.resolve("domain.pddl"), domain());
        Path p = dir.resolve(problemFileName);
        Files.writeString(p, text);
        return p;
    }

    private static void deleteQuietly(Path dir) {
        try (Stream<Path> s = Files.walk(dir)) {
            s.sorted(Comparator.reverseOrder()).forEach(p -> {
                try {
                    Files.deleteIfExists(p);
                } catch (IOException e) {
                    LOG.debug("cannot delete {}: {}", p, e.getMessage());
                }
            });
        } catch (IOException e) {
            LOG.debug("cannot clean {}: {}", dir, e.getMessage());
        }
    }
}
