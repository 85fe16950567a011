package org.uavta.planning.lns;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TestProblems;

/**
 * A fleet that starts far from its work (the JSBSim mapping's shape: two fixed-wings 3-4 km from
 * four strips of twenty 200 m pieces): one task at a time never moves to the second vehicle,
 * since each pays its whole approach before the makespan falls; the split of a route's tail
 * finds the shared plan.
 */
class IdleSplitTest {

    private static PlanningProblem farFromTheStrips() {
        PlanningProblem.Builder b = PlanningProblem.builder("far", Timeline.SIMULATION)
                .vehicle(new ProblemVehicle("UAV_1", Point.of(-3500, -3000), 0, Double.POSITIVE_INFINITY, 30, 40, 45))
                .vehicle(new ProblemVehicle("UAV_2", Point.of(-3000, -3500), 0, Double.POSITIVE_INFINITY, 30, 40, 45));
        double[] ys = {-750, -250, 250, 750};
        for (int s = 0; s < ys.length; s++) {
            for (int p = 0; p < 20; p++) {
                b.task(ProblemTask.flight("M1.s" + (s + 1) + ".p" + (p + 1), "M1", Point.of(-2000 + 200 * p, ys[s]),
                        Point.of(-1800 + 200 * p, ys[s])).asReversible());
            }
        }
        return b.build();
    }

    @Test
    void anIdleVehicleTakesTheTailOfARoute() {
        PlanningProblem p = farFromTheStrips();
        Plan plan = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(300, 7)));
        assertThat(plan.taskSteps("UAV_1")).as("UAV_1's tasks").isNotEmpty();
        assertThat(plan.taskSteps("UAV_2")).as("UAV_2's tasks").isNotEmpty();
        // all on one vehicle: 67.6 s to the area, 400 s of strips, three 12.5 s moves = 505.1, plus the moves: 610.2;
        // two strips each (by hand): 499.1
        assertThat(plan.thesisMetric()).isLessThan(505.0);
    }

    @Test
    void aSplitIsTakenOnlyWhenItImproves() {
        PlanningProblem p = farFromTheStrips();
        Instance in = new Instance(p);
        Solution s = new Solution(in);
        for (int t = 0; t < in.nT; t++) {
            s.routes[0].appendBest(in, t);
            s.routeOf[t] = 0;
        }
        s.reindex(0);
        double before = s.cost(in);
        assertThat(new IdleSplit(in).descend(s)).isTrue();
        assertThat(s.cost(in)).isLessThan(before);
        assertThat(s.routes[1].n).isPositive();
        // a local optimum of the move: nothing more to give
        assertThat(new IdleSplit(in).descend(s)).isFalse();
    }
}
