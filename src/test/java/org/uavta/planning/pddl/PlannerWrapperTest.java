package org.uavta.planning.pddl;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.planning.Cancellation;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanningBackend;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TestProblems;
import org.uavta.planning.lns.NativeBackend;

/**
 * The OPTIC backend against fake planners (test resources) that replay a transcript slowly,
 * ignore SIGTERM, fork a child, fork children all the time, end at once leaving a child behind, or
 * run out of memory: the deadline
 * holds (within the grace period and a second for a loaded machine), no process is left behind,
 * and the best plan so far comes back.
 */
class PlannerWrapperTest {

    private static final Duration DEADLINE = Duration.ofSeconds(2);
    private static final Duration GRACE = Duration.ofMillis(500);

    @TempDir
    Path dir;

    private final PlanningProblem problem = TestProblems.firstPlanning("patrol").interrupting();
    private double secondMetric;

    @AfterEach
    void nothingIsLeftBehind() throws IOException {
        assertThat(ProcessHandle.current().descendants().filter(PlannerProcess::running).toList())
                .as("processes left behind").isEmpty();
        Path pids = dir.resolve("pids");
        if (Files.exists(pids)) {
            for (String pid : Files.readAllLines(pids)) {
                assertThat(ProcessHandle.of(Long.parseLong(pid.trim())).filter(PlannerProcess::running)).as("pid " + pid).isEmpty();
            }
        }
    }

    /** Copies a fake planner and an OPTIC-style transcript of two real plans (the second better) into the temp dir. */
    private Path fake(String script) throws IOException {
        Path target = dir.resolve(script);
        try (InputStream in = getClass().getResourceAsStream("/fake-planners/" + script)) {
            Files.copy(in, target);
        }
        target.toFile().setExecutable(true);
        PddlProblem pddl = ProblemBuilder.build(problem);
        NativeBackend nb = new NativeBackend();
        Plan first = TestProblems.solvedAndValid(problem, nb.solve(problem, SolveLimits.iterations(0, 1)));
        Plan second = TestProblems.solvedAndValid(problem, nb.solve(problem, SolveLimits.iterations(500, 1)));
        secondMetric = second.thesisMetric();
        List<String> t = new ArrayList<>(List.of("Number of literals: 24", "Initial heuristic = 9.000",
                "b (8.000 | 6.666)b (7.000 | 9.333)(G)", "; LP calculated the cost", "",
                "; Plan found with metric " + String.format(java.util.Locale.ROOT, "%.3f", first.thesisMetric()),
                "; Time 0.00"));
        t.addAll(PddlPlanWriter.write(pddl, first));
        t.addAll(List.of("", "Resorting to best-first search", "b (7.000 | 3.333)(G)", "",
                "; Plan found with metric " + String.format(java.util.Locale.ROOT, "%.3f", secondMetric), "; Time 0.02"));
        t.addAll(PddlPlanWriter.write(pddl, second));
        t.add("");
        Files.write(dir.resolve("transcript.txt"), t);
        return target;
    }

    private PlanningOutcome run(Path binary, long memoryKib) {
        OpticBackend b = new OpticBackend(Optional.of(new PlannerLocator.Location(binary, true, "test")), memoryKib, GRACE, System::nanoTime);
        return b.solve(problem, new SolveLimits(DEADLINE, Long.MAX_VALUE, Long.MAX_VALUE, 1, 1));
    }

    private void assertBestPlanWithinDeadline(PlanningOutcome o) {
        // the deadline, the grace and 2 s for a loaded machine (3.77 s seen with a fork storm beside
        // two busy JVMs on 2 cores); a planner that is not ended takes its 60 s, and a child that
        // escaped is caught by nothingIsLeftBehind
        assertThat(o.elapsed()).isLessThan(DEADLINE.plus(GRACE).plus(Duration.ofSeconds(2)));
        assertThat(o).isInstanceOfSatisfying(PlanningOutcome.Solved.class, s -> {
            assertThat(s.finished()).isFalse();
            assertThat(s.plansFound()).isEqualTo(2);
            assertThat(s.metric()).isCloseTo(secondMetric, org.assertj.core.data.Offset.offset(0.001));
            TestProblems.assertValidStrict(problem, s.plan());
        });
    }

