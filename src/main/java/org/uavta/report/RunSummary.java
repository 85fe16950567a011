package org.uavta.report;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import org.uavta.record.RunEvent;
import org.uavta.record.RunRecord;
import org.uavta.record.TaskOutcome;
import org.uavta.model.Mission;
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
 * @param tasks        per task, how it ended
 * @param vehicles     per UAV
 * @param replannings  per replanning
 * @param drift        completion minus planned end: over all completions, then per UAV type
 * @param fleet        what happened to the fleet: losses, link losses, returns home, landings, rejoins, hand-overs
 * @param winds        the wind plans were made for, from each change on (empty: still air throughout)
 */
public record RunSummary(String scenario, long endMs, List<MissionLine> missions, List<TaskLine> tasks, List<VehicleLine> vehicles,
                         List<ReplanningLine> replannings, List<Drift> drift, List<FleetLine> fleet, List<WindLine> winds) {

    /** The wind from {@code atMs} on: m/s, where it blows from (degrees clockwise from north), gusts m/s. */
    public record WindLine(long atMs, double speed, double fromDeg, double gust) {
    }

    /**
     * One thing that happened to a vehicle.
     *
     * @param atMs    when
     * @param vehicle the vehicle
     * @param what    what, in words
     */
    public record FleetLine(long atMs, String vehicle, String what) {
    }

    /** The fleet's events of a run, in order. */
    static List<FleetLine> fleet(RunRecord r) {
        List<FleetLine> out = new ArrayList<>();
        for (RunEvent e : r.events()) {
            long t = e.at().millis();
            if (e instanceof RunEvent.VehicleLost l) {
                out.add(new FleetLine(t, l.vehicleId(), l.why() + (l.returned().isEmpty() ? "" : "; back to planning: "
                        + String.join(", ", l.returned()))));
            } else if (e instanceof RunEvent.VehicleSentHome h) {
                out.add(new FleetLine(t, h.vehicleId(), "sent home to " + h.home() + ": " + h.why() + (h.returned().isEmpty() ? ""
                        : "; back to planning: " + String.join(", ", h.returned()))));
            } else if (e instanceof RunEvent.VehicleLanded l) {
                out.add(new FleetLine(t, l.vehicleId(), "landed at " + l.where()));
            } else if (e instanceof RunEvent.VehicleRejoined j) {
                out.add(new FleetLine(t, j.vehicleId(), "rejoined at " + j.where()));
            } else if (e instanceof RunEvent.LinkRestored k) {
                out.add(new FleetLine(t, k.vehicleId(), String.format(java.util.Locale.ROOT, "heard again after %.1f s", k.silentSeconds())));
            } else if (e instanceof RunEvent.TrackingHandedOver h) {
                out.add(new FleetLine(t, h.fromVehicle(), "its tracking of " + h.missionId() + " handed over: new task " + h.newTaskId()));
            } else if (e instanceof RunEvent.Incursion i) {
                out.add(new FleetLine(t, i.vehicleId(), "entered no-fly zone " + i.zoneId() + " at " + i.where()));
            } else if (e instanceof RunEvent.VehicleHeld h) {
                out.add(new FleetLine(t, h.vehicleId(), "held at " + h.where() + ": its way crossed no-fly zone " + h.zoneId()));
            }
        }
        return out;
    }

    /**
     * A mission's outcome.
     *
     * @param id          mission id
     * @param kind        mapping, search, ...
     * @param tasks       tasks that had to be done by the end of the run (or by the mission's end)
     * @param done        of those, done in time
     * @param late        of those, done after their deadline (missed for the mission's goal)
     * @param missed      of those, not done before their window closed
     * @param leftOut     of those, not done when the run ended
     * @param dropped     open tasks dropped when the operator ended the mission (not counted in {@code tasks})
     * @param ok          whether the mission met its goal: every task it had to do done in time
     * @param completedMs when its last task was done, if all were
     * @param endedMs     when the operator ended it, if they did
     * @param requires    what a UAV must carry to take its tasks ("none" for any)
     * @param note        what failed, or how an ended mission stood
     */
    public record MissionLine(String id, String kind, int tasks, int done, int late, int missed, int leftOut, int dropped,
                              boolean ok, Optional<Long> completedMs, Optional<Long> endedMs, String requires, String note) {
    }

    /**
     * How one task ended.
     *
     * @param id        task id
     * @param missionId its mission
     * @param outcome   how it ended
     * @param atMs      when
     * @param vehicle   the vehicle that did it, or that the last plan gave it to ("" for none)
     * @param reason    why it ended so ("" for done)
     */
    public record TaskLine(String id, String missionId, TaskOutcome outcome, long atMs, String vehicle, String reason) {
    }

    /**
     * A UAV's work.
     *
     * @param id        vehicle id
     * @param type      UAV type
     * @param tasks     tasks it completed
     * @param distanceM distance flown, metres
     * @param busyS     time on tasks and moves (not waiting), seconds
     * @param payload   what it carries
     */
    public record VehicleLine(String id, String type, int tasks, double distanceM, double busyS, String payload) {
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
     * @param churn             for an applied plan, how much it changed the plan applied before it
     */
    public record ReplanningLine(long generation, long atMs, long offsetMs, String reason, String backend, String variant,
                                 double costInterrupting, double costNonInterrupting, long planningMs, boolean applied,
                                 boolean superseded, int unassigned, Churn churn) {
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
        Map<String, Long> ended = new LinkedHashMap<>();
        for (RunEvent e : r.events()) {
            if (e instanceof RunEvent.MissionEnded me) {
                ended.put(me.missionId(), me.at().millis());
            }
        }
        List<MissionLine> ml = new ArrayList<>();
        for (Mission m : missions.values()) {
            ml.add(missionLine(m, r, Optional.ofNullable(ended.get(m.id()))));
        }
        List<TaskLine> tl = new ArrayList<>();
        for (RunRecord.TaskRecord t : r.tasks().values()) {
            TaskOutcome o = t.outcome().orElse(TaskOutcome.LEFT_OUT);
            tl.add(new TaskLine(t.taskId(), t.missionId(), o, t.endedAt().orElse(r.end()).millis(),
                    t.doneBy().or(t::plannedFor).orElse(""), t.outcome().isPresent() ? t.reason() : "the run ended first"));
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
            vl.add(new VehicleLine(f.id(), f.type(), tasks, dist, busy, f.vehicle().payload().describe()));
        }
        List<ReplanningLine> rl = new ArrayList<>();
        Optional<org.uavta.planning.Plan> before = Optional.empty();
        for (RunRecord.ReplanningDigest rp : r.allReplannings()) {
            Churn churn = Churn.NONE;
            if (rp.applied() && rp.plan().isPresent()) {
                churn = before.map(b -> Churn.between(b, rp.plan().get())).orElse(Churn.NONE);
                before = rp.plan();
            }
            rl.add(new ReplanningLine(rp.generation(), rp.requestedAt().millis(), rp.offset().millis(), rp.reason(), rp.backend(),
                    rp.chosen().map(v -> v.name().toLowerCase(java.util.Locale.ROOT).replace('_', '-')).orElse("none"), rp.costInterrupting(),
                    rp.costNonInterrupting(), rp.planningTime().toMillis(), rp.applied(), rp.superseded(), rp.unassigned(), churn));
        }
        List<WindLine> winds = r.events().stream().filter(e -> e instanceof org.uavta.record.RunEvent.WindChanged)
                .map(e -> (org.uavta.record.RunEvent.WindChanged) e).map(w -> new WindLine(w.at().millis(), w.speed(), w.fromDeg(), w.gust()))
                .toList();
        return new RunSummary(s.name(), r.end().millis(), ml, tl, vl, rl, Drift.of(s, r), fleet(r), winds);
    }

    /**
     * A mission's line: the tasks it had to do are those that ended before the run (or the
     * mission) did, and those without a deadline or whose deadline had passed; tasks the
     * operator's end dropped and tasks not yet due do not count.
     */
    private static MissionLine missionLine(Mission m, RunRecord r, Optional<Long> endedMs) {
        List<RunRecord.TaskRecord> counted = new ArrayList<>();
        int dropped = 0;
        for (RunRecord.TaskRecord t : r.tasksOf(m.id())) {
            TaskOutcome o = t.outcome().orElse(TaskOutcome.LEFT_OUT);
            if (o == TaskOutcome.DROPPED) {
                dropped++;
            } else if (o != TaskOutcome.LEFT_OUT || t.deadline().isEmpty() || !t.deadline().get().isAfter(r.end())) {
                counted.add(t);
            }
        }
        Map<TaskOutcome, List<String>> by = new java.util.EnumMap<>(TaskOutcome.class);
        for (RunRecord.TaskRecord t : counted) {
            by.computeIfAbsent(t.outcome().orElse(TaskOutcome.LEFT_OUT), k -> new ArrayList<>()).add(t.taskId());
        }
        int done = by.getOrDefault(TaskOutcome.DONE, List.of()).size();
        int late = by.getOrDefault(TaskOutcome.DONE_LATE, List.of()).size();
        int missed = by.getOrDefault(TaskOutcome.MISSED, List.of()).size();
        int leftOut = by.getOrDefault(TaskOutcome.LEFT_OUT, List.of()).size();
        boolean ok = done == counted.size() && (!counted.isEmpty() || endedMs.isPresent());
        List<String> parts = new ArrayList<>();
        if (!ok && counted.isEmpty()) {
            // a mission that waited for a vehicle to be decomposed says so
            parts.add(r.events().stream().filter(e -> e instanceof org.uavta.record.RunEvent.MissionClipped c && c.missionId().equals(m.id()))
                    .flatMap(e -> ((org.uavta.record.RunEvent.MissionClipped) e).notes().stream()).filter(n -> n.contains("waits for a vehicle"))
                    .findFirst().orElse("no task was due"));
        }
        if (!ok && done < counted.size()) {
            parts.add((counted.size() - done) + " of " + counted.size() + " tasks not done in time");
        }
        describe(parts, "missed", by.get(TaskOutcome.MISSED));
        describe(parts, "done late", by.get(TaskOutcome.DONE_LATE));
        describe(parts, "left out", by.get(TaskOutcome.LEFT_OUT));
        // name the requirement when tasks went undone for want of a capable vehicle
        boolean forPayload = counted.stream().anyMatch(t -> t.outcome().filter(o -> o != TaskOutcome.DONE).isPresent()
                && t.reason().contains("NO_CAPABLE_VEHICLE"));
        if (forPayload && !m.requires().isNone()) {
            parts.add("no UAV that carries " + m.requires().describe() + " could take them");
        }
        if (endedMs.isPresent()) {
            parts.add(0, String.format(java.util.Locale.ROOT, "ended by the operator at %.1f s with %d of %d tasks done", endedMs.get() / 1000.0,
                    done, counted.size() + dropped) + (dropped > 0 ? ", " + dropped + " dropped" : ""));
        }
        Optional<Long> completed = endedMs.isEmpty() && ok
                ? counted.stream().map(t -> t.completedAt().orElseThrow().millis()).max(Long::compare) : Optional.empty();
        return new MissionLine(m.id(), m.kind(), counted.size(), done, late, missed, leftOut, dropped, ok, completed, endedMs,
                m.requires().describe(), String.join("; ", parts));
    }

    private static void describe(List<String> parts, String what, List<String> ids) {
        if (ids == null || ids.isEmpty()) {
            return;
        }
        String shown = String.join(", ", ids.subList(0, Math.min(5, ids.size()))) + (ids.size() > 5 ? ", ..." : "");
        parts.add(ids.size() + " " + what + " (" + shown + ")");
    }
}
