package org.uavta.control;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;

/** Collects a {@link RunRecord} while a run goes on. Thread-safe. */
public final class RunRecorder {

    private final List<RunRecord.Replanning> replannings = new ArrayList<>();
    private final Map<String, RunRecord.TaskRecord> tasks = new LinkedHashMap<>();
    private final Map<String, List<RunRecord.Sample>> trajectories = new LinkedHashMap<>();
    private final List<RunEvent> events = new ArrayList<>();

    /** Records an event. */
    public synchronized void event(RunEvent e) {
        events.add(e);
    }

    /** Records a replanning (or replaces the one of the same generation). */
    public synchronized void replanning(RunRecord.Replanning r) {
        replannings.removeIf(x -> x.generation() == r.generation());
        replannings.add(r);
        replannings.sort(java.util.Comparator.comparingLong(RunRecord.Replanning::generation));
    }

    /** How many replannings are recorded. */
    public synchronized int replanningCount() {
        return replannings.size();
    }

    /** The replanning of a generation. */
    public synchronized Optional<RunRecord.Replanning> replanningOf(long generation) {
        return replannings.stream().filter(r -> r.generation() == generation).findFirst();
    }

    /** Makes sure a task has a record. */
    public synchronized void task(String taskId, String missionId) {
        tasks.putIfAbsent(taskId, new RunRecord.TaskRecord(taskId, missionId, Optional.empty(), Optional.empty(),
                Optional.empty(), Optional.empty()));
    }

    /** The vehicle a plan gives the task to. */
    public synchronized void planned(String taskId, String vehicleId) {
        tasks.computeIfPresent(taskId, (k, t) -> new RunRecord.TaskRecord(k, t.missionId(), Optional.of(vehicleId),
                t.startedAt(), t.completedAt(), t.doneBy()));
    }

    /** A vehicle began the task. */
    public synchronized void started(String taskId, AbsoluteTime at) {
        tasks.computeIfPresent(taskId, (k, t) -> new RunRecord.TaskRecord(k, t.missionId(), t.plannedFor(), Optional.of(at),
                t.completedAt(), t.doneBy()));
    }

    /** A vehicle completed the task. */
    public synchronized void completed(String taskId, String vehicleId, AbsoluteTime at) {
        tasks.computeIfPresent(taskId, (k, t) -> new RunRecord.TaskRecord(k, t.missionId(), t.plannedFor(),
                t.startedAt().or(() -> Optional.of(at)), Optional.of(at), Optional.of(vehicleId)));
    }

    /** A trajectory sample. */
    public synchronized void sample(String vehicleId, AbsoluteTime at, Point p) {
        trajectories.computeIfAbsent(vehicleId, k -> new ArrayList<>()).add(new RunRecord.Sample(at, p));
    }

    /** The record so far. */
    public synchronized RunRecord snapshot(AbsoluteTime end) {
        Map<String, List<RunRecord.Sample>> tr = new LinkedHashMap<>();
        trajectories.forEach((k, v) -> tr.put(k, List.copyOf(v)));
        List<RunEvent> ev = new ArrayList<>(events);
        ev.sort(java.util.Comparator.comparing(RunEvent::at));
        return new RunRecord(replannings, tasks, tr, ev, end);
    }
}
