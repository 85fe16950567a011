package org.uavta.planning.lns;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.EnumMap;
import java.util.Map;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/** The search's strategy mixes draw each strategy as often as its weight says. */
class StrategyMixTest {

    private static final int DRAWS = 100_000;

    @Test
    void theLargeRuinMixNeverDrawsRandomOrWorstAndMakespanTwiceAsOften() {
        SplittableRandom rng = new SplittableRandom(3);
        Map<RuinStrategy, Integer> n = new EnumMap<>(RuinStrategy.class);
        for (int i = 0; i < DRAWS; i++) {
            n.merge(RuinMix.LARGE.draw(rng), 1, Integer::sum);
        }
        assertThat(n).doesNotContainKeys(RuinStrategy.RANDOM, RuinStrategy.WORST);
        assertThat(n.get(RuinStrategy.MAKESPAN) / (double) DRAWS).isCloseTo(0.4, within(0.01));
        assertThat(n.get(RuinStrategy.RADIAL) / (double) DRAWS).isCloseTo(0.2, within(0.01));
        for (int i = 0; i < 1000; i++) {
            assertThat(RuinMix.ALL.draw(rng)).isNotNull();
        }
        assertThatThrownBy(() -> new RuinMix(Map.of(RuinStrategy.RADIAL, 0))).hasMessageContaining("must not all be 0");
    }

    @Test
    void recreationIsRegret2HalfTheTimeRegret3AndGreedyAQuarterEach() {
        SplittableRandom rng = new SplittableRandom(5);
        Map<RecreateStrategy, Integer> n = new EnumMap<>(RecreateStrategy.class);
        for (int i = 0; i < DRAWS; i++) {
            n.merge(RecreateStrategy.draw(rng), 1, Integer::sum);
        }
        assertThat(n.get(RecreateStrategy.REGRET_2) / (double) DRAWS).isCloseTo(0.5, within(0.01));
        assertThat(n.get(RecreateStrategy.REGRET_3) / (double) DRAWS).isCloseTo(0.25, within(0.01));
        assertThat(n.get(RecreateStrategy.GREEDY) / (double) DRAWS).isCloseTo(0.25, within(0.01));
        assertThat(RecreateStrategy.GREEDY.k()).isEqualTo(1);
    }

    @Test
    void annealingTakesEveryBetterCandidateAndCools() {
        Annealing a = new Annealing(10, 0.1);
        assertThat(a.temperature(0)).isEqualTo(10);
        assertThat(a.temperature(1)).isCloseTo(0.1, within(1e-12));
        assertThat(a.temperature(2)).isCloseTo(0.1, within(1e-12));
        assertThat(a.temperature(0.5)).isCloseTo(1.0, within(1e-12));
        SplittableRandom rng = new SplittableRandom(1);
        assertThat(a.accepts(9, 10, 1e-12, rng)).isTrue();
        assertThat(a.accepts(20, 10, 1e-12, rng)).isFalse();
    }
}
