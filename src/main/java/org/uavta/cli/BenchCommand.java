package org.uavta.cli;

import java.io.PrintWriter;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;

import org.uavta.bench.Bench;
import org.uavta.bench.BenchInstance;
import org.uavta.bench.BenchInstances;
import org.uavta.bench.BenchRow;
import org.uavta.bench.Convergence;
import org.uavta.bench.PeerBackend;
import org.uavta.planning.PlanningBackend;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.backends.BackendChoice;
import org.uavta.planning.backends.Backends;
import org.uavta.planning.lns.NativeBackend;
import org.uavta.scenario.InvalidInputException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code uavta bench}: the benchmark table. */
@Command(name = "bench", mixinStandardHelpOptions = true,
        description = {"Solve named instances with every backend that can run here, side by side, and print a table:",
                "time to the first and to the final plan, the metric (makespan + move time), and its ratio to the best known",
                "(* marks a ratio to the best of this run where none is known). Every plan is checked by the validator;",
                "the exit code is 1 when it rejects one (marked INVALID in the table)."})
final class BenchCommand implements Callable<Integer> {

    @Spec
    picocli.CommandLine.Model.CommandSpec spec;

    @Option(names = "--instances", split = ",", paramLabel = "NAME",
            description = "instances to run (default: all but gen-3000-100): grid-25, grid-36, grid-49, grid-64, grid-81, mapping,"
                    + " patrol, replan, gen-200-10, gen-500-20, gen-500-20-zones, gen-1000-50, gen-3000-100")
    List<String> instances;

    @Option(names = "--budget", paramLabel = "TIME", defaultValue = "1s", converter = DurationConverter.class,
            description = "wall-clock budget per instance and backend (default: ${DEFAULT-VALUE})")
    Duration budget;

    @Option(names = "--backends", split = ",", paramLabel = "NAME", defaultValue = "native,lpg,optic,jsprit,ortools",
            description = "backends to compare: native, lpg and optic where installed, jsprit and ortools where built in"
                    + " (UAVTA_PEERS=1 ./uavta, or mvn -Ppeers package) (default: ${DEFAULT-VALUE})")
    List<String> backends;

    @Option(names = "--seed", defaultValue = "1", description = "seed (default: ${DEFAULT-VALUE})")
    long seed;

    @Option(names = "--scenarios", paramLabel = "DIR", defaultValue = "scenarios", description = "folder of the scenario files (default: ${DEFAULT-VALUE})")
    Path scenarios;

    @Option(names = "--seeds", paramLabel = "N", defaultValue = "1",
            description = "after the table, run every instance and backend for N seeds (seed, seed+1, ...) and print the spread"
                    + " of the metric and of the time to the final plan (default: ${DEFAULT-VALUE}: no spread table)")
    int seeds;

    @Option(names = "--threads", paramLabel = "N", defaultValue = "2",
            description = "parallel searches of the embedded planner (default: ${DEFAULT-VALUE})")
    int threads;

    @Option(names = "--convergence", description = {"also run the --convergence-on instance for a short and a long budget and compare: per seed,",
            "and with several seeds each short result against the mean of the long ones"})
    boolean convergence;

    @Option(names = "--convergence-on", paramLabel = "NAME", defaultValue = "gen-1000-50",
            description = {"with --convergence: gen-1000-50 (10 s against 60 s, target 2 %%; 70 s per seed) or gen-3000-100",
                    "(30 s against 120 s, target 3 %%; 150 s per seed) (default: ${DEFAULT-VALUE})"})
    String convergenceOn;

    @Option(names = "--convergence-seeds", paramLabel = "N", defaultValue = "1",
            description = "with --convergence: compare for the seeds seed, seed+1, ... seed+N-1 (default: ${DEFAULT-VALUE})")
    int convergenceSeeds;

    @Option(names = "--travel", split = ",", paramLabel = "MODEL", defaultValue = "straight",
            converter = PlannerOptions.TravelConverter.class,
            description = "travel models to plan every instance with, side by side: straight, turn-aware (default: ${DEFAULT-VALUE});"
                    + " rows of turn-aware instances are named NAME+turns; the PDDL planners are given only straight instances")
    List<org.uavta.planning.TravelModel> travel;

    @Option(names = "--drift", description = {"instead of the planners' table: fly every scenario of --scenarios in the bundled",
            "simulator (virtual time, --drift-iterations per planning, --seed) and print how far the flights drift from their",
            "plans: completion minus planned end, median, 90th percentile and maximum, over all completions and per UAV type"})
    boolean drift;

