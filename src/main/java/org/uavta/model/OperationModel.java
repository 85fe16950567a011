package org.uavta.model;

import java.util.ArrayList;
import java.util.Collection;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;

/**
 * The state of one operation (thesis 6.1): its vehicles, its missions and their elementary
 * tasks, the current time, the timeline task windows are written on, and the constants.
 *
 * <p>It is the single owner of this state; all methods are {@code synchronized}, so the
 * simulation thread and a planner callback may call it concurrently. Values it returns are
 * immutable snapshots.
 */
public final class OperationModel {

    /**
     * A mission as the model holds it: the mission, when it was added, its priority, and the
     * stability weight of its tasks when it has its own (s per task a replanning moves to another
     * vehicle; empty: the operation's).
     */
    public record MissionEntry(Mission mission, AbsoluteTime addedAt, double priority, java.util.OptionalDouble stability) {
        public MissionEntry {
            Objects.requireNonNull(mission, "mission");
            Objects.requireNonNull(addedAt, "addedAt");
            Objects.requireNonNull(stability, "stability");
            if (!(priority > 0) || !Double.isFinite(priority)) {
                throw new IllegalArgumentException("priority (" + priority + ") of mission " + mission.id() + " must be > 0");
            }
            if (stability.isPresent() && !(stability.getAsDouble() >= 0 && Double.isFinite(stability.getAsDouble()))) {
                throw new IllegalArgumentException("stability (" + stability.getAsDouble() + ") of mission " + mission.id()
                        + " must be finite and >= 0");
            }
        }
    }

    private final Constants constants;
    private final MissionDecomposer decomposer;
    private final Map<String, Vehicle> vehicles = new LinkedHashMap<>();
    private final Map<String, MissionEntry> missions = new LinkedHashMap<>();
    private final Map<String, Task> tasks = new LinkedHashMap<>();
    private final java.util.Set<String> ended = new java.util.HashSet<>();
    private final Map<String, NoFlyZone> zones = new LinkedHashMap<>();
    private Wind wind = Wind.CALM;
    private final Map<String, Point> homes = new LinkedHashMap<>();
    private final Map<String, List<String>> notes = new LinkedHashMap<>();
    /** Counts the changes of the world a decomposition depends on: zones and the fleet. */
    private long world;
    /** Per mission id, the {@link #world} it was last decomposed in. */
    private final Map<String, Long> decomposedAt = new HashMap<>();
    /** The missions that wait for a vehicle, with why. */
    private final Map<String, String> waiting = new LinkedHashMap<>();
    private AbsoluteTime now = AbsoluteTime.ZERO;
    private Timeline timeline = Timeline.SIMULATION;

    /**
     * An empty operation.
     *
     * @param constants  the operation's constants
     * @param decomposer how missions become tasks
     */
    public OperationModel(Constants constants, MissionDecomposer decomposer) {
        this.constants = Objects.requireNonNull(constants, "constants");
        this.decomposer = Objects.requireNonNull(decomposer, "decomposer");
    }

    /** The constants. */
    public Constants constants() {
        return constants;
    }

    /** Current absolute time. */
    public synchronized AbsoluteTime now() {
        return now;
    }

    /** The timeline task windows are currently written on. */
    public synchronized Timeline timeline() {
        return timeline;
    }

    /**
     * Moves the current time forward and lets growing missions (patrol) add the tasks that
     * now fall inside {@code PLAN_AHEAD_LIMIT}.
     *
     * @return the tasks added
     * @throws IllegalArgumentException if {@code t} lies before the current time
     */
    public synchronized List<Task> advanceTo(AbsoluteTime t) {
        if (t.isBefore(now)) {
            throw new IllegalArgumentException("time cannot go back from " + now + " to " + t);
        }
        AbsoluteTime before = now;
        now = t;
        // a zone whose end passes frees its airspace: the world the decompositions clip by changes
        if (zones.values().stream().anyMatch(z -> z.until().filter(u -> u.isAfter(before) && !u.isAfter(t)).isPresent())) {
            world++;
        }
        List<Task> added = new ArrayList<>();
        for (MissionEntry e : missions.values()) {
            // a mission is decomposed again when it grows with time or the world changed since it last was
            if (e.mission().growsWithTime() || decomposedAt.getOrDefault(e.mission().id(), -1L) != world) {
                added.addAll(addTasks(e, false));
            }
        }
        return added;
    }

    /**
     * The missions that wait for a vehicle to be decomposed ({@link NoVehicleException}), with
     * why; empty when none waits.
     */
    public synchronized Map<String, String> waiting() {
        return Map.copyOf(waiting);
    }

