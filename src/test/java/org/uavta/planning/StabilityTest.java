package org.uavta.planning;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.HashMap;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.uavta.bench.InstanceGenerator;
import org.uavta.planning.lns.NativeBackend;

/** The stability term: the search keeps tasks with the vehicle the flown plan gave them, at a price it reports. */
class StabilityTest {

    @Test
    void aHeavyWeightKeepsEveryTaskWithItsVehicleAndAZeroWeightChangesNothing() {
        keepsEveryTask(InstanceGenerator.generate("g", 60, 4, 60));
    }

    /** Above 200 tasks the tail exchange runs too: it must price the term as well. */
    @Test
    void theTailExchangeOfLargeProblemsKeepsThemToo() {
        keepsEveryTask(InstanceGenerator.generate("g", 240, 6, 240));
    }

    private static void keepsEveryTask(PlanningProblem p) {
        Plan free = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(800, 1)));
        // the "flown" plan: every task with the vehicle of a plan made with another seed
        Plan other = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(800, 99)));
        Map<String, String> keep = new HashMap<>();
        for (String v : other.routes().keySet()) {
            other.taskSteps(v).forEach(s -> keep.put(s.taskId(), v));
        }
        PlanningProblem stable = p.toBuilder().stability(1e4, keep).build();
        Plan kept = TestProblems.solvedAndValid(stable, new NativeBackend().solve(stable, SolveLimits.iterations(800, 1)));
        long moved = keep.entrySet().stream().filter(e -> !kept.vehicleOf(e.getKey()).map(e.getValue()::equals).orElse(true)).count();
        long movedFree = keep.entrySet().stream().filter(e -> !free.vehicleOf(e.getKey()).map(e.getValue()::equals).orElse(true)).count();
        assertThat(movedFree).as("without the term the two seeds' plans differ").isPositive();
        assertThat(moved).as("tasks given to another vehicle than the flown plan's").isZero();
        assertThat(kept.unassigned()).hasSameSizeAs(free.unassigned());
        // weight 0: the same search, the same plan
        PlanningProblem zero = p.toBuilder().stability(0, keep).build();
        Plan same = TestProblems.solvedAndValid(zero, new NativeBackend().solve(zero, SolveLimits.iterations(800, 1)));
        assertThat(same.thesisMetric()).isEqualTo(free.thesisMetric());
    }
}
