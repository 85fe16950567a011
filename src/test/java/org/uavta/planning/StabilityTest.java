package org.uavta.planning;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.HashMap;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.testkit.InstanceGenerator;
import org.uavta.planning.lns.NativeBackend;

/** The stability term: the search keeps tasks with the vehicle the flown plan gave them, at a price it reports. */
class StabilityTest {

    @TempDir
    java.nio.file.Path dir;

    /**
     * A scenario's mission with its own weight (\"stability\" beside \"add\"): the controller's
     * problems charge its tasks that weight and leave the other mission's to the operation's (0).
     */
    @Test
    void theControllerChargesAMissionsTasksItsOwnWeight() throws Exception {
        java.nio.file.Path f = dir.resolve("own.json");
        java.nio.file.Files.writeString(f, """
                {"name": "own", "spawnAt": 0, "endAt": 120000,
                 "fleet": [{"id": "U1", "type": "fast", "position": [0, 0]}, {"id": "U2", "type": "normal", "position": [300, 0]}],
                 "events": [{"at": 1000, "add": {"id": "A", "type": "measurement", "area": [0, 0, 300, 200], "spacing": 100,
                                                 "height": 50, "duration": 5}, "stability": 3},
                            {"at": 1000, "add": {"id": "B", "type": "measurement", "area": [0, 300, 300, 500], "spacing": 100,
                                                 "height": 50, "duration": 5}},
                            {"at": 20000, "add": {"id": "T", "type": "tracking", "target": [150, 250], "vMin": 5, "vMax": 10}}]}
                """);
        var run = org.uavta.testkit.ScenarioRuns.of(org.uavta.scenario.ScenarioLoader.load(f).orElseThrow()).seed(1).iterations(100).run();
        var later = run.record().replannings().stream().filter(rp -> !rp.problem().moveWeights().isEmpty()).toList();
        assertThat(later).as("replannings with the plan being flown").isNotEmpty();
        for (var rp : later) {
            assertThat(rp.problem().moveWeights()).allSatisfy((t, w) -> {
                assertThat(t).startsWith("A.");
                assertThat(w).isEqualTo(3.0);
            });
            rp.problem().tasks().stream().filter(t -> t.missionId().equals("B"))
                    .forEach(t -> assertThat(rp.problem().moveWeight(t.id())).isZero());
        }
    }

    @Test
    void aHeavyWeightKeepsEveryTaskWithItsVehicleAndAZeroWeightChangesNothing() {
        keepsEveryTask(InstanceGenerator.generate("g", 60, 4, 60));
    }

    /** Above 200 tasks the tail exchange runs too: it must price the term as well. */
    @Test
    void theTailExchangeOfLargeProblemsKeepsThemToo() {
        keepsEveryTask(InstanceGenerator.generate("g", 240, 6, 240));
    }

