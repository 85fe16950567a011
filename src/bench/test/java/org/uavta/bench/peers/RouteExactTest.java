package org.uavta.bench.peers;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.time.Duration;
import java.util.Optional;
import java.util.Random;

import org.junit.jupiter.api.Test;
import org.uavta.bench.ExactSolver;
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
 * Branch-and-price over routes against enumeration and against CP-SAT: on small random instances
 * without windows (flights one way or both, visits, a track, three vehicles of other speeds, one
 * of them free later and one with a home and an endurance that may bind), its proven optimum is
 * the best valid plan of every assignment, order and direction, its plan passes the validator,
 * and its bound never exceeds a valid plan; on a 3 x 3 grid it proves what CP-SAT proves.
 */
class RouteExactTest {

    private static final Duration BUDGET = Duration.ofSeconds(30);

    @Test
    void theProvenOptimumIsTheBestOfEveryPlanOnSmallInstances() {
        Random rnd = new Random(20261224);
        int optimal = 0;
        int boundOnly = 0;
        for (int k = 0; k < 30; k++) {
            boolean tight = k % 3 == 2;
            PlanningProblem p = instance(rnd, tight);
            assertThat(new RouteExact().unsupported(p)).as("instance " + k).isEmpty();
            double best = Enumeration.best(p);
            ExactSolver.Result r = new RouteExact().solve(p, Optional.empty(), BUDGET, 2);
            assertThat(r.bound()).as("instance " + k + ": the bound is below every valid plan").isLessThanOrEqualTo(best + 1e-6);
            if (!tight) {
                assertThat(r.status()).as("instance " + k).isEqualTo("OPTIMAL");
            }
            if (r.optimal()) {
                Plan plan = r.plan().orElseThrow();
                assertThat(PlanValidator.validate(p, plan)).as("instance " + k).isEmpty();
                assertThat(plan.thesisMetric()).as("instance " + k + ": the exact plan is the best one").isCloseTo(best, within(1e-3));
                assertThat(r.bound()).as("instance " + k).isCloseTo(best, within(1e-2));
                optimal++;
            } else {
                // only where the endurance may bind: a relaxed optimum that breaks it is a bound, not a plan
                assertThat(tight).as("instance " + k + ": " + r.status()).isTrue();
                assertThat(r.status()).as("instance " + k).isIn("FEASIBLE", "UNKNOWN", "INFEASIBLE");
                if (r.plan().isPresent()) {
                    assertThat(PlanValidator.validate(p, r.plan().get())).as("instance " + k).isEmpty();
                    assertThat(r.plan().get().thesisMetric()).as("instance " + k).isGreaterThanOrEqualTo(best - 1e-6);
                }
                boundOnly++;
            }
        }
        assertThat(optimal).as("instances proven optimal").isGreaterThanOrEqualTo(20);
        assertThat(optimal + boundOnly).isEqualTo(30);
    }

    @Test
    void itProvesWhatCpSatProvesOnAGrid() {
        PlanningProblem.Builder b = PlanningProblem.builder("grid-9", Timeline.SIMULATION).objective(Objective.THESIS);
        b.vehicle(ProblemVehicle.builder("fast", Point.of(0, -50)).speeds(10, 30, 35).build());
        b.vehicle(ProblemVehicle.builder("left", Point.of(-50, -175)).speeds(5, 15, 20).build());
        b.vehicle(ProblemVehicle.builder("right", Point.of(50, -175)).speeds(5, 15, 20).build());
        for (int i = 0; i < 9; i++) {
            b.task(ProblemTask.visit("v" + i, "ME", Point.of(-200 + 200 * (i % 3), -450 + 200 * (i / 3)), 8));
        }
        PlanningProblem p = b.build();
        ExactSolver.Result routes = new RouteExact().solve(p, Optional.empty(), BUDGET, 2);
        ExactSolver.Result cpSat = new CpSatExact().solve(p, Optional.empty(), Duration.ofSeconds(60), 2);
        assertThat(routes.status()).isEqualTo("OPTIMAL");
        assertThat(cpSat.status()).isEqualTo("OPTIMAL");
        assertThat(PlanValidator.validate(p, routes.plan().orElseThrow())).isEmpty();
        assertThat(routes.plan().orElseThrow().thesisMetric()).isCloseTo(cpSat.plan().orElseThrow().thesisMetric(), within(0.02));
    }

    @Test
    void itDeclinesWhatItsTablesAreNotExactFor() {
        PlanningProblem.Builder b = PlanningProblem.builder("windows", Timeline.SIMULATION).objective(Objective.THESIS);
        b.vehicle(ProblemVehicle.builder("u", Point.of(0, 0)).speeds(5, 15, 20).build());
        b.task(ProblemTask.visit("v", "M", Point.of(100, 0), 5).withWindow(30, 90));
        assertThat(new RouteExact().unsupported(b.build())).get().asString().contains("time windows (v)");
        PlanningProblem.Builder t = PlanningProblem.builder("turns", Timeline.SIMULATION).objective(Objective.THESIS)
                .travel(TravelModel.TURN_AWARE);
        t.vehicle(ProblemVehicle.builder("u", Point.of(0, 0)).speeds(10, 20, 25).turns(30, 0).build());
        t.task(ProblemTask.visit("v", "M", Point.of(100, 0), 5));
        assertThat(new RouteExact().unsupported(t.build())).get().asString().isEqualTo("turn-aware travel");
    }

    /** Four or five tasks (and maybe a track) and three vehicles, at random; {@code tight}: an endurance that may bind. */
    private static PlanningProblem instance(Random rnd, boolean tight) {
        PlanningProblem.Builder b = PlanningProblem.builder("small", Timeline.SIMULATION).objective(Objective.THESIS);
        b.vehicle(ProblemVehicle.builder("fast", Point.of(rnd.nextInt(200), rnd.nextInt(200))).speeds(10, 20, 25)
                .enduranceEnd(tight ? 40 + rnd.nextInt(60) : 10_000).home(Optional.of(Point.of(0, 0))).build());
        b.vehicle(ProblemVehicle.builder("slow", Point.of(rnd.nextInt(200), rnd.nextInt(200))).speeds(0, 8, 10)
                .availableFrom(rnd.nextInt(10)).build());
        b.vehicle(ProblemVehicle.builder("mid", Point.of(rnd.nextInt(200), rnd.nextInt(200))).speeds(0, 12, 14).build());
        int n = 4 + rnd.nextInt(2);
        for (int i = 0; i < n; i++) {
            Point a = Point.of(rnd.nextInt(400) - 100, rnd.nextInt(400) - 100);
            b.task(switch (rnd.nextInt(3)) {
                case 0 -> ProblemTask.flight("F" + i, "M", a, Point.of(a.x() + 50 + rnd.nextInt(100), a.y() + rnd.nextInt(60) - 30));
                case 1 -> ProblemTask.flight("R" + i, "M", a, Point.of(a.x() + rnd.nextInt(60) - 30, a.y() + 50 + rnd.nextInt(100))).asReversible();
                default -> ProblemTask.visit("V" + i, "M", a, 2 + rnd.nextInt(8));
            });
        }
        if (rnd.nextBoolean()) {
            b.task(ProblemTask.track("T", "MT", Point.of(rnd.nextInt(300), rnd.nextInt(300)), 5, 9));
        }
        return b.build();
    }
}
