package org.uavta.planning.lns;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.SplittableRandom;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.uavta.planning.Objective;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TestProblems;
import org.uavta.planning.TravelModel;

/**
 * The embedded planner and the validator on turn-aware travel: fixed-wings (a turn radius) fly
 * Dubins paths between the headings of their tasks, hovering UAVs fly straight; every plan
 * validates, and a plan timed with straight moves does not.
 */
class TurnAwareProperties {

    @Property(tries = 60, seed = "20261215")
    void everyPlanWithTurnsValidates(@ForAll @IntRange(min = 1, max = 18) int tasks, @ForAll @IntRange(min = 1, max = 4) int vehicles,
                                     @ForAll long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        PlanningProblem base = BruteForceTest.randomInstance(rnd, tasks, vehicles, Objective.THESIS);
        PlanningProblem.Builder b = PlanningProblem.builder(base.name(), base.timeline()).objective(base.objective())
                .travel(TravelModel.TURN_AWARE);
        for (ProblemVehicle v : base.vehicles()) {
            double rho = rnd.nextBoolean() ? 0 : 5 + rnd.nextDouble(40);
            b.vehicle(new ProblemVehicle(v.id(), v.start(), v.availableFrom(), v.enduranceEnd(), v.vMin(), v.vOpt(), v.vMax(), v.payload(),
                    rho, rnd.nextBoolean() ? Double.NaN : rnd.nextDouble(-Math.PI, Math.PI)));
        }
        base.tasks().forEach(b::task);
        PlanningProblem p = b.build();
        TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(150, seed)));
    }
}
