package org.uavta.report;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import org.uavta.record.RunRecord;
import org.uavta.model.AbsoluteTime;
import org.uavta.planning.PlanElement;
import org.uavta.scenario.FleetEntry;
import org.uavta.scenario.Scenario;

/**
 * How far the flights drift from their plans: for every completed task, its completion time
 * minus its planned end in the latest applied plan (started at or before the completion) that
 * held it. A plan whose travel ignores turns is late where fixed-wings turn a lot.
 *
 * @param type        a UAV type, or {@code all}
 * @param completions completed tasks measured
 * @param medianS     median drift, seconds (positive: later than planned)
 * @param p90S        90th percentile (nearest rank)
 * @param maxS        largest drift
 */
public record Drift(String type, int completions, double medianS, double p90S, double maxS) {

    /** The line of every type, for {@link #of}. */
    public static final String ALL = "all";

    /** The drift of a run: one line for all completions, then one per UAV type that completed any. */
    public static List<Drift> of(Scenario s, RunRecord r) {
        Map<String, String> typeOf = new LinkedHashMap<>();
        for (FleetEntry f : s.fleet()) {
            typeOf.put(f.id(), f.type());
        }
        List<RunRecord.Replanning> applied = r.replannings().stream().filter(x -> x.applied() && x.plan().isPresent()).toList();
        Map<String, List<Double>> byType = new LinkedHashMap<>();
        List<Double> all = new ArrayList<>();
        for (RunRecord.TaskRecord t : r.tasks().values()) {
            if (t.completedAt().isEmpty() || t.doneBy().isEmpty()) {
                continue;
            }
            Optional<AbsoluteTime> planned = plannedEnd(applied, t.taskId(), t.completedAt().get());
            if (planned.isEmpty()) {
                continue;
            }
            double d = t.completedAt().get().secondsSince(planned.get());
            all.add(d);
            byType.computeIfAbsent(typeOf.getOrDefault(t.doneBy().get(), "?"), k -> new ArrayList<>()).add(d);
        }
        List<Drift> out = new ArrayList<>();
        out.add(line(ALL, all));
        byType.forEach((k, v) -> out.add(line(k, v)));
        return out;
    }

    private static Optional<AbsoluteTime> plannedEnd(List<RunRecord.Replanning> applied, String taskId, AbsoluteTime done) {
        Optional<AbsoluteTime> end = Optional.empty();
        for (RunRecord.Replanning rp : applied) {
            if (rp.offset().isAfter(done)) {
                continue;
            }
            var plan = rp.plan().orElseThrow();
            for (var route : plan.routes().values()) {
                for (PlanElement e : route) {
                    if (e instanceof PlanElement.TaskStep st && st.taskId().equals(taskId)) {
                        end = Optional.of(plan.timeline().toAbsolute(org.uavta.model.PlanTime.ofSeconds(st.end())));
                    }
                }
            }
        }
        return end;
    }

    private static Drift line(String type, List<Double> values) {
        if (values.isEmpty()) {
            return new Drift(type, 0, Double.NaN, Double.NaN, Double.NaN);
        }
        List<Double> v = new ArrayList<>(values);
        v.sort(Double::compare);
        int n = v.size();
        double median = n % 2 == 1 ? v.get(n / 2) : (v.get(n / 2 - 1) + v.get(n / 2)) / 2;
        double p90 = v.get(Math.max(0, (int) Math.ceil(0.9 * n) - 1));
        return new Drift(type, n, median, p90, v.get(n - 1));
    }
}
