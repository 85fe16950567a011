package org.uavta.planning.pddl;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import java.util.function.LongSupplier;
import java.util.function.Predicate;
import java.util.stream.Stream;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Runs an external planner under supervision: started from an argument list, both streams
 * drained concurrently, a wall-clock deadline, and at the deadline (or when the planner ends
 * and leaves children behind) the whole process tree ended: SIGTERM to every process of the
 * tree, then SIGKILL to whatever still lives after the grace period.
 *
 * <p>Where {@code setsid} is installed (util-linux; every Linux has it) the planner runs as the
 * leader of a process group of its own, and the signals go to the whole group at once, so a
 * child forked just before the signal cannot escape it. Descendants are also tracked while the
 * planner runs, so a child that left the group, or outlived its parent where there is no
 * {@code setsid}, is ended too.
 */
public final class PlannerProcess {

    private static final Logger LOG = LoggerFactory.getLogger(PlannerProcess.class);
    private static final int STDERR_TAIL = 40;
    /** {@code setsid}, if installed: the planner then leads a process group of its own. */
    private static final Optional<Path> SETSID = PlannerLocator.onPath("setsid", System.getenv());
    /**
     * The planners running now. In a group of its own a planner no longer gets the terminal's
     * SIGINT with the JVM, so when the JVM ends (Ctrl-C, SIGTERM, System.exit) a shutdown hook
     * kills them and their groups.
     */
    private static final Set<ProcessHandle> RUNNING = ConcurrentHashMap.newKeySet();

    static {
        Runtime.getRuntime().addShutdownHook(new Thread(PlannerProcess::killRunning, "uavta-planner-cleanup"));
    }

    private static void killRunning() {
        for (ProcessHandle h : RUNNING) {
            if (SETSID.isPresent()) {
                signalGroup(h.pid(), "KILL");
            }
            h.descendants().forEach(ProcessHandle::destroyForcibly);
            h.destroyForcibly();
        }
    }

    /**
     * What a run gave.
     *
     * @param exitStatus exit status (128 + N for signal N); -1 if it did not start
     * @param timedOut   whether the deadline ended it
     * @param startError why it did not start, or null
     * @param stdout     every line it wrote to standard output
     * @param stdoutAt   when each of those lines came, from the start
     * @param stderrTail the last lines it wrote to standard error
     * @param elapsed    wall-clock time from start to the end of the tree
     */
    public record Result(int exitStatus, boolean timedOut, String startError, List<String> stdout, List<Duration> stdoutAt,
                         List<String> stderrTail, Duration elapsed) {
        public Result {
            stdout = List.copyOf(stdout);
            stdoutAt = List.copyOf(stdoutAt);
            stderrTail = List.copyOf(stderrTail);
            if (stdout.size() != stdoutAt.size()) {
                throw new IllegalArgumentException("a time is needed for every line of standard output");
            }
        }

        /** When the first line for which {@code test} holds came, if one did. */
        public Optional<Duration> firstLine(Predicate<String> test) {
            for (int i = 0; i < stdout.size(); i++) {
                if (test.test(stdout.get(i))) {
                    return Optional.of(stdoutAt.get(i));
                }
            }
            return Optional.empty();
        }

        /** When the last line for which {@code test} holds came, if one did. */
        public Optional<Duration> lastLine(Predicate<String> test) {
            for (int i = stdout.size() - 1; i >= 0; i--) {
                if (test.test(stdout.get(i))) {
                    return Optional.of(stdoutAt.get(i));
                }
            }
            return Optional.empty();
        }
    }

    private PlannerProcess() {
    }

    /**
     * Runs {@code command} in {@code workDir} until it ends or {@code deadline} passes.
     *
     * @param grace time between SIGTERM and SIGKILL
     * @param clock monotonic nanoseconds
     */
    public static Result run(List<String> command, Path workDir, Duration deadline, Duration grace, LongSupplier clock) {
        return run(command, workDir, deadline, grace, clock, () -> false);
    }

