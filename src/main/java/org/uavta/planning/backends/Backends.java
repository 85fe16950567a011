package org.uavta.planning.backends;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;

import org.uavta.planning.PlanningBackend;
import org.uavta.planning.lns.NativeBackend;
import org.uavta.planning.pddl.LpgBackend;
import org.uavta.planning.pddl.OpticBackend;
import org.uavta.planning.pddl.PlannerLocator;

/** Makes the backend a user chose, saying which it took and why. */
public final class Backends {

    /**
     * Where planner binaries may be given.
     *
     * @param opticFlag  {@code --optic PATH}, or null
     * @param opticConfig the configuration file's OPTIC path, or null
     * @param lpgFlag    {@code --lpg PATH}, or null
     * @param lpgConfig  the configuration file's LPG-td path, or null
     * @param projectDir folder whose {@code .tools/lpg/lpg} is tried for LPG-td, or null
     * @param env        the environment ({@code UAVTA_OPTIC}, {@code UAVTA_LPG}, {@code PATH})
     */
    public record Paths(String opticFlag, String opticConfig, String lpgFlag, String lpgConfig, Path projectDir,
                        Map<String, String> env) {
        public Paths {
            env = Map.copyOf(Objects.requireNonNull(env, "env"));
        }

        /** Nothing given; the environment of this process. */
        public static Paths fromEnvironment() {
            return new Paths(null, null, null, null, Path.of("").toAbsolutePath(), System.getenv());
        }

        Optional<PlannerLocator.Location> optic() {
            return PlannerLocator.locate(opticFlag, opticConfig, "UAVTA_OPTIC", env, List.of(), "optic-clp");
        }

        Optional<PlannerLocator.Location> lpg() {
            List<Path> defaults = projectDir == null ? List.of() : List.of(projectDir.resolve(".tools/lpg/lpg"));
            return PlannerLocator.locate(lpgFlag, lpgConfig, "UAVTA_LPG", env, defaults, "lpg");
        }
    }

    /**
     * The backend chosen and a sentence on how.
     *
     * @param backend   the backend
     * @param how       e.g. "auto: no OPTIC configured or on the PATH, using the embedded planner"
     * @param installed whether it can run here: always for the embedded planner, for a PDDL planner
     *                  when its binary was found (solving a missing one says not installed)
     */
    public record Selection(PlanningBackend backend, String how, boolean installed) {
    }

    private Backends() {
    }

    /**
     * The backend for a choice. OPTIC and LPG-td are returned even when missing (solving then
     * says not installed); {@code auto} falls back to the embedded planner only when no OPTIC
     * is named anywhere, never from a path the user gave.
     */
    public static Selection select(BackendChoice choice, Paths paths) {
        return switch (choice) {
            case NATIVE -> new Selection(new NativeBackend(), "native: the embedded planner", true);
            case OPTIC -> {
                var loc = paths.optic();
                yield new Selection(new OpticBackend(loc), "optic: " + describe(loc), found(loc));
            }
            case LPG -> {
                var loc = paths.lpg();
                yield new Selection(new LpgBackend(loc), "lpg: " + describe(loc), found(loc));
            }
            case AUTO -> {
                var loc = paths.optic();
                if (loc.isPresent()) {
                    // a path the user named is used even if nothing is there: solving then says so
                    yield new Selection(new OpticBackend(loc), "auto: OPTIC " + describe(loc), found(loc));
                }
                yield new Selection(new NativeBackend(), "auto: no OPTIC configured or on the PATH, using the embedded planner", true);
            }
        };
    }

    private static boolean found(Optional<PlannerLocator.Location> loc) {
        return loc.isPresent() && loc.get().found();
    }

    private static String describe(Optional<PlannerLocator.Location> loc) {
        return loc.map(l -> l.path() + " (from " + l.how() + (l.found() ? ")" : ", not there)")).orElse("not configured, not on the PATH");
    }
}
