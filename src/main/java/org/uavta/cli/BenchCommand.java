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
import org.uavta.json.InvalidInputException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code uavta bench}: the benchmark table. */
@Command(name = "bench", mixinStandardHelpOptions = true,
        subcommands = {BenchStudies.Drift.class, BenchStudies.Replan.class, BenchStudies.Bounds.class, BenchStudies.Turns.class,
                BenchStudies.Airspace.class, BenchStudies.Console.class, WindStudy.class},
        description = {"Solve named instances with every backend that can run here, side by side, and print a table:",
                "time to the first and to the final plan, the metric (makespan + move time), and its ratio to the best known",
                "(* marks a ratio to the best of this run where none is known). Every plan is checked by the validator;",
                "the exit code is 1 when it rejects one (marked INVALID in the table).",
                "The studies (drift, replan, bounds, turns, airspace, console, wind) are subcommands: uavta bench drift --help."})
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


    @Override
    public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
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
        return instances(scenarios, instances, defaults, err);
    }

    /** The instances {@code names} names (null: {@code defaults}) of the folder {@code scenarios}, or null after printing why they cannot be had. */
    static List<BenchInstance> instances(Path scenarios, List<String> names, List<String> defaults, PrintWriter err) {
        try {
            return BenchInstances.load(scenarios, names == null ? defaults : names);
        } catch (InvalidInputException e) {
            e.problems().forEach(err::println);
            return null;
        } catch (IllegalArgumentException e) {
            err.println("--instances: " + e.getMessage());
            return null;
        }
    }

    /** Whether a count option is at least 1; prints the problem otherwise. */
    static boolean atLeastOne(String option, int value, PrintWriter err) {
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
