package org.uavta.report;

import java.util.ArrayList;
import java.util.List;

import org.uavta.control.RunRecord;
import org.uavta.model.PlanTime;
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
}
