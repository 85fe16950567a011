package org.uavta.bench.peers;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.time.Duration;
import java.util.Optional;
import java.util.Random;

import org.junit.jupiter.api.Test;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.Objective;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanValidator;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.TravelModel;

/**
 * The exact model against enumeration: on small random instances (flights one way or both,
 * visits, a track, windows, endurance with a home, two vehicles of other speeds, straight and
 * turn-aware travel) CP-SAT's proven optimum is the best valid plan of every assignment, order
 * and direction, and its plan passes the plan validator.
 */
class CpSatExactTest {

    @Test
    void theProvenOptimumIsTheBestOfEveryPlanOnSmallInstances() {
        Random rnd = new Random(20261223);
        int compared = 0;
        int infeasible = 0;
        for (int k = 0; k < 30; k++) {
            PlanningProblem p = instance(rnd, k % 2 == 0 ? TravelModel.STRAIGHT_LINE : TravelModel.TURN_AWARE);
            double best = Enumeration.best(p);
            org.uavta.bench.ExactSolver.Result r = new CpSatExact().solve(p, Optional.empty(), Duration.ofSeconds(20), 2);
            if (!Double.isFinite(best)) {
                assertThat(r.status()).as("instance " + k + ": no valid plan, so none proven").isIn("INFEASIBLE", "OPTIMAL");
                if (r.plan().isPresent()) {
                    // the model relaxes times by a millisecond a step: a plan on the edge of a window may pass it
                    assertThat(PlanValidator.validate(p, r.plan().get())).as("instance " + k).isNotEmpty();
                }
                infeasible++;
                continue;
            }
            assertThat(r.status()).as("instance " + k).isEqualTo("OPTIMAL");
            Plan plan = r.plan().orElseThrow();
            assertThat(PlanValidator.validate(p, plan)).as("instance " + k).isEmpty();
            assertThat(plan.thesisMetric()).as("instance " + k + ": the exact plan is the best one").isCloseTo(best, within(0.02));
            assertThat(r.bound()).as("instance " + k + ": the bound is below every valid plan").isLessThanOrEqualTo(best + 1e-6);
            compared++;
        }
        assertThat(compared).as("instances with a plan").isGreaterThanOrEqualTo(20);
        assertThat(compared + infeasible).isEqualTo(30);
        assertThat(org.uavta.bench.ExactSolver.all()).as("found as services").extracting(org.uavta.bench.ExactSolver::name).containsExactly("routes", "CP-SAT");
    }

    @Test
    void theEmbeddedPlannersPlanAsAHintGivesTheSameOptimum() {
        PlanningProblem p = instance(new Random(5), TravelModel.STRAIGHT_LINE);
        org.uavta.bench.ExactSolver.Result cold = new CpSatExact().solve(p, Optional.empty(), Duration.ofSeconds(20), 2);
        org.uavta.bench.ExactSolver.Result warm = new CpSatExact().solve(p, cold.plan(), Duration.ofSeconds(20), 2);
        assertThat(warm.status()).isEqualTo("OPTIMAL");
        assertThat(warm.plan().orElseThrow().thesisMetric()).isCloseTo(cold.plan().orElseThrow().thesisMetric(), within(0.02));
    }

    /** Four or five tasks and two vehicles, at random. */
    private static PlanningProblem instance(Random rnd, TravelModel travel) {
        PlanningProblem.Builder b = PlanningProblem.builder("small", Timeline.SIMULATION).objective(Objective.THESIS).travel(travel);
        Point home = Point.of(0, 0);
        b.vehicle(ProblemVehicle.builder("fast", Point.of(rnd.nextInt(200), rnd.nextInt(200))).speeds(10, 20, 25)
                .turns(travel.turnAware() ? 30 : 0, rnd.nextDouble() * 2 * Math.PI).enduranceEnd(150 + rnd.nextInt(200))
                .home(Optional.of(home)).build());
        b.vehicle(ProblemVehicle.builder("slow", Point.of(rnd.nextInt(200), rnd.nextInt(200))).speeds(0, 8, 10)
                .availableFrom(rnd.nextInt(10)).build());
        int n = 4 + rnd.nextInt(2);
        for (int i = 0; i < n; i++) {
            Point a = Point.of(rnd.nextInt(400) - 100, rnd.nextInt(400) - 100);
            ProblemTask t = switch (rnd.nextInt(3)) {
                case 0 -> ProblemTask.flight("F" + i, "M", a, Point.of(a.x() + 50 + rnd.nextInt(100), a.y() + rnd.nextInt(60) - 30));
                case 1 -> ProblemTask.flight("R" + i, "M", a, Point.of(a.x() + rnd.nextInt(60) - 30, a.y() + 50 + rnd.nextInt(100))).asReversible();
                default -> ProblemTask.visit("V" + i, "M", a, 2 + rnd.nextInt(8));
            };
            if (rnd.nextInt(3) == 0) {
                double from = rnd.nextInt(40);
                t = t.withWindow(from, from + 40 + rnd.nextInt(120));
            }
            b.task(t);
        }
        if (rnd.nextBoolean()) {
            b.task(ProblemTask.track("T", "MT", Point.of(rnd.nextInt(300), rnd.nextInt(300)), 5, 9));
        }
        return b.build();
    }
}
