package org.uavta.planning.lns;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Arrays;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.uavta.testkit.InstanceGenerator;

class RouteTest {

    private static final Instance IN = new Instance(InstanceGenerator.generate("gen-80-2", 80, 2, 7));

    private static void assertSameSchedule(Route a, Route b) {
        assertThat(a.n).isEqualTo(b.n);
        int n = a.n;
        assertThat(Arrays.copyOf(a.start, n)).containsExactly(Arrays.copyOf(b.start, n));
        assertThat(Arrays.copyOf(a.end, n)).containsExactly(Arrays.copyOf(b.end, n));
        assertThat(Arrays.copyOf(a.latestStart, n)).containsExactly(Arrays.copyOf(b.latestStart, n));
        assertThat(Arrays.copyOf(a.fa, n + 1)).containsExactly(Arrays.copyOf(b.fa, n + 1));
        assertThat(Arrays.copyOf(a.fb, n + 1)).containsExactly(Arrays.copyOf(b.fb, n + 1));
        assertThat(Arrays.copyOf(a.linkIn, n)).containsExactly(Arrays.copyOf(b.linkIn, n));
        assertThat(Arrays.copyOf(a.entryPt, n)).containsExactly(Arrays.copyOf(b.entryPt, n));
        assertThat(Arrays.copyOf(a.exitPt, n)).containsExactly(Arrays.copyOf(b.exitPt, n));
        assertThat(a.endTime).isEqualTo(b.endTime);
        assertThat(a.moveTime).isEqualTo(b.moveTime);
        assertThat(a.weighted).isEqualTo(b.weighted);
    }

    @Test
    void anUpdateFromTheFirstChangedTaskGivesExactlyTheFullUpdate() {
        SplittableRandom rng = new SplittableRandom(11);
        int changed = 0;
        for (int trial = 0; trial < 2000; trial++) {
            Route r = new Route(rng.nextInt(IN.nV), 4);
            int len = rng.nextInt(25);
            for (int i = 0; i < len; i++) {
                int t = rng.nextInt(IN.nT);
                r.insert(r.n, t, rng.nextInt(IN.modeCount[t]));
            }
            boolean feasibleBefore = r.update(IN);
            Route partial = r.copy();
            int from;
            if (r.n > 0 && rng.nextBoolean()) {
                // remove one or more tasks, the first at index from
                from = rng.nextInt(r.n);
                int count = 1 + rng.nextInt(Math.min(3, r.n - from));
                for (int k = count - 1; k >= 0; k--) {
                    partial.removeAt(from + k);
                }
            } else {
                from = rng.nextInt(r.n + 1);
                int t = rng.nextInt(IN.nT);
                partial.insert(from, t, rng.nextInt(IN.modeCount[t]));
            }
            Route full = partial.copy();
            boolean okFull = full.update(IN);
            boolean okPartial = partial.update(IN, from);
            assertSameSchedule(partial, full);
            if (feasibleBefore) {
                // the kept prefix was feasible: both judge the changed route alike
                assertThat(okPartial).isEqualTo(okFull);
                changed++;
            }
        }
        assertThat(changed).as("trials on routes feasible before the change").isGreaterThan(100);
    }
}
