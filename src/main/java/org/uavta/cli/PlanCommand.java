package org.uavta.cli;

import java.io.PrintWriter;
import java.util.List;
import java.util.Optional;

import org.uavta.planning.PlanJson;
import org.uavta.planning.Planner;
import org.uavta.planning.ProblemPair;
import org.uavta.planning.Variant;
import org.uavta.planning.backends.Backends;
import org.uavta.planning.pddl.PddlPlanWriter;
import org.uavta.planning.pddl.ProblemBuilder;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioModels;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code uavta plan SCENARIO}: plan once, without flying. */
@Command(name = "plan", mixinStandardHelpOptions = true,
        description = {"Plan a scenario once, at the time its first missions appear, without flying; print the plan and its metric.",
                "Exit 0 when every task is planned, 1 when a task is left out or no plan was found, 2 on bad input."})
final class PlanCommand extends ScenarioCommand {

    @Mixin
    PlannerOptionsMixin options;

    @Mixin
    TRepOption tRep;

    @Option(names = "--json", description = "print the plan as JSON")
    boolean json;

    @Option(names = "--pddl", description = {"print the plan as PDDL plan lines (START: (ACTION ARGS)  [DURATION]) of the problem"
            + " `uavta pddl` writes for the same scenario and --t-rep, to check it with VAL or any PDDL tool;"
            + " a first comment line names the problem file"})
    boolean pddl;

    @Option(names = "--mavlink", paramLabel = "DIR", description = {"also write each vehicle's way-points of the plan as an"
            + " autopilot mission into DIR: plan-1-VEHICLE.plan (QGroundControl) and plan-1-VEHICLE.waypoints (QGC WPL 110);"
            + " see docs/autopilot.md"})
    java.nio.file.Path mavlink;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        Optional<Scenario> s = scenario(tRep);
        if (s.isEmpty()) {
            return Main.EXIT_BAD_INPUT;
        }
        PlannerOptions o = options.options;
        Backends.Selection sel = o.backend(spec.commandLine());
        ProblemPair pair = ScenarioModels.firstPlanning(s.get(), tRep.seconds, o.objective(), o.travel, s.get().name() + "-1");
        if (pddl) {
            // before planning: a problem too large for PDDL gets no PDDL plan lines
            try {
                ProblemBuilder.build(pair.interrupting());
            } catch (org.uavta.planning.pddl.PddlTooLargeException e) {
                err.println("--pddl: " + scenarioFile + ": " + e.getMessage());
                return Main.EXIT_BAD_INPUT;
            }
        }
        try (Planner planner = new Planner(sel.backend())) {
            Planner.Result r = planner.plan(1, pair, o.limits());
            if (json) {
                r.plan().ifPresent(p -> out.println(PlanJson.write(p)));
            } else if (pddl) {
                r.plan().ifPresent(p -> {
                    Variant v = r.chosen().orElseThrow();
                    PddlPlanWriter.Written w = PddlPlanWriter.written(ProblemBuilder.build(r.chosenProblem().orElseThrow()), p);
                    out.println("; " + s.get().name() + ": plan of " + (v == Variant.INTERRUPTING ? "problem-interrupting.pddl"
                            : "problem-non-interrupting.pddl") + " (uavta pddl), by " + sel.backend().name()
                            + String.format(java.util.Locale.ROOT, ", metric %.3f (%.3f as planned; each action of a vehicle"
                            + " starts %.3f s after the one before, as PDDL 2.1 needs)", w.metric(), p.thesisMetric(),
                            org.uavta.planning.pddl.PddlValidator.EPSILON));
                    w.lines().forEach(out::println);
                });
            } else {
                out.println("planner: " + sel.how());
                out.printf("problem: %s, plan time 0 = %d ms: %d vehicles, %d tasks%n", s.get().name(),
                        pair.interrupting().timeline().offset().millis(), pair.interrupting().vehicles().size(),
                        pair.interrupting().tasks().size());
                r.plan().ifPresent(p -> PlanPrinter.print(out, r.chosenProblem().orElseThrow(), p));
                PlanPrinter.summary(out, r);
            }
            out.flush();
            if (mavlink != null && r.plan().isPresent()) {
                try {
                    int n = writeMissions(s.get(), r);
                    err.println("missions: " + n + " files in " + mavlink);
                } catch (java.io.IOException | RuntimeException e) {
                    err.println("--mavlink: " + mavlink + ": " + e.getMessage());
                    return Main.EXIT_BAD_INPUT;
                }
            }
            if (r.plan().isEmpty()) {
                err.println("no plan: " + PlanPrinter.describe(r.interrupting()));
                return Main.EXIT_FAILED;
            }
            return r.plan().get().unassigned().isEmpty() ? 0 : Main.EXIT_FAILED;
        }
    }

    /** Each vehicle's way-points of the plan as a mission in {@link #mavlink}; returns how many files were written. */
    private int writeMissions(Scenario s, Planner.Result r) throws java.io.IOException {
        var plan = r.plan().orElseThrow();
        var problem = r.chosenProblem().orElseThrow();
        var model = ScenarioModels.at(s, ScenarioModels.firstEvent(s));
        List<org.uavta.record.RunRecord.FlightPlan> plans = new java.util.ArrayList<>();
        for (String v : plan.routes().keySet()) {
            if (!plan.route(v).isEmpty()) {
                plans.add(new org.uavta.record.RunRecord.FlightPlan(1, v, problem.timeline().offset(), problem.vehicle(v).orElseThrow().start(),
                        org.uavta.control.WayPoints.forPlan(model, plan, problem, v, options.options.travel.turnAware())));
            }
        }
        return org.uavta.report.AutopilotMission.writeAll(mavlink, s, plans).size();
    }
}
