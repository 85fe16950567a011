package org.uavta.record;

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
    private final List<RunRecord.ReplanningDigest> earlier = new ArrayList<>();
    private final Map<String, RunRecord.TaskRecord> tasks = new LinkedHashMap<>();
    private final Map<String, List<RunRecord.Sample>> trajectories = new LinkedHashMap<>();
    private final List<RunEvent> events = new ArrayList<>();
    private final List<RunRecord.FlightPlan> flightPlans = new ArrayList<>();
    private Journal journal;
    private final List<java.util.function.Consumer<RunEvent>> listeners = new java.util.concurrent.CopyOnWriteArrayList<>();

    /** Tells {@code l} of every event recorded from now on, on the recording thread (it must not block). */
    public void listen(java.util.function.Consumer<RunEvent> l) {
        listeners.add(l);
    }

    /** Writes everything recorded from now on to {@code j} as well (the operation journal). */
    public synchronized void journal(Journal j) {
        this.journal = j;
    }

    /** Records an event. */
    public synchronized void event(RunEvent e) {
        events.add(e);
        listeners.forEach(l -> l.accept(e));
        if (journal != null) {
            journal.event(e);
            if (e instanceof RunEvent.PlanApplied a) {
                replanningOf(a.generation()).flatMap(RunRecord.Replanning::plan).ifPresent(p -> journal.plan(a.at(), a.generation(), p));
            }
        }
    }

    /** Records a replanning (or replaces the one of the same generation). */
    public synchronized void replanning(RunRecord.Replanning r) {
        replannings.removeIf(x -> x.generation() == r.generation());
        replannings.add(r);
        replannings.sort(java.util.Comparator.comparingLong(RunRecord.Replanning::generation));
        if (journal != null) {
            journal.replanning(r.digest());
        }
    }

    /** Records a replanning of the operation before its restart, as its journal kept it. */
    public synchronized void earlier(RunRecord.ReplanningDigest r) {
        earlier.removeIf(x -> x.generation() == r.generation());
        earlier.add(r);
        earlier.sort(java.util.Comparator.comparingLong(RunRecord.ReplanningDigest::generation));
    }

    /** The replannings recorded so far, in order. */
    public synchronized List<RunRecord.Replanning> replannings() {
        return List.copyOf(replannings);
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
    public synchronized void task(String taskId, String missionId, Optional<AbsoluteTime> deadline) {
        tasks.putIfAbsent(taskId, RunRecord.TaskRecord.created(taskId, missionId, deadline));
    }

    /** The vehicle a plan gives the task to. */
    public synchronized void planned(String taskId, String vehicleId) {
        tasks.computeIfPresent(taskId, (k, t) -> t.planned(vehicleId));
    }

    /** A vehicle began the task. */
    public synchronized void started(String taskId, AbsoluteTime at) {
        tasks.computeIfPresent(taskId, (k, t) -> t.started(at));
    }

    /**
     * A vehicle completed the task, in time or late.
     *
     * @throws IllegalStateException if the task has ended already
     */
    public synchronized void completed(String taskId, String vehicleId, AbsoluteTime at, TaskOutcome how, String why) {
        tasks.computeIfPresent(taskId, (k, t) -> once(t).completed(vehicleId, at, how, why));
        if (journal != null && tasks.containsKey(taskId)) {
            journal.taskEnded(taskId, vehicleId, how, at, why);
        }
    }

    /**
     * The task ended without being done: missed, dropped, or left out at the end of the run.
     *
     * @throws IllegalStateException if the task has ended already
     */
    public synchronized void ended(String taskId, TaskOutcome how, AbsoluteTime at, String why) {
        tasks.computeIfPresent(taskId, (k, t) -> once(t).ended(how, at, why));
        if (journal != null && tasks.containsKey(taskId)) {
            journal.taskEnded(taskId, null, how, at, why);
        }
    }

    /** The tasks that have not ended yet. */
    public synchronized List<String> unended() {
        return tasks.values().stream().filter(t -> t.outcome().isEmpty()).map(RunRecord.TaskRecord::taskId).toList();
    }

    private static RunRecord.TaskRecord once(RunRecord.TaskRecord t) {
        if (t.outcome().isPresent()) {
            throw new IllegalStateException("task " + t.taskId() + " ended already (" + t.outcome().get() + " at " + t.endedAt().orElseThrow()
                    + ")");
        }
        return t;
    }

    /** A trajectory sample. */
    /** Records the way-points an applied plan sent a vehicle. */
    public synchronized void flightPlan(RunRecord.FlightPlan f) {
        flightPlans.add(f);
    }

    /** The record of a task, if it was created. */
    public synchronized Optional<RunRecord.TaskRecord> task(String taskId) {
        return Optional.ofNullable(tasks.get(taskId));
    }

    /**
     * By vehicle, the flown track: the samples' points, at most {@code most} of them (evenly
     * thinned out, the last one kept).
     */
    public synchronized Map<String, List<Point>> tracks(int most) {
        Map<String, List<Point>> out = new LinkedHashMap<>();
        trajectories.forEach((v, samples) -> {
            int n = samples.size();
            int stride = Math.max(1, (n + most - 1) / Math.max(1, most));
            List<Point> pts = new ArrayList<>();
            for (int k = 0; k < n; k += stride) {
                pts.add(samples.get(k).point());
            }
            if (n > 0 && (n - 1) % stride != 0) {
                pts.add(samples.get(n - 1).point());
            }
            out.put(v, pts);
        });
        return out;
    }

    /** The way-points the last applied plan sent {@code vehicleId}, if one did. */
    public synchronized Optional<RunRecord.FlightPlan> lastFlightPlan(String vehicleId) {
        for (int k = flightPlans.size() - 1; k >= 0; k--) {
            if (flightPlans.get(k).vehicleId().equals(vehicleId)) {
                return Optional.of(flightPlans.get(k));
            }
        }
        return Optional.empty();
    }

    public synchronized void sample(String vehicleId, AbsoluteTime at, Point p) {
        trajectories.computeIfAbsent(vehicleId, k -> new ArrayList<>()).add(new RunRecord.Sample(at, p));
    }

    /** The record so far, without the model's states. */
    public synchronized RunRecord snapshot(AbsoluteTime end) {
        return snapshot(end, Map.of());
    }

    /** The record so far, with the operation model's state of every task. */
    public synchronized RunRecord snapshot(AbsoluteTime end, org.uavta.model.OperationModel model) {
        Map<String, org.uavta.model.TaskState> states = new LinkedHashMap<>();
        model.tasks().forEach(t -> states.put(t.id(), t.state()));
        return snapshot(end, states);
    }

    private RunRecord snapshot(AbsoluteTime end, Map<String, org.uavta.model.TaskState> states) {
        Map<String, List<RunRecord.Sample>> tr = new LinkedHashMap<>();
        trajectories.forEach((k, v) -> tr.put(k, List.copyOf(v)));
        List<RunEvent> ev = new ArrayList<>(events);
        ev.sort(java.util.Comparator.comparing(RunEvent::at));
        return new RunRecord(replannings, tasks, tr, ev, end, states, earlier, flightPlans);
    }
}
