package org.uavta.bench;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class ConvergenceTest {

    @Test
    void pairedSummaryCountsTheSeedsWithinTheTarget() {
        // six gaps of about 1-2.4 %, against long runs of 100
        Convergence c = new Convergence(new double[]{101.12, 101.15, 100.87, 101.76, 101.85, 102.37},
                new double[]{100, 100, 100, 100, 100, 100});
        assertThat(c.summary("10 s", "60 s", 2.0).get(0)).isEqualTo(
                "convergence over 6 seeds: 10 s is 1.52 % above 60 s on average (0.87 to 2.37 %); 5 of 6 within 2 %");
        assertThat(c.pairedWithin(2.0)).isEqualTo(5);
        // the long runs do not vary: no correlation to speak of
        assertThat(c.correlation()).isNaN();
    }

    @Test
    void againstTheSearchEachShortRunMeetsTheMeanOfTheLongOnes() {
        // seed 2's long run is lucky: paired it fails, against the long mean (99.5) it is 3.5 % above too,
        // seed 1's is 1.0 % above its own and 1.5 % above the mean
        Convergence c = new Convergence(new double[]{101, 103}, new double[]{100, 99});
        assertThat(c.pairedGaps()).containsExactly(new double[]{1.0, 100 * (103 / 99.0 - 1)}, within(1e-9));
        assertThat(c.meanGap()).isCloseTo(100 * (102 / 99.5 - 1), within(1e-9));
        // sd 1.414 and 0.707: 1.96 * sqrt(2 / 2 + 0.5 / 2) / 99.5
        assertThat(c.meanGapHalfWidth()).isCloseTo(100 * 1.96 * Math.sqrt(1.25) / 99.5, within(1e-9));
        assertThat(c.correlation()).isCloseTo(-1.0, within(1e-12));
        assertThat(c.withinOfLongMean(2.0)).isEqualTo(1);
        assertThat(c.withinOfLongMean(3.6)).isEqualTo(2);
        assertThat(c.summary("10 s", "60 s", 2.0)).hasSize(3).element(2).asString()
                .isEqualTo("  against the search: mean 10 s 2.51 % above mean 60 s (95 % interval 0.31 to 4.71 %); "
                        + "1 of 2 runs of 10 s within 2 % of the 60 s mean (worst 3.52 %)");
        assertThat(c.summary("10 s", "60 s", 2.0).get(1))
                .isEqualTo("  10 s: mean 102.00, sd 1.41; 60 s: mean 99.50, sd 0.71; correlation of a seed's two results -1.00");
    }

    @Test
    void oneSeedHasOnlyThePairedLineAndRunsMustPair() {
        assertThat(new Convergence(new double[]{101}, new double[]{100}).summary("10 s", "60 s", 2.0)).hasSize(1);
        assertThat(new Convergence(new double[]{101}, new double[]{100}).meanGapHalfWidth()).isNaN();
        assertThatThrownBy(() -> new Convergence(new double[]{1, 2}, new double[]{1}))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("2 and 1");
        assertThatThrownBy(() -> new Convergence(new double[0], new double[0])).isInstanceOf(IllegalArgumentException.class);
    }
}
