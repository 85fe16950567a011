package org.uavta.testkit;

import java.nio.file.Path;
import java.time.Duration;
import java.util.Objects;
import java.util.Optional;

import org.uavta.control.ControllerConfig;
import org.uavta.record.Journal;
import org.uavta.model.AbsoluteTime;
import org.uavta.planning.Objective;
import org.uavta.planning.PlanningBackend;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TravelModel;
import org.uavta.planning.lns.NativeBackend;
import org.uavta.json.InvalidInputException;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioLoader;
import org.uavta.operation.ScenarioPlayer;
import org.uavta.sim.FlightSimulator;

/**
 * Runs a scenario in the bundled simulator for a test: virtual time, the embedded planner
 * with an iteration budget and a seed (so the run repeats exactly), t_rep of 15 s, and
 * otherwise the settings {@code uavta run} uses by default (the embedded planner's
 * {@link org.uavta.planning.lns.NativeOptions#DEFAULT} with its warm start, turn-aware travel,
 * the commitment of {@link ControllerConfig#COMMIT_S}), unless told otherwise;
 * {@code travel(STRAIGHT_LINE)} gives the thesis' straight lines and
 * {@link #commandLineLimits()} the command line's own limits instead of the iteration budget.
 */
public final class ScenarioRuns {

    /** The travel model of a run unless told otherwise: the command line's default. */
    public static final TravelModel DEFAULT_TRAVEL = TravelModel.TURN_AWARE;

    private Scenario scenario;
    private long seed = 1;
    private long iterations = 1500;
    private Duration budget = Duration.ofMinutes(10);
    private double tRep = 15;
    private Objective objective = Objective.THESIS;
    private TravelModel travel = DEFAULT_TRAVEL;
    private PlanningBackend backend = new NativeBackend();
    private Optional<AbsoluteTime> until = Optional.empty();
    private double commitSeconds = ControllerConfig.COMMIT_S;
    private boolean commandLineLimits;

    private ScenarioRuns(Scenario s) {
        this.scenario = Objects.requireNonNull(s, "scenario");
    }

    /**
     * A run of a scenario file.
     *
     * @throws IllegalArgumentException listing the file's problems if it does not load
     */
    public static ScenarioRuns of(Path scenarioFile) {
        try {
            return new ScenarioRuns(ScenarioLoader.load(scenarioFile).orElseThrow());
        } catch (InvalidInputException e) {
            throw new IllegalArgumentException(e.getMessage(), e);
        }
    }

    /** A run of a scenario value. */
    public static ScenarioRuns of(Scenario s) {
        return new ScenarioRuns(s);
    }

    private org.uavta.planning.Stability stability = org.uavta.planning.Stability.NONE;

    /** Flies the scenario with {@code w} blowing throughout in place of its own wind ({@link Scenario#withWind}). */
    public ScenarioRuns wind(org.uavta.model.Wind w) {
        this.scenario = scenario.withWind(w);
        return this;
    }

    /** The seed of the planner and the controller (default 1). */
    public ScenarioRuns seed(long s) {
        this.seed = s;
        return this;
    }

    /** The planner's iteration budget per planning (default 1500). */
    public ScenarioRuns iterations(long n) {
        if (n < 0) {
            throw new IllegalArgumentException("iterations (" + n + ") must be >= 0");
        }
        this.iterations = n;
        return this;
    }

    /**
     * Each planning under the limits {@code uavta run} uses by default
     * ({@link SolveLimits#commandLine()}, with this run's seed) instead of the iteration budget:
     * what a user gets. The search then follows the wall clock, so the run need not repeat.
     */
    public ScenarioRuns commandLineLimits() {
        this.commandLineLimits = true;
        return this;
    }

    /**
     * The wall-clock cap of each planning (default 10 minutes: the iteration budget decides);
     * for backends without iterations, such as a PDDL planner.
     */
    public ScenarioRuns budget(Duration d) {
        this.budget = Objects.requireNonNull(d, "budget");
        return this;
    }

