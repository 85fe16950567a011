package org.uavta.report;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import org.uavta.control.RunEvent;
import org.uavta.control.RunRecord;
import org.uavta.model.Mission;
import org.uavta.model.TrackingMission;
import org.uavta.planning.PlanElement;
import org.uavta.scenario.FleetEntry;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioEvent;

/**
 * The numbers of a run, computed once from the record so that every report shows the same.
 *
 * @param scenario     scenario name
 * @param endMs        when the run stopped
 * @param missions     per mission
 * @param vehicles     per UAV
 * @param replannings  per replanning
 */
public record RunSummary(String scenario, long endMs, List<MissionLine> missions, List<VehicleLine> vehicles,
                         List<ReplanningLine> replannings) {

    /**
     * A mission's outcome.
     *
     * @param id          mission id
     * @param kind        mapping, search, ...
     * @param tasks       tasks that had to be done by the end of the run
     * @param done        of those, done
     * @param ok          whether the mission met its goal (for tracking: reached before the deadline)
     * @param completedMs when its last task was done, if all were
     * @param note        what failed, if anything
     */
    public record MissionLine(String id, String kind, int tasks, int done, boolean ok, Optional<Long> completedMs, String note) {
    }

    /**
     * A UAV's work.
     *
     * @param id        vehicle id
     * @param type      UAV type
     * @param tasks     tasks it completed
     * @param distanceM distance flown, metres
     * @param busyS     time on tasks and moves (not waiting), seconds
     */
    public record VehicleLine(String id, String type, int tasks, double distanceM, double busyS) {
    }

    /**
     * A replanning.
     *
     * @param generation        its number
     * @param atMs              when it started
     * @param offsetMs          when its plan started
     * @param reason            why
     * @param backend           backend
     * @param variant           variant kept, or "none"
     * @param costInterrupting  cost of the interrupting plan (NaN if none)
     * @param costNonInterrupting cost of the non-interrupting plan (NaN if none)
     * @param planningMs        planning time
     * @param applied           whether applied
     * @param superseded        whether a newer replanning cancelled it
     * @param unassigned        tasks left out
     */
    public record ReplanningLine(long generation, long atMs, long offsetMs, String reason, String backend, String variant,
                                 double costInterrupting, double costNonInterrupting, long planningMs, boolean applied,
                                 boolean superseded, int unassigned) {
    }

    /** Whether every mission met its goal and every planning that was not superseded found a plan. */
    public boolean allOk() {
        return missions.stream().allMatch(MissionLine::ok)
                && replannings.stream().noneMatch(r -> r.variant().equals("none") && !r.superseded());
    }

    /** The summary of a run of a scenario. */
    public static RunSummary of(Scenario s, RunRecord r) {
        Map<String, Mission> missions = new LinkedHashMap<>();
        for (ScenarioEvent e : s.events()) {
            if (e instanceof ScenarioEvent.AddMission a) {
                missions.put(a.mission().id(), a.mission());
            }
        }
        Map<String, RunRecord.Window> windows = r.windows();
        List<String> dropped = r.events().stream().filter(e -> e instanceof RunEvent.TasksDropped)
                .flatMap(e -> ((RunEvent.TasksDropped) e).taskIds().stream()).distinct().toList();
        List<MissionLine> ml = new ArrayList<>();
        for (Mission m : missions.values()) {
            List<RunRecord.TaskRecord> tasks = r.tasksOf(m.id()).stream().filter(t -> {
                // a task counts when its window closed before the end of the run, or it has none
                RunRecord.Window w = windows.get(t.taskId());
                return w == null || w.deadlineS() * 1000 <= r.end().millis() || !Double.isFinite(w.deadlineS())
                        || t.completedAt().isPresent();
            }).toList();
            int done = (int) tasks.stream().filter(t -> t.completedAt().isPresent()).count();
            long drops = dropped.stream().filter(d -> r.tasks().containsKey(d) && r.tasks().get(d).missionId().equals(m.id())).count();
            boolean ok = done == tasks.size() && drops == 0 && !tasks.isEmpty();
            String note = ok ? "" : (tasks.size() - done) + " of " + tasks.size() + " tasks not done" + (drops > 0 ? ", " + drops + " given up" : "");
            if (m instanceof TrackingMission t && ok) {
                long reached = tasks.get(0).completedAt().orElseThrow().millis();
                if (t.deadline().isPresent() && reached > t.deadline().get().millis()) {
                    ok = false;
                    note = "reached at " + reached + " ms, after the deadline " + t.deadline().get().millis() + " ms";
                }
            }
            Optional<Long> completed = done == tasks.size() && !tasks.isEmpty()
                    ? tasks.stream().map(t -> t.completedAt().orElseThrow().millis()).max(Long::compare) : Optional.empty();
            ml.add(new MissionLine(m.id(), m.kind(), tasks.size(), done, ok, completed, note));
        }
        List<ExecutedPlan.Piece> pieces = ExecutedPlan.of(r);
        List<VehicleLine> vl = new ArrayList<>();
        for (FleetEntry f : s.fleet()) {
            int tasks = (int) r.tasks().values().stream().filter(t -> t.doneBy().filter(f.id()::equals).isPresent()).count();
            double dist = 0;
            List<RunRecord.Sample> tr = r.trajectories().getOrDefault(f.id(), List.of());
            for (int i = 1; i < tr.size(); i++) {
                dist += tr.get(i - 1).point().distanceTo(tr.get(i).point());
            }
            double busy = pieces.stream().filter(p -> p.vehicleId().equals(f.id()) && !(p.element() instanceof PlanElement.Wait))
                    .mapToDouble(p -> Math.max(0, p.endS() - p.startS())).sum();
            vl.add(new VehicleLine(f.id(), f.type(), tasks, dist, busy));
        }
        List<ReplanningLine> rl = new ArrayList<>();
        for (RunRecord.Replanning rp : r.replannings()) {
            rl.add(new ReplanningLine(rp.generation(), rp.requestedAt().millis(), rp.offset().millis(), rp.reason(), rp.backend(),
                    rp.chosen().map(v -> v.name().toLowerCase(java.util.Locale.ROOT).replace('_', '-')).orElse("none"), rp.costInterrupting(),
                    rp.costNonInterrupting(), rp.planningTime().toMillis(), rp.applied(), rp.superseded(), rp.unassigned().size()));
        }
        return new RunSummary(s.name(), r.end().millis(), ml, vl, rl);
    }
}