    @Option(names = "--replan", description = {"instead of the planners' table: fly scenarios/operation-16.json replanning",
            "from scratch, with warm start, and warm with stability weights, a price and a shift charge; print churn and its",
            "price in the thesis' metric"})
    boolean replan;

    @Option(names = "--replan-50", description = {"like --replan, on operation-50 (operation-16 three times side by side and two",
            "more UAVs: 50), from scratch, with warm start and warm with the two stability weights that came nearest the target"})
    boolean replanLarge;

    @Option(names = "--replan-random", paramLabel = "N", defaultValue = "0", description = {"like --replan, on N random operations",
            "(the property tests' generator, testkit.RandomOperations, seeds --seed .. --seed + N - 1: 2-20 UAVs, 1-10 missions of",
            "every kind), pooled in one table"})
    int replanRandom;

    @Option(names = "--replan-seeds", paramLabel = "N", defaultValue = "1",
            description = {"with --replan or --replan-50: fly each variant with seeds --seed .. --seed + N - 1 and pool the runs",
                "in its row (default: ${DEFAULT-VALUE}; each run's plans make its next problems, so runs differ)"})
    int replanSeeds;

    @Option(names = "--console", description = {"instead of the planners' table: the operator console under load (20 UAVs,",
            "5 pages, 60 s at 10x on 127.0.0.1); print how far its loops fell behind"})
    boolean console;

    @Option(names = "--bounds", description = {"instead of the planners' table: the proven lower bound of the thesis' metric on the",
            "grids and the thesis' scenarios (or --instances), the best known plan and the embedded planner's of this run",
            "(--budget, --seed), the gap and whether the best is proven optimal (docs/bounds.md)"})
    boolean bounds;

    @Option(names = "--exact-budget", paramLabel = "DURATION", defaultValue = "10s", converter = DurationConverter.class,
            description = {"with --bounds: the exact solver's budget per instance (CP-SAT, when built with the profile peers;",
                    "default: ${DEFAULT-VALUE})"})
    java.time.Duration exactBudget;

    @Option(names = "--airspace", description = {"instead of the planners' table: build travel matrices around random no-fly",
            "zones (100-2000 points, 10-30 zones, --seed) and print their build times against the target (1000 points, 30 zones <= 1 s)"})
    boolean airspace;

    @Option(names = "--turns", description = {"instead of the planners' table: the embedded planner under straight and turn-aware",
            "travel on the grids and the generated instances (or --instances), same iterations, side by side; exit 1 when the",
            "turn-aware time to the final plan is above 1.3 x the straight one's"})
    boolean turns;

    @Option(names = "--drift-iterations", paramLabel = "N", defaultValue = "3000",
            description = "with --drift or --replan: iteration budget of each planning (default: ${DEFAULT-VALUE})")
    long driftIterations;