    /**
     * The same, also ending the process group as at the deadline as soon as {@code cancelled}
     * holds (it is asked every 50 ms): the work is no longer wanted.
     */
    public static Result run(List<String> command, Path workDir, Duration deadline, Duration grace, LongSupplier clock,
                             BooleanSupplier cancelled) {
        long t0 = clock.getAsLong();
        List<String> full = new ArrayList<>();
        SETSID.ifPresent(s -> full.add(s.toString()));
        full.addAll(command);
        ProcessBuilder pb = new ProcessBuilder(full).directory(workDir.toFile());
        Process p;
        try {
            p = pb.start();
        } catch (IOException e) {
            return new Result(-1, false, e.getMessage(), List.of(), List.of(), List.of(), Duration.ofNanos(clock.getAsLong() - t0));
        }
        RUNNING.add(p.toHandle());
        try {
            return supervise(p, deadline, grace, clock, t0, cancelled);
        } finally {
            RUNNING.remove(p.toHandle());
        }
    }

    private static Result supervise(Process p, Duration deadline, Duration grace, LongSupplier clock, long t0,
                                    BooleanSupplier cancelled) {
        List<String> out = new ArrayList<>();
        List<Duration> outAt = new ArrayList<>();
        Deque<String> err = new ArrayDeque<>();
        Thread outReader = drain(p.getInputStream(), line -> {
            synchronized (out) {
                out.add(line);
                outAt.add(Duration.ofNanos(clock.getAsLong() - t0));
            }
        }, "uavta-planner-stdout");
        Thread errReader = drain(p.getErrorStream(), line -> {
            synchronized (err) {
                err.addLast(line);
                while (err.size() > STDERR_TAIL) {
                    err.removeFirst();
                }
            }
        }, "uavta-planner-stderr");
        Map<Long, ProcessHandle> tree = new LinkedHashMap<>();
        long deadlineNanos = t0 + deadline.toNanos();
        boolean timedOut = false;
        try {
            while (true) {
                track(p.toHandle(), tree);
                long left = deadlineNanos - clock.getAsLong();
                if (left <= 0 || cancelled.getAsBoolean()) {
                    timedOut = p.isAlive();
                    break;
                }
                if (p.waitFor(Math.min(left, 50_000_000L), TimeUnit.NANOSECONDS)) {
                    break;
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            timedOut = true;
        }
        endTree(p.toHandle(), tree, grace);
        long joinUntil = System.nanoTime() + 500_000_000L;
        join(outReader, joinUntil);
        join(errReader, joinUntil);
        int status;
        try {
            status = p.waitFor();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            status = -1;
        }
        List<String> tail;
        synchronized (err) {
            tail = List.copyOf(err);
        }
        List<String> stdout;
        List<Duration> stdoutAt;
        synchronized (out) {
            stdout = List.copyOf(out);
            stdoutAt = List.copyOf(outAt);
        }
        return new Result(status, timedOut, null, stdout, stdoutAt, tail, Duration.ofNanos(clock.getAsLong() - t0));
    }

    private static void track(ProcessHandle root, Map<Long, ProcessHandle> tree) {
        tree.putIfAbsent(root.pid(), root);
        root.descendants().forEach(h -> tree.putIfAbsent(h.pid(), h));
    }

    /**
     * Ends the process, its process group (where it has one of its own) and every process of
     * its tree seen so far.
     */
    private static void endTree(ProcessHandle root, Map<Long, ProcessHandle> tree, Duration grace) {
        long group = root.pid();
        boolean ownGroup = SETSID.isPresent();
        BooleanSupplier anyLeft = () -> tree.values().stream().anyMatch(PlannerProcess::running)
                || ownGroup && groupRunning(group);
        track(root, tree);
        // a group with no running process cannot fork one: nothing to signal then
        if (!anyLeft.getAsBoolean()) {
            return;
        }
        if (ownGroup) {
            signalGroup(group, "TERM");
        }
        List<ProcessHandle> alive = tree.values().stream().filter(PlannerProcess::running).toList();
        LOG.debug("ending planner process tree {}", alive.stream().map(ProcessHandle::pid).toList());
        alive.forEach(ProcessHandle::destroy);
        waitWhile(anyLeft, grace, () -> track(root, tree));
        if (ownGroup) {
            signalGroup(group, "KILL");
        }
        tree.values().stream().filter(PlannerProcess::running).forEach(ProcessHandle::destroyForcibly);
        waitWhile(anyLeft, Duration.ofSeconds(1), () -> { });
    }

    /** Polls every 20 ms, doing {@code each} first, while {@code condition} holds and {@code limit} has not passed. */
    private static void waitWhile(BooleanSupplier condition, Duration limit, Runnable each) {
        long until = System.nanoTime() + limit.toNanos();
        while (System.nanoTime() < until && condition.getAsBoolean()) {
            each.run();
            try {
                Thread.sleep(20);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
        }
    }

    /**
     * Sends a signal to every process of a process group at once, through the shell's
     * {@code kill} (Java can signal single processes only). A group that no longer exists is
     * not an error.
     */
    private static void signalGroup(long group, String signal) {
        try {
            Process k = new ProcessBuilder("bash", "-c", "kill -s " + signal + " -- -" + group + " 2>/dev/null; exit 0")
                    .redirectErrorStream(true).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
            if (!k.waitFor(2, TimeUnit.SECONDS)) {
                k.destroyForcibly();
                LOG.warn("kill -s {} -- -{} did not return within 2 s", signal, group);
            }
        } catch (IOException e) {
            LOG.warn("cannot signal process group {}: {}", group, e.getMessage());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** Whether a process of the group still runs (not a zombie), from {@code /proc}; false where there is none. */
    private static boolean groupRunning(long group) {
        Path proc = Path.of("/proc");
        if (!Files.isDirectory(proc)) {
            return false;
        }
        try (Stream<Path> s = Files.list(proc)) {
            return s.filter(d -> d.getFileName().toString().chars().allMatch(Character::isDigit))
                    .anyMatch(d -> stat(d.resolve("stat")).filter(f -> !f[0].equals("Z") && f[2].equals(Long.toString(group))).isPresent());
        } catch (IOException | RuntimeException e) {
            return false;
        }
    }

    /**
     * Whether a process still runs: alive and not a zombie (an orphan killed here waits for
     * its new parent to reap it, which a container's init may do late).
     */
    static boolean running(ProcessHandle h) {
        if (!h.isAlive()) {
            return false;
        }
        return stat(Path.of("/proc", Long.toString(h.pid()), "stat")).map(f -> !f[0].equals("Z")).orElseGet(h::isAlive);
    }

    /**
     * The fields of a {@code /proc/PID/stat} after the command name (state, ppid, pgrp, ...),
     * or empty when it cannot be read (the process is gone, or there is no {@code /proc}).
     */
    private static Optional<String[]> stat(Path stat) {
        try {
            String s = Files.readString(stat);
            int close = s.lastIndexOf(')');
            String[] f = close < 0 || close + 2 >= s.length() ? new String[0] : s.substring(close + 2).split(" ", 4);
            return f.length >= 3 ? Optional.of(f) : Optional.empty();
        } catch (IOException | RuntimeException e) {
            return Optional.empty();
        }
    }

    private static Thread drain(InputStream in, Consumer<String> sink, String name) {
        Thread t = new Thread(() -> {
            try (BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8))) {
                String line;
                while ((line = r.readLine()) != null) {
                    sink.accept(line);
                }
            } catch (IOException e) {
                LOG.debug("stream {} closed: {}", name, e.getMessage());
            }
        }, name);
        t.setDaemon(true);
        t.start();
        return t;
    }

    /** Waits for a reader thread until {@code untilNanos} (both readers share one wait). */
    private static void join(Thread t, long untilNanos) {
        try {
            long left = untilNanos - System.nanoTime();
            if (left > 0) {
                t.join(Math.max(1, left / 1_000_000));
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