    @Test
    void aSlowReplayIsStoppedAtTheDeadlineWithTheBestPlanSoFar() throws IOException {
        PlanningOutcome o = run(fake("replay-slowly.sh"), 4_000_000);
        assertBestPlanWithinDeadline(o);
        // lines come 20 ms apart: the time stamps of the two "Plan found" lines tell when each plan came
        PlanningOutcome.Solved s = (PlanningOutcome.Solved) o;
        assertThat(s.firstPlanAfter()).isLessThan(s.bestPlanAfter());
        assertThat(s.bestPlanAfter()).isLessThan(DEADLINE);
    }

    @Test
    void aPlannerThatIgnoresSigtermIsKilled() throws IOException {
        assertBestPlanWithinDeadline(run(fake("ignore-sigterm.sh"), 4_000_000));
    }

    @Test
    void aChildThatWouldOutliveThePlannerIsEndedToo() throws IOException {
        assertBestPlanWithinDeadline(run(fake("fork-child.sh"), 4_000_000));
    }

    @Test
    void childrenForkedUpToTheLastMomentAreEndedWithThePlanner() throws IOException {
        // a child forked between a look at the tree and the signal to its parent escaped tree
        // tracking: one to three of about seventy "sleep 30" survived, and holding the pipes
        // they kept the readers waiting a second; the process group ends them all
        assertBestPlanWithinDeadline(run(fake("fork-storm.sh"), 4_000_000));
        assertThat(Files.readAllLines(dir.resolve("pids"))).hasSizeGreaterThan(10);
    }

    @Test
    void aChildLeftBehindByAPlannerThatEndsAtOnceIsEnded() throws IOException {
        PlanningOutcome o = run(fake("exit-leaving-child.sh"), 4_000_000);
        assertThat(o.elapsed()).isLessThan(DEADLINE);
        assertThat(o).isInstanceOfSatisfying(PlanningOutcome.Solved.class, s -> TestProblems.assertValid(problem, s.plan()));
        assertThat(Files.readAllLines(dir.resolve("pids"))).hasSize(1);
    }

    @Test
    void whenTheJvmEndsThePlannerItRunsEndsWithIt() throws Exception {
        // in a group of its own the planner no longer gets the terminal's SIGINT with the JVM;
        // the child of fork-child.sh ignores SIGTERM, so only the shutdown hook's SIGKILL ends it
        Path script = fake("fork-child.sh");
        Path javaBin = Path.of(System.getProperty("java.home"), "bin", "java");
        Process jvm = new ProcessBuilder(javaBin.toString(), "-cp", System.getProperty("java.class.path"),
                ShutdownProbe.class.getName(), script.toString(), dir.toString())
                .redirectErrorStream(true).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        Path pids = dir.resolve("pids");
        long child = -1;
        try {
            for (int i = 0; i < 200 && child < 0; i++) {
                List<String> lines = Files.exists(pids) ? Files.readAllLines(pids) : List.of();
                child = lines.isEmpty() || lines.get(0).isBlank() ? -1 : Long.parseLong(lines.get(0).trim());
                Thread.sleep(50);
            }
            assertThat(child).as("the fake planner's child started").isPositive();
            jvm.destroy();
            assertThat(jvm.waitFor(10, java.util.concurrent.TimeUnit.SECONDS)).as("the JVM ended").isTrue();
            long pid = child;
            for (int i = 0; i < 100 && ProcessHandle.of(pid).filter(PlannerProcess::running).isPresent(); i++) {
                Thread.sleep(20);
            }
            assertThat(ProcessHandle.of(pid).filter(PlannerProcess::running)).as("the planner's child").isEmpty();
        } finally {
            jvm.destroyForcibly();
            if (child > 0) {
                ProcessHandle.of(child).ifPresent(ProcessHandle::destroyForcibly);
            }
        }
    }

    @Test
    void runningOutOfMemoryIsACrashWithTheTailOfStderr() throws IOException {
        PlanningOutcome o = run(fake("eat-memory.sh"), 200_000);
        assertThat(o.elapsed()).isLessThan(DEADLINE.plus(Duration.ofSeconds(1)));
        assertThat(o).isInstanceOfSatisfying(PlanningOutcome.Crashed.class, c -> {
            assertThat(c.exitStatus()).isNotZero();
            assertThat(String.join("\n", c.stderrTail())).contains("MemoryError");
        });
    }