    /**
     * The stability price: after the same search, tasks go back to their vehicles while the
     * objective stays within the price; more price, no more moved tasks; none left out for it.
     */
    @Test
    void aStabilityPriceGivesTasksBackWithinIt() {
        for (PlanningProblem p : new PlanningProblem[]{InstanceGenerator.generate("g", 60, 4, 60), InstanceGenerator.generate("g", 240, 6, 240)}) {
            Plan free = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(800, 1)));
            Map<String, String> keep = flownWith(p, 99);
            long before = moved(keep, free);
            assertThat(before).as("without the price the two seeds' plans differ").isPositive();
            long last = before;
            for (double price : new double[]{0.0, 0.002, 0.01, 0.05, 1.0}) {
                PlanningProblem stable = p.toBuilder().stability(Stability.NONE.withPrice(price), keep, Map.of()).build();
                Plan kept = TestProblems.solvedAndValid(stable, new NativeBackend().solve(stable, SolveLimits.iterations(800, 1)));
                assertThat(kept.cost(stable)).as("objective at price %s", price).isLessThanOrEqualTo(free.cost(p) * (1 + price) + 1e-6);
                assertThat(kept.unassigned()).hasSameSizeAs(free.unassigned());
                long now = moved(keep, kept);
                assertThat(now).as("tasks on another vehicle at price %s", price).isLessThanOrEqualTo(last);
                if (price == 0.0) {
                    assertThat(kept.thesisMetric()).isEqualTo(free.thesisMetric());
                }
                last = now;
            }
            assertThat(last).as("at a price of 100 %% some task went back").isLessThan(before);
        }
    }

    /** A shift charge: the search starts fewer tasks later than the flown plan did; a zero charge changes nothing. */
    @Test
    void aShiftChargeKeepsTasksToTheirPlannedStarts() {
        PlanningProblem p = InstanceGenerator.generate("g", 60, 4, 60);
        Plan flown = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(800, 99)));
        Map<String, String> keep = new HashMap<>();
        Map<String, Double> starts = new HashMap<>();
        for (String v : flown.routes().keySet()) {
            flown.taskSteps(v).forEach(s -> {
                keep.put(s.taskId(), v);
                starts.put(s.taskId(), s.start());
            });
        }
        Plan free = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(800, 1)));
        long lateFree = late(starts, free, 10);
        assertThat(lateFree).as("tasks the free plan starts more than 10 s late").isGreaterThan(10);
        PlanningProblem stable = p.toBuilder().stability(new Stability(0, 1e4, 10, 60, 0), keep, starts).build();
        Plan kept = TestProblems.solvedAndValid(stable, new NativeBackend().solve(stable, SolveLimits.iterations(800, 1)));
        assertThat(late(starts, kept, 10)).as("tasks started more than 10 s late under the charge").isLessThan(lateFree / 4);
        assertThat(kept.unassigned()).hasSameSizeAs(free.unassigned());
        PlanningProblem zero = p.toBuilder().stability(new Stability(0, 0, 10, 60, 0), keep, starts).build();
        Plan same = TestProblems.solvedAndValid(zero, new NativeBackend().solve(zero, SolveLimits.iterations(800, 1)));
        assertThat(same.thesisMetric()).isEqualTo(free.thesisMetric());
    }

    private static long late(Map<String, Double> starts, Plan plan, double after) {
        return plan.routes().keySet().stream().flatMap(v -> plan.taskSteps(v).stream())
                .filter(s -> s.start() > starts.get(s.taskId()) + after).count();
    }

    /** Every task with the vehicle a plan made with another seed gives it: the "flown" plan. */
    private static Map<String, String> flownWith(PlanningProblem p, long seed) {
        Plan other = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(800, seed)));
        Map<String, String> keep = new HashMap<>();
        for (String v : other.routes().keySet()) {
            other.taskSteps(v).forEach(s -> keep.put(s.taskId(), v));
        }
        return keep;
    }

    private static long moved(Map<String, String> keep, Plan plan) {
        return keep.entrySet().stream().filter(e -> !plan.vehicleOf(e.getKey()).map(e.getValue()::equals).orElse(true)).count();
    }

    /**
     * A mission's own weight: its tasks keep their vehicles under a heavy weight of their own while
     * the operation's is 0, and the other tasks may move as without a term.
     */
    @Test
    void aMissionsOwnWeightKeepsItsTasksAlone() {
        PlanningProblem p = InstanceGenerator.generate("g", 60, 4, 60);
        Map<String, String> keep = flownWith(p, 99);
        Plan free = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(800, 1)));
        // half the tasks (every other one) carry a weight of their own
        Map<String, Double> own = new HashMap<>();
        for (int i = 0; i < p.tasks().size(); i += 2) {
            own.put(p.tasks().get(i).id(), 1e4);
        }
        Map<String, String> ownKeep = new HashMap<>(keep);
        ownKeep.keySet().retainAll(own.keySet());
        Map<String, String> otherKeep = new HashMap<>(keep);
        otherKeep.keySet().removeAll(own.keySet());
        assertThat(moved(ownKeep, free)).as("the free plan moves some of the weighted tasks").isPositive();
        PlanningProblem mixed = p.toBuilder().stability(Stability.NONE, keep, Map.of()).moveWeights(own).build();
        assertThat(mixed.moveWeight(p.tasks().get(0).id())).isEqualTo(1e4);
        assertThat(mixed.moveWeight(p.tasks().get(1).id())).isZero();
        Plan kept = TestProblems.solvedAndValid(mixed, new NativeBackend().solve(mixed, SolveLimits.iterations(800, 1)));
        assertThat(moved(ownKeep, kept)).as("weighted tasks on another vehicle").isZero();
        assertThat(moved(otherKeep, kept)).as("the others still move").isPositive();
        assertThat(kept.stabilityCharge(mixed)).isZero();
        assertThat(free.stabilityCharge(mixed)).isEqualTo(1e4 * moved(ownKeep, free));
    }

    private static void keepsEveryTask(PlanningProblem p) {
        Plan free = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(800, 1)));
        Map<String, String> keep = flownWith(p, 99);
        PlanningProblem stable = p.toBuilder().stability(Stability.moves(1e4, 60), keep, Map.of()).build();
        Plan kept = TestProblems.solvedAndValid(stable, new NativeBackend().solve(stable, SolveLimits.iterations(800, 1)));
        assertThat(moved(keep, free)).as("without the term the two seeds' plans differ").isPositive();
        assertThat(moved(keep, kept)).as("tasks given to another vehicle than the flown plan's").isZero();
        assertThat(kept.unassigned()).hasSameSizeAs(free.unassigned());
        // weight 0: the same search, the same plan
        PlanningProblem zero = p.toBuilder().stability(Stability.NONE, keep, Map.of()).build();
        Plan same = TestProblems.solvedAndValid(zero, new NativeBackend().solve(zero, SolveLimits.iterations(800, 1)));
        assertThat(same.thesisMetric()).isEqualTo(free.thesisMetric());
    }
}
