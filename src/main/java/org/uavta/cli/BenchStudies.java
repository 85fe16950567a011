package org.uavta.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

import org.uavta.bench.AirspaceBench;
import org.uavta.bench.BenchInstance;
import org.uavta.bench.BoundsBench;
import org.uavta.bench.ConsoleLoadBench;
import org.uavta.bench.ExactSolver;
import org.uavta.bench.ReplanBench;
import org.uavta.bench.TurnsBench;
import org.uavta.planning.SolveLimits;
import org.uavta.json.LoadResult;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioEvent;
import org.uavta.scenario.ScenarioLoader;
import org.uavta.testkit.RandomOperations;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * The studies of {@code uavta bench} beside its planners' table, one subcommand each: drift,
 * replanning churn, proven bounds, the cost of turn-aware travel, the airspace matrices and the
 * console under load (docs/performance.md).
 */
final class BenchStudies {

    /** The drift target of turn-aware travel, seconds (over all completions of a run, as printed to 0.1 s). */
    static final double DRIFT_P90_S = 1;
    static final double DRIFT_MAX_S = 3;

    private BenchStudies() {
    }

    /** {@code --scenarios} and {@code --seed}, which every study reads. */
    static final class Inputs {
        @Option(names = "--scenarios", paramLabel = "DIR", defaultValue = "scenarios",
                description = "folder of the scenario files (default: ${DEFAULT-VALUE})")
        Path scenarios;

        @Option(names = "--seed", defaultValue = "1", description = "seed (default: ${DEFAULT-VALUE})")
        long seed;

        /** The JSON files of {@code --scenarios}, sorted; empty (said on {@code err}) when the folder cannot be listed. */
        java.util.Optional<List<Path>> files(PrintWriter err) {
            try (var s = java.nio.file.Files.list(scenarios)) {
                return java.util.Optional.of(s.filter(f -> f.toString().endsWith(".json")).sorted().toList());
            } catch (java.io.IOException e) {
                err.println(scenarios + ": cannot list the scenarios: " + e.getMessage());
                return java.util.Optional.empty();
            }
        }
    }

    /** {@code --iterations}: the studies that fly operations plan each replanning with an iteration budget. */
    static final class Iterations {
        @Option(names = "--iterations", paramLabel = "N", defaultValue = "3000",
                description = "iteration budget of each planning (default: ${DEFAULT-VALUE})")
        long iterations;

        /** Whether it is at least 1; says why not. */
        boolean valid(PrintWriter err) {
            if (iterations < 1) {
                err.println("--iterations: value " + iterations + " must be >= 1");
                return false;
            }
            return true;
        }
    }

    private static void machine(PrintWriter out, String more) {
        out.printf(Locale.ROOT, "machine: %d cores, Java %s%s%n", Runtime.getRuntime().availableProcessors(),
                System.getProperty("java.version"), more);
    }

    /** {@code uavta bench drift}. */
    @Command(name = "drift", mixinStandardHelpOptions = true, description = {"Fly every scenario of --scenarios in the bundled simulator",
            "(virtual time, --iterations per planning, --seed) with both travel models and print how far the flights drift from",
            "their plans: completion minus planned end, median, 90th percentile and maximum, over all completions and per UAV type.",
            "Exit 1 when the validator rejects a plan of a run."})
    static final class Drift implements Callable<Integer> {

        @Spec
        CommandSpec spec;

        @Mixin
        Inputs inputs;

        @Mixin
        Iterations budget;

