package org.uavta.planning.lns;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;

class TailExchangeTest {

    private static final double INF = Double.POSITIVE_INFINITY;

    private static ProblemTask visit(String id, double x, double latest) {
        return ProblemTask.visit(id, "M", Point.of(x, 0), 1).withWindow(0, latest);
    }

    /** A solution with the given task orders per vehicle, mode 0 throughout. */
    private static Solution solution(Instance in, int[]... routes) {
        Solution s = new Solution(in);
        for (int v = 0; v < routes.length; v++) {
            for (int t : routes[v]) {
                s.routes[v].insert(s.routes[v].n, t, 0);
                s.routeOf[t] = v;
            }
            assertThat(s.routes[v].update(in)).as("route %d feasible", v).isTrue();
            s.reindex(v);
        }
        return s;
    }

    private static int[] tasks(Route r) {
        int[] out = new int[r.n];
        System.arraycopy(r.task, 0, out, 0, r.n);
        return out;
    }

    @Test
    void crossedRoutesAreUncrossed() {
        PlanningProblem p = PlanningProblem.builder("crossed", Timeline.SIMULATION)
                .vehicle(new ProblemVehicle("V1", Point.of(0, 0), 0, 1e6, 5, 10, 15))
                .vehicle(new ProblemVehicle("V2", Point.of(1000, 0), 0, 1e6, 5, 10, 15))
                .task(visit("t0", 100, INF)).task(visit("t1", 200, INF)).task(visit("t2", 900, INF)).task(visit("t3", 800, INF))
                .build();
        Instance in = new Instance(p);
        // V1 flies to t0 and then across to t3, V2 to t2 and then across to t1
        Solution s = solution(in, new int[]{0, 3}, new int[]{2, 1});
        double before = s.cost(in);
        assertThat(new TailExchange(in, System::nanoTime, 8).descend(s, Long.MAX_VALUE)).isTrue();
        assertThat(tasks(s.routes[0])).containsExactly(0, 1);
        assertThat(tasks(s.routes[1])).containsExactly(2, 3);
        assertThat(s.cost(in)).isLessThan(before);
        assertThat(s.routeOf).containsExactly(0, 0, 1, 1);
        assertThat(s.posOf).containsExactly(0, 1, 0, 1);
    }

    @Test
    void aTailFlownSlowerIsTimedAtItsNewVehiclesSpeedAndKeepsItsWindows() {
        // V1 is slow (1 m/s), V2 fast (100 m/s); t1 must be done within 50 s, which only V2 can
        PlanningProblem p = PlanningProblem.builder("speeds", Timeline.SIMULATION)
                .vehicle(new ProblemVehicle("V1", Point.of(0, 0), 0, 1e6, 0.5, 1, 2))
                .vehicle(new ProblemVehicle("V2", Point.of(1000, 0), 0, 1e6, 50, 100, 150))
                .task(visit("t0", 100, INF)).task(visit("t1", 200, 50)).task(visit("t2", 900, INF)).task(visit("t3", 800, INF))
                .build();
        Instance in = new Instance(p);
        Solution s = solution(in, new int[]{0, 3}, new int[]{2, 1});
        double before = s.cost(in);
        assertThat(new TailExchange(in, System::nanoTime, 8).descend(s, Long.MAX_VALUE)).isTrue();
        assertThat(s.routeOf[1]).isEqualTo(1);
        assertThat(s.cost(in)).isLessThan(before);
        for (Route r : s.routes) {
            assertThat(r.update(in)).isTrue();
        }
    }

