package org.uavta.planning.lns;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.uavta.testkit.InstanceGenerator;
import org.uavta.model.Payload;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.Objective;
import org.uavta.planning.PlanValidator;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.SolveLimits;

/** Trackings that only a matching can place all of: the repair moves a tracking to make room for another. */
class TrackMatchingTest {

    private static ProblemVehicle vehicle(String id, double x, double vMin, double vMax) {
        return new ProblemVehicle(id, Point.of(x, 0), 0, Double.POSITIVE_INFINITY, vMin, (vMin + vMax) / 2, vMax, Payload.EMPTY, 0, Double.NaN);
    }

    /**
     * U1 may track both targets, U2 only the slow one. With U1 tracking the slow target, the fast
     * one is left out; the repair gives the slow one to U2 and the fast one to U1.
     */
    @Test
    void aTrackingIsMovedToMakeRoomForAnother() {
        PlanningProblem p = PlanningProblem.builder("two", Timeline.SIMULATION).objective(Objective.THESIS)
                .vehicle(vehicle("U1", 0, 5, 35)).vehicle(vehicle("U2", 1000, 5, 20))
                .task(ProblemTask.track("slow", "T1", Point.of(10, 0), 8, 12))
                .task(ProblemTask.track("fast", "T2", Point.of(900, 0), 25, 30)).build();
        Instance in = new Instance(p);
        Solution s = new Solution(in);
        int slow = in.taskIndex.get("slow");
        int fast = in.taskIndex.get("fast");
        Route u1 = s.routes[in.vehicleIndex.get("U1")];
        u1.insert(0, slow, 0);
        assertThat(u1.update(in, 0)).isTrue();
        s.routeOf[slow] = in.vehicleIndex.get("U1");
        s.reindex(in.vehicleIndex.get("U1"));
        s.unassignedCount = 1;
        assertThat(TrackMatching.repair(in, s, new boolean[in.nT])).isEqualTo(1);
        assertThat(s.unassignedCount).isZero();
        assertThat(s.routeOf[fast]).isEqualTo(in.vehicleIndex.get("U1"));
        assertThat(s.routeOf[slow]).isEqualTo(in.vehicleIndex.get("U2"));
        assertThat(s.routes[in.vehicleIndex.get("U1")].n).isEqualTo(1);
        assertThat(s.routes[in.vehicleIndex.get("U2")].n).isEqualTo(1);
    }

    /** 3000 tasks, 100 UAVs, 30 trackings: the search left one to three out before the repair; none now, and the plan validates. */
    @Test
    void everyTrackingOfALargeInstanceIsPlaced() {
        PlanningProblem p = InstanceGenerator.generate("gen-3000-100", 3000, 100, 3000);
        PlanningOutcome o = new NativeBackend().solve(p, SolveLimits.iterations(2000, 1));
        var plan = ((PlanningOutcome.Solved) o).plan();
        assertThat(plan.unassigned()).isEmpty();
        assertThat(PlanValidator.validate(p, plan)).isEmpty();
    }
}
