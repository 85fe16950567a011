package org.uavta.record;

import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;
import org.uavta.planning.Plan;
import org.uavta.planning.Planner;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.Unassigned;
import org.uavta.planning.Variant;
import org.uavta.model.WayPoint;

/**
 * What happened in a run: every replanning, every task, every vehicle's trajectory, and the
 * events in time order.
 *
 * @param replannings  in the order they started
 * @param tasks        by task id, in the order they were created
 * @param trajectories by vehicle id: samples of the flown path
 * @param events       every event, in time order
 * @param end          when the run stopped
 * @param modelStates  the operation model's state of every task when the run stopped (empty when not taken)
 * @param earlier      the replannings of the same operation before a restart (a run resumed from its journal),
 *                     as the journal keeps them; empty for a run that was not resumed
 * @param flightPlans  the way-points each applied plan sent each vehicle, in the order they were sent
 */
public record RunRecord(List<Replanning> replannings, Map<String, TaskRecord> tasks,
                        Map<String, List<Sample>> trajectories, List<RunEvent> events, AbsoluteTime end,
                        Map<String, org.uavta.model.TaskState> modelStates, List<ReplanningDigest> earlier,
                        List<FlightPlan> flightPlans) {

    /**
     * How late, in seconds, a completion may come after its deadline and still count as in
     * time: the simulator reports a way-point on the step it is reached (0.1 s steps, a
     * capture radius), so the same plan completes a little after its planned end.
     */
    public static final double LATE_TOLERANCE_S = 0.5;

    public RunRecord {
        replannings = List.copyOf(replannings);
        earlier = List.copyOf(earlier);
        flightPlans = List.copyOf(flightPlans);
        tasks = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(tasks));
        trajectories = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(trajectories));
        events = List.copyOf(events);
        modelStates = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(modelStates));
    }

    /**
     * One replanning.
     *
     * @param generation        its number
     * @param requestedAt       when it started
     * @param offset            when its plan starts
     * @param reason            why it was started
     * @param backend           the backend
     * @param chosen            the variant kept
     * @param costInterrupting  cost of the interrupting plan (NaN if none)
     * @param costNonInterrupting cost of the non-interrupting plan (NaN if none)
     * @param planningTime      how long planning took
     * @param problem           the problem of the kept plan (the interrupting one if none was kept)
     * @param plan              the kept plan
     * @param applied           whether it was applied
     * @param superseded        whether a newer replanning started before it was applied, so that it was
     *                          cancelled (its search stopped, its planner processes ended) and nothing of it kept
     * @param unassigned        tasks the kept plan leaves out
     */
    public record Replanning(long generation, AbsoluteTime requestedAt, AbsoluteTime offset, String reason, String backend,
                             Optional<Variant> chosen, double costInterrupting, double costNonInterrupting,
                             Duration planningTime, PlanningProblem problem, Optional<Plan> plan, boolean applied,
                             boolean superseded, List<Unassigned> unassigned) {

        /**
         * What every replanning has from its start, finished or not.
         *
         * @param generation  its number
         * @param requestedAt when it started
         * @param offset      when its plan starts
         * @param reason      why it was started
         * @param backend     the backend's name
         */
        public record Start(long generation, AbsoluteTime requestedAt, AbsoluteTime offset, String reason, String backend) {
        }

        /** A replanning that a newer one cancelled before it found a plan: nothing of its search is kept. */
        public static Replanning superseded(Start s, PlanningProblem problem) {
            return new Replanning(s.generation(), s.requestedAt(), s.offset(), s.reason(), s.backend(), Optional.empty(),
                    Double.NaN, Double.NaN, Duration.ZERO, problem, Optional.empty(), false, true, List.of());
        }

        /**
         * A replanning whose planner answered.
         *
         * @param fallback the problem recorded when no variant was kept
         * @param applied  whether its plan was applied
         */
        public static Replanning finished(Start s, Planner.Result r, PlanningProblem fallback, boolean applied) {
            return new Replanning(s.generation(), s.requestedAt(), s.offset(), s.reason(), s.backend(), r.chosen(),
                    r.cost(Variant.INTERRUPTING), r.cost(Variant.NON_INTERRUPTING), r.planningTime(),
                    r.chosenProblem().orElse(fallback), r.plan(), applied, false,
                    r.plan().map(Plan::unassigned).orElse(List.of()));
        }

        /** What the journal keeps of it. */
        public ReplanningDigest digest() {
            return new ReplanningDigest(generation, requestedAt, offset, reason, backend, chosen, costInterrupting, costNonInterrupting,
                    planningTime, plan, applied, superseded, unassigned.size());
        }
    }

    /**
     * A {@link Replanning} as the journal keeps it: all of it but its problem (the part a resumed
     * run reports of the replannings before its restart).
     *
     * @param unassigned how many tasks the kept plan leaves out
     */
    public record ReplanningDigest(long generation, AbsoluteTime requestedAt, AbsoluteTime offset, String reason, String backend,
                                   Optional<Variant> chosen, double costInterrupting, double costNonInterrupting,
                                   Duration planningTime, Optional<Plan> plan, boolean applied, boolean superseded, int unassigned) {
    }

    /** Every replanning of the operation, also those before a restart, in the order they started. */
    public List<ReplanningDigest> allReplannings() {
        List<ReplanningDigest> all = new java.util.ArrayList<>(earlier);
        replannings.forEach(r -> all.add(r.digest()));
        all.sort(java.util.Comparator.comparingLong(ReplanningDigest::generation));
        return all;
    }

    /**
     * One task.
     *
     * @param taskId      the task
     * @param missionId   its mission
     * @param deadline    when its window closes, if it has a deadline
     * @param plannedFor  the vehicle the last applied plan gave it to
     * @param startedAt   when a vehicle began it
     * @param completedAt when it was completed
     * @param doneBy      the vehicle that completed it
     * @param outcome     how it ended, once it has
     * @param endedAt     when it ended
     * @param reason      why it ended so, for every outcome but {@link TaskOutcome#DONE} ("" then)
     */
    public record TaskRecord(String taskId, String missionId, Optional<AbsoluteTime> deadline, Optional<String> plannedFor,
                             Optional<AbsoluteTime> startedAt, Optional<AbsoluteTime> completedAt, Optional<String> doneBy,
                             Optional<TaskOutcome> outcome, Optional<AbsoluteTime> endedAt, String reason) {

        /** A task just created. */
        public static TaskRecord created(String taskId, String missionId, Optional<AbsoluteTime> deadline) {
            return new TaskRecord(taskId, missionId, deadline, Optional.empty(), Optional.empty(), Optional.empty(),
                    Optional.empty(), Optional.empty(), Optional.empty(), "");
        }

        TaskRecord planned(String vehicleId) {
            return new TaskRecord(taskId, missionId, deadline, Optional.of(vehicleId), startedAt, completedAt, doneBy, outcome, endedAt, reason);
        }

        TaskRecord started(AbsoluteTime at) {
            return new TaskRecord(taskId, missionId, deadline, plannedFor, Optional.of(at), completedAt, doneBy, outcome, endedAt, reason);
        }

        TaskRecord completed(String vehicleId, AbsoluteTime at, TaskOutcome how, String why) {
            return new TaskRecord(taskId, missionId, deadline, plannedFor, startedAt.or(() -> Optional.of(at)), Optional.of(at),
                    Optional.of(vehicleId), Optional.of(how), Optional.of(at), why);
        }

        TaskRecord ended(TaskOutcome how, AbsoluteTime at, String why) {
            return new TaskRecord(taskId, missionId, deadline, plannedFor, startedAt, completedAt, doneBy, Optional.of(how),
                    Optional.of(at), why);
        }
    }

    /**
     * A point of a trajectory.
     *
     * @param at    when
     * @param point where
     */
    public record Sample(AbsoluteTime at, Point point) {
    }

    /**
     * The way-points an applied plan sent a vehicle.
     *
     * @param generation the replanning whose plan it is
     * @param vehicleId  the vehicle
     * @param at         when the vehicle begins to fly them (the plan's start, or when they were sent if that is later)
     * @param from       where the vehicle was when they were sent
     * @param wayPoints  the way-points, in order
     */
    public record FlightPlan(long generation, String vehicleId, AbsoluteTime at, Point from, List<WayPoint> wayPoints) {
        public FlightPlan {
            wayPoints = List.copyOf(wayPoints);
        }
    }

    /**
     * When a task could be done, in absolute seconds.
     *
     * @param delayS    earliest start
     * @param deadlineS latest end, {@code Double.POSITIVE_INFINITY} for none
     */
    public record Window(double delayS, double deadlineS) {
    }

    /** The window of every task, from the last applied replanning whose problem held it. */
    public Map<String, Window> windows() {
        Map<String, Window> w = new java.util.HashMap<>();
        for (Replanning rp : replannings) {
            if (!rp.applied()) {
                continue;
            }
            for (org.uavta.planning.ProblemTask t : rp.problem().tasks()) {
                var tl = rp.problem().timeline();
                double a = tl.toAbsolute(org.uavta.model.PlanTime.ofSeconds(Math.max(0, t.earliest()))).millis() / 1000.0;
                double b = t.hasDeadline() ? tl.toAbsolute(org.uavta.model.PlanTime.ofSeconds(t.latest())).millis() / 1000.0
                        : Double.POSITIVE_INFINITY;
                w.put(t.id(), new Window(a, b));
            }
        }
        return w;
    }

    /** The tasks of one mission. */
    public List<TaskRecord> tasksOf(String missionId) {
        return tasks.values().stream().filter(t -> t.missionId().equals(missionId)).toList();
    }

    /** When every task of a mission was completed, if all were. */
    public Optional<AbsoluteTime> missionCompleted(String missionId) {
        List<TaskRecord> ts = tasksOf(missionId);
        if (ts.isEmpty() || ts.stream().anyMatch(t -> t.completedAt().isEmpty())) {
            return Optional.empty();
        }
        return ts.stream().map(t -> t.completedAt().orElseThrow()).max(AbsoluteTime::compareTo);
    }
}
