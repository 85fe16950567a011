package org.uavta.testkit;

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

    /**
     * The same instance in restricted airspace: {@code zones} random no-fly zones over its square
     * (boxes and concave L shapes, 3 to 8 % of the side across, some overlapping), grown by the
     * clearance an operation with its fleet keeps ({@link org.uavta.model.Constants#clearanceFor}:
     * twice the fixed-wings' largest turn radius). Tasks that would fall inside are moved out, so
     * every task can be planned and the travel between them goes round the zones.
     */
    public static PlanningProblem withZones(PlanningProblem p, int zones, long seed) {
        SplittableRandom r = new SplittableRandom(seed ^ 0x5A0E5L);
        double half = p.vehicles().stream().mapToDouble(v -> Math.max(Math.abs(v.start().x()), Math.abs(v.start().y()))).max().orElse(500);
        java.util.List<org.locationtech.jts.geom.Polygon> polys = new java.util.ArrayList<>();
        while (polys.size() < zones) {
            double w = (0.06 + 0.10 * r.nextDouble()) * half;
            double h = (0.06 + 0.10 * r.nextDouble()) * half;
            Point c = point(r, half * 0.9);
            double x = c.x() - w / 2;
            double y = c.y() - h / 2;
            java.util.List<Point> ring;
            if (r.nextBoolean()) {
                ring = java.util.List.of(Point.of(x, y), Point.of(x + w, y), Point.of(x + w, y + h), Point.of(x, y + h));
            } else {
                double t = Math.min(w, h) / 3;
                ring = java.util.List.of(Point.of(x, y), Point.of(x + w, y), Point.of(x + w, y + t), Point.of(x + t, y + t),
                        Point.of(x + t, y + h), Point.of(x, y + h));
            }
            org.locationtech.jts.geom.Polygon z = org.uavta.planning.travel.Airspace.polygon(ring);
            // no vehicle starts in a zone (a scenario refuses that)
            if (p.vehicles().stream().noneMatch(v -> z.buffer(70).contains(z.getFactory().createPoint(
                    new org.locationtech.jts.geom.Coordinate(v.start().x(), v.start().y()))))) {
                polys.add(z);
            }
        }
        double rho = p.vehicles().stream().mapToDouble(ProblemVehicle::turnRadius).max().orElse(0);
        double clearance = Math.max(org.uavta.model.Constants.NO_FLY_CLEARANCE, 2 * rho);
        org.uavta.planning.travel.Airspace air = org.uavta.planning.travel.Airspace.of(polys, clearance);
        // as an operator draws missions around the zones: a task the airspace forbids is moved (same kind,
        // window and length) to a random place where it is allowed, so every task can still be planned
        PlanningProblem.Builder b = PlanningProblem.builder(p.name(), p.timeline()).objective(p.objective())
                .travel(p.travel().avoiding(air));
        p.vehicles().forEach(b::vehicle);
        java.util.Set<String> forbidden = new java.util.HashSet<>();
        p.toBuilder().travel(p.travel().avoiding(air)).build().leftOutByAirspace().forEach(u -> forbidden.add(u.taskId()));
        java.util.List<Point> starts = p.vehicles().stream().map(ProblemVehicle::start).toList();
        for (ProblemTask t : p.tasks()) {
            ProblemTask moved = t;
            while (forbidden.contains(t.id()) && (moved == t || !allowed(air, moved, starts))) {
                Point a = point(r, half);
                moved = t.movedBy(a.x() - t.a().x(), a.y() - t.a().y());
            }
            b.task(moved);
        }
        return b.build();
    }

    private static boolean allowed(org.uavta.planning.travel.Airspace air, ProblemTask t, java.util.List<Point> starts) {
        return !air.inside(t.a()) && !air.inside(t.b()) && !(t.kind() == org.uavta.planning.TaskKind.FLIGHT && air.blocked(t.a(), t.b()))
                && air.reachable(starts, java.util.List.of(t.a()))[0];
    }

    private static Point point(SplittableRandom r, double half) {
        return Point.of(Math.rint((r.nextDouble() * 2 - 1) * half), Math.rint((r.nextDouble() * 2 - 1) * half));
    }
}
