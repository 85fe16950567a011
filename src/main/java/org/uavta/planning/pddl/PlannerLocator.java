package org.uavta.planning.pddl;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * Finds a planner binary: an explicit path (a flag), then the configuration file, then an
 * environment variable, then fixed places, then the {@code PATH}, in that order. The first
 * that is given wins, even if nothing is there: a path the user names is never silently
 * replaced by another.
 */
public final class PlannerLocator {

    /**
     * Where a binary was looked for.
     *
     * @param path  the path found or tried
     * @param found whether an executable file is there
     * @param how   which source named it (flag, config, environment, default, PATH)
     */
    public record Location(Path path, boolean found, String how) {
    }

    private PlannerLocator() {
    }

    /**
     * Resolves a binary.
     *
     * @param flag       path from a command-line flag, or null
     * @param config     path from the configuration file, or null
     * @param envName    environment variable to read, e.g. {@code UAVTA_OPTIC}
     * @param env        the environment
     * @param defaults   fixed places to try (e.g. the installed LPG-td), in order
     * @param binaryName name to look for on the PATH, e.g. {@code optic-clp}
     * @return the location, or empty when no source names one and nothing is on the PATH
     */
    public static Optional<Location> locate(String flag, String config, String envName, Map<String, String> env,
                                            List<Path> defaults, String binaryName) {
        if (flag != null) {
            return Optional.of(at(Path.of(flag), "flag"));
        }
        if (config != null) {
            return Optional.of(at(Path.of(config), "config"));
        }
        String e = env.get(envName);
        if (e != null && !e.isBlank()) {
            return Optional.of(at(Path.of(e), envName));
        }
        for (Path d : defaults) {
            if (Files.isExecutable(d)) {
                return Optional.of(new Location(d, true, "default"));
            }
        }
        return onPath(binaryName, env).map(c -> new Location(c, true, "PATH"));
    }

    /** The first executable file called {@code name} in the directories of {@code env}'s PATH. */
    public static Optional<Path> onPath(String name, Map<String, String> env) {
        for (String dir : env.getOrDefault("PATH", "").split(java.io.File.pathSeparator)) {
            if (!dir.isBlank()) {
                Path candidate = Path.of(dir).resolve(name);
                if (Files.isRegularFile(candidate) && Files.isExecutable(candidate)) {
                    return Optional.of(candidate);
                }
            }
        }
        return Optional.empty();
    }

    /** A planner given by a path; a relative one is resolved now, against the working folder (planners run elsewhere). */
    private static Location at(Path given, String how) {
        Path p = given.toAbsolutePath().normalize();
        return new Location(p, Files.isRegularFile(p) && Files.isExecutable(p), how);
    }
}