    @Test
    void anActionTheDomainLacksIsUnreadableOutputNamingTheLine() throws IOException {
        Path bin = fake("print-transcript.sh");
        Files.write(dir.resolve("transcript.txt"), List.of("; Plan found with metric 12.000", "; Time 0.00",
                "0.000: (teleport uav_1 s-uav_1 l1)  [1.000]", "", ";;;; Solution Found"));
        PlanningOutcome o = run(bin, 4_000_000);
        assertThat(o).isInstanceOfSatisfying(PlanningOutcome.UnreadableOutput.class, u -> {
            assertThat(u.line()).isEqualTo("0.000: (teleport uav_1 s-uav_1 l1)  [1.000]");
            assertThat(u.why()).contains("unknown action \"teleport\"");
        });
    }

    @Test
    void aFinishedRunIsSolvedAndFinished() throws IOException {
        Path bin = fake("print-transcript.sh");
        List<String> t = new ArrayList<>(Files.readAllLines(dir.resolve("transcript.txt")));
        t.add(";;;; Solution Found");
        Files.write(dir.resolve("transcript.txt"), t);
        PlanningOutcome o = run(bin, 4_000_000);
        assertThat(o).isInstanceOfSatisfying(PlanningOutcome.Solved.class, s -> {
            assertThat(s.finished()).isTrue();
            TestProblems.assertValidStrict(problem, s.plan());
        });
    }

    @Test
    void aMissingBinaryIsNotInstalledNamingThePath() {
        Path missing = dir.resolve("no-such-optic");
        OpticBackend b = new OpticBackend(Optional.of(new PlannerLocator.Location(missing, false, "flag")));
        assertThat(b.solve(problem, SolveLimits.iterations(1, 1))).isInstanceOfSatisfying(PlanningOutcome.NotInstalled.class,
                n -> assertThat(n.pathTried()).contains(missing.toString()).contains("flag"));
        assertThat(new OpticBackend(Optional.empty()).solve(problem, SolveLimits.iterations(1, 1)))
                .isInstanceOf(PlanningOutcome.NotInstalled.class);
    }

    @Test
    void theLocatorTakesTheFlagFirstAndNeverFallsBackFromANamedPath() throws IOException {
        Path bin = dir.resolve("optic-clp");
        Files.writeString(bin, "#!/bin/sh\n");
        bin.toFile().setExecutable(true);
        var env = java.util.Map.of("UAVTA_OPTIC", "/nowhere/optic", "PATH", dir.toString());
        assertThat(PlannerLocator.locate(bin.toString(), "/cfg/optic", "UAVTA_OPTIC", env, List.of(), "optic-clp"))
                .hasValueSatisfying(l -> assertThat(l.how()).isEqualTo("flag"));
        assertThat(PlannerLocator.locate(null, null, "UAVTA_OPTIC", env, List.of(), "optic-clp"))
                .hasValueSatisfying(l -> {
                    assertThat(l.how()).isEqualTo("UAVTA_OPTIC");
                    assertThat(l.found()).isFalse();
                });
        assertThat(PlannerLocator.locate(null, null, "UAVTA_OPTIC", java.util.Map.of("PATH", dir.toString()), List.of(), "optic-clp"))
                .hasValueSatisfying(l -> assertThat(l.how()).isEqualTo("PATH"));
    }

    @Test
    void aSelectionSaysWhetherThePlannerIsThere() throws IOException {
        Path bin = dir.resolve("lpg");
        Files.writeString(bin, "#!/bin/sh\n");
        bin.toFile().setExecutable(true);
        var env = java.util.Map.of("PATH", "/nowhere");
        var there = org.uavta.planning.backends.Backends.select(org.uavta.planning.backends.BackendChoice.LPG,
                new org.uavta.planning.backends.Backends.Paths(null, null, bin.toString(), null, null, env));
        var missing = org.uavta.planning.backends.Backends.select(org.uavta.planning.backends.BackendChoice.OPTIC,
                new org.uavta.planning.backends.Backends.Paths("/nowhere/optic", null, null, null, null, env));
        var embedded = org.uavta.planning.backends.Backends.select(org.uavta.planning.backends.BackendChoice.AUTO,
                new org.uavta.planning.backends.Backends.Paths(null, null, null, null, null, env));
        assertThat(there.installed()).as(there.how()).isTrue();
        assertThat(missing.installed()).as(missing.how()).isFalse();
        assertThat(missing.how()).contains("/nowhere/optic").contains("not there");
        assertThat(embedded.installed()).isTrue();
        assertThat(embedded.backend().name()).isEqualTo("native");
    }

