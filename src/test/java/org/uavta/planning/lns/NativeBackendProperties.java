package org.uavta.planning.lns;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.uavta.planning.Objective;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TestProblems;
import org.uavta.planning.Unassigned;

/** Over random fleets and task sets: every plan validates and every left-out task has a true reason. */
class NativeBackendProperties {

    @Property(tries = 120, seed = "20261213")
    void everyPlanIsValidAndEveryReasonTrue(@ForAll @IntRange(min = 1, max = 25) int tasks,
                                            @ForAll @IntRange(min = 1, max = 5) int vehicles,
                                            @ForAll long instanceSeed, @ForAll boolean weighted) {
        PlanningProblem p = BruteForceTest.randomInstance(new SplittableRandom(instanceSeed), tasks, vehicles,
                weighted ? Objective.WEIGHTED_COMPLETION : Objective.THESIS);
        Plan plan = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(150, instanceSeed)));
        for (Unassigned u : plan.unassigned()) {
            ProblemTask t = p.task(u.taskId()).orElseThrow();
            boolean anyCapable = p.vehicles().stream().anyMatch(t::capable);
            switch (u.reason()) {
                case NO_CAPABLE_VEHICLE -> assertThat(anyCapable).as(u.toString()).isFalse();
                case WINDOW_UNREACHABLE -> assertThat(p.vehicles().stream().filter(t::capable)
                        .noneMatch(v -> aloneEnd(p, v, t) <= t.latest() + 1e-6)).as(u.toString()).isTrue();
                case ENDURANCE -> assertThat(p.vehicles().stream().filter(t::capable)
                        .noneMatch(v -> aloneEnd(p, v, t) <= Math.min(t.latest(), v.enduranceEnd()) + 1e-6)).as(u.toString()).isTrue();
                case CONFLICT -> assertThat(p.vehicles().stream().filter(t::capable)
                        .anyMatch(v -> aloneEnd(p, v, t) <= Math.min(t.latest(), v.enduranceEnd()) + 1e-6)).as(u.toString()).isTrue();
            }
        }
    }

    /** Earliest end of the task by a vehicle that does nothing else. */
    private static double aloneEnd(PlanningProblem p, ProblemVehicle v, ProblemTask t) {
        double best = Double.POSITIVE_INFINITY;
        for (int dir = 0; dir < (t.reversible() ? 2 : 1); dir++) {
            var entry = dir == 0 ? t.a() : t.b();
            double s = Math.max(v.availableFrom() + p.travel().distance(v.start(), entry) / v.vOpt(), Math.max(0, t.earliest()));
            best = Math.min(best, s + t.duration(v));
        }
        return best;
    }
}
