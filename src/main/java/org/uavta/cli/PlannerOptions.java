package org.uavta.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.uavta.planning.Objective;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.backends.BackendChoice;
import org.uavta.planning.backends.Backends;
import picocli.CommandLine;
import picocli.CommandLine.Option;

/** The options every planning command shares. */
final class PlannerOptions {

    /** The configuration file read when {@code --config} is not given and it exists. */
    static final Path DEFAULT_CONFIG = Path.of("config", "planners.json");

    @Option(names = "--planner", paramLabel = "NAME", defaultValue = "auto",
            description = "auto, native, optic or lpg (default: ${DEFAULT-VALUE}; auto takes OPTIC if one is configured"
                    + " or on the PATH, else the embedded planner)")
    String planner;

    @Option(names = "--budget", paramLabel = "TIME", defaultValue = "2s", converter = DurationConverter.class,
            description = "wall-clock budget of each planning, e.g. 500ms, 15s (default: ${DEFAULT-VALUE})")
    Duration budget;

    @Option(names = "--seed", paramLabel = "N", defaultValue = "1", description = "seed of the search (default: ${DEFAULT-VALUE})")
    long seed;

    @Option(names = "--iterations", paramLabel = "N",
            description = "iteration budget of the embedded planner per search thread (default: none); with it, runs repeat exactly")
    Long iterations;

    @Option(names = "--stall", paramLabel = "N", defaultValue = "2000",
            description = "the embedded planner stops after N iterations without improvement (default: ${DEFAULT-VALUE})")
    long stall;

    @Option(names = "--threads", paramLabel = "N", defaultValue = "2",
            description = "independent search threads of the embedded planner (default: ${DEFAULT-VALUE})")
    int threads;

    @Option(names = "--objective", paramLabel = "NAME", defaultValue = "makespan+move-time",
            description = "makespan+move-time (the thesis' metric) or weighted-completion (default: ${DEFAULT-VALUE})")
    String objective;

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
        return new SolveLimits(budget, iterations == null ? Long.MAX_VALUE : iterations, stall, seed, threads);
    }

    /** The objective the options name. */
    Objective objective(CommandLine cmd) {
        try {
            return Objective.named(objective);
        } catch (IllegalArgumentException e) {
            throw new CommandLine.ParameterException(cmd, "--objective: " + e.getMessage());
        }
    }

    /** The backend the options choose. */
    Backends.Selection backend(CommandLine cmd) {
        BackendChoice choice;
        try {
            choice = BackendChoice.parse(planner);
        } catch (IllegalArgumentException e) {
            throw new CommandLine.ParameterException(cmd, "--planner: " + e.getMessage());
        }
        String cfgOptic = null;
        String cfgLpg = null;
        Path cfg = config != null ? config : (Files.isRegularFile(DEFAULT_CONFIG) ? DEFAULT_CONFIG : null);
        if (cfg != null) {
            try {
                JsonNode n = new ObjectMapper().readTree(cfg.toFile());
                if (n == null || !n.isObject()) {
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
            } catch (IOException e) {
                throw new CommandLine.ParameterException(cmd, cfg + ": $: cannot read the configuration: " + e.getMessage());
            }
        }
        return Backends.select(choice, new Backends.Paths(optic, cfgOptic, lpg, cfgLpg, Path.of("").toAbsolutePath(), System.getenv()));
    }
}
