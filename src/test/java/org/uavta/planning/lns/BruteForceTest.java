package org.uavta.planning.lns;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.Objective;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TestProblems;

/**
 * On tiny instances (up to 7 tasks, 2 or 3 vehicles, windows, both directions, a track task)
 * the embedded planner finds the optimum that an exhaustive enumeration of every assignment,
 * order and direction finds. Starting every task as early as possible is optimal for a fixed
 * sequence under both objectives, so the enumeration only has to try sequences.
 */
class BruteForceTest {

    private static final double[][] TYPES = {{0, 7, 10}, {5, 15, 20}, {10, 30, 35}};

    static PlanningProblem randomInstance(SplittableRandom rnd, int nTasks, int nVehicles, Objective objective) {
        PlanningProblem.Builder b = PlanningProblem.builder("tiny", Timeline.SIMULATION).objective(objective);
        for (int v = 0; v < nVehicles; v++) {
            double[] t = TYPES[rnd.nextInt(3)];
            double endurance = rnd.nextInt(4) == 0 ? 150 + rnd.nextInt(150) : Double.POSITIVE_INFINITY;
            b.vehicle(new ProblemVehicle("V" + v, pt(rnd), rnd.nextInt(3) == 0 ? rnd.nextInt(20) : 0, endurance, t[0], t[1], t[2]));
        }
        boolean track = rnd.nextBoolean();
        for (int i = 0; i < nTasks; i++) {
            Point a = pt(rnd);
            double early = rnd.nextInt(3) == 0 ? rnd.nextInt(60) : 0;
            double late = rnd.nextInt(3) == 0 ? early + 20 + rnd.nextInt(120) : Double.POSITIVE_INFINITY;
            if (track && i == nTasks - 1) {
                double lo = 4 + rnd.nextInt(10);
                b.task(ProblemTask.track("t" + i, "T", a, lo, lo + rnd.nextInt(15)).withWindow(0, late).withPriority(10));
            } else if (rnd.nextBoolean()) {
                Point c = Point.of(a.x() + 50 + rnd.nextInt(150), a.y() + rnd.nextInt(100) - 50);
                b.task(ProblemTask.flight("t" + i, "M", a, c).withReversible(rnd.nextBoolean()).withWindow(early, late)
                        .withPriority(1 + rnd.nextInt(3)));
            } else {
                b.task(ProblemTask.visit("t" + i, "M", a, 1 + rnd.nextInt(10)).withWindow(early, late).withPriority(1 + rnd.nextInt(3)));
            }
        }
        return b.build();
    }

    private static Point pt(SplittableRandom rnd) {
        return Point.of(rnd.nextInt(601) - 300, rnd.nextInt(601) - 300);
    }

    /** Exhaustive optimum: {fewest unassigned, lowest objective}. */
    static final class Exhaustive {
        final Instance in;
        final int[] routeLen;
        final int[][] seqTask;
        final int[][] seqMode;
        final double[] routeEnd;
        final double[] routeMove;
        final double[] routeW;
        final boolean[] used;
        String bestRoutes = "";
        int bestUnassigned = Integer.MAX_VALUE;
        double bestCost = Double.POSITIVE_INFINITY;

        Exhaustive(PlanningProblem p) {
            in = new Instance(p);
            routeLen = new int[in.nV];
            seqTask = new int[in.nV][in.nT];
            seqMode = new int[in.nV][in.nT];
            routeEnd = new double[in.nV];
            routeMove = new double[in.nV];
            routeW = new double[in.nV];
            used = new boolean[in.nT];
        }

        void run() {
            extend(0, 0);
        }

