package org.uavta.planning.travel;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.LongRange;
import org.locationtech.jts.geom.Polygon;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.PlanValidator;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TravelModel;
import org.uavta.planning.Unassigned;
import org.uavta.planning.lns.NativeBackend;

/**
 * A plan never crosses a zone: random worlds of 1-6 zones (boxes and concave L shapes, some
 * overlapping) with random visits, flights and vehicles, planned by the embedded planner; every
 * plan passes the validator, whose airspace rule checks each leg of each move's path with JTS's
 * relate, and every task left out for airspace is really inside, across, or out of reach.
 */
class AirspacePlanProperties {

    @Property(tries = 40, seed = "20261217")
    void plansKeepOutOfEveryZone(@ForAll @LongRange(min = 1, max = 1_000_000) long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        List<Polygon> zones = new ArrayList<>();
        int nz = 1 + rnd.nextInt(6);
        for (int i = 0; i < nz; i++) {
            double x = rnd.nextDouble(-800, 600);
            double y = rnd.nextDouble(-800, 600);
            double w = rnd.nextDouble(40, 300);
            double h = rnd.nextDouble(40, 300);
            if (rnd.nextBoolean()) {
                zones.add(Airspace.polygon(List.of(Point.of(x, y), Point.of(x + w, y), Point.of(x + w, y + h), Point.of(x, y + h))));
            } else {
                double t = Math.min(w, h) / 3;
                zones.add(Airspace.polygon(List.of(Point.of(x, y), Point.of(x + w, y), Point.of(x + w, y + t), Point.of(x + t, y + t),
                        Point.of(x + t, y + h), Point.of(x, y + h))));
            }
        }
        Airspace air = Airspace.of(zones, rnd.nextBoolean() ? 0 : rnd.nextDouble(5, 40));
        PlanningProblem.Builder b = PlanningProblem.builder("random-" + seed, Timeline.SIMULATION)
                .travel(TravelModel.STRAIGHT_LINE.avoiding(air));
        int nv = 1 + rnd.nextInt(3);
        for (int v = 0; v < nv; v++) {
            Point s;
            do {
                s = Point.of(rnd.nextDouble(-1000, 1000), rnd.nextDouble(-1000, 1000));
            } while (air.inside(s));
            b.vehicle(new ProblemVehicle("V" + v, s, 0, Double.POSITIVE_INFINITY, 0, rnd.nextDouble(8, 25), 30));
        }
        int nt = 5 + rnd.nextInt(20);
        for (int t = 0; t < nt; t++) {
            Point a = Point.of(rnd.nextDouble(-1000, 1000), rnd.nextDouble(-1000, 1000));
            if (rnd.nextInt(3) == 0) {
                Point c = Point.of(a.x() + rnd.nextDouble(-200, 200), a.y() + rnd.nextDouble(-200, 200));
                b.task(ProblemTask.flight("f" + t, "M", a, c).withReversible(rnd.nextBoolean()));
            } else {
                b.task(ProblemTask.visit("v" + t, "M", a, rnd.nextDouble(1, 10)));
            }
        }
        PlanningProblem p = b.build();
        PlanningOutcome o = new NativeBackend().solve(p, SolveLimits.iterations(100, seed));
        assertThat(o).isInstanceOf(PlanningOutcome.Solved.class);
        Plan plan = ((PlanningOutcome.Solved) o).plan();
        assertThat(PlanValidator.validate(p, plan)).isEmpty();
        for (var route : plan.routes().values()) {
            for (PlanElement e : route) {
                if (e instanceof PlanElement.Move m) {
                    List<Point> path = air.path(m.from(), m.to()).orElseThrow();
                    for (int k = 0; k + 1 < path.size(); k++) {
                        assertThat(air.blockedByRelate(path.get(k), path.get(k + 1))).isFalse();
                    }
                } else {
                    assertThat(air.blockedByRelate(e.from(), e.to())).isFalse();
                }
            }
        }
        for (Unassigned u : plan.unassigned()) {
            ProblemTask t = p.task(u.taskId()).orElseThrow();
            switch (u.reason()) {
                case IN_NO_FLY_ZONE -> assertThat(air.inside(t.a()) || air.inside(t.b()) || air.blockedByRelate(t.a(), t.b())).isTrue();
                case NO_PATH -> assertThat(p.vehicles()).allMatch(v -> air.distance(v.start(), t.a()).isEmpty()
                        && (!t.reversible() || air.distance(v.start(), t.b()).isEmpty()));
                default -> {
                }
            }
        }
    }
}
