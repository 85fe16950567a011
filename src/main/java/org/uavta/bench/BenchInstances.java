package org.uavta.bench;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.OptionalDouble;

import org.uavta.model.AbsoluteTime;
import org.uavta.model.OperationModel;
import org.uavta.planning.Objective;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemFactory;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TravelModel;
import org.uavta.planning.lns.NativeBackend;
import org.uavta.json.InvalidInputException;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioEvent;
import org.uavta.scenario.ScenarioLoader;
import org.uavta.scenario.ScenarioModels;
import org.uavta.testkit.InstanceGenerator;

/** The named instances of {@code uavta bench}. */
public final class BenchInstances {

    /** t_rep of the thesis: plans start 15 s after the missions appear. */
    private static final double T_REP = 15;

    private BenchInstances() {
    }

    /** Names of the standard instances, in table order. */
    public static final List<String> NAMES = List.of("grid-25", "grid-36", "grid-49", "grid-64", "grid-81", "mapping", "patrol",
            "replan", "gen-200-10", "gen-500-20", "gen-500-20-zones", "gen-1000-50");

    /** Instances run only when named: {@code gen-3000-100} (3000 tasks, 100 UAVs), for the scale table. */
    public static final List<String> BY_NAME_ONLY = List.of("gen-3000-100");

    /**
     * The instances of those names.
     *
     * @param scenarios the folder of the scenario files
     * @throws InvalidInputException if a scenario file is missing or bad
     * @throws IllegalArgumentException for an unknown name
     */
    public static List<BenchInstance> load(Path scenarios, List<String> names) throws InvalidInputException {
        List<BenchInstance> out = new ArrayList<>();
        for (String n : names) {
            out.add(switch (n) {
                case "grid-25" -> first(scenarios, "measurement", n, 400.36);
                case "grid-36" -> first(scenarios, "measurement-36", n, Double.NaN);
                case "grid-49" -> first(scenarios, "measurement-49", n, 588.25);
                case "grid-64" -> first(scenarios, "measurement-64", n, Double.NaN);
                case "grid-81" -> first(scenarios, "measurement-81", n, 787.85);
                case "mapping", "patrol", "tracking", "search" -> first(scenarios, n, n, Double.NaN);
                // the same under the command line's default travel model: fixed-wings fly Dubins paths between headings
                case "mapping-turns", "patrol-turns", "tracking-turns", "search-turns" -> first(scenarios, n.replace("-turns", ""), n,
                        Double.NaN, TravelModel.TURN_AWARE);
                case "replan" -> replan(scenarios);
                case "gen-200-10" -> new BenchInstance(n, InstanceGenerator.generate(n, 200, 10, 200), OptionalDouble.empty());
                case "gen-500-20" -> new BenchInstance(n, InstanceGenerator.generate(n, 500, 20, 500), OptionalDouble.empty());
                case "gen-500-20-zones" -> new BenchInstance(n, InstanceGenerator.withZones(
                        InstanceGenerator.generate(n, 500, 20, 500), 20, 500), OptionalDouble.empty());
                case "gen-1000-50" -> new BenchInstance(n, InstanceGenerator.generate(n, 1000, 50, 1000), OptionalDouble.empty());
                case "gen-3000-100" -> new BenchInstance(n, InstanceGenerator.generate(n, 3000, 100, 3000), OptionalDouble.empty());
                default -> throw new IllegalArgumentException("unknown instance \"" + n + "\" (known: " + String.join(", ", NAMES) + ", "
                        + String.join(", ", BY_NAME_ONLY) + ")");
            });
        }
        return out;
    }

    private static Scenario scenario(Path dir, String name) throws InvalidInputException {
        return ScenarioLoader.load(dir.resolve(name + ".json")).orElseThrow();
    }

    private static BenchInstance first(Path dir, String scenario, String name, double best) throws InvalidInputException {
        return first(dir, scenario, name, best, TravelModel.STRAIGHT_LINE);
    }

    private static BenchInstance first(Path dir, String scenario, String name, double best, TravelModel travel) throws InvalidInputException {
        PlanningProblem p = ScenarioModels.firstPlanning(scenario(dir, scenario), T_REP, Objective.THESIS, travel, name).interrupting();
        return new BenchInstance(name, p, Double.isNaN(best) ? OptionalDouble.empty() : OptionalDouble.of(best));
    }

    /**
     * The replanning of the replan scenario when T1 appears at 60 s: the patrol plan of the
     * first planning (embedded planner, fixed seed and budget) is being flown, the new plan
     * starts 15 s later; the interrupting problem.
     */
    private static BenchInstance replan(Path dir) throws InvalidInputException {
        Scenario s = scenario(dir, "replan");
        PlanningProblem first = ScenarioModels.firstPlanning(s, T_REP, Objective.THESIS, "replan-1").interrupting();
        Plan flown = ((PlanningOutcome.Solved) new NativeBackend().solve(first, SolveLimits.iterations(2000, 1))).plan();
        AbsoluteTime t1 = s.events().stream().filter(e -> e instanceof ScenarioEvent.AddMission a && a.mission().id().equals("T1"))
                .map(ScenarioEvent::at).findFirst().orElseThrow();
        OperationModel m1 = ScenarioModels.at(s, t1);
        PlanningProblem p = ProblemFactory.build(m1, Optional.of(flown), t1.plusSeconds(T_REP), Objective.THESIS,
                TravelModel.STRAIGHT_LINE, "replan").interrupting();
        return new BenchInstance("replan", p, OptionalDouble.empty());
    }
}