    /** t_rep in seconds (default 15, as in the thesis). */
    public ScenarioRuns tRep(double seconds) {
        this.tRep = seconds;
        return this;
    }

    /** The objective (default the thesis' metric). */
    public ScenarioRuns objective(Objective o) {
        this.objective = Objects.requireNonNull(o, "objective");
        return this;
    }

    /** The travel model (default {@link #DEFAULT_TRAVEL}, turn-aware; {@link TravelModel#STRAIGHT_LINE} for the thesis'). */
    public ScenarioRuns travel(TravelModel t) {
        this.travel = Objects.requireNonNull(t, "travel");
        return this;
    }

    /** Another planning backend (default the embedded planner). */
    public ScenarioRuns backend(PlanningBackend b) {
        this.backend = Objects.requireNonNull(b, "backend");
        return this;
    }

    /** A charge per task moved, within a horizon, for every replanning after the first (default none). */
    public ScenarioRuns stability(double weight, double horizonSeconds) {
        return stability(org.uavta.planning.Stability.moves(weight, horizonSeconds));
    }

    /** What every replanning after the first does to keep the plan being flown (default nothing; see {@link ControllerConfig#stability()}). */
    public ScenarioRuns stability(org.uavta.planning.Stability s) {
        this.stability = Objects.requireNonNull(s, "stability");
        return this;
    }

    /** How long past its first promise a task without a deadline may end ({@code +inf}: no promises; default {@link ControllerConfig#COMMIT_S}). */
    public ScenarioRuns commit(double seconds) {
        this.commitSeconds = seconds;
        return this;
    }

    /** Stop at this simulated time (default the scenario's endAt). */
    public ScenarioRuns until(Duration d) {
        this.until = Optional.of(AbsoluteTime.ofMillis(d.toMillis()));
        return this;
    }

    /** The player's options of this run. */
    public ScenarioPlayer.Options options() {
        SolveLimits limits = commandLineLimits ? SolveLimits.commandLine().withSeed(seed)
                : SolveLimits.wallClock(budget).withIterations(iterations).withSeed(seed).withThreads(1);
        ControllerConfig cc = ControllerConfig.builder().tRep(tRep).limits(limits).objective(objective).travel(travel).seed(seed)
                .stability(stability).commit(commitSeconds).build();
        return new ScenarioPlayer.Options(backend, cc, FlightSimulator.Config.DEFAULT, until, false, 1000, ScenarioPlayer.Progress.NONE);
    }

    /** Plays the scenario. */
    public RunResult run() {
        return new RunResult(scenario, ScenarioPlayer.play(scenario, options()));
    }

    /**
     * Plays the scenario with an operation journal, stops it at {@code crash} as a crash would
     * (nothing more is written), and resumes it from the journal alone: the result is the
     * resumed run's, which reports the whole operation.
     *
     * @throws java.io.UncheckedIOException if the journal cannot be written or read
     * @throws AssertionError               if the journal cannot be resumed
     */
    public RunResult runWithRestartAt(Duration crash) {
        ScenarioPlayer.Options o = options();
        try {
            java.nio.file.Path j = java.nio.file.Files.createTempFile("uavta-journal-", ".jsonl");
            try {
                ScenarioPlayer.Options first = new ScenarioPlayer.Options(o.backend(), o.controller(), o.simulator(),
                        Optional.of(AbsoluteTime.ofMillis(crash.toMillis())), false, o.sampleMillis(), o.progress());
                try (Journal w = Journal.open(j, 1000, System::nanoTime)) {
                    ScenarioPlayer.play(scenario, first, w);
                }
                Journal.Read read = Journal.read(j);
                try {
                    return new RunResult(scenario, ScenarioPlayer.resume(scenario, o, read, null));
                } catch (InvalidInputException e) {
                    throw new AssertionError("the journal of " + scenario.name() + " stopped at " + crash + " cannot be resumed: "
                            + e.getMessage(), e);
                }
            } finally {
                java.nio.file.Files.deleteIfExists(j);
            }
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }
}
