package org.uavta.planning.lns;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.uavta.testkit.InstanceGenerator;
import org.uavta.planning.PlanningProblem;

class SoftMakespanTest {

    /** A solution of a generated instance with each vehicle's tasks in index order, some routes left empty. */
    private static Solution someSolution(Instance in, long seed) {
        Solution s = new Solution(in);
        SplittableRandom r = new SplittableRandom(seed);
        for (int t = 0; t < in.nT; t++) {
            int v = r.nextInt(in.nV);
            if (v % 4 == 3 || in.track[t] || !in.capable[v][t]) {
                continue;
            }
            Route route = s.routes[v];
            route.insert(route.n, t, 0);
            s.routeOf[t] = v;
        }
        for (Route route : s.routes) {
            route.update(in);
        }
        return s;
    }

    @Test
    void liesBetweenTheMakespanAndTheMakespanPlusTLogRoutes() {
        PlanningProblem p = InstanceGenerator.generate("gen-60-8", 60, 8, 60);
        Instance in = new Instance(p);
        for (long seed = 1; seed <= 20; seed++) {
            Solution s = someSolution(in, seed);
            int nonEmpty = 0;
            for (Route r : s.routes) {
                nonEmpty += r.n > 0 ? 1 : 0;
            }
            for (double t : new double[]{0.5, 5, 50}) {
                double v = new SoftMakespan(t).of(s).value();
                assertThat(v).isGreaterThanOrEqualTo(s.makespan() - 1e-9)
                        .isLessThanOrEqualTo(s.makespan() + t * Math.log(nonEmpty) + 1e-9);
            }
            // a smoothing far below the gaps between route ends is the makespan itself
            assertThat(new SoftMakespan(1e-3).of(s).value()).isCloseTo(s.makespan(), within(1e-2));
        }
    }

    @Test
    void aChangedRouteUpdatesTheSumAsARecomputationWould() {
        PlanningProblem p = InstanceGenerator.generate("gen-60-8", 60, 8, 60);
        Instance in = new Instance(p);
        Solution s = someSolution(in, 7);
        SoftMakespan sm = new SoftMakespan(20).of(s);
        // the route that ends last loses its last task: the value must fall
        Route r = s.routes[0];
        for (Route x : s.routes) {
            if (x.endTime > r.endTime) {
                r = x;
            }
        }
        double old = sm.own(r);
        // the value predicted for the route's new end, before the change
        r.removeAt(r.n - 1);
        r.update(in);
        double predicted = sm.with(old, sm.own(r));
        sm.changed(old, r);
        assertThat(sm.value()).isCloseTo(predicted, within(1e-9));
        SoftMakespan fresh = new SoftMakespan(20);
        fresh.of(s);
        assertThat(sm.value()).isCloseTo(fresh.value(), within(1e-9));
        assertThat(sm.value()).isLessThan(new SoftMakespan(20).of(someSolution(in, 7)).value());
    }
}
