package org.uavta.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

import org.uavta.json.LoadResult;
import org.uavta.model.Wind;
import org.uavta.record.TaskOutcome;
import org.uavta.report.Drift;
import org.uavta.report.RunSummary;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioLoader;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code uavta bench wind}: every scenario flown in still air and in a steady wind from the
 * four quarters, under the command line's defaults (turn-aware travel); the drift of each and
 * what the wind costs (tasks done, when the last was done) against still air.
 */
@Command(name = "wind", mixinStandardHelpOptions = true, description = {"Fly every scenario of --scenarios in the bundled simulator",
        "in still air and in a steady wind of --share of its slowest fixed-wing's v_opt (its slowest UAV's if it has none) from",
        "north, east, south and west, and print the drift (completion minus planned end) and what the wind costs: the",
        "metric of the first plan and when the last task was done, against still air.",
        "Exit 1 when the validator rejects a plan of a run."})
final class WindStudy implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Mixin
    BenchStudies.Inputs inputs;

    @Mixin
    BenchStudies.Iterations budget;

    @Option(names = "--share", defaultValue = "0.3", paramLabel = "F",
            description = "wind speed as a share of the slowest fixed-wing's v_opt, 0 to 0.9 (default: ${DEFAULT-VALUE})")
    double share;

    @Option(names = "--gust", defaultValue = "0", paramLabel = "M/S",
            description = "standard deviation of the gusts, m/s, 0 to 25 (default: ${DEFAULT-VALUE})")
    double gust;

    /** The directions the wind comes from, degrees. */
    static final List<Double> QUARTERS = List.of(0.0, 90.0, 180.0, 270.0);

    @Override
    public Integer call() throws java.io.IOException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        if (!budget.valid(err)) {
            return Main.EXIT_BAD_INPUT;
        }
        if (!(share >= 0 && share <= 0.9)) {
            err.println("--share: value " + share + " must be in [0, 0.9]");
            return Main.EXIT_BAD_INPUT;
        }
        if (!(gust >= 0 && gust <= 25)) {
            err.println("--gust: value " + gust + " must be in [0, 25] m/s");
            return Main.EXIT_BAD_INPUT;
        }
        java.util.Optional<List<Path>> listed = inputs.files(err);
        if (listed.isEmpty()) {
            return Main.EXIT_BAD_INPUT;
        }
        List<Path> files = listed.get();
        out.printf(Locale.ROOT, "wind: %.0f %% of the slowest fixed-wing's v_opt, gusts %.1f m/s, turn-aware travel, %d iterations per"
                + " planning, seed %d, virtual time%n", share * 100, gust, budget.iterations, inputs.seed);
        out.printf(Locale.ROOT, "| %-16s | %-20s | %6s | %6s | %6s | %8s | %8s | %9s | %8s | %-6s |%n", "scenario", "wind", "done", "p90",
                "max", "plan 1", "vs still", "last done", "vs still", "target");
        out.println("|------------------|----------------------|--------|--------|--------|----------|----------|-----------|----------|--------|");
        int code = 0;
        List<String> missed = new ArrayList<>();
        int rows = 0;
        for (Path f : files) {
            if (!(ScenarioLoader.load(f) instanceof LoadResult.Loaded<Scenario> l)) {
                continue; // a UAV type file or another file that is not a scenario
            }
            Scenario sc = l.value();
            double speed = share * slowest(sc);
            Row still = null;
            for (Wind w : winds(speed)) {
                RunResult r = ScenarioRuns.of(sc).wind(w).seed(inputs.seed).iterations(budget.iterations).run();
                try {
                    RunAssert.assertThat(r).everyPlanIsValid();
                } catch (AssertionError e) {
                    err.println(f + " (" + w + "): " + e.getMessage());
                    code = Main.EXIT_FAILED;
                }
                Row row = Row.of(r.summary());
                still = still == null ? row : still;
                // a run with no completion has no drift to judge (every task left out: e.g. a track no UAV can follow in this wind)
                boolean judged = row.done > 0;
                boolean met = row.p90 <= BenchStudies.DRIFT_P90_S + 0.05 && row.max <= BenchStudies.DRIFT_MAX_S + 0.05;
                if (!w.isCalm() && judged) {
                    rows++;
                    if (!met) {
                        missed.add(String.format(Locale.ROOT, "%s %s (%.1f / %.1f s)", sc.name(), w, row.p90, row.max));
                    }
                }
                out.printf(Locale.ROOT, "| %-16s | %-20s | %6d | %4.1f s | %4.1f s | %8.2f | %+6.1f %% | %7.0f s | %+6.1f %% | %-6s |%n",
                        sc.name(), w, row.done, row.p90, row.max, row.firstMetric, change(row.firstMetric, still.firstMetric),
                        row.lastDone, change(row.lastDone, still.lastDone), !judged ? "-" : met ? "met" : "missed");
                out.flush();
            }
        }
        out.printf(Locale.ROOT, "drift target p90 <= %.0f s and max <= %.0f s in wind: met on %d of %d runs with a completion%s%n",
                BenchStudies.DRIFT_P90_S, BenchStudies.DRIFT_MAX_S, rows - missed.size(), rows,
                missed.isEmpty() ? "" : "; missed: " + String.join(", ", missed));
        return code;
    }

    /** The change from {@code still} to {@code windy}, per cent. */
    private static double change(double windy, double still) {
        return 100 * (windy / Math.max(1e-9, still) - 1);
    }

    /** Still air, then {@code speed} m/s from each quarter (with the gusts asked for). */
    private List<Wind> winds(double speed) {
        List<Wind> out = new ArrayList<>(List.of(new Wind(0, 0, gust)));
        QUARTERS.forEach(d -> out.add(new Wind(speed, d, gust)));
        return out;
    }

    /** The slowest fixed-wing's v_opt; the slowest vehicle's without one. */
    static double slowest(Scenario s) {
        return s.slowestFixedWingSpeed().orElse(s.fleet().stream().mapToDouble(e -> e.vehicle().vOpt()).min().orElse(0));
    }

    /**
     * What one run did: tasks done, the drift over all its completions, the thesis' metric of its
     * first applied plan, when its last task was done (s).
     */
    private record Row(int done, double p90, double max, double firstMetric, double lastDone) {
        static Row of(RunSummary s) {
            Drift all = s.drift().stream().filter(d -> d.type().equals(Drift.ALL)).findFirst().orElse(null);
            List<RunSummary.TaskLine> done = s.tasks().stream()
                    .filter(t -> t.outcome() == TaskOutcome.DONE || t.outcome() == TaskOutcome.DONE_LATE).toList();
            double first = s.replannings().stream().filter(RunSummary.ReplanningLine::applied).findFirst()
                    .map(r -> r.variant().equals("interrupting") ? r.costInterrupting() : r.costNonInterrupting()).orElse(Double.NaN);
            return new Row(done.size(), all == null ? 0 : all.p90S(), all == null ? 0 : all.maxS(), first,
                    done.stream().mapToLong(RunSummary.TaskLine::atMs).max().orElse(0) / 1000.0);
        }
    }
}
