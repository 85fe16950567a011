package org.uavta.bench;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.lns.NativeBackend;

/** The replan bench's paired backend: each problem also from scratch, and warm with a third of the iterations. */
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
        ReplanBench.Paired plain = new ReplanBench.Paired(new NativeBackend(), new NativeBackend());
        plain.solve(p, SolveLimits.iterations(900, 1));
        assertThat(plain.inAThird).isEmpty();
    }
}
