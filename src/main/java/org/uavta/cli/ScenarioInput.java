package org.uavta.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Optional;

import org.uavta.json.InputProblem;
import org.uavta.json.LoadResult;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioLoader;

/** Loading the scenario a command names, printing one line per problem. */
final class ScenarioInput {

    private ScenarioInput() {
    }

    /** The scenario, or empty after printing its problems to {@code err}. */
    static Optional<Scenario> load(Path file, PrintWriter err) {
        return loaded(file, ScenarioLoader.load(file), err);
    }

    /** The empty operation of a fleet file, or empty after printing its problems to {@code err}. */
    static Optional<Scenario> loadFleet(Path file, PrintWriter err) {
        return loaded(file, ScenarioLoader.loadFleet(file), err);
    }

    private static Optional<Scenario> loaded(Path file, LoadResult<Scenario> r, PrintWriter err) {
        if (r instanceof LoadResult.Loaded<Scenario> l) {
            return Optional.of(l.value());
        }
        var problems = ((LoadResult.Rejected<Scenario>) r).problems();
        for (InputProblem p : problems) {
            err.println(p);
        }
        err.println(problems.size() + (problems.size() == 1 ? " problem" : " problems") + " in " + file);
        err.flush();
        return Optional.empty();
    }
}
