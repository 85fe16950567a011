package org.uavta.bench;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioLoader;
import org.uavta.testkit.InstanceGenerator;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.lns.NativeBackend;

/** The replan bench's paired backend: each problem also from scratch, and both with a third of the iterations. */
class ReplanBenchTest {

    @Test
    void eachProblemIsSolvedFromScratchAsideAndWithAThirdOfTheIterations() {
        PlanningProblem p = InstanceGenerator.generate("gen-30-3", 30, 3, 5);
        ReplanBench.Paired paired = new ReplanBench.Paired(new NativeBackend(), new NativeBackend(), true);
        PlanningOutcome o = paired.solve(p, SolveLimits.iterations(900, 1));
        assertThat(o).isInstanceOf(PlanningOutcome.Solved.class);
        assertThat(paired.pairs).hasSize(1);
        // the same backend and seed on both sides: the same plan
        assertThat(paired.pairs.get(0)[0]).isEqualTo(paired.pairs.get(0)[1]);
        assertThat(paired.inAThird).hasSize(1);
        // and the same third on both sides
        assertThat(paired.scratchInAThird).isEqualTo(paired.inAThird);
        // both searches timed to within 1 % of the final: the warm one (here the same) gets there
        assertThat(paired.toTarget).hasSize(1);
        assertThat(paired.toTarget.get(0)[0]).isNotNaN().isGreaterThanOrEqualTo(0);
        assertThat(paired.toTarget.get(0)[1]).isGreaterThanOrEqualTo(0).isLessThanOrEqualTo(paired.toTarget.get(0)[2]);
        // the same backend and seed on both sides: the same search, so the same iterations to the target
        assertThat(paired.toTarget.get(0)[0]).isEqualTo(paired.toTarget.get(0)[1]);
        assertThat(paired.toTarget.get(0)[2]).isEqualTo(900);
        ReplanBench.Paired plain = new ReplanBench.Paired(new NativeBackend(), new NativeBackend());
        plain.solve(p, SolveLimits.iterations(900, 1));
        assertThat(plain.inAThird).isEmpty();
    }

    /** Of the tasks a problem keeps, those moved are told apart: their vehicle gone, taken by a tracking, or moved for the objective. */
    @Test
    void movesOfKeptTasksAreToldApartByCause() {
        org.uavta.model.Point o = org.uavta.model.Point.of(0, 0);
        PlanningProblem.Builder b = PlanningProblem.builder("kept", org.uavta.model.Timeline.SIMULATION);
        b.vehicle(org.uavta.planning.ProblemVehicle.builder("A", o).speeds(1, 10, 12).build());
        b.vehicle(org.uavta.planning.ProblemVehicle.builder("B", o).speeds(1, 10, 12).build());
        for (String t : List.of("stays", "forObjective", "vehicleGone", "displacedByTrack")) {
            b.task(org.uavta.planning.ProblemTask.visit(t, "M", o, 1));
        }
        b.task(org.uavta.planning.ProblemTask.track("T.track", "T", o, 0, 5));
        java.util.Map<String, String> keep = java.util.Map.of("stays", "A", "forObjective", "A", "vehicleGone", "C",
                "displacedByTrack", "B", "notPlanned", "A");
        PlanningProblem p = b.stability(org.uavta.planning.Stability.moves(2, 900), keep, java.util.Map.of()).build();
        org.uavta.planning.Plan plan = new org.uavta.planning.Plan(org.uavta.model.Timeline.SIMULATION, java.util.Map.of(
                "A", List.of(step("stays", 0), step("displacedByTrack", 1)),
                "B", List.of(step("forObjective", 0), step("vehicleGone", 1), step("T.track", 2))), List.of());
        assertThat(ReplanBench.Displaced.of(p, plan)).isEqualTo(new ReplanBench.Displaced(4, 3, 1, 1));
    }

    private static org.uavta.planning.PlanElement step(String task, double at) {
        org.uavta.model.Point o = org.uavta.model.Point.of(0, 0);
        return new org.uavta.planning.PlanElement.TaskStep(task, o, o, at, 1);
    }

    /** With several seeds a row pools the runs: its plans and common tasks are those of the runs one by one, added. */
    @Test
    void aRowPoolsTheRunsOfItsSeeds() throws Exception {
        Scenario s = ScenarioLoader.load(Path.of("scenarios/replan.json")).orElseThrow();
        List<ReplanBench.Variant> warm = List.of(new ReplanBench.Variant("warm start", true, 0, 60));
        String[] one = row(table(s, warm, 1, 1));
        String[] two = row(table(s, warm, 2, 1));
        String both = table(s, warm, 1, 2);
        assertThat(both).contains("seeds 1-2 pooled").contains("from scratch with a third:");
        String[] pooled = row(both);
        for (int col : new int[]{2, 3}) {
            assertThat(Integer.parseInt(pooled[col].trim())).isEqualTo(Integer.parseInt(one[col].trim()) + Integer.parseInt(two[col].trim()));
        }
        assertThat(Integer.parseInt(pooled[2].trim())).isPositive();
    }

    private static String table(Scenario s, List<ReplanBench.Variant> vs, long seed, int seeds) {
        StringWriter w = new StringWriter();
        ReplanBench.table(s, vs, 300, seed, seeds, new PrintWriter(w));
        return w.toString();
    }

    /** The cells of the table's one row of a variant. */
    private static String[] row(String table) {
        return table.lines().filter(l -> l.startsWith("| warm start")).findFirst().orElseThrow().split("\\|");
    }

    @Test
    void theTimeToTheTargetLineGivesTheMedianRatioAndTheThirds() {
        String line = ReplanBench.timeToTarget("warm", List.of(new double[]{10, 100, 300}, new double[]{50, 100, 120},
                new double[]{Double.NaN, 200, 300}, new double[]{0, 0, 100}, new double[]{0, 30, 300}));
        // ratios 0.1, 0.5 and 0, one both at once; within a third of the whole planning on all but the second; one never there
        assertThat(line).contains("5 problems").contains("from-scratch planning's on 3").contains("never within the budget on 1")
                .contains("both with their first plan on 1").contains("median over the from-scratch search's own 0.10");
    }
}