    @Override
    public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        if (drift) {
            return driftTable(out, err);
        }
        if (airspace) {
            return org.uavta.bench.AirspaceBench.table(out, seed) ? 0 : Main.EXIT_FAILED;
        }
        if (console) {
            return org.uavta.bench.ConsoleLoadBench.table(out) ? 0 : Main.EXIT_FAILED;
        }
        if (replan || replanLarge || replanRandom != 0) {
            return replanTables(out, err);
        }
        if (turns) {
            List<BenchInstance> which = instances(org.uavta.bench.TurnsBench.INSTANCES, err);
            if (which == null) {
                return Main.EXIT_BAD_INPUT;
            }
            out.printf(Locale.ROOT, "machine: %d cores, Java %s%n", Runtime.getRuntime().availableProcessors(),
                    System.getProperty("java.version"));
            return org.uavta.bench.TurnsBench.table(which, seed, out) ? 0 : Main.EXIT_FAILED;
        }
        if (bounds) {
            List<BenchInstance> which = instances(org.uavta.bench.BoundsBench.INSTANCES, err);
            if (which == null) {
                return Main.EXIT_BAD_INPUT;
            }
            out.printf(Locale.ROOT, "machine: %d cores, Java %s; embedded planner %d ms per instance, seed %d%n",
                    Runtime.getRuntime().availableProcessors(), System.getProperty("java.version"), budget.toMillis(), seed);
            var exact = org.uavta.bench.ExactSolver.find();
            out.println(exact.map(e -> "exact solver: " + e.name() + ", " + exactBudget.toSeconds() + " s per instance, seeded with the"
                    + " embedded planner's plan").orElse("exact solver: not built in (mvn -Ppeers package)"));
            return org.uavta.bench.BoundsBench.table(which, SolveLimits.wallClock(budget).withSeed(seed).withThreads(threads), exact,
                    exactBudget, out) ? 0 : Main.EXIT_FAILED;
        }
        if (!atLeastOne("--convergence-seeds", convergenceSeeds, err) || !atLeastOne("--seeds", seeds, err)
                || !atLeastOne("--threads", threads, err)) {
            return Main.EXIT_BAD_INPUT;
        }
        if (!CONVERGENCE.containsKey(convergenceOn)) {
            err.println("--convergence-on: '" + convergenceOn + "' is not one of " + String.join(", ", new java.util.TreeSet<>(CONVERGENCE.keySet())));
            return Main.EXIT_BAD_INPUT;
        }
        List<BenchInstance> list = instances(BenchInstances.NAMES, err);
        if (list == null) {
            return Main.EXIT_BAD_INPUT;
        }
        List<PlanningBackend> bs = backends(out, err);
        if (bs == null) {
            return Main.EXIT_BAD_INPUT;
        }
        out.printf(Locale.ROOT, "machine: %d cores, Java %s, max heap %d MiB; budget %d ms per run, seed %d, %d native threads%n",
                Runtime.getRuntime().availableProcessors(), System.getProperty("java.version"),
                Runtime.getRuntime().maxMemory() >> 20, budget.toMillis(), seed, threads);
        SolveLimits limits = SolveLimits.wallClock(budget).withSeed(seed).withThreads(threads);
        list = withTravel(list);
        List<BenchRow> rows = Bench.run(list, bs, limits, out);
        if (seeds > 1) {
            out.printf(Locale.ROOT, "%nspread over seeds %d-%d (complete valid plans only):%n", seed, seed + seeds - 1);
            Bench.spread(list, bs, limits, seeds, out);
        }
        if (convergence) {
            convergenceRuns(limits, out);
        }
        long peak = 0;
        for (MemoryPoolMXBean p : ManagementFactory.getMemoryPoolMXBeans()) {
            if (p.getType() == MemoryType.HEAP && p.getPeakUsage() != null) {
                peak += p.getPeakUsage().getUsed();
            }
        }
        out.printf(Locale.ROOT, "peak heap use (sum of pool peaks): %d MiB%n", peak >> 20);
        out.flush();
        List<String> invalid = rows.stream().filter(r -> r.violations() > 0).map(r -> r.backend() + " on " + r.instance()).toList();
        if (!invalid.isEmpty()) {
            err.println("the validator rejected " + invalid.size() + " plan(s) of the table: " + String.join(", ", invalid)
                    + " (marked INVALID)");
            return Main.EXIT_FAILED;
        }
        return 0;
    }

    /** {@code --replan} and {@code --replan-large}: churn and price of the stability settings on operation-16 (and its 50-UAV form). */
    private Integer replanTables(PrintWriter out, PrintWriter err) {
        if (!atLeastOne("--replan-seeds", replanSeeds, err)) {
            return Main.EXIT_BAD_INPUT;
        }
        var l = org.uavta.scenario.ScenarioLoader.load(scenarios.resolve("operation-16.json"));
        if (l instanceof org.uavta.scenario.LoadResult.Rejected<org.uavta.scenario.Scenario> rej) {
            rej.problems().forEach(err::println);
            return Main.EXIT_BAD_INPUT;
        }
        org.uavta.scenario.Scenario op16 = ((org.uavta.scenario.LoadResult.Loaded<org.uavta.scenario.Scenario>) l).value();
        boolean met = true;
        if (replanRandom < 0) {
            err.println("--replan-random: a number of operations >= 0, got " + replanRandom);
            return Main.EXIT_BAD_INPUT;
        }
        if (replanRandom > 0) {
            List<org.uavta.scenario.Scenario> ops = new ArrayList<>();
            for (long k = seed; k < seed + replanRandom; k++) {
                ops.add(org.uavta.testkit.RandomOperations.operation(new java.util.SplittableRandom(k), "random-" + k));
            }
            String sizes = ops.stream().map(o -> o.fleet().size() + "/" + o.events().stream()
                    .filter(e -> e instanceof org.uavta.scenario.ScenarioEvent.AddMission).count()).collect(java.util.stream.Collectors.joining(" "));
            met = org.uavta.bench.ReplanBench.table(replanRandom + " random operations (UAVs/missions: " + sizes + ")", ops,
                    org.uavta.bench.ReplanBench.VARIANTS, driftIterations, seed, 1, out);
        }
        if (replan) {
            met &= org.uavta.bench.ReplanBench.table(op16, org.uavta.bench.ReplanBench.VARIANTS, driftIterations, seed, replanSeeds, out);
        }
        if (replanLarge) {
            met &= org.uavta.bench.ReplanBench.table(org.uavta.bench.ReplanBench.operation50(op16), org.uavta.bench.ReplanBench.LARGE,
                    driftIterations, seed, replanSeeds, out);
        }
        return met ? 0 : Main.EXIT_FAILED;
    }

    /** The backends {@code --backends} names that can run here (peers only when built in), or null after saying why one cannot be had. */
    private List<PlanningBackend> backends(PrintWriter out, PrintWriter err) {
        List<PlanningBackend> bs = new ArrayList<>();
        java.util.Map<String, PeerBackend> peers = new java.util.LinkedHashMap<>();
        for (var it = java.util.ServiceLoader.load(PeerBackend.class).iterator(); ; ) {
            try {
                if (!it.hasNext()) {
                    break;
                }
                PeerBackend pb = it.next();
                peers.put(pb.name(), pb);
            } catch (java.util.ServiceConfigurationError e) {
                // a peer named in META-INF/services whose classes are not in this build
                err.println("bench: a peer solver is listed but not built in: " + e.getMessage());
            }
        }
        for (String b : backends) {
            if (b.equals("jsprit") || b.equals("ortools") || peers.containsKey(b)) {
                if (peers.containsKey(b)) {
                    out.println("backend " + b + ": built in (profile peers)");
                    bs.add(peers.get(b));
                } else {
                    out.println("skipped " + b + ": not in this build (UAVTA_PEERS=1 ./uavta bench, or mvn -Ppeers package)");
                }
                continue;
            }
            BackendChoice c;
            try {
                c = BackendChoice.parse(b);
            } catch (IllegalArgumentException e) {
                err.println("--backends: " + e.getMessage());
                return null;
            }
            Backends.Selection sel = Backends.select(c, Backends.Paths.fromEnvironment());
            boolean runs = sel.installed();
            out.println((runs ? "backend " : "skipped ") + sel.how());
            if (runs) {
                bs.add(sel.backend());
            }
        }
        return bs;
    }

    /** {@code --convergence}: the embedded planner's first plan and its metric after the short and the long budget, per seed. */
    private void convergenceRuns(SolveLimits limits, PrintWriter out) throws Exception {
        ConvergenceTarget c = CONVERGENCE.get(convergenceOn);
        BenchInstance big = BenchInstances.load(scenarios, List.of(c.instance())).get(0);
        NativeBackend nb = new NativeBackend();
        double[] shortRuns = new double[convergenceSeeds];
        double[] longRuns = new double[convergenceSeeds];
        String shortLabel = c.shortBudget().toSeconds() + " s";
        String longLabel = c.longBudget().toSeconds() + " s";
        for (int i = 0; i < convergenceSeeds; i++) {
            long sd = seed + i;
            BenchRow first = measured(nb, big, limits.withSeed(sd));
            BenchRow shortRun = measured(nb, big, SolveLimits.wallClock(c.shortBudget()).withSeed(sd).withThreads(threads));
            BenchRow longRun = measured(nb, big, SolveLimits.wallClock(c.longBudget()).withSeed(sd).withThreads(threads));
            shortRuns[i] = shortRun.metric();
            longRuns[i] = longRun.metric();
            out.printf(Locale.ROOT, "convergence %s, seed %d: first plan after %.3f s; %.2f after %d ms, %.2f after %s "
                    + "(%d left out), %.2f after %s (%d left out): %s is %.2f %% above %s%n", big.name(), sd, first.firstPlanS(),
                    first.metric(), budget.toMillis(), shortRuns[i], shortLabel, shortRun.unassigned(), longRuns[i], longLabel,
                    longRun.unassigned(), shortLabel, Convergence.gapPercent(shortRuns[i], longRuns[i]), longLabel);
            out.flush();
        }
        if (convergenceSeeds > 1) {
            new Convergence(shortRuns, longRuns).summary(shortLabel, longLabel, c.targetPercent()).forEach(out::println);
        }
    }

    /** The target: after 10 s within this many per cent of what the same search reaches in 60 s. */
    static final double TARGET_GAP_PERCENT = 2.0;

    /** The instances --instances names (else {@code defaults}), or null after printing why they cannot be had. */
    private List<BenchInstance> instances(List<String> defaults, PrintWriter err) {
        try {
            return BenchInstances.load(scenarios, instances == null ? defaults : instances);
        } catch (InvalidInputException e) {
            e.problems().forEach(err::println);
            return null;
        } catch (IllegalArgumentException e) {
            err.println("--instances: " + e.getMessage());
            return null;
        }
    }

    /** Whether a count option is at least 1; prints the problem otherwise. */
    private static boolean atLeastOne(String option, int value, PrintWriter err) {
        if (value < 1) {
            err.println(option + ": must be at least 1, got " + value);
            return false;
        }
        return true;
    }

    /** The instances once per travel model of {@link #travel}; turn-aware copies have no best known. */
    private List<BenchInstance> withTravel(List<BenchInstance> list) {
        List<BenchInstance> out = new ArrayList<>();
        for (BenchInstance in : list) {
            for (org.uavta.planning.TravelModel t : travel) {
                out.add(t.turnAware() ? new BenchInstance(in.name() + "+turns", in.problem().toBuilder()
                        .travel(t.avoiding(in.problem().travel().airspace())).build(),
                        java.util.OptionalDouble.empty()) : in);
            }
        }
        return out;
    }

    /** The drift target of turn-aware travel, seconds (over all completions of a run, as printed to 0.1 s). */
    static final double DRIFT_P90_S = 1;
    static final double DRIFT_MAX_S = 3;

    /** The drift table of every scenario file in {@link #scenarios}; exit 1 when a plan of a run is invalid. */
    private int driftTable(PrintWriter out, PrintWriter err) throws java.io.IOException {
        if (driftIterations < 1) {
            err.println("--drift-iterations: value " + driftIterations + " must be >= 1");
            return Main.EXIT_BAD_INPUT;
        }
        List<Path> files;
        try (var s = java.nio.file.Files.list(scenarios)) {
            files = s.filter(f -> f.toString().endsWith(".json")).sorted().toList();
        } catch (java.io.IOException e) {
            err.println(scenarios + ": cannot list the scenarios: " + e.getMessage());
            return Main.EXIT_BAD_INPUT;
        }
        out.printf(Locale.ROOT, "drift: completion minus planned end, %d iterations per planning, seed %d, virtual time%n",
                driftIterations, seed);
        out.printf(Locale.ROOT, "| %-16s | %-10s | %-10s | %11s | %8s | %8s | %8s |%n", "scenario", "travel", "UAV type", "completions",
                "median", "p90", "max");
        out.println("|------------------|------------|------------|-------------|----------|----------|----------|");
        int code = 0;
        // the target of turn-aware travel, over all UAV types of a run: p90 <= 1 s and max <= 3 s
        List<String> met = new java.util.ArrayList<>();
        List<String> missed = new java.util.ArrayList<>();
        for (Path f : files) {
            var loaded = org.uavta.scenario.ScenarioLoader.load(f);
            if (!(loaded instanceof org.uavta.scenario.LoadResult.Loaded<org.uavta.scenario.Scenario> l)) {
                continue; // a UAV type file or another file that is not a scenario
            }
            for (org.uavta.planning.TravelModel travel : List.of(org.uavta.planning.TravelModel.STRAIGHT_LINE,
                    org.uavta.planning.TravelModel.TURN_AWARE)) {
                org.uavta.testkit.RunResult r = org.uavta.testkit.ScenarioRuns.of(l.value()).seed(seed).iterations(driftIterations)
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

    /** Metric of the embedded planner's plan for the instance under these limits, checked by the validator. */
    private static BenchRow measured(NativeBackend nb, BenchInstance big, SolveLimits limits) {
        BenchRow r = Bench.measure(big, nb, limits);
        if (Double.isNaN(r.metric()) || r.violations() > 0) {
            throw new IllegalStateException("the embedded planner gave no valid plan for " + big.name() + ": " + r);
        }
        return r;
    }

    /** A convergence criterion: after the short budget within {@code targetPercent} of the long budget's result. */
    record ConvergenceTarget(String instance, Duration shortBudget, Duration longBudget, double targetPercent) {
    }

    /** The issues' criteria, by instance. */
    static final Map<String, ConvergenceTarget> CONVERGENCE = Map.of(
            "gen-1000-50", new ConvergenceTarget("gen-1000-50", Duration.ofSeconds(10), Duration.ofSeconds(60), TARGET_GAP_PERCENT),
            "gen-3000-100", new ConvergenceTarget("gen-3000-100", Duration.ofSeconds(30), Duration.ofSeconds(120), 3.0));
}
