package org.uavta;

import java.nio.file.Files;
import java.nio.file.Path;

import org.uavta.json.LoadResult;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioLoader;

/** The project's scenario files, for tests. */
public final class TestScenarios {

    private TestScenarios() {
    }

    /** The path of {@code scenarios/NAME.json}, found from the working directory up. */
    public static Path path(String name) {
        Path dir = Path.of("").toAbsolutePath();
        while (dir != null && !Files.isDirectory(dir.resolve("scenarios"))) {
            dir = dir.getParent();
        }
        if (dir == null) {
            throw new IllegalStateException("no scenarios/ folder above " + Path.of("").toAbsolutePath());
        }
        return dir.resolve("scenarios").resolve(name + ".json");
    }

    /** The project's top folder. */
    public static Path root() {
        return path("mapping").getParent().getParent();
    }

    /**
     * The recorded planner transcripts and reference data, {@code src/test/resources/fixtures/}
     * (read where they are: the tests of the other modules have them in the core's test jar).
     */
    public static Path fixtures() {
        Path dir = root().resolve("src/test/resources/fixtures");
        if (!Files.isRegularFile(dir.resolve("README.md"))) {
            throw new IllegalStateException("no fixtures/README.md in " + dir);
        }
        return dir;
    }

    /** The scenario {@code scenarios/NAME.json}; fails the test if it does not load. */
    public static Scenario load(String name) {
        LoadResult<Scenario> r = ScenarioLoader.load(path(name));
        if (r instanceof LoadResult.Loaded<Scenario> l) {
            return l.value();
        }
        throw new AssertionError("scenario " + name + " does not load: " + r);
    }
}
