package org.uavta.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.time.Duration;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.Locale;
import java.util.Optional;

import org.uavta.control.ControllerConfig;
import org.uavta.record.RunRecord;
import org.uavta.model.AbsoluteTime;
import org.uavta.planning.backends.Backends;
import org.uavta.report.folder.ReportWriter;
import org.uavta.report.RunSummary;
import org.uavta.operation.Restoration;
import org.uavta.scenario.Scenario;
import org.uavta.operation.ScenarioPlayer;
import org.uavta.sim.FlightSimulator;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code uavta run SCENARIO}: simulate a scenario to its end and write the reports. */
@Command(name = "run", mixinStandardHelpOptions = true,
        description = {"Simulate a scenario in the bundled 2D flight simulator to its end, replanning as missions come and go;",
                "print a summary and write the reports (map, timeline, plans, events, summary, GeoJSON, HTML).",
                "Exit 0 when every mission met its goal, 1 when one failed or a planning found no plan, 2 on bad input."})
final class RunCommand extends ScenarioCommand {

    @Mixin
    PlannerOptionsMixin options;

    @Mixin
    TRepOption tRep;

    @Mixin
    CommitOption commit;

    @Option(names = "--until", paramLabel = "TIME", converter = DurationConverter.class,
            description = "stop the simulation at this simulated time, e.g. 300s (default: the scenario's endAt)")
    Duration until;

    @Option(names = "--realtime", description = "pace the simulation to the wall clock (a late plan then starts from where the UAV is)")
    boolean realtime;

    @Option(names = "--out", paramLabel = "DIR", description = "folder for the reports (default: runs/<scenario>-<time>/)")
    Path out;

    @Option(names = "--no-reports", description = "do not write the reports")
    boolean noReports;

    @Option(names = "--speed", paramLabel = "N", description = "with --realtime: N simulated seconds per wall-clock second (default: 1)")
    double speed = 1;

    @Mixin
    StabilityOptions stability;

    @Mixin
    JournalArgs journaling;

    @Mixin
    SimulatorOptions simulator;

    @Override
    public Integer call() throws IOException {
        PrintWriter o = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        // every option first: a refused command writes nothing (no report folder, no journal)
        if (!speedValid(err) || !simulator.valid(err)) {
            return Main.EXIT_BAD_INPUT;
        }
        double commitSeconds = commit.seconds(err);
        if (Double.isNaN(commitSeconds) || !stability.valid(err)) {
            return Main.EXIT_BAD_INPUT;
        }
        PlannerOptions po = options.options;
        Backends.Selection sel = po.backend(spec.commandLine());
        Optional<JournalArgs.Start> start = journaling.start(this, tRep, o, err);
        if (start.isEmpty()) {
            return Main.EXIT_BAD_INPUT;
        }
        Scenario s = start.get().scenario();
        Restoration restoration = start.get().restoration();
        Path dir = out != null ? out : Path.of("runs", s.name() + "-"
                + LocalDateTime.now().format(DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss")));
        // JSBSim before the report folder is touched: a refusal removes no earlier run's reports
        org.uavta.sim.FixedWingDynamics dynamics;
        try {
            dynamics = simulator.dynamics(s, o);
        } catch (SimulatorOptions.Refused e) {
            err.println(e.getMessage());
            return Main.EXIT_BAD_INPUT;
        }
        if (!noReports && !reportsCanGo(dir, o, err)) {
            SimulatorOptions.close(dynamics);
            return Main.EXIT_BAD_INPUT;
        }
        o.println("planner: " + sel.how());
        double tRepSeconds = realtime ? tRep.paced(po.limits().wallClock(), speed, o) : tRep.seconds;
        ControllerConfig cc = ControllerConfig.builder().tRep(tRepSeconds).limits(po.limits()).objective(po.objective()).travel(po.travel)
                .waitForPlans(!realtime).seed(po.seed).commit(commitSeconds).stability(stability.stability()).build();
        // a live progress line only on a terminal this process writes to; plain lines otherwise
        boolean terminal = System.console() != null && System.getenv("CI") == null && Main.usesSystemOut(spec.commandLine());
        ScenarioPlayer.Progress progress = progress(o, terminal);
        ScenarioPlayer.Options opts = new ScenarioPlayer.Options(sel.backend(), cc, FlightSimulator.Config.DEFAULT,
                Optional.ofNullable(until).map(d -> AbsoluteTime.ofMillis(d.toMillis())), realtime, 1000, progress, speed);
        RunRecord record;
        org.uavta.record.Journal journal = null;
        try {
            journal = journaling.open();
            opts = opts.withDynamics(dynamics);
            record = restoration == null ? ScenarioPlayer.play(s, opts, journal) : ScenarioPlayer.resume(restoration, opts, start.get().read(), journal);
        } catch (IOException e) {
            err.println(e instanceof org.uavta.record.Journal.InUseException ? e.getMessage()
                    : journaling.path() + ": cannot write the journal: " + e.getMessage());
            return Main.EXIT_BAD_INPUT;
        } finally {
            if (journal != null) {
                journal.close();
            }
            SimulatorOptions.close(dynamics);
        }
        if (terminal) {
            o.println();
        }
        RunSummary summary = RunSummary.of(s, record);
        Summaries.print(o, summary);
        if (!noReports) {
            try {
                ReportWriter.write(dir, s, record, summary);
                o.println("reports: " + dir.resolve("report.html"));
            } catch (IOException e) {
                err.println(dir + ": cannot write the reports: " + e.getMessage());
                return Main.EXIT_BAD_INPUT;
            }
        }
        o.flush();
        return summary.allOk() ? 0 : Main.EXIT_FAILED;
    }

    /** Whether {@code --speed} is in range and has {@code --realtime}; says why not. */
    private boolean speedValid(PrintWriter err) {
        if (!(speed > 0) || !Double.isFinite(speed) || speed > 1000) {
            err.println("--speed: value " + speed + " out of range: must be in (0, 1000]");
            return false;
        }
        if (speed != 1 && !realtime) {
            err.println("--speed: value " + speed + " needs --realtime (a virtual-time run goes as fast as it can)");
            return false;
        }
        return true;
    }

    /** Before flying: whether the folder can take the reports (an earlier run's are removed); a folder that cannot is bad input. */
    private static boolean reportsCanGo(Path dir, PrintWriter o, PrintWriter err) {
        try {
            int removed = ReportWriter.prepare(dir);
            if (removed > 0) {
                o.println("reports: removed the " + removed + " files of an earlier run from " + dir);
            }
            return true;
        } catch (IOException e) {
            err.println(dir + ": cannot write the reports there: " + e.getMessage());
            return false;
        }
    }

    /** The progress line: live on a terminal, else a plain line every 30 s of the operation. */
    private static ScenarioPlayer.Progress progress(PrintWriter o, boolean terminal) {
        long[] lastLine = {-30_000};
        return (now, done, total, replannings) -> {
            String line = String.format(Locale.ROOT, "t = %7.1f s   tasks %d / %d   replannings %d", now.millis() / 1000.0, done, total, replannings);
            if (terminal) {
                o.print("\r" + line);
                o.flush();
            } else if (now.millis() - lastLine[0] >= 30_000) {
                lastLine[0] = now.millis();
                o.println(line);
                o.flush();
            }
        };
    }

}
