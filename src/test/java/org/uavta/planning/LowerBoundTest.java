package org.uavta.planning;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.uavta.testkit.InstanceGenerator;
import org.uavta.model.Payload;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.lns.NativeBackend;

/** The proven lower bound: exact on what it can be, never above a valid plan, its two solvers against brute force. */
class LowerBoundTest {

    private static ProblemVehicle vehicle(String id, Point at, double available, double vOpt) {
        return new ProblemVehicle(id, at, available, Double.POSITIVE_INFINITY, 0, vOpt, vOpt + 5, Payload.EMPTY, 0, Double.NaN);
    }

    /** One vehicle, one visit: the bound is the optimum (fly there, visit), so the plan is proven optimal. */
    @Test
    void oneVisitIsBoundedExactly() {
        PlanningProblem p = PlanningProblem.builder("one", Timeline.SIMULATION).objective(Objective.THESIS)
                .vehicle(vehicle("U1", Point.of(0, 0), 2, 10)).task(ProblemTask.visit("v1", "M", Point.of(300, 400), 8)).build();
        LowerBound lb = LowerBound.of(p);
        assertThat(lb.moveTime()).isCloseTo(50, org.assertj.core.data.Offset.offset(1e-6));
        assertThat(lb.makespan()).isCloseTo(2 + 50 + 8, org.assertj.core.data.Offset.offset(1e-5));
        Plan plan = ((PlanningOutcome.Solved) new NativeBackend().solve(p, SolveLimits.iterations(200, 1))).plan();
        assertThat(PlanValidator.validate(p, plan)).isEmpty();
        assertThat(lb.proves(plan.thesisMetric())).isTrue();
        assertThat(lb.gap(plan.thesisMetric())).isLessThan(1e-6);
        // in a tailwind the plan beats the still-air bound: there is none in wind
        PlanningProblem windy = p.toBuilder().wind(org.uavta.model.Wind.of(5, 225)).build();
        assertThatThrownBy(() -> LowerBound.of(windy)).hasMessageContaining("still air only").hasMessageContaining("5.0 m/s from 225 deg");
    }

    /** On random mixed problems (visits, reversible flights, tracks, windows, vehicles of three speeds available at different times), never above the embedded planner's valid plans. */
    @Test
    void neverAboveAValidPlan() {
        for (long seed = 1; seed <= 40; seed++) {
            PlanningProblem g = InstanceGenerator.generate("g" + seed, 4 + (int) (seed % 11), 1 + (int) (seed % 4), seed);
            SplittableRandom r = new SplittableRandom(seed);
            PlanningProblem.Builder b = PlanningProblem.builder(g.name(), g.timeline()).objective(Objective.THESIS);
            g.vehicles().forEach(v -> b.vehicle(new ProblemVehicle(v.id(), v.start(), r.nextInt(3) == 0 ? r.nextInt(120) : 0,
                    v.enduranceEnd(), v.vMin(), v.vOpt(), v.vMax(), v.payload(), v.turnRadius(), v.startHeading())));
            g.tasks().forEach(b::task);
            PlanningProblem p = b.build();
            LowerBound lb = LowerBound.of(p);
            for (long s = 1; s <= 3; s++) {
                PlanningOutcome o = new NativeBackend().solve(p, SolveLimits.iterations(400, s));
                if (o instanceof PlanningOutcome.Solved solved && solved.plan().unassigned().isEmpty()) {
                    assertThat(PlanValidator.validate(p, solved.plan())).isEmpty();
                    assertThat(lb.value()).as("seed %d, plan seed %d: %s", seed, s, lb)
                            .isLessThanOrEqualTo(solved.plan().thesisMetric() + 1e-6);
                }
            }
        }
    }

    @Test
    void theAssignmentIsTheLeastOfAllByBruteForce() {
        SplittableRandom r = new SplittableRandom(7);
        for (int k = 0; k < 30; k++) {
            int n = 1 + r.nextInt(5);
            int m = n + r.nextInt(3);
            double[][] a = new double[n][m];
            for (int i = 0; i < n; i++) {
                for (int j = 0; j < m; j++) {
                    a[i][j] = r.nextInt(8) == 0 ? Double.POSITIVE_INFINITY : r.nextInt(100);
                }
            }
            assertThat(LowerBound.Hungarian.minCost(a)).as("case %d", k).isEqualTo(bruteAssignment(a, 0, new boolean[m]));
        }
    }

    private static double bruteAssignment(double[][] a, int row, boolean[] used) {
        if (row == a.length) {
            return 0;
        }
        double best = Double.POSITIVE_INFINITY;
        for (int j = 0; j < used.length; j++) {
            if (!used[j] && Double.isFinite(a[row][j])) {
                used[j] = true;
                best = Math.min(best, a[row][j] + bruteAssignment(a, row + 1, used));
                used[j] = false;
            }
        }
        return best;
    }

    @Test
    void theArborescenceIsTheLeastTreeByBruteForce() {
        SplittableRandom r = new SplittableRandom(11);
        for (int k = 0; k < 40; k++) {
            int n = 1 + r.nextInt(5);
            double[] root = new double[n];
            double[][] c = new double[n][n];
            for (int i = 0; i < n; i++) {
                root[i] = r.nextInt(4) == 0 ? Double.POSITIVE_INFINITY : 20 + r.nextInt(100);
                for (int j = 0; j < n; j++) {
                    c[i][j] = r.nextInt(6) == 0 ? Double.POSITIVE_INFINITY : r.nextInt(60);
                }
            }
            assertThat(Arborescence.minCost(root, c)).as("case %d", k).isEqualTo(bruteTree(root, c));
        }
    }

    /** Every choice of parents (0 = the root, i+1 = node i) without a cycle. */
    private static double bruteTree(double[] root, double[][] c) {
        int n = root.length;
        int[] parent = new int[n];
        double best = Double.POSITIVE_INFINITY;
        int total = (int) Math.pow(n + 1, n);
        for (int code = 0; code < total; code++) {
            int x = code;
            double cost = 0;
            for (int i = 0; i < n; i++) {
                parent[i] = x % (n + 1);
                x /= n + 1;
                cost += parent[i] == 0 ? root[i] : parent[i] - 1 == i ? Double.POSITIVE_INFINITY : c[parent[i] - 1][i];
            }
            if (!Double.isFinite(cost) || cost >= best) {
                continue;
            }
            boolean acyclic = true;
            for (int i = 0; i < n && acyclic; i++) {
                int y = i;
                for (int steps = 0; steps <= n && y >= 0; steps++) {
                    y = parent[y] - 1;
                }
                acyclic = y < 0;
            }
            if (acyclic) {
                best = cost;
            }
        }
        return best;
    }

    @Test
    void theWorkIsSpreadOverTheVehiclesAsTheyBecomeFree() {
        assertThat(LowerBound.spread(new double[]{0, 0, 0}, 90)).isEqualTo(30);
        // the third vehicle is free only after the others could have done the work
        assertThat(LowerBound.spread(new double[]{0, 0, 100}, 90)).isEqualTo(45);
        assertThat(LowerBound.spread(new double[]{10, 20}, 30)).isEqualTo(30);
    }

    @Test
    void onlyTheThesisMetric() {
        PlanningProblem p = PlanningProblem.builder("w", Timeline.SIMULATION).objective(Objective.WEIGHTED_COMPLETION)
                .vehicle(vehicle("U1", Point.of(0, 0), 0, 10)).task(ProblemTask.visit("v1", "M", Point.of(3, 4), 1)).build();
        assertThatThrownBy(() -> LowerBound.of(p)).hasMessageContaining("thesis' metric only");
    }
}
