package org.uavta.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import org.uavta.planning.Objective;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TravelModel;
import org.uavta.planning.backends.BackendChoice;
import org.uavta.planning.backends.Backends;
import org.uavta.json.Json;
import org.uavta.json.LoadResult;
import picocli.CommandLine;
import picocli.CommandLine.Option;

/** The options every planning command shares. */
final class PlannerOptions {

    /** The configuration file read when {@code --config} is not given and it exists. */
    static final Path DEFAULT_CONFIG = Path.of("config", "planners.json");

    @Option(names = "--planner", paramLabel = "NAME", defaultValue = "auto", converter = PlannerConverter.class,
            completionCandidates = PlannerNames.class,
            description = "${COMPLETION-CANDIDATES} (default: auto: OPTIC if one is configured or on the PATH, else the embedded planner)")
    BackendChoice planner;

    @Option(names = "--budget", paramLabel = "TIME", defaultValue = SolveLimits.DEFAULT_BUDGET_S + "s", converter = DurationConverter.class,
            description = "wall-clock budget of each planning, e.g. 500ms, 15s (default: ${DEFAULT-VALUE})")
    Duration budget;

    @Option(names = "--seed", paramLabel = "N", defaultValue = "1", description = "seed of the search (default: ${DEFAULT-VALUE})")
    long seed;

    @Option(names = "--iterations", paramLabel = "N",
            description = "iteration budget of the embedded planner per search thread (default: none); with it, runs repeat exactly")
    Long iterations;

    @Option(names = "--stall", paramLabel = "N", defaultValue = "" + SolveLimits.DEFAULT_STALL,
            description = "the embedded planner stops after N iterations without improvement (default: ${DEFAULT-VALUE})")
    long stall;

    @Option(names = "--threads", paramLabel = "N", defaultValue = "" + SolveLimits.DEFAULT_THREADS,
            description = "independent search threads of the embedded planner (default: ${DEFAULT-VALUE})")
    int threads;

    @Option(names = "--objective", paramLabel = "NAME", defaultValue = "makespan+move-time", converter = ObjectiveConverter.class,
            completionCandidates = ObjectiveNames.class,
            description = "${COMPLETION-CANDIDATES}: the thesis' metric, or the sum of priority x completion time"
                    + " (default: makespan+move-time)")
    Objective objective;

    /** The travel model of every command that plans or writes problems when {@code --travel} is not given. */
    static final String DEFAULT_TRAVEL = "turn-aware";

    /** What {@code --travel} says, wherever it is an option. */
    static final String TRAVEL_DESCRIPTION = "${COMPLETION-CANDIDATES}: straight lines at cruise speed with turns on the spot (the"
            + " thesis' model), or shortest paths of bounded curvature for fixed-wings (Dubins; hovering UAVs fly straight)"
            + " (default: ${DEFAULT-VALUE})";

    @Option(names = "--travel", paramLabel = "MODEL", defaultValue = DEFAULT_TRAVEL, converter = TravelConverter.class,
            completionCandidates = TravelNames.class, description = TRAVEL_DESCRIPTION)
    TravelModel travel;

    @Option(names = "--warm-start", negatable = true, description = "the embedded planner starts each replanning from the plan"
            + " being flown (what still fits, in its order) and inserts only the rest; the default with the embedded planner"
            + " (--no-warm-start: from scratch, as the thesis' planner)")
    Boolean warmStart;

    /** The travel model names. */
    static final class TravelNames implements Iterable<String> {
        @Override
        public java.util.Iterator<String> iterator() {
            return java.util.List.of(TravelModel.STRAIGHT_LINE.toString(), TravelModel.TURN_AWARE.toString()).iterator();
        }
    }

    /** A travel model by its name. */
    static final class TravelConverter implements CommandLine.ITypeConverter<TravelModel> {
        @Override
        public TravelModel convert(String value) {
            for (TravelModel t : List.of(TravelModel.STRAIGHT_LINE, TravelModel.TURN_AWARE)) {
                if (t.toString().equals(value)) {
                    return t;
                }
            }
            throw new CommandLine.TypeConversionException("unknown travel model \"" + value + "\" (known: "
                    + String.join(", ", new TravelNames()) + ")");
        }
    }

    /** The planner names, as the command line writes them. */
    static final class PlannerNames implements Iterable<String> {
        @Override
        public java.util.Iterator<String> iterator() {
            return java.util.Arrays.stream(BackendChoice.values()).map(c -> c.name().toLowerCase(java.util.Locale.ROOT)).iterator();
        }
    }