    /**
     * Moves every task window to {@code newTimeline} (same instants), as a replanning does.
     */
    public synchronized void rebaseTo(Timeline newTimeline) {
        Objects.requireNonNull(newTimeline, "newTimeline");
        tasks.replaceAll((id, task) -> task.rebase(newTimeline));
        timeline = newTimeline;
    }

    /**
     * Adds or replaces a vehicle.
     */
    public synchronized void putVehicle(Vehicle v) {
        Vehicle was = vehicles.put(v.id(), Objects.requireNonNull(v, "vehicle"));
        // its place and endurance change all the time; what it can do, which decompositions use, seldom
        if (was == null || !was.payload().equals(v.payload()) || was.vMin() != v.vMin() || was.vOpt() != v.vOpt()
                || was.vMax() != v.vMax() || was.turnRadius() != v.turnRadius()) {
            world++;
        }
    }

    /**
     * Takes a vehicle out of the operation (lost, gone home): no plan gives it anything more.
     *
     * @return whether it was there
     */
    public synchronized boolean removeVehicle(String id) {
        boolean was = vehicles.remove(id) != null;
        if (was) {
            world++;
        }
        return was;
    }

    /**
     * A tracking whose vehicle is gone must be taken up again: a new track task of the same
     * mission at {@code at} (where the target was last seen), with no deadline, open. Its id is
     * the old one's with {@code .h1}, {@code .h2}, ... after it.
     *
     * @return the new task
     * @throws IllegalArgumentException if {@code taskId} is no track task of the model
     */
    public synchronized Task handOverTracking(String taskId, Point at) {
        Task t = tasks.get(taskId);
        if (!(t instanceof TrackTask k)) {
            throw new IllegalArgumentException("no track task " + taskId);
        }
        String base = taskId.replaceAll("\\.h\\d+$", "");
        int n = 1;
        while (tasks.containsKey(base + ".h" + n)) {
            n++;
        }
        Task fresh = new TrackTask(base + ".h" + n, k.missionId(), at, k.targetMinSpeed(), k.targetMaxSpeed(), timeline,
                TimeWindow.ALWAYS, TaskState.PENDING, k.requires());
        tasks.put(fresh.id(), fresh);
        return fresh;
    }

    /** Where a vehicle goes home to; plans keep the flight home within its endurance. */
    public synchronized void setHome(String vehicleId, Point home) {
        homes.put(Objects.requireNonNull(vehicleId, "vehicleId"), Objects.requireNonNull(home, "home"));
    }

    /** A vehicle's home, if it has one. */
    public synchronized Optional<Point> home(String vehicleId) {
        return Optional.ofNullable(homes.get(vehicleId));
    }

    /** The vehicles, in the order they were added. */
    public synchronized List<Vehicle> vehicles() {
        return List.copyOf(vehicles.values());
    }

    /** A vehicle by id. */
    public synchronized Optional<Vehicle> vehicle(String id) {
        return Optional.ofNullable(vehicles.get(id));
    }

    /**
     * Adds a mission at the current time with its default priority and decomposes it.
     *
     * @return its tasks
     * @throws IllegalArgumentException if a mission with that id exists or it cannot be decomposed
     */
    public synchronized List<Task> addMission(Mission mission) {
        return addMission(mission, mission.defaultPriority());
    }

    /**
     * Adds a mission at the current time with a priority and decomposes it.
     *
     * @return its tasks
     * @throws MissionTooLargeException if it would make more tasks than the constants allow (nothing is added)
     * @throws IllegalArgumentException if a mission with that id exists or it cannot be decomposed
     */
    public synchronized List<Task> addMission(Mission mission, double priority) {
        return addMission(mission, priority, java.util.OptionalDouble.empty());
    }

    /**
     * Adds a mission at the current time with a priority and its own stability weight (empty:
     * the operation's), and decomposes it.
     *
     * @return its tasks
     * @throws MissionTooLargeException if it would make more tasks than the constants allow (nothing is added)
     * @throws IllegalArgumentException if a mission with that id exists or it cannot be decomposed
     */
    public synchronized List<Task> addMission(Mission mission, double priority, java.util.OptionalDouble stability) {
        Objects.requireNonNull(mission, "mission");
        if (missions.containsKey(mission.id())) {
            throw new IllegalArgumentException("mission " + mission.id() + " exists already");
        }
        if (ended.contains(mission.id())) {
            // its tasks are in the model for the record, under the same ids
            throw new IllegalArgumentException("mission " + mission.id() + " was ended; a new mission needs a new id");
        }
        MissionEntry entry = new MissionEntry(mission, now, priority, stability);
        List<Task> added = addTasks(entry, true);
        missions.put(mission.id(), entry);
        return added;
    }