        /** Extends the route of vehicle v (or closes it and moves to v + 1). */
        private void extend(int v, int placed) {
            if (v == in.nV) {
                double makespan = 0;
                double move = 0;
                double w = 0;
                for (int i = 0; i < in.nV; i++) {
                    if (routeLen[i] > 0) {
                        makespan = Math.max(makespan, routeEnd[i]);
                    }
                    move += routeMove[i];
                    w += routeW[i];
                }
                int unassigned = in.nT - placed;
                double cost = in.objective.cost(makespan, move, w);
                if (unassigned < bestUnassigned || (unassigned == bestUnassigned && cost < bestCost)) {
                    bestUnassigned = unassigned;
                    bestCost = cost;
                    StringBuilder sb = new StringBuilder();
                    for (int i = 0; i < in.nV; i++) {
                        sb.append("V").append(i).append(":");
                        for (int j = 0; j < routeLen[i]; j++) {
                            sb.append(" t").append(seqTask[i][j]).append("/").append(seqMode[i][j]);
                        }
                        sb.append("; ");
                    }
                    bestRoutes = sb.toString();
                }
                return;
            }
            extend(v + 1, placed);
            int n = routeLen[v];
            if (n > 0 && in.track[seqTask[v][n - 1]]) {
                return;
            }
            double t = n == 0 ? in.vAvail[v] : routeEnd[v];
            int at = n == 0 ? in.vStart[v] : in.exit[seqTask[v][n - 1]][seqMode[v][n - 1]];
            for (int k = 0; k < in.nT; k++) {
                if (used[k] || !in.capable[v][k]) {
                    continue;
                }
                for (int m = 0; m < in.modeCount[k]; m++) {
                    double tr = in.travel(v, at, in.entry[k][m]);
                    double s = Math.max(t + tr, in.earliest[k]);
                    double e = s + in.duration(v, k, m);
                    if (e > in.latest[k] + 1e-9 || e > in.vEndCap[v] + 1e-9) {
                        continue;
                    }
                    double oldEnd = routeEnd[v];
                    double oldMove = routeMove[v];
                    double oldW = routeW[v];
                    used[k] = true;
                    seqTask[v][n] = k;
                    seqMode[v][n] = m;
                    routeLen[v] = n + 1;
                    routeEnd[v] = e;
                    routeMove[v] += tr;
                    routeW[v] += in.priority[k] * e;
                    extend(v, placed + 1);
                    used[k] = false;
                    routeLen[v] = n;
                    routeEnd[v] = oldEnd;
                    routeMove[v] = oldMove;
                    routeW[v] = oldW;
                }
            }
        }
    }

    private static void compare(long seed, int nTasks, int nVehicles, Objective objective) {
        PlanningProblem p = randomInstance(new SplittableRandom(seed), nTasks, nVehicles, objective);
        Exhaustive ex = new Exhaustive(p);
        ex.run();
        Plan plan = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(1500, seed)));
        assertThat(plan.unassigned()).as("unassigned, instance seed %d", seed).hasSize(ex.bestUnassigned);
        assertThat(plan.cost(p)).as("cost, instance seed %d (%d tasks, %d vehicles, %s)", seed, nTasks, nVehicles, objective.name())
                .withFailMessage("instance seed %d: plan %s costs %s; the optimum %s costs %s", seed,
                        org.uavta.planning.PlanJson.write(plan), plan.cost(p), ex.bestRoutes, ex.bestCost)
                .isCloseTo(ex.bestCost, org.assertj.core.data.Offset.offset(1e-6));
    }

    @Test
    void thesisMetricEqualsTheExhaustiveOptimum() {
        List<long[]> cases = new ArrayList<>();
        for (long seed = 1; seed <= 40; seed++) {
            cases.add(new long[]{seed, 4 + seed % 4, 2 + seed % 2});
        }
        for (long[] c : cases) {
            compare(c[0], (int) c[1], (int) c[2], Objective.THESIS);
        }
    }

    @Test
    void weightedCompletionEqualsTheExhaustiveOptimum() {
        for (long seed = 101; seed <= 125; seed++) {
            compare(seed, 4 + (int) (seed % 3), 2 + (int) (seed % 2), Objective.WEIGHTED_COMPLETION);
        }
    }
}