    /** Random fleets of three speeds and tasks of every kind, some with windows; tasks dealt to routes where they fit. */
    private static PlanningProblem randomProblem(SplittableRandom r, int nV, int nT) {
        PlanningProblem.Builder b = PlanningProblem.builder("random", Timeline.SIMULATION);
        for (int v = 0; v < nV; v++) {
            double vOpt = new double[]{5, 12, 30}[v % 3];
            b.vehicle(new ProblemVehicle("V" + v, Point.of(r.nextDouble(2000), r.nextDouble(2000)), r.nextDouble(20),
                    2000 + r.nextDouble(4000), vOpt * 0.5, vOpt, vOpt * 1.5));
        }
        for (int t = 0; t < nT; t++) {
            Point a = Point.of(r.nextDouble(2000), r.nextDouble(2000));
            double earliest = r.nextDouble() < 0.3 ? r.nextDouble(300) : 0;
            double latest = r.nextDouble() < 0.3 ? earliest + 200 + r.nextDouble(1500) : INF;
            int kind = r.nextInt(10);
            if (kind < 4) {
                b.task(ProblemTask.flight("f" + t, "M", a, Point.of(r.nextDouble(2000), r.nextDouble(2000))).withReversible(r.nextBoolean())
                        .withWindow(earliest, latest));
            } else if (kind < 9) {
                b.task(ProblemTask.visit("v" + t, "M", a, r.nextDouble(30)).withWindow(earliest, latest));
            } else {
                b.task(ProblemTask.track("k" + t, "M", a, 4, 8));
            }
        }
        return b.build();
    }

    /** Deals the tasks in a random order to random routes, each where it keeps the route feasible (else left out). */
    private static Solution randomSolution(Instance in, SplittableRandom r) {
        Solution s = new Solution(in);
        List<Integer> order = new ArrayList<>();
        for (int t = 0; t < in.nT; t++) {
            order.add(t);
        }
        for (int i = order.size() - 1; i > 0; i--) {
            int j = r.nextInt(i + 1);
            order.set(i, order.set(j, order.get(i)));
        }
        for (int t : order) {
            int v0 = r.nextInt(in.nV);
            boolean placed = false;
            for (int k = 0; k < in.nV && !placed; k++) {
                int v = (v0 + k) % in.nV;
                Route route = s.routes[v];
                if (!in.capable[v][t] || route.endsWithTrack(in)) {
                    continue;
                }
                route.insert(route.n, t, r.nextInt(in.modeCount[t]));
                if (route.update(in)) {
                    s.routeOf[t] = v;
                    placed = true;
                } else {
                    route.removeAt(route.n - 1);
                    route.update(in);
                }
            }
            if (!placed) {
                s.unassignedCount++;
            }
        }
        for (int v = 0; v < in.nV; v++) {
            s.reindex(v);
        }
        return s;
    }

    @Test
    void onRandomFleetsItNeverRaisesTheCostLosesATaskOrBreaksARoute() {
        SplittableRandom r = new SplittableRandom(42);
        int changed = 0;
        for (int trial = 0; trial < 300; trial++) {
            Instance in = new Instance(randomProblem(r, 2 + r.nextInt(5), 6 + r.nextInt(30)));
            Solution s = randomSolution(in, r);
            double before = s.cost(in);
            int unassigned = s.unassignedCount;
            boolean did = new TailExchange(in, System::nanoTime, 1 + r.nextInt(Instance.NEIGHBOURS)).descend(s, Long.MAX_VALUE);
            double after = s.cost(in);
            if (did) {
                changed++;
                assertThat(after).as("trial %d", trial).isLessThan(before - 1e-9);
            } else {
                assertThat(after).as("trial %d", trial).isEqualTo(before);
            }
            assertThat(s.unassignedCount).isEqualTo(unassigned);
            int planned = 0;
            for (int v = 0; v < in.nV; v++) {
                Route route = s.routes[v];
                double end = route.endTime;
                double move = route.moveTime;
                // the schedule kept is the schedule of the order kept, and it is feasible
                assertThat(route.update(in)).as("trial %d route %d", trial, v).isTrue();
                assertThat(route.endTime).isEqualTo(end);
                assertThat(route.moveTime).isEqualTo(move);
                for (int i = 0; i < route.n; i++) {
                    int t = route.task[i];
                    assertThat(s.routeOf[t]).isEqualTo(v);
                    assertThat(s.posOf[t]).isEqualTo(i);
                    assertThat(in.capable[v][t]).isTrue();
                    assertThat(in.track[t] && i != route.n - 1).as("track task last").isFalse();
                }
                planned += route.n;
            }
            assertThat(planned + unassigned).isEqualTo(in.nT);
        }
        // the trials must exercise the exchange, not only its refusals
        assertThat(changed).isGreaterThan(100);
    }
}