    /**
     * Decomposes a mission and adds its new tasks; with {@code limited}, refuses (before
     * adding any) when the operation would then hold more than {@code maxTasksPerOperation}.
     */
    private List<Task> addTasks(MissionEntry e, boolean limited) {
        List<Task> fresh = new ArrayList<>();
        List<String> said = new ArrayList<>();
        DecompositionContext ctx = new DecompositionContext(List.copyOf(vehicles.values()), timeline, now, e.addedAt(), constants,
                restricted(), said::add, wind);
        decomposedAt.put(e.mission().id(), world);
        List<Task> made;
        try {
            made = decomposer.decompose(e.mission(), ctx);
            waiting.remove(e.mission().id());
        } catch (NoVehicleException none) {
            // no vehicle to fix its geometry: it keeps the tasks it has and waits for one
            if (waiting.put(e.mission().id(), none.getMessage()) == null) {
                said.add("mission " + e.mission().id() + " waits for a vehicle: " + none.getMessage());
            }
            made = List.of();
        }
        for (Task t : made) {
            if (!t.missionId().equals(e.mission().id())) {
                throw new IllegalStateException("decomposer gave task " + t.id() + " of mission " + t.missionId()
                        + " for mission " + e.mission().id());
            }
            if (!tasks.containsKey(t.id())) {
                fresh.add(t.rebase(timeline));
            }
        }
        long open = tasks.values().stream().filter(Task::isOpen).count();
        if (limited && open + fresh.size() > constants.maxTasksPerOperation()) {
            throw new MissionTooLargeException(e.mission().id(), "", open + fresh.size(), constants.maxTasksPerOperation(),
                    "mission " + e.mission().id() + " adds " + fresh.size() + " tasks to the " + open + " open ones; at most "
                            + constants.maxTasksPerOperation() + " are allowed in an operation (constants.maxTasksPerOperation)");
        }
        for (Task t : fresh) {
            tasks.put(t.id(), t);
        }
        if (!said.isEmpty()) {
            notes.computeIfAbsent(e.mission().id(), k -> new ArrayList<>()).addAll(said);
        }
        return List.copyOf(fresh);
    }

    /**
     * Ends a mission: it leaves the operation and its open tasks become
     * {@link TaskState#DROPPED}; all its tasks stay in the model for the record.
     *
     * @return the open tasks dropped
     * @throws IllegalArgumentException if no such mission exists
     */
    public synchronized List<Task> removeMission(String missionId) {
        if (missions.remove(missionId) == null) {
            throw new IllegalArgumentException("no mission " + missionId);
        }
        ended.add(missionId);
        List<Task> dropped = new ArrayList<>();
        tasks.replaceAll((id, t) -> {
            if (t.missionId().equals(missionId) && t.isOpen()) {
                dropped.add(t);
                return t.withState(TaskState.DROPPED);
            }
            return t;
        });
        return dropped;
    }

    /** The ids of the missions the operation has or had (a new mission may use none of them). */
    public synchronized java.util.Set<String> usedMissionIds() {
        java.util.Set<String> out = new java.util.TreeSet<>(missions.keySet());
        out.addAll(ended);
        return out;
    }

    /** Whether the operator ended the mission. */
    public synchronized boolean wasEnded(String missionId) {
        return ended.contains(missionId);
    }

    /** The missions, in the order they were added. */
    public synchronized List<MissionEntry> missions() {
        return List.copyOf(missions.values());
    }

    /** A mission by id. */
    public synchronized Optional<MissionEntry> mission(String id) {
        return Optional.ofNullable(missions.get(id));
    }

    /** All tasks, in the order they were created. */
    public synchronized List<Task> tasks() {
        return List.copyOf(tasks.values());
    }

    /** The tasks of one mission. */
    public synchronized List<Task> tasksOf(String missionId) {
        return tasks.values().stream().filter(t -> t.missionId().equals(missionId)).toList();
    }

    /** Tasks that may still be done (pending or executing). */
    public synchronized List<Task> openTasks() {
        return tasks.values().stream().filter(Task::isOpen).toList();
    }

    /** A task by id. */
    public synchronized Optional<Task> task(String id) {
        return Optional.ofNullable(tasks.get(id));
    }

