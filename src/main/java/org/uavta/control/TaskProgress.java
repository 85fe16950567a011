package org.uavta.control;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.OperationModel;
import org.uavta.model.Task;
import org.uavta.model.TaskState;
import org.uavta.planning.Plan;
import org.uavta.planning.Unassigned;
import org.uavta.model.WayPoint;
import org.uavta.record.RunEvent;
import org.uavta.record.RunRecord;
import org.uavta.record.RunRecorder;
import org.uavta.record.TaskOutcome;

/**
 * How the tasks go, as the controller sees it: which vehicle executes each task being executed,
 * when each visit's measurement began, each task started, done (in time or late), missed when
 * its window closed, or abandoned by a new plan, all said in the record.
 */
final class TaskProgress {

    private static final Logger LOG = LoggerFactory.getLogger(TaskProgress.class);

    private final OperationModel model;
    private final FleetState fleet;
    private final RunRecorder recorder;
    /** The vehicle executing each task that is executing. */
    private final Map<String, String> executingBy = new HashMap<>();
    /** When the hold of each visit being measured began (from its way-point's arrival). */
    private final Map<String, AbsoluteTime> visitHoldStart = new HashMap<>();

    TaskProgress(OperationModel model, FleetState fleet, RunRecorder recorder) {
        this.model = model;
        this.fleet = fleet;
        this.recorder = recorder;
    }

    /** The vehicle executing a task, if one is. */
    Optional<String> executor(String taskId) {
        return Optional.ofNullable(executingBy.get(taskId));
    }

    /** The tasks being executed, with their vehicles (a copy). */
    Map<String, String> executing() {
        return new LinkedHashMap<>(executingBy);
    }

    /** The task is no longer executed by anyone (open again, or gone); its visit's hold is forgotten. */
    void stop(String taskId) {
        executingBy.remove(taskId);
        visitHoldStart.remove(taskId);
    }

    /** A visit's measurement began at {@code at} (its way-point's arrival), unless it began before. */
    void holdBegan(String taskId, AbsoluteTime at) {
        visitHoldStart.putIfAbsent(taskId, at);
    }

    /** When a visit's measurement began ({@code otherwise} if it is not known), forgotten now: the visit is done. */
    AbsoluteTime holdEnded(String taskId, AbsoluteTime otherwise) {
        AbsoluteTime began = visitHoldStart.getOrDefault(taskId, otherwise);
        visitHoldStart.remove(taskId);
        return began;
    }

    /** A visit being measured that the new plan does not let its vehicle finish starts afresh when it is done again. */
    void keepHoldsOf(Set<String> kept) {
        visitHoldStart.keySet().removeIf(t -> !kept.contains(t));
    }

    /**
     * A visit's way-point as it is sent again with a new plan that starts at {@code from}: the
     * part of its hold already done by then is not held again.
     */
    WayPoint rest(WayPoint visit, AbsoluteTime from) {
        AbsoluteTime began = visitHoldStart.get(visit.startsTask().orElseThrow());
        if (began == null || began.isAfter(from)) {
            return visit;
        }
        return visit.withHoldSeconds(Math.max(0, visit.holdSeconds() - from.secondsSince(began)));
    }

    /** Every task gets its record. */
    void created(List<Task> tasks) {
        tasks.forEach(t -> recorder.task(t.id(), t.missionId(), deadline(t)));
    }

    /** A vehicle began an open task. */
    void start(String taskId, String vehicle, AbsoluteTime at) {
        if (model.task(taskId).filter(Task::isOpen).isPresent()) {
            model.setState(taskId, TaskState.EXECUTING);
            executingBy.put(taskId, vehicle);
            recorder.started(taskId, at);
            recorder.event(new RunEvent.TaskStarted(at, taskId, vehicle));
        }
    }

    /**
     * A vehicle completed an open task, in time or late (more than
     * {@link RunRecord#LATE_TOLERANCE_S} after its deadline).
     *
     * @return the task, if it was open
     */
    Optional<Task> complete(String taskId, String vehicle, AbsoluteTime at) {
        Optional<Task> t = model.task(taskId);
        if (t.isEmpty() || !t.get().isOpen()) {
            return Optional.empty();
        }
        model.setState(taskId, TaskState.COMPLETED);
        executingBy.remove(taskId);
        Optional<AbsoluteTime> deadline = deadline(t.get());
        boolean late = deadline.isPresent() && at.secondsSince(deadline.get()) > RunRecord.LATE_TOLERANCE_S;
        recorder.completed(taskId, vehicle, at, late ? TaskOutcome.DONE_LATE : TaskOutcome.DONE, late
                ? String.format(java.util.Locale.ROOT, "done %.1f s after its deadline", at.secondsSince(deadline.get())) : "");
        recorder.event(new RunEvent.TaskCompleted(at, taskId, vehicle, late));
        return t;
    }

