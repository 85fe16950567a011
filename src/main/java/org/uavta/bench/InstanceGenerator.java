package org.uavta.bench;

import java.util.SplittableRandom;

import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.Objective;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;

/**
 * Large random instances of mixed task types: about half visits (5 to 20 s), two fifths flights
 * of 100 to 400 m (most reversible), one track task per hundred (every normal UAV can take it);
 * one task in five has a window.
 * Vehicles are of the three thesis types, spread over a square of {@code 1000 * sqrt(tasks / 50)} metres.
 */
public final class InstanceGenerator {

    private static final double[][] TYPES = {{0, 7, 10}, {5, 15, 20}, {10, 30, 35}};

    private InstanceGenerator() {
    }

    /** A reproducible instance. */
    public static PlanningProblem generate(String name, int tasks, int vehicles, long seed) {
        SplittableRandom r = new SplittableRandom(seed);
        double half = 500 * Math.sqrt(tasks / 50.0);
        PlanningProblem.Builder b = PlanningProblem.builder(name, Timeline.SIMULATION).objective(Objective.THESIS);
        for (int v = 0; v < vehicles; v++) {
            double[] t = TYPES[v % 3];
            // a fixed-wing (v_min > 0) turns at the default rate, with the radius at v_max, under a turn-aware travel model
            double radius = t[0] > 0 ? t[2] / Math.toRadians(org.uavta.model.Vehicle.DEFAULT_TURN_RATE) : 0;
            b.vehicle(new ProblemVehicle("UAV_" + (v + 1), point(r, half), 0, Double.POSITIVE_INFINITY, t[0], t[1], t[2],
                    org.uavta.model.Payload.EMPTY, radius, Double.NaN));
        }
        int tracks = Math.max(1, tasks / 100);
        for (int i = 0; i < tasks; i++) {
            Point a = point(r, half);
            boolean window = r.nextInt(5) == 0;
            double early = window ? r.nextInt(600) : 0;
            double late = window ? early + 600 + r.nextInt(1200) : Double.POSITIVE_INFINITY;
            String id = "t" + (i + 1);
            if (i < tracks) {
                double lo = 5 + r.nextInt(6);
                b.task(ProblemTask.track(id, "T" + (i + 1), a, lo, Math.min(20, lo + 2 + r.nextInt(10))).withPriority(10));
            } else if (r.nextInt(10) < 4) {
                double ang = r.nextDouble() * 2 * Math.PI;
                double len = 100 + r.nextInt(300);
                Point c = Point.of(a.x() + len * Math.cos(ang), a.y() + len * Math.sin(ang));
                b.task(ProblemTask.flight(id, "F", a, c).withReversible(r.nextInt(10) < 7).withWindow(early, late));
            } else {
                b.task(ProblemTask.visit(id, "V", a, 5 + r.nextInt(16)).withWindow(early, late));
            }
        }
        return b.build();
    }

    private static Point point(SplittableRandom r, double half) {
        return Point.of(Math.rint((r.nextDouble() * 2 - 1) * half), Math.rint((r.nextDouble() * 2 - 1) * half));
    }
}
