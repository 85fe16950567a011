package org.uavta.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Optional;

import org.uavta.planning.ProblemPair;
import org.uavta.planning.pddl.PddlBackend;
import org.uavta.scenario.Scenario;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code uavta pddl SCENARIO --out DIR}: the PDDL files of the first replanning. */
@Command(name = "pddl", mixinStandardHelpOptions = true,
        description = "Write the domain and both problems (interrupting, non-interrupting) of a scenario's first replanning,"
                + " so that any PDDL planner can be run on them by hand.")
final class PddlCommand extends ScenarioCommand {

    @Option(names = "--out", paramLabel = "DIR", required = true, description = "folder to write into (created if needed)")
    Path out;

    @Mixin
    TRepOption tRep;

    @Mixin
    TravelOption travel;

    @Override
    public Integer call() {
        PrintWriter o = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        Optional<Scenario> s = scenario(tRep);
        if (s.isEmpty()) {
            return Main.EXIT_BAD_INPUT;
        }
        ProblemPair pair = firstPlanningForPddl(s.get(), tRep, travel);
        try {
            Path a = PddlBackend.writeFiles(pair.interrupting(), out, "problem-interrupting.pddl");
            Path b = PddlBackend.writeFiles(pair.nonInterrupting(), out, "problem-non-interrupting.pddl");
            o.println("wrote " + out.resolve("domain.pddl"));
            o.println("wrote " + a);
            o.println("wrote " + b);
            o.println("e.g.: pddl/solve.sh 60 4000000 optic-clp " + out.resolve("domain.pddl") + " " + a);
            o.flush();
            return 0;
        } catch (IOException e) {
            err.println(out + ": cannot write: " + e.getMessage());
            return Main.EXIT_BAD_INPUT;
        } catch (org.uavta.planning.pddl.PddlTooLargeException e) {
            err.println(scenarioFile + ": " + e.getMessage());
            return Main.EXIT_BAD_INPUT;
        }
    }
}
