package org.uavta.planning;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.uavta.model.Point;

/**
 * Turns task sequences into a {@link Plan}: every task as early as its window, the vehicle's
 * availability and the previous task allow, with the moves and waits between. For a fixed
 * sequence that is optimal for the thesis' metric and for weighted completion, so other
 * solvers (and hand-made plans) need only give the order.
 */
public final class Sequences {

    /**
     * One task of a sequence.
     *
     * @param taskId   the task
     * @param reversed fly a reversible flight B to A
     */
    public record Step(String taskId, boolean reversed) {
    }

    private Sequences() {
    }

    /**
     * The plan of these sequences.
     *
     * @param sequences  task order per vehicle id
     * @param unassigned tasks left out, with their reason
     * @throws IllegalArgumentException for an unknown vehicle or task
     */
    public static Plan toPlan(PlanningProblem p, Map<String, List<Step>> sequences, List<Unassigned> unassigned) {
        Map<String, List<PlanElement>> routes = new LinkedHashMap<>();
        for (Map.Entry<String, List<Step>> e : sequences.entrySet()) {
            ProblemVehicle v = p.vehicle(e.getKey()).orElseThrow(() -> new IllegalArgumentException("no vehicle " + e.getKey()));
            List<PlanElement> els = new ArrayList<>();
            double t = v.availableFrom();
            Point at = v.start();
            // under turn-aware travel a fixed-wing's moves run between headings: its own at the start, a flight's direction
            boolean turns = p.travel().turnAware() && v.turnRadius() > 0;
            double heading = turns ? v.startHeading() : Double.NaN;
            for (Step s : e.getValue()) {
                ProblemTask k = p.task(s.taskId()).orElseThrow(() -> new IllegalArgumentException("no task " + s.taskId()));
                Point from = s.reversed() ? k.b() : k.a();
                Point to = s.reversed() ? k.a() : k.b();
                double entry = turns && k.kind() == TaskKind.FLIGHT && from.distanceTo(to) > 0 ? from.headingTo(to) : Double.NaN;
                double length = turns ? p.travel().distance(v, at, heading, from, entry) : p.travel().distance(at, from);
                // a fixed-wing at the right place with the wrong heading still flies a loop
                if (!at.equals(from) || length > 1e-9) {
                    double d = p.wind().isCalm() ? length / v.vOpt()
                            : p.moveTime(v, at, turns ? heading : Double.NaN, from, turns ? entry : Double.NaN);
                    els.add(new PlanElement.Move(at, from, t, d));
                    t += d;
                }
                heading = entry;
                double start = Math.max(t, Math.max(0, k.earliest()));
                if (start > t + 1e-9) {
                    els.add(new PlanElement.Wait(from, t, start - t));
                }
                double d = p.taskTime(k, v, s.reversed());
                els.add(new PlanElement.TaskStep(k.id(), from, to, start, d));
                t = start + d;
                at = to;
            }
            if (!els.isEmpty()) {
                routes.put(v.id(), els);
            }
        }
        return new Plan(p.timeline(), routes, unassigned);
    }
}