    /**
     * Sets the state of a task that is still open.
     *
     * @throws IllegalArgumentException if no such task exists
     * @throws IllegalStateException    if the task has ended already (completed, missed, dropped)
     */
    public synchronized Task setState(String taskId, TaskState state) {
        Task t = tasks.get(taskId);
        if (t == null) {
            throw new IllegalArgumentException("no task " + taskId);
        }
        if (!t.isOpen()) {
            throw new IllegalStateException("task " + taskId + " has ended already (" + t.state() + "); it cannot become " + state);
        }
        Task updated = t.withState(state);
        tasks.put(taskId, updated);
        return updated;
    }

    /**
     * Gives up open tasks whose window has closed: they become {@link TaskState#MISSED}, stay
     * in the model for the record, and a mission that decomposes again does not bring them back.
     *
     * @return the tasks given up (those that were open)
     */
    public synchronized List<Task> dropTasks(Collection<String> taskIds) {
        List<Task> out = new ArrayList<>();
        for (String id : taskIds) {
            Task t = tasks.get(id);
            if (t != null && t.isOpen()) {
                tasks.put(id, t.withState(TaskState.MISSED));
                out.add(t);
            }
        }
        return out;
    }

    /** Sets the state of several tasks at once. */
    public synchronized void setStates(Collection<String> taskIds, TaskState state) {
        for (String id : taskIds) {
            setState(id, state);
        }
    }

    /**
     * What the decompositions of a mission left out and why (coverage clipped by no-fly zones),
     * one line each, in order.
     */
    public synchronized List<String> decompositionNotes(String missionId) {
        return List.copyOf(notes.getOrDefault(missionId, List.of()));
    }

    /**
     * Adds a no-fly zone.
     *
     * @throws IllegalArgumentException if a zone with that id exists
     */
    public synchronized void addZone(NoFlyZone z) {
        Objects.requireNonNull(z, "zone");
        if (zones.containsKey(z.id())) {
            throw new IllegalArgumentException("no-fly zone " + z.id() + " exists already");
        }
        zones.put(z.id(), z);
        world++;
    }

    /**
     * Ends a no-fly zone now (one that has not begun yet never does).
     *
     * @return the zone as it now is
     * @throws IllegalArgumentException if there is no such zone
     */
    public synchronized NoFlyZone endZone(String id) {
        NoFlyZone z = zones.get(id);
        if (z == null) {
            throw new IllegalArgumentException("no no-fly zone " + id);
        }
        NoFlyZone ended = z.endingAt(now);
        zones.put(id, ended);
        world++;
        return ended;
    }

    /** The open tasks of missions with their own stability weight, and that weight. */
    public synchronized Map<String, Double> ownMoveWeights() {
        Map<String, Double> out = new HashMap<>();
        for (Task t : openTasks()) {
            mission(t.missionId()).map(MissionEntry::stability).filter(java.util.OptionalDouble::isPresent)
                    .ifPresent(w -> out.put(t.id(), w.getAsDouble()));
        }
        return out;
    }

    /** The wind known now (plans are made for it); still air until one is set. */
    public synchronized Wind wind() {
        return wind;
    }

    /** The wind is now {@code w}: plans made from now on are made for it. */
    public synchronized void setWind(Wind w) {
        this.wind = Objects.requireNonNull(w, "wind");
    }

    /** Every zone, ended ones included, in the order they were added. */
    public synchronized List<NoFlyZone> zones() {
        return List.copyOf(zones.values());
    }

    /**
     * The zones a plan made now must avoid: those active now or later. A zone known to begin
     * later is avoided from now on, so that no leg flown when it begins crosses it.
     */
    public synchronized List<NoFlyZone> zonesAhead() {
        return zones.values().stream().filter(z -> z.activeFrom(now)).toList();
    }

    /** The clearance paths keep from the zones, with this fleet ({@link Constants#clearanceFor}). */
    public synchronized double clearance() {
        return constants.clearanceFor(vehicles.values());
    }

    /** The zones ahead grown by the clearance, united; an empty geometry for none. */
    public synchronized org.locationtech.jts.geom.Geometry restricted() {
        List<NoFlyZone> ahead = zonesAhead();
        if (ahead.isEmpty()) {
            return DecompositionContext.UNRESTRICTED;
        }
        double c = clearance();
        return org.locationtech.jts.operation.union.UnaryUnionOp.union(ahead.stream().map(z -> NoFlyZone.grow(z.polygon(), c)).toList());
    }
}