    /** A planner name, any case. */
    static final class PlannerConverter implements CommandLine.ITypeConverter<BackendChoice> {
        @Override
        public BackendChoice convert(String value) {
            try {
                return BackendChoice.parse(value);
            } catch (IllegalArgumentException e) {
                throw new CommandLine.TypeConversionException(e.getMessage());
            }
        }
    }

    /** The objective names. */
    static final class ObjectiveNames implements Iterable<String> {
        @Override
        public java.util.Iterator<String> iterator() {
            return java.util.List.of(Objective.THESIS.name(), Objective.WEIGHTED_COMPLETION.name()).iterator();
        }
    }

    /** An objective by its name. */
    static final class ObjectiveConverter implements CommandLine.ITypeConverter<Objective> {
        @Override
        public Objective convert(String value) {
            try {
                return Objective.named(value);
            } catch (IllegalArgumentException e) {
                throw new CommandLine.TypeConversionException(e.getMessage());
            }
        }
    }

    @Option(names = "--optic", paramLabel = "PATH", description = "the OPTIC binary (else the config file, UAVTA_OPTIC, optic-clp on the PATH)")
    String optic;

    @Option(names = "--lpg", paramLabel = "PATH", description = "the LPG-td binary (else the config file, UAVTA_LPG, .tools/lpg/lpg, lpg on the PATH)")
    String lpg;

    @Option(names = "--config", paramLabel = "FILE", description = "planner configuration, JSON {\"optic\": PATH, \"lpg\": PATH}"
            + " (default: config/planners.json if it exists)")
    Path config;

    /** The limits the options give. */
    SolveLimits limits() {
        if (threads < 1) {
            throw new CommandLine.ParameterException(new CommandLine(this), "--threads: value " + threads + " must be >= 1");
        }
        if (stall < 1) {
            throw new CommandLine.ParameterException(new CommandLine(this), "--stall: value " + stall + " must be >= 1");
        }
        return SolveLimits.wallClock(budget).withIterations(iterations == null ? Long.MAX_VALUE : iterations).withStall(stall)
                .withSeed(seed).withThreads(threads);
    }

    /** The objective the options name. */
    Objective objective() {
        return objective;
    }

    /** The backend the options choose. */
    Backends.Selection backend(CommandLine cmd) {
        BackendChoice choice = planner;

        String cfgOptic = null;
        String cfgLpg = null;
        Path cfg = config != null ? config : (Files.isRegularFile(DEFAULT_CONFIG) ? DEFAULT_CONFIG : null);
        if (cfg != null) {
            LoadResult<JsonNode> read = Json.read(cfg);
            if (read instanceof LoadResult.Rejected<JsonNode> rej) {
                throw new CommandLine.ParameterException(cmd, rej.problems().get(0).toString());
            }
            JsonNode n = ((LoadResult.Loaded<JsonNode>) read).value();
            if (!n.isObject()) {
                throw new CommandLine.ParameterException(cmd, cfg + ": $: expected an object {\"optic\": PATH, \"lpg\": PATH}");
            }
            for (var it = n.fieldNames(); it.hasNext(); ) {
                String k = it.next();
                if (!k.equals("optic") && !k.equals("lpg")) {
                    throw new CommandLine.ParameterException(cmd, cfg + ": $." + k + ": unknown field \"" + k + "\" (known: optic, lpg)");
                }
                JsonNode v = n.get(k);
                if (!v.isNull() && !v.isTextual()) {
                    throw new CommandLine.ParameterException(cmd, cfg + ": $." + k + ": expected a path or null, got " + v);
                }
            }
            cfgOptic = n.path("optic").isTextual() ? n.get("optic").asText() : null;
            cfgLpg = n.path("lpg").isTextual() ? n.get("lpg").asText() : null;
        }
        Backends.Selection sel = Backends.select(choice, new Backends.Paths(optic, cfgOptic, lpg, cfgLpg, Path.of("").toAbsolutePath(),
                System.getenv()));
        boolean embedded = sel.backend() instanceof org.uavta.planning.lns.NativeBackend;
        if (!embedded) {
            if (Boolean.TRUE.equals(warmStart)) {
                throw new CommandLine.ParameterException(cmd, "--warm-start: only the embedded planner starts from the plan being flown, and "
                        + sel.how());
            }
            return sel;
        }
        if (Boolean.FALSE.equals(warmStart)) {
            return new Backends.Selection(new org.uavta.planning.lns.NativeBackend(
                    org.uavta.planning.lns.NativeOptions.FROM_SCRATCH, System::nanoTime),
                    sel.how() + ", from scratch", true);
        }
        return new Backends.Selection(sel.backend(), sel.how() + ", warm start", true);
    }
}