        @Override
        public Integer call() throws java.io.IOException {
            PrintWriter out = spec.commandLine().getOut();
            PrintWriter err = spec.commandLine().getErr();
            if (!budget.valid(err)) {
                return Main.EXIT_BAD_INPUT;
            }
            java.util.Optional<List<Path>> listed = inputs.files(err);
            if (listed.isEmpty()) {
                return Main.EXIT_BAD_INPUT;
            }
            List<Path> files = listed.get();
            out.printf(Locale.ROOT, "drift: completion minus planned end, %d iterations per planning, seed %d, virtual time%n",
                    budget.iterations, inputs.seed);
            out.printf(Locale.ROOT, "| %-16s | %-10s | %-10s | %11s | %8s | %8s | %8s |%n", "scenario", "travel", "UAV type", "completions",
                    "median", "p90", "max");
            out.println("|------------------|------------|------------|-------------|----------|----------|----------|");
            int code = 0;
            // the target of turn-aware travel, over all UAV types of a run: p90 <= 1 s and max <= 3 s
            List<String> met = new java.util.ArrayList<>();
            List<String> missed = new java.util.ArrayList<>();
            for (Path f : files) {
                var loaded = ScenarioLoader.load(f);
                if (!(loaded instanceof LoadResult.Loaded<Scenario> l)) {
                    continue; // a UAV type file or another file that is not a scenario
                }
                for (org.uavta.planning.TravelModel travel : List.of(org.uavta.planning.TravelModel.STRAIGHT_LINE,
                        org.uavta.planning.TravelModel.TURN_AWARE)) {
                    org.uavta.testkit.RunResult r = org.uavta.testkit.ScenarioRuns.of(l.value()).seed(inputs.seed).iterations(budget.iterations)
                            .travel(travel).run();
                    try {
                        org.uavta.testkit.RunAssert.assertThat(r).everyPlanIsValid();
                    } catch (AssertionError e) {
                        err.println(f + " (" + travel + "): " + e.getMessage());
                        code = Main.EXIT_FAILED;
                    }
                    for (org.uavta.report.Drift d : r.summary().drift()) {
                        out.printf(Locale.ROOT, "| %-16s | %-10s | %-10s | %11d | %6.1f s | %6.1f s | %6.1f s |%n", l.value().name(), travel,
                                d.type(), d.completions(), d.medianS(), d.p90S(), d.maxS());
                        if (travel.turnAware() && d.type().equals(org.uavta.report.Drift.ALL)) {
                            (d.p90S() <= DRIFT_P90_S + 0.05 && d.maxS() <= DRIFT_MAX_S + 0.05 ? met : missed)
                                    .add(String.format(Locale.ROOT, "%s (%.1f / %.1f s)", l.value().name(), d.p90S(), d.maxS()));
                        }
                    }
                    out.flush();
                }
            }
            out.printf(Locale.ROOT, "turn-aware target p90 <= %.0f s and max <= %.0f s: met on %d of %d scenarios%s%n", DRIFT_P90_S,
                    DRIFT_MAX_S, met.size(), met.size() + missed.size(), missed.isEmpty() ? "" : "; missed: " + String.join(", ", missed));
            return code;
        }
    }

    /** {@code uavta bench replan}. */
    @Command(name = "replan", mixinStandardHelpOptions = true, description = {"Fly operations replanning from scratch, with warm start,",
            "and warm with stability weights, a price and a shift charge; print the churn (the share of the tasks two consecutive",
            "plans share that change vehicle) and its price in the thesis' metric. Exit 1 when a variant misses the target."})
    static final class Replan implements Callable<Integer> {

        @Spec
        CommandSpec spec;

        @Mixin
        Inputs inputs;

        @Mixin
        Iterations budget;

        @Option(names = "--operations", split = ",", paramLabel = "NAME", description = {"operation-16 (16 UAVs) and/or operation-50",
                "(operation-16 three times side by side and two more UAVs, from scratch, warm and warm with the two stability weights",
                "that came nearest the target) (default: operation-16, none when --random is given)"})
        List<String> operations;

        @Option(names = "--random", paramLabel = "N", defaultValue = "0", description = {"also N random operations (the property tests'",
                "generator, testkit.RandomOperations, seeds --seed .. --seed + N - 1: 2-20 UAVs, 1-10 missions of every kind), pooled",
                "in one table"})
        int random;

