package org.uavta.report;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.uavta.record.RunRecord;
import org.uavta.model.PlanTime;
import org.uavta.model.Point;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;

/**
 * The plan as it was flown: each applied plan from its start until the next applied plan
 * took over, in absolute seconds.
 */
public final class ExecutedPlan {

    /**
     * One piece of it.
     *
     * @param vehicleId  the vehicle
     * @param generation the replanning it came from
     * @param element    the plan element
     * @param startS     absolute start, seconds
     * @param endS       absolute end, seconds (cut where the next plan took over)
     */
    public record Piece(String vehicleId, long generation, PlanElement element, double startS, double endS) {
    }

    private ExecutedPlan() {
    }

    /** The pieces, plan by plan, vehicle by vehicle. */
    public static List<Piece> of(RunRecord r) {
        List<RunRecord.Replanning> applied = r.replannings().stream().filter(x -> x.applied() && x.plan().isPresent()).toList();
        List<Piece> out = new ArrayList<>();
        for (int i = 0; i < applied.size(); i++) {
            RunRecord.Replanning rp = applied.get(i);
            Plan p = rp.plan().get();
            double until = i + 1 < applied.size() ? applied.get(i + 1).offset().millis() / 1000.0 : r.end().millis() / 1000.0;
            for (var route : p.routes().entrySet()) {
                for (PlanElement e : route.getValue()) {
                    double s = p.timeline().toAbsolute(PlanTime.ofSeconds(e.start())).millis() / 1000.0;
                    double t = p.timeline().toAbsolute(PlanTime.ofSeconds(e.end())).millis() / 1000.0;
                    if (s >= until) {
                        continue;
                    }
                    out.add(new Piece(route.getKey(), rp.generation(), e, s, Math.min(t, until)));
                }
            }
        }
        return out;
    }

    /**
     * The planned line of piece {@code k} of a vehicle's pieces: straight; for a move around
     * no-fly zones, the path around them it was planned along; for a move of a fixed-wing
     * planned with turn-aware travel from a known heading, the Dubins path.
     */
    public static List<Point> line(RunRecord record, List<Piece> mine, int k) {
        PlanElement e = mine.get(k).element();
        List<Point> straight = List.of(e.from(), e.to());
        if (!(e instanceof PlanElement.Move)) {
            return straight;
        }
        java.util.Optional<RunRecord.Replanning> rp = record.replannings().stream()
                .filter(x -> x.generation() == mine.get(k).generation()).findFirst();
        if (rp.isEmpty()) {
            return straight;
        }
        double rho = rp.get().problem().vehicle(mine.get(k).vehicleId()).map(org.uavta.planning.ProblemVehicle::turnRadius).orElse(0.0);
        org.uavta.planning.travel.Airspace air = rp.get().problem().travel().airspace().forTurnRadius(rho);
        if (air.blocked(e.from(), e.to())) {
            return air.path(e.from(), e.to()).orElse(straight);
        }
        if (!rp.get().problem().travel().turnAware()) {
            return straight;
        }
        double before = k > 0 ? flightHeading(mine.get(k - 1).element()) : Double.NaN;
        double after = Double.NaN;
        for (int j = k + 1; j < mine.size() && !(mine.get(j).element() instanceof PlanElement.Move); j++) {
            if (mine.get(j).element() instanceof PlanElement.TaskStep) {
                after = flightHeading(mine.get(j).element());
                break;
            }
        }
        if (rho <= 0 || Double.isNaN(before)) {
            return straight;
        }
        return org.uavta.planning.travel.Dubins.between(e.from(), before, e.to(), after, rho).sample(5);
    }

    /** The direction of a flight's step, NaN for anything else. */
    private static double flightHeading(PlanElement e) {
        return e instanceof PlanElement.TaskStep && e.from().distanceTo(e.to()) > 1e-9
                ? e.from().headingTo(e.to()) : Double.NaN;
    }

    /** By vehicle: the path of the plan it flew (the pieces of each plan up to the next applied one), waits left out. */
    public static Map<String, List<Point>> paths(RunRecord r) {
        Map<String, List<Point>> planned = new LinkedHashMap<>();
        List<ExecutedPlan.Piece> pieces = ExecutedPlan.of(r);
        Map<String, List<ExecutedPlan.Piece>> byVehicle = new LinkedHashMap<>();
        pieces.forEach(p -> byVehicle.computeIfAbsent(p.vehicleId(), k -> new ArrayList<>()).add(p));
        byVehicle.forEach((v, mine) -> {
            for (int k = 0; k < mine.size(); k++) {
                if (mine.get(k).element() instanceof PlanElement.Wait) {
                    continue;
                }
                List<Point> line = planned.computeIfAbsent(v, x -> new ArrayList<>());
                for (Point q : ExecutedPlan.line(r, mine, k)) {
                    if (line.isEmpty() || !line.get(line.size() - 1).equals(q)) {
                        line.add(q);
                    }
                }
            }
        });
        return planned;
    }
}
