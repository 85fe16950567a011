package org.uavta.planning;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;

import org.uavta.model.Timeline;

/**
 * A plan: for each vehicle an ordered list of plan elements in plan-relative seconds on
 * {@link #timeline()}, and the tasks it leaves out. Vehicles without elements may be absent.
 *
 * @param timeline   plan time 0
 * @param routes     elements per vehicle id, each list in time order
 * @param unassigned tasks no vehicle does, with the reason
 */
public record Plan(Timeline timeline, Map<String, List<PlanElement>> routes, List<Unassigned> unassigned) {

    public Plan {
        Objects.requireNonNull(timeline, "timeline");
        Map<String, List<PlanElement>> copy = new LinkedHashMap<>();
        routes.forEach((k, v) -> copy.put(Objects.requireNonNull(k, "vehicle id"), List.copyOf(v)));
        routes = java.util.Collections.unmodifiableMap(copy);
        unassigned = List.copyOf(unassigned);
    }

    /** The same plan leaving out {@code more} tasks as well. */
    public Plan withUnassigned(List<Unassigned> more) {
        if (more.isEmpty()) {
            return this;
        }
        List<Unassigned> all = new java.util.ArrayList<>(unassigned);
        all.addAll(more);
        return new Plan(timeline, routes, all);
    }

    /** The elements of one vehicle (empty if it has none). */
    public List<PlanElement> route(String vehicleId) {
        return routes.getOrDefault(vehicleId, List.of());
    }

    /** End of the last task or move of any vehicle (waits do not count), seconds; 0 for an empty plan. */
    public double makespan() {
        double m = 0;
        for (List<PlanElement> r : routes.values()) {
            for (PlanElement e : r) {
                if (!(e instanceof PlanElement.Wait)) {
                    m = Math.max(m, e.end());
                }
            }
        }
        return m;
    }

    /** Sum of the durations of all moves, seconds. */
    public double moveTime() {
        double s = 0;
        for (List<PlanElement> r : routes.values()) {
            for (PlanElement e : r) {
                if (e instanceof PlanElement.Move) {
                    s += e.duration();
                }
            }
        }
        return s;
    }

    /** The thesis' metric: {@code total-time + move-time}. */
    public double thesisMetric() {
        return makespan() + moveTime();
    }

    /** Sum over planned tasks of their priority in {@code p} times their end. */
    public double weightedCompletion(PlanningProblem p) {
        double s = 0;
        for (List<PlanElement> r : routes.values()) {
            for (PlanElement e : r) {
                if (e instanceof PlanElement.TaskStep t) {
                    s += p.task(t.taskId()).map(ProblemTask::priority).orElse(1.0) * t.end();
                }
            }
        }
        return s;
    }

    /** The cost of this plan under the problem's objective. */
    public double cost(PlanningProblem p) {
        return p.objective().cost(makespan(), moveTime(),
                p.objective().usesCompletionTimes() ? weightedCompletion(p) : 0.0);
    }

    /**
     * What the problem's stability term charges this plan (the embedded planner's search adds it
     * to the objective): {@link PlanningProblem#moveWeight} per task of {@link PlanningProblem#keepWith()}
     * on another vehicle, {@link Stability#shiftWeight()} per task starting more than
     * {@link Stability#shiftAfterSeconds()} after its {@link PlanningProblem#keepStart()}; 0 without one.
     */
    public double stabilityCharge(PlanningProblem p) {
        Stability st = p.stability();
        if (st.moveWeight() == 0 && st.shiftWeight() == 0 && p.moveWeights().isEmpty()) {
            return 0;
        }
        double c = 0;
        for (Map.Entry<String, List<PlanElement>> e : routes.entrySet()) {
            for (PlanElement el : e.getValue()) {
                if (el instanceof PlanElement.TaskStep t) {
                    String own = p.keepWith().get(t.taskId());
                    if (own != null && !own.equals(e.getKey())) {
                        c += p.moveWeight(t.taskId());
                    }
                    Double at = p.keepStart().get(t.taskId());
                    if (at != null && t.start() > at + st.shiftAfterSeconds() + 1e-6) {
                        c += st.shiftWeight();
                    }
                }
            }
        }
        return c;
    }

    /** Which vehicle does the task, if any. */
    public Optional<String> vehicleOf(String taskId) {
        for (Map.Entry<String, List<PlanElement>> e : routes.entrySet()) {
            for (PlanElement el : e.getValue()) {
                if (el instanceof PlanElement.TaskStep t && t.taskId().equals(taskId)) {
                    return Optional.of(e.getKey());
                }
            }
        }
        return Optional.empty();
    }

    /** The task steps of one vehicle, in order. */
    public List<PlanElement.TaskStep> taskSteps(String vehicleId) {
        return route(vehicleId).stream().filter(e -> e instanceof PlanElement.TaskStep)
                .map(e -> (PlanElement.TaskStep) e).toList();
    }
}