        @Option(names = "--seeds", paramLabel = "N", defaultValue = "1", description = {"fly each variant of operation-16 and -50 with",
                "seeds --seed .. --seed + N - 1 and pool the runs in its row (default: ${DEFAULT-VALUE}; each run's plans make its next",
                "problems, so runs differ)"})
        int seeds;

        @Override
        public Integer call() {
            PrintWriter out = spec.commandLine().getOut();
            PrintWriter err = spec.commandLine().getErr();
            if (!BenchCommand.atLeastOne("--seeds", seeds, err)) {
                return Main.EXIT_BAD_INPUT;
            }
            if (!budget.valid(err)) {
                return Main.EXIT_BAD_INPUT;
            }
            if (random < 0) {
                err.println("--random: a number of operations >= 0, got " + random);
                return Main.EXIT_BAD_INPUT;
            }
            List<String> which = operations != null ? operations : random > 0 ? List.of() : List.of("operation-16");
            for (String o : which) {
                if (!o.equals("operation-16") && !o.equals("operation-50")) {
                    err.println("--operations: '" + o + "' is not one of operation-16, operation-50");
                    return Main.EXIT_BAD_INPUT;
                }
            }
            Scenario op16 = null;
            if (!which.isEmpty()) {
                Path f = inputs.scenarios.resolve("operation-16.json");
                var l = ScenarioLoader.load(f);
                if (l instanceof LoadResult.Rejected<Scenario> rej) {
                    rej.problems().forEach(err::println);
                    return Main.EXIT_BAD_INPUT;
                }
                op16 = ((LoadResult.Loaded<Scenario>) l).value();
            }
            boolean met = true;
            if (random > 0) {
                List<Scenario> ops = new ArrayList<>();
                for (long k = inputs.seed; k < inputs.seed + random; k++) {
                    ops.add(RandomOperations.operation(new java.util.SplittableRandom(k), "random-" + k));
                }
                String sizes = ops.stream().map(o -> o.fleet().size() + "/" + o.events().stream()
                        .filter(e -> e instanceof ScenarioEvent.AddMission).count()).collect(java.util.stream.Collectors.joining(" "));
                met = ReplanBench.table(random + " random operations (UAVs/missions: " + sizes + ")", ops, ReplanBench.VARIANTS,
                        budget.iterations, inputs.seed, 1, out);
            }
            if (which.contains("operation-16")) {
                met &= ReplanBench.table(op16, ReplanBench.VARIANTS, budget.iterations, inputs.seed, seeds, out);
            }
            if (which.contains("operation-50")) {
                met &= ReplanBench.table(ReplanBench.operation50(op16), ReplanBench.LARGE, budget.iterations, inputs.seed, seeds, out);
            }
            return met ? 0 : Main.EXIT_FAILED;
        }
    }

    /** {@code uavta bench bounds}. */
    @Command(name = "bounds", mixinStandardHelpOptions = true, description = {"The proven lower bound of the thesis' metric on the grids",
            "and the thesis' scenarios (or --instances), the best known plan and the embedded planner's of this run (--budget,",
            "--seed), the exact solver's optimum or bound, the gap, and whether the best is proven optimal (docs/bounds.md)."})
    static final class Bounds implements Callable<Integer> {

        @Spec
        CommandSpec spec;

        @Option(names = "--instances", split = ",", paramLabel = "NAME", description = "instances (default: the thesis' and the grids)")
        List<String> instances;

        @Mixin
        Inputs inputs;

        @Option(names = "--budget", paramLabel = "TIME", defaultValue = "1s", converter = DurationConverter.class,
                description = "the embedded planner's wall-clock budget per instance (default: ${DEFAULT-VALUE})")
        Duration budget;