    /** When a task's window closes, if it has a deadline. */
    static Optional<AbsoluteTime> deadline(Task t) {
        return t.window().hasDeadline() ? Optional.of(t.timeline().toAbsolute(t.window().deadline())) : Optional.empty();
    }

    /** Whether the vehicle executing a task still has the way-point that ends it. */
    boolean stillFlown(String taskId) {
        String v = executingBy.get(taskId);
        return v != null && fleet.remaining(v).stream().anyMatch(w -> w.endsTask().filter(taskId::equals).isPresent());
    }

    /**
     * Records as missed every open task whose window has closed (by more than
     * {@link RunRecord#LATE_TOLERANCE_S}), unless a vehicle is still flying it: that one ends
     * done late, or missed if it is abandoned. The reason says what {@code current} made of it.
     */
    void dropExpired(AbsoluteTime now, Optional<Plan> current) {
        List<String> expired = new ArrayList<>();
        for (Task t : model.openTasks()) {
            Optional<AbsoluteTime> d = deadline(t);
            if (d.isEmpty() || now.secondsSince(d.get()) <= RunRecord.LATE_TOLERANCE_S) {
                continue;
            }
            if (t.state() == TaskState.EXECUTING && stillFlown(t.id())) {
                continue;
            }
            expired.add(t.id());
        }
        Map<String, List<String>> byReason = new LinkedHashMap<>();
        for (String id : expired) {
            Optional<String> v = current.flatMap(pl -> pl.vehicleOf(id));
            Optional<Unassigned> u = current.flatMap(pl -> pl.unassigned().stream().filter(x -> x.taskId().equals(id)).findFirst());
            String why = v.map(x -> "its window closed before " + x + ", which the plan gave it to, did it")
                    .or(() -> u.map(x -> "its window closed; the plan left it out: " + x.reason()))
                    .orElse("its window closed before a plan gave it to a vehicle");
            byReason.computeIfAbsent(why, k -> new ArrayList<>()).add(id);
        }
        byReason.forEach((why, ids) -> missed(now, ids, why));
    }

    /** The tasks are missed now, for {@code why}. */
    void missed(AbsoluteTime now, List<String> ids, String why) {
        model.dropTasks(ids);
        for (String id : ids) {
            executingBy.remove(id);
            recorder.ended(id, TaskOutcome.MISSED, now, why);
        }
        recorder.event(new RunEvent.TasksMissed(now, ids, why));
        LOG.info("{} tasks missed: {} ({})", ids.size(), ids, why);
    }

    /**
     * A task a vehicle is executing that the applied plan neither plans again nor lets it
     * finish is abandoned: said in the events, open again, or missed if its window has closed.
     */
    void abandon(AbsoluteTime now, Plan plan, Set<String> planned, Map<String, String> keepExecuting) {
        List<String> closed = new ArrayList<>();
        for (Task t : model.openTasks()) {
            if (t.state() != TaskState.EXECUTING || planned.contains(t.id()) || keepExecuting.containsKey(t.id())) {
                continue;
            }
            String why = plan.unassigned().stream().filter(u -> u.taskId().equals(t.id())).findFirst()
                    .map(u -> "the new plan leaves it out: " + u.reason() + (u.detail().isEmpty() ? "" : " (" + u.detail() + ")"))
                    .orElse("the new plan does not hold it: its window closes before the plan starts");
            String v = executingBy.getOrDefault(t.id(), "?");
            recorder.event(new RunEvent.TaskAbandoned(now, t.id(), v, why));
            LOG.warn("task {} abandoned by {}: {}", t.id(), v, why);
            model.setState(t.id(), TaskState.PENDING);
            executingBy.remove(t.id());
            if (deadline(t).filter(d -> now.secondsSince(d) > RunRecord.LATE_TOLERANCE_S).isPresent()) {
                closed.add(t.id());
            }
        }
        if (!closed.isEmpty()) {
            missed(now, closed, "abandoned after its window closed");
        }
    }
}