    @Test
    void aCancelledRunEndsItsProcessGroupAtOnce() throws Exception {
        OpticBackend b = new OpticBackend(Optional.of(new PlannerLocator.Location(fake("replay-slowly.sh"), true, "test")), 4_000_000,
                GRACE, System::nanoTime);
        org.uavta.planning.Cancellation cancel = org.uavta.planning.Cancellation.create();
        java.util.concurrent.CompletableFuture<PlanningOutcome> f = java.util.concurrent.CompletableFuture.supplyAsync(
                () -> b.solve(problem, new SolveLimits(Duration.ofSeconds(60), Long.MAX_VALUE, Long.MAX_VALUE, 1, 1, cancel)));
        Thread.sleep(600);
        long t0 = System.nanoTime();
        cancel.cancel();
        PlanningOutcome o = f.get(10, java.util.concurrent.TimeUnit.SECONDS);
        assertThat(Duration.ofNanos(System.nanoTime() - t0)).isLessThan(GRACE.plus(Duration.ofSeconds(1)));
        assertThat(o.elapsed()).isLessThan(Duration.ofSeconds(5));
    }

    @Test
    void aSupersededReplanningIsCancelledBeforeTheNextOneRuns() throws Exception {
        // the patrol scenario: replanning 1 when P1 is added, replanning 2 a tick later for a new
        // period; the run stops at 20 s, before plan 2 starts, so that no later planning runs.
        // The fake planner ignores SIGTERM, so each lives out the grace once cancelled; each
        // cancellation reaches it only once it runs (in virtual time the tick comes at once)
        Path binary = fake("log-starts.sh");
        Path starts = dir.resolve("starts.log");
        PlanningBackend b = cancelledOnceStarted(new OpticBackend(Optional.of(new PlannerLocator.Location(binary, true, "test")),
                4_000_000, GRACE, System::nanoTime), starts);
        org.uavta.testkit.RunResult r = org.uavta.testkit.ScenarioRuns.of(org.uavta.TestScenarios.path("patrol")).backend(b)
                .budget(Duration.ofSeconds(5)).until(Duration.ofSeconds(20)).run();
        var first = r.record().replannings().get(0);
        assertThat(first.superseded()).isTrue();
        assertThat(first.applied()).isFalse();
        assertThat(r.record().replannings()).hasSize(2);
        // the run ended while replanning 2 was under way: it was cancelled too, and nothing is left (see nothingIsLeftBehind)
        assertThat(r.record().replannings().get(1).superseded()).isTrue();
        // each start of the fake names the other plannings whose planner was still running then
        List<String[]> log = Files.readAllLines(starts).stream().map(l -> l.split(" ", -1)).toList();
        assertThat(log).extracting(f -> f[0]).as("plannings whose planner ran").containsOnly("plan-1", "plan-2")
                .contains("plan-1", "plan-2");
        assertThat(log).allSatisfy(f -> assertThat(f[2]).as("plannings still running when %s's planner %s started", f[0], f[1])
                .isEmpty());
    }

    /**
     * A backend whose cancellation reaches the planner only once the planner has logged its
     * start in {@code starts} (at most 10 s): a planner busy searching when it is cancelled.
     */
    private static PlanningBackend cancelledOnceStarted(PlanningBackend backend, Path starts) {
        return new PlanningBackend() {
            @Override
            public String name() {
                return backend.name();
            }

            @Override
            public PlanningOutcome solve(PlanningProblem p, SolveLimits limits) {
                String planning = p.name().replaceAll("-(non-)?interrupting$", "");
                Cancellation inner = Cancellation.create();
                java.util.concurrent.atomic.AtomicBoolean done = new java.util.concurrent.atomic.AtomicBoolean();
                Thread relay = new Thread(() -> {
                    long until = System.nanoTime() + 10_000_000_000L;
                    try {
                        while (!done.get() && System.nanoTime() < until && !startedIn(starts, planning)) {
                            Thread.sleep(5);
                        }
                        while (!done.get() && !limits.cancellation().isCancelled()) {
                            Thread.sleep(5);
                        }
                        inner.cancel();
                    } catch (InterruptedException e) {
                        inner.cancel();
                    }
                }, "cancel-relay");
                relay.start();
                try {
                    return backend.solve(p, limits.withCancellation(inner));
                } finally {
                    done.set(true);
                }
            }
        };
    }

    private static boolean startedIn(Path starts, String planning) {
        try {
            return Files.exists(starts) && Files.readAllLines(starts).stream().anyMatch(l -> l.startsWith(planning + " "));
        } catch (IOException e) {
            return false;
        }
    }
}