        @Option(names = "--exact-budget", paramLabel = "TIME", defaultValue = "10s", converter = DurationConverter.class,
                description = {"each exact solver's budget per instance (the route model, then CP-SAT, when built with the",
                        "profile peers; default: ${DEFAULT-VALUE})"})
        Duration exactBudget;

        @Option(names = "--threads", paramLabel = "N", defaultValue = "2",
                description = "parallel searches of the embedded planner (default: ${DEFAULT-VALUE})")
        int threads;

        @Override
        public Integer call() {
            PrintWriter out = spec.commandLine().getOut();
            PrintWriter err = spec.commandLine().getErr();
            if (!BenchCommand.atLeastOne("--threads", threads, err)) {
                return Main.EXIT_BAD_INPUT;
            }
            List<BenchInstance> which = BenchCommand.instances(inputs.scenarios, instances, BoundsBench.INSTANCES, err);
            if (which == null) {
                return Main.EXIT_BAD_INPUT;
            }
            machine(out, String.format(Locale.ROOT, "; embedded planner %d ms per instance, seed %d", budget.toMillis(), inputs.seed));
            List<ExactSolver> exact = ExactSolver.all();
            out.println(exact.isEmpty() ? "exact solvers: not built in (mvn -Ppeers package)"
                    : "exact solvers: " + exact.stream().map(ExactSolver::name).collect(java.util.stream.Collectors.joining(", "))
                    + " in turn, each up to " + exactBudget.toSeconds() + " s per instance, seeded with the embedded planner's plan");
            return BoundsBench.table(which, SolveLimits.wallClock(budget).withSeed(inputs.seed).withThreads(threads), exact, exactBudget, out)
                    ? 0 : Main.EXIT_FAILED;
        }
    }

    /** {@code uavta bench turns}. */
    @Command(name = "turns", mixinStandardHelpOptions = true, description = {"The embedded planner under straight and turn-aware travel",
            "on the grids and the generated instances (or --instances), same iterations, side by side; exit 1 when the turn-aware",
            "time to the final plan is above 1.3 x the straight one's."})
    static final class Turns implements Callable<Integer> {

        @Spec
        CommandSpec spec;

        @Option(names = "--instances", split = ",", paramLabel = "NAME", description = "instances (default: the grids and generated ones)")
        List<String> instances;

        @Mixin
        Inputs inputs;

        @Override
        public Integer call() {
            PrintWriter out = spec.commandLine().getOut();
            List<BenchInstance> which = BenchCommand.instances(inputs.scenarios, instances, TurnsBench.INSTANCES, spec.commandLine().getErr());
            if (which == null) {
                return Main.EXIT_BAD_INPUT;
            }
            machine(out, "");
            return TurnsBench.table(which, inputs.seed, out) ? 0 : Main.EXIT_FAILED;
        }
    }

    /** {@code uavta bench airspace}. */
    @Command(name = "airspace", mixinStandardHelpOptions = true, description = {"Build travel matrices around random no-fly zones",
            "(100-2000 points, 10-30 zones, --seed) and print their build times against the target (1000 points, 30 zones <= 1 s)."})
    static final class Airspace implements Callable<Integer> {

        @Spec
        CommandSpec spec;

        @Option(names = "--seed", defaultValue = "1", description = "seed (default: ${DEFAULT-VALUE})")
        long seed;

        @Override
        public Integer call() {
            return AirspaceBench.table(spec.commandLine().getOut(), seed) ? 0 : Main.EXIT_FAILED;
        }
    }

    /** {@code uavta bench console}. */
    @Command(name = "console", mixinStandardHelpOptions = true, description = {"The operator console under load (20 UAVs, 5 pages,",
            "60 s at 10x on 127.0.0.1); print how far its loops fell behind."})
    static final class Console implements Callable<Integer> {

        @Spec
        CommandSpec spec;

        @Override
        public Integer call() throws Exception {
            return ConsoleLoadBench.table(spec.commandLine().getOut()) ? 0 : Main.EXIT_FAILED;
        }
    }
}
