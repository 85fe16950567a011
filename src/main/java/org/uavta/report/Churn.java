package org.uavta.report;

import java.util.HashMap;
import java.util.Map;

import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;

/**
 * How much an applied plan changes what the plan before it said, over the tasks both hold:
 * how many moved to another vehicle, and how many kept their vehicle but start more than
 * {@link #SHIFT_S} seconds earlier or later (absolute times). Operators distrust a plan that
 * moves work between vehicles without need; this is what a stable replanning keeps low.
 *
 * @param common  tasks both plans hold
 * @param moved   of those, given to another vehicle
 * @param shifted of those that kept their vehicle, starting more than {@link #SHIFT_S} s apart
 */
public record Churn(int common, int moved, int shifted) {

    /** How far a planned start may move, seconds, before it counts as shifted. */
    public static final double SHIFT_S = 10;

    /** No plan before: nothing in common. */
    public static final Churn NONE = new Churn(0, 0, 0);

    /** The churn from {@code before} to {@code after}. */
    public static Churn between(Plan before, Plan after) {
        Map<String, String> vehicle = new HashMap<>();
        Map<String, Double> start = new HashMap<>();
        index(before, vehicle, start);
        Map<String, String> vehicle2 = new HashMap<>();
        Map<String, Double> start2 = new HashMap<>();
        index(after, vehicle2, start2);
        int common = 0;
        int moved = 0;
        int shifted = 0;
        for (Map.Entry<String, String> e : vehicle2.entrySet()) {
            String was = vehicle.get(e.getKey());
            if (was == null) {
                continue;
            }
            common++;
            if (!was.equals(e.getValue())) {
                moved++;
            } else if (Math.abs(start2.get(e.getKey()) - start.get(e.getKey())) > SHIFT_S) {
                shifted++;
            }
        }
        return new Churn(common, moved, shifted);
    }

    private static void index(Plan p, Map<String, String> vehicle, Map<String, Double> start) {
        double offset = p.timeline().offset().millis() / 1000.0;
        for (var route : p.routes().entrySet()) {
            for (PlanElement e : route.getValue()) {
                if (e instanceof PlanElement.TaskStep s) {
                    vehicle.put(s.taskId(), route.getKey());
                    start.put(s.taskId(), offset + s.start());
                }
            }
        }
    }
}
