package org.uavta.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Optional;
import java.util.concurrent.Callable;

import org.uavta.planning.Objective;
import org.uavta.planning.ProblemPair;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioModels;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** What the commands that take a scenario file share: the file argument, the writers, loading it. */
abstract class ScenarioCommand implements Callable<Integer> {

    @Spec
    picocli.CommandLine.Model.CommandSpec spec;

    // optional for picocli so that `run --resume JOURNAL` can go without it; required by scenario() otherwise
    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENARIO", description = "scenario file (JSON)")
    Path scenarioFile;

    PrintWriter out() {
        return spec.commandLine().getOut();
    }

    PrintWriter err() {
        return spec.commandLine().getErr();
    }

    /**
     * The two problems of the scenario's first planning as {@code uavta pddl} writes them (the
     * thesis metric, named after the scenario): {@code uavta validate} reads plans against them.
     */
    static ProblemPair firstPlanningForPddl(Scenario s, TRepOption tRep, TravelOption travel) {
        return firstPlanningForPddl(s, tRep, travel.travel);
    }

    /** The same under a travel model of the caller's. */
    static ProblemPair firstPlanningForPddl(Scenario s, TRepOption tRep, org.uavta.planning.TravelModel travel) {
        return ScenarioModels.firstPlanning(s, tRep.seconds, Objective.THESIS, travel, s.name() + "-1");
    }

    /**
     * The scenario, or empty after printing every problem of the file (and of {@code tRep},
     * when the command has one).
     */
    Optional<Scenario> scenario(TRepOption tRep) {
        if (tRep != null && !tRep.valid(err())) {
            return Optional.empty();
        }
        if (scenarioFile == null) {
            err().println("Missing required parameter: 'SCENARIO' (the scenario file, JSON)");
            return Optional.empty();
        }
        return ScenarioInput.load(scenarioFile, err());
    }
}
