package org.uavta.control;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import java.util.SplittableRandom;
import java.util.concurrent.CompletableFuture;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.FlightTask;
import org.uavta.model.Mission;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Task;
import org.uavta.model.TaskState;
import org.uavta.model.TrackTask;
import org.uavta.model.Vehicle;
import org.uavta.model.VisitTask;
import org.uavta.planning.Cancellation;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.Planner;
import org.uavta.planning.ProblemFactory;
import org.uavta.planning.ProblemPair;
import org.uavta.planning.Unassigned;
import org.uavta.planning.Variant;

/**
 * The controller (thesis 6.3): holds the model, the planner and the current plan; registers
 * vehicles; adds and ends missions for the operator and replans on each change, and when
 * patrols need their next periods; applies the newest plan as way-points; follows way-point
 * completion.
 *
 * <p>Threads: every method is called on the simulation thread. Planning runs on the
 * planner's threads; a result is applied on the simulation thread by {@link #tick}, at its
 * plan's start (t_offset), and only if no newer replanning has started.
 */
public final class Controller implements SimulationListener {

    private static final Logger LOG = LoggerFactory.getLogger(Controller.class);

    private record Pending(long generation, AbsoluteTime requestedAt, AbsoluteTime offset, String reason, ProblemPair pair,
                           Cancellation cancellation, CompletableFuture<Planner.Result> result, int worldVersion,
                           Set<String> brokenPromises) {
    }

    private final OperationModel model;
    private final Planner planner;
    private ControllerConfig config;
    private final RunRecorder recorder;
    private final SplittableRandom rng;
    private Simulator sim;
    private final Map<String, Vehicle> registered = new LinkedHashMap<>();
    private final Map<String, AbsoluteTime> registeredAt = new HashMap<>();
    private final Map<String, Double> fullEndurance = new HashMap<>();
    /** Per task without a deadline, the end the first plan that held it promised (see {@link ControllerConfig#commitSeconds()}). */
    private final Map<String, AbsoluteTime> promised = new HashMap<>();
    private final Map<String, List<WayPoint>> remaining = new HashMap<>();
    private final Map<String, String> tracking = new HashMap<>();
    private final Map<String, Point> trackTarget = new HashMap<>();
    /** When the hold of each visit being measured began (from its way-point's arrival). */
    private final Map<String, AbsoluteTime> visitHoldStart = new HashMap<>();
    /** The vehicle executing each task that is executing. */
    private final Map<String, String> executingBy = new HashMap<>();
    private Optional<Plan> current = Optional.empty();
    private long generation;
    private Pending pending;
    private final List<String> reasons = new ArrayList<>();
    /** Counts the zones added and the vehicles lost or sent home: a plan made before the last is not applied. */
    private int worldVersion;
    /** Real time: how long the last late plan took to come, simulated s (halved by each plan in time); a replanning plans from at least that far ahead. */
    private double planLeadSeconds;
    private long leadMeasured;
    /** Vehicles held out of a zone just added, until the next plan, and where. */
    private final Map<String, Point> holding = new LinkedHashMap<>();
    /** Vehicles out of the operation (lost, link lost, gone home), with why. */
    private final Map<String, String> out = new LinkedHashMap<>();
    /** Vehicles taken as lost because nothing was heard from them, since when they were last heard. */
    private final Map<String, AbsoluteTime> silent = new HashMap<>();
    /** When each vehicle was last heard (only vehicles whose simulator reports telemetry). */
    private final Map<String, AbsoluteTime> lastHeard = new HashMap<>();
    /** Vehicles on their way home. */
    private final Set<String> goingHome = new HashSet<>();
    /** Zones whose end has been recorded. */
    private final Set<String> zonesEnded = new HashSet<>();
    private List<org.uavta.model.NoFlyZone> airspaceZones = List.of();
    private double airspaceClearance = Double.NaN;
    private org.uavta.planning.travel.Airspace airspace = org.uavta.planning.travel.Airspace.NONE;

    /**
     * A controller.
     *
     * @param model    the operation
     * @param planner  the planning module
     * @param config   how to replan
     * @param recorder where the run is recorded
     */
    public Controller(OperationModel model, Planner planner, ControllerConfig config, RunRecorder recorder) {
        this.model = Objects.requireNonNull(model, "model");
        this.planner = Objects.requireNonNull(planner, "planner");
        this.config = Objects.requireNonNull(config, "config");
        this.recorder = Objects.requireNonNull(recorder, "recorder");
        this.rng = new SplittableRandom(config.seed());
    }

    /**
     * Changes how the controller replans from the next replanning on (t_rep, the planner's
     * limits, ...), e.g. at the operator's request; one under way finishes as it started.
     */
    public void reconfigure(ControllerConfig c) {
        this.config = Objects.requireNonNull(c, "config");
    }

    /** How the controller replans now. */
    public ControllerConfig config() {
        return config;
    }

    /** Connects the simulator the controller commands. */
    public void attach(Simulator simulator) {
        this.sim = Objects.requireNonNull(simulator, "simulator");
    }

    /** The operation model. */
    public OperationModel model() {
        return model;
    }

    /** The plan being flown, if any. */
    public Optional<Plan> currentPlan() {
        return current;
    }

    /** Vehicles tracking a target, with their tracking mission. */
    public Map<String, String> tracking() {
        return Map.copyOf(tracking);
    }

    /** Whether a vehicle is still on its way home. */
    public boolean homeward() {
        return !goingHome.isEmpty();
    }

    /** When the plan of the replanning under way is to start (its t_offset), if one is under way. */
    public Optional<AbsoluteTime> planDue() {
        Pending p = pending;
        return p == null ? Optional.empty() : Optional.of(p.offset());
    }

    /** Whether the plan of the replanning under way is there (waiting for its offset or, late, for the next tick). */
    public boolean planInHand() {
        Pending p = pending;
        return p != null && p.result().isDone();
    }

    /** Whether a replanning is under way or due. */
    public boolean busy() {
        return pending != null || !reasons.isEmpty();
    }

    // ------------------------------------------------------------------ simulator side

    @Override
    public void vehicleRegistered(Vehicle description) {
        String id = description.id();
        boolean again = registered.containsKey(id);
        registered.put(id, description);
        registeredAt.put(id, sim.now());
        model.putVehicle(description);
        if (model.home(id).isEmpty()) {
            model.setHome(id, description.position());
        }
        if (!again) {
            recorder.event(new RunEvent.VehicleRegistered(sim.now(), id));
            return;
        }
        fullEndurance.remove(id);
        out.remove(id);
        silent.remove(id);
        goingHome.remove(id);
        lastHeard.put(id, sim.now());
        remaining.put(id, new ArrayList<>());
        // the plan being flown knows nothing of it: the next one starts it where it is
        holding.put(id, description.position());
        recorder.event(new RunEvent.VehicleRejoined(sim.now(), id, description.position()));
        LOG.info("{} rejoined at {}", id, description.position());
        if (!model.openTasks().isEmpty()) {
            reasons.add(id + " rejoined");
        }
    }

    /**
     * Takes over a model rebuilt from a journal (a resumed run): every task of the model gets its
     * record, the vehicles listed track for their missions as they did, and a replanning starts
     * at the next tick, from where the vehicles are.
     *
     * @param trackers vehicle id to the tracking mission it holds, and the target it tracks
     * @param why      the replanning's reason
     */
    public void adopt(Map<String, Map.Entry<String, Point>> trackers, String why) {
        created(model.tasks());
        trackers.forEach((v, t) -> {
            tracking.put(v, t.getKey());
            trackTarget.put(v, t.getValue());
        });
        reasons.add(why);
    }

    /**
     * A vehicle that was out of the operation when the run stopped is out again in the resumed
     * run (recorded as lost, with {@code why}).
     *
     * @throws IllegalArgumentException for a vehicle that is not registered
     */
    public void outBeforeRestart(String vehicleId, String why) {
        if (!registered.containsKey(vehicleId)) {
            throw new IllegalArgumentException("no vehicle " + vehicleId);
        }
        if (!out.containsKey(vehicleId)) {
            sim.land(vehicleId);
            takeOut(vehicleId, sim.now(), why);
        }
    }

    /**
     * A vehicle whose link was down when the run stopped is out again in the resumed run, as
     * lost for its silence since {@code since}, until it is heard ({@code LinkRestored}).
     *
     * @throws IllegalArgumentException for a vehicle that is not registered
     */
    public void unheardBeforeRestart(String vehicleId, AbsoluteTime since) {
        if (!registered.containsKey(vehicleId)) {
            throw new IllegalArgumentException("no vehicle " + vehicleId);
        }
        if (!out.containsKey(vehicleId)) {
            silent.put(vehicleId, since);
            takeOut(vehicleId, sim.now(), "link lost before the restart, not heard since");
        }
    }

    /** A resumed run numbers its replannings on from the last one journaled before its restart. */
    public void continueGenerations(long last) {
        if (last < generation) {
            throw new IllegalArgumentException("generation " + last + " is before this controller's " + generation);
        }
        generation = last;
    }

    /**
     * The endurance a resumed run's vehicle had when it took off, s: its reserve is a share of
     * that, not of the endurance it has left when it registers again after the restart.
     */
    public void setFullEndurance(String vehicleId, double seconds) {
        if (!(seconds >= 0)) {
            throw new IllegalArgumentException("endurance (" + seconds + ") of " + vehicleId + " must be >= 0");
        }
        fullEndurance.put(Objects.requireNonNull(vehicleId, "vehicleId"), seconds);
    }

    /** The endurance a vehicle keeps in reserve, s: the scenario's share of its endurance at take-off. */
    private double reserve(Vehicle v) {
        return model.constants().enduranceReserve() * fullEndurance.getOrDefault(v.id(), v.tRem());
    }

    /** The endurance a vehicle has left at {@code now}, s (NaN for one not registered). */
    public double enduranceLeft(String vehicleId, AbsoluteTime now) {
        Vehicle v = registered.get(vehicleId);
        return v == null ? Double.NaN : Math.max(0, v.tRem() - now.secondsSince(registeredAt.get(vehicleId)));
    }

    /** Where a vehicle goes home to (default: where it registered first). */
    public void setHome(String vehicleId, Point home) {
        model.setHome(Objects.requireNonNull(vehicleId, "vehicleId"), Objects.requireNonNull(home, "home"));
    }

    /** The vehicles out of the operation (lost, link lost, gone home), with why. */
    public Map<String, String> outOfOperation() {
        return Map.copyOf(out);
    }

    @Override
    public void vehicleLost(String vehicleId, AbsoluteTime at) {
        if (registered.containsKey(vehicleId) && !out.containsKey(vehicleId)) {
            takeOut(vehicleId, at, "lost");
        }
    }

    @Override
    public void heard(String vehicleId, AbsoluteTime at) {
        lastHeard.put(vehicleId, at);
        AbsoluteTime since = silent.remove(vehicleId);
        if (since != null && !goingHome.contains(vehicleId)) {
            // back: it takes tasks again from where it is, with the endurance it has left
            out.remove(vehicleId);
            Vehicle v = registered.get(vehicleId);
            double used = at.secondsSince(registeredAt.get(vehicleId));
            Point where = sim.position(vehicleId);
            model.putVehicle(v.at(where).withRemaining(Math.max(0, v.tRem() - used)));
            // what it flew while unheard is not known to the plan: it holds where it is until the next plan
            WayPoint hold = WayPoint.waitAt(where, 100, at.plusSeconds(config.waitLoopSeconds()));
            remaining.put(vehicleId, new ArrayList<>(List.of(hold)));
            sim.replaceFlightPlan(vehicleId, at, List.of(hold));
            holding.put(vehicleId, where);
            double gap = at.secondsSince(since);
            recorder.event(new RunEvent.LinkRestored(at, vehicleId, gap));
            LOG.info("{} heard again after {} s", vehicleId, gap);
            if (!model.openTasks().isEmpty()) {
                reasons.add(vehicleId + " heard again");
            }
        }
    }

    /**
     * Takes a vehicle out of the operation now: the tasks it was executing or was given go back
     * to the next problem (one it was executing counts as not done), a tracking it held is handed
     * over, a plan made before is not applied, and a replanning starts.
     */
    private List<String> release(String v, AbsoluteTime now) {
        model.removeVehicle(v);
        worldVersion++;
        List<String> returned = new ArrayList<>();
        for (var e : new ArrayList<>(executingBy.entrySet())) {
            if (e.getValue().equals(v)) {
                executingBy.remove(e.getKey());
                visitHoldStart.remove(e.getKey());
                if (model.task(e.getKey()).filter(Task::isOpen).isPresent()) {
                    model.setState(e.getKey(), TaskState.PENDING);
                    returned.add(e.getKey());
                }
            }
        }
        current.ifPresent(pl -> pl.taskSteps(v).forEach(s -> {
            if (model.task(s.taskId()).filter(Task::isOpen).isPresent() && !returned.contains(s.taskId())) {
                returned.add(s.taskId());
            }
        }));
        String mission = tracking.remove(v);
        Point target = trackTarget.remove(v);
        if (mission != null && model.mission(mission).isPresent()) {
            Task done = model.tasksOf(mission).stream().filter(t -> t instanceof TrackTask).reduce((a, b) -> b).orElseThrow();
            Task fresh = model.handOverTracking(done.id(), target);
            created(List.of(fresh));
            recorder.event(new RunEvent.TrackingHandedOver(now, mission, v, fresh.id()));
            LOG.info("tracking of {} held by {} handed over: new task {}", mission, v, fresh.id());
        }
        // what it was to do is promised anew by the plan that gives it to another
        promised.keySet().removeAll(returned);
        return returned;
    }

    private void takeOut(String v, AbsoluteTime now, String why) {
        out.put(v, why);
        List<String> returned = release(v, now);
        remaining.put(v, new ArrayList<>());
        recorder.event(new RunEvent.VehicleLost(now, v, why, returned));
        LOG.warn("{} out of the operation ({}); {} tasks go back to the problem", v, why, returned.size());
        reasons.add(v + " " + why);
    }

    /**
     * Sends a vehicle home now, whatever the plan says (it lands, or its endurance is down to the
     * flight home and the reserve): it takes no more tasks, flies home around the no-fly zones,
     * lands there and leaves the operation.
     *
     * @throws IllegalArgumentException for a vehicle that is not in the operation
     */
    public void sendHome(String vehicleId, String why) {
        if (!registered.containsKey(vehicleId) || out.containsKey(vehicleId)) {
            throw new IllegalArgumentException("vehicle " + vehicleId + " is not in the operation");
        }
        AbsoluteTime now = sim.now();
        goingHome.add(vehicleId);
        out.put(vehicleId, "gone home: " + why);
        List<String> returned = release(vehicleId, now);
        Point home = model.home(vehicleId).orElseThrow();
        org.uavta.planning.travel.Airspace air = airspaceOf(vehicleId);
        Point at = sim.position(vehicleId);
        List<Point> path = air.path(at, home).orElse(List.of(at, home));
        List<WayPoint> wps = new ArrayList<>();
        for (Point q : path.subList(1, path.size() - 1)) {
            wps.add(WayPoint.through(q, 100, Optional.empty()));
        }
        wps.add(WayPoint.through(home, 100, Optional.empty()).withEnd(Optional.of(HOME)));
        remaining.put(vehicleId, new ArrayList<>(wps));
        sim.replaceFlightPlan(vehicleId, now, wps);
        recorder.event(new RunEvent.VehicleSentHome(now, vehicleId, why, home, returned));
        LOG.info("{} sent home to {}: {}", vehicleId, home, why);
        if (!model.openTasks().isEmpty() || pending != null) {
            reasons.add(vehicleId + " sent home (" + why + ")");
        }
    }

    /** The end marker of the way-point home: no task has this id. */
    private static final String HOME = "#home";

    /**
     * The failsafe: a vehicle whose remaining endurance is down to its flight home (around the
     * zones, at v_opt) plus its reserve goes home, whatever the plan says; and a vehicle heard
     * from before that is not heard for the link timeout is taken as lost.
     */
    private void watchFleet(AbsoluteTime now) {
        for (Vehicle v : List.copyOf(registered.values())) {
            String id = v.id();
            if (goingHome.contains(id) && v.tRem() - now.secondsSince(registeredAt.get(id)) <= 0) {
                // on its way home with no endurance left: it is down where it is, not flying on
                sim.land(id);
                goingHome.remove(id);
                out.remove(id);
                takeOut(id, now, "down: its endurance ran out");
                continue;
            }
            if (out.containsKey(id)) {
                continue;
            }
            AbsoluteTime heard = lastHeard.get(id);
            if (heard != null && now.secondsSince(heard) > config.linkTimeoutSeconds()) {
                silent.put(id, heard);
                takeOut(id, now, String.format(java.util.Locale.ROOT, "link lost: nothing heard for %.1f s", now.secondsSince(heard)));
                continue;
            }
            double left = v.tRem() - now.secondsSince(registeredAt.get(id));
            if (!Double.isFinite(left)) {
                continue;
            }
            if (left <= 0) {
                // no endurance left: it is down where it is, not flying on
                sim.land(id);
                goingHome.remove(id);
                takeOut(id, now, "down: its endurance ran out");
                continue;
            }
            Point at = sim.position(id);
            Point h = model.home(id).orElseThrow();
            double home = HomeFlight.seconds(v, at, h, airspaceOf(id));
            double reserve = reserve(v);
            if (left <= home + reserve) {
                sendHome(id, String.format(java.util.Locale.ROOT, "endurance: %.0f s left, %.0f s to fly home and %.0f s of reserve",
                        left, home, reserve));
            }
        }
    }

    @Override
    public void wayPointReached(WayPointEvent e) {
        String v = e.vehicleId();
        WayPoint wp = e.wayPoint();
        if (goingHome.contains(v)) {
            if (wp.endsTask().filter(HOME::equals).isPresent()) {
                goingHome.remove(v);
                sim.land(v);
                recorder.event(new RunEvent.VehicleLanded(e.arrivedAt(), v, wp.point()));
                LOG.info("{} landed at {}", v, wp.point());
            }
            return;
        }
        if (out.containsKey(v)) {
            return;
        }
        boolean visit = wp.startsTask().isPresent() && wp.startsTask().equals(wp.endsTask());
        if (e.phase() == WayPointEvent.Phase.ARRIVED) {
            // a flight or a track ends on arrival, even where the vehicle then holds
            if (wp.endsTask().isPresent() && !visit) {
                complete(wp.endsTask().get(), v, e.arrivedAt());
            }
            if (visit) {
                // the visit's measurement runs from here: a plan applied during it keeps what is done
                visitHoldStart.putIfAbsent(wp.startsTask().get(), e.holdStart());
            }
            return;
        }
        List<WayPoint> rest = remaining.getOrDefault(v, new ArrayList<>());
        int i = rest.indexOf(wp);
        if (i >= 0) {
            rest.subList(0, i + 1).clear();
        }
        if (visit) {
            AbsoluteTime began = visitHoldStart.getOrDefault(wp.startsTask().get(), e.holdStart());
            visitHoldStart.remove(wp.startsTask().get());
            start(wp.startsTask().get(), v, began.isAfter(e.holdStart()) ? e.holdStart() : began);
            complete(wp.endsTask().get(), v, e.doneAt());
        } else {
            wp.endsTask().ifPresent(t -> complete(t, v, e.arrivedAt()));
            wp.startsTask().ifPresent(t -> start(t, v, e.doneAt()));
        }
        if (tracking.containsKey(v) && (wp.tracking() || wp.endsTask().isPresent())) {
            Point c = trackTarget.get(v);
            double ang = rng.nextDouble() * 2 * Math.PI;
            double r = config.trackingRadius() * Math.sqrt(rng.nextDouble());
            WayPoint next = WayPoint.tracking(Point.of(c.x() + r * Math.cos(ang), c.y() + r * Math.sin(ang)), wp.height());
            append(v, next);
        } else if (rest.isEmpty()) {
            append(v, WayPoint.waitAt(sim.position(v), wp.height(), sim.now().plusSeconds(config.waitLoopSeconds())));
        }
    }

    private void append(String v, WayPoint wp) {
        WayPoint sent = keptOut(v, List.of(wp)).get(0);
        remaining.computeIfAbsent(v, k -> new ArrayList<>()).add(sent);
        sim.appendWayPoints(v, List.of(sent));
    }

    private void start(String taskId, String vehicle, AbsoluteTime at) {
        if (model.task(taskId).filter(Task::isOpen).isPresent()) {
            model.setState(taskId, TaskState.EXECUTING);
            executingBy.put(taskId, vehicle);
            recorder.started(taskId, at);
            recorder.event(new RunEvent.TaskStarted(at, taskId, vehicle));
        }
    }

    private void complete(String taskId, String vehicle, AbsoluteTime at) {
        Optional<Task> t = model.task(taskId);
        if (t.isEmpty() || !t.get().isOpen()) {
            return;
        }
        model.setState(taskId, TaskState.COMPLETED);
        executingBy.remove(taskId);
        Optional<AbsoluteTime> deadline = deadline(t.get());
        boolean late = deadline.isPresent() && at.secondsSince(deadline.get()) > RunRecord.LATE_TOLERANCE_S;
        recorder.completed(taskId, vehicle, at, late ? TaskOutcome.DONE_LATE : TaskOutcome.DONE, late
                ? String.format(java.util.Locale.ROOT, "done %.1f s after its deadline", at.secondsSince(deadline.get())) : "");
        recorder.event(new RunEvent.TaskCompleted(at, taskId, vehicle, late));
        if (t.get() instanceof TrackTask k) {
            tracking.put(vehicle, k.missionId());
            trackTarget.put(vehicle, k.at());
            recorder.event(new RunEvent.TrackingStarted(at, k.missionId(), vehicle));
            // the vehicle now tracks: nothing else is planned for it
            remaining.put(vehicle, new ArrayList<>());
            sim.replaceFlightPlan(vehicle, at, List.of());
        }
    }

    /** When a task's window closes, if it has a deadline. */
    private static Optional<AbsoluteTime> deadline(Task t) {
        return t.window().hasDeadline() ? Optional.of(t.timeline().toAbsolute(t.window().deadline())) : Optional.empty();
    }

    private void created(List<Task> tasks) {
        tasks.forEach(t -> recorder.task(t.id(), t.missionId(), deadline(t)));
    }

    // ------------------------------------------------------------------ operator side

    /** The operator adds a mission now, with its default priority. */
    public void addMission(Mission m) {
        addMission(m, m.defaultPriority());
    }

    /** The operator adds a mission now. */
    public void addMission(Mission m, double priority) {
        addMission(m, priority, java.util.OptionalDouble.empty());
    }

    /** The operator adds a mission now, with its own stability weight (empty: the operation's, {@link ControllerConfig#stability()}). */
    public void addMission(Mission m, double priority, java.util.OptionalDouble stability) {
        AbsoluteTime now = sim.now();
        model.advanceTo(now);
        List<Task> tasks = model.addMission(m, priority, stability);
        created(tasks);
        recorder.event(new RunEvent.MissionAdded(now, m.id(), m.kind(), tasks.size()));
        List<String> clipped = model.decompositionNotes(m.id());
        if (!clipped.isEmpty()) {
            recorder.event(new RunEvent.MissionClipped(now, m.id(), clipped));
            clipped.forEach(n -> LOG.info("{}", n));
        }
        reasons.add("mission " + m.id() + " added");
    }

    /** The operator ends a mission now: its open tasks go, a vehicle tracking for it is freed. */
    public void endMission(String missionId) {
        AbsoluteTime now = sim.now();
        List<Task> dropped = model.removeMission(missionId);
        for (Task t : dropped) {
            executingBy.remove(t.id());
            recorder.ended(t.id(), TaskOutcome.DROPPED, now, "mission " + missionId + " ended by the operator");
        }
        recorder.event(new RunEvent.MissionEnded(now, missionId, dropped.stream().map(Task::id).toList()));
        for (String v : new ArrayList<>(tracking.keySet())) {
            if (tracking.get(v).equals(missionId)) {
                tracking.remove(v);
                trackTarget.remove(v);
                WayPoint hold = WayPoint.waitAt(sim.position(v), 100, now.plusSeconds(config.waitLoopSeconds()));
                remaining.put(v, new ArrayList<>(List.of(hold)));
                sim.replaceFlightPlan(v, now, List.of(hold));
            }
        }
        reasons.add("mission " + missionId + " ended");
    }

    /**
     * A no-fly zone becomes known now (it may be active already or later). Plans avoid it from
     * now on: a replanning starts at once, a plan made before it is not applied, and every
     * vehicle whose way ahead crosses it (or that is inside it) is stopped and held outside it
     * until the next plan.
     *
     * @throws IllegalArgumentException if a zone of that id exists
     */
    public void addZone(org.uavta.model.NoFlyZone z) {
        AbsoluteTime now = sim.now();
        model.advanceTo(now);
        model.addZone(z);
        worldVersion++;
        sim.setNoFlyZones(model.zones());
        recorder.event(new RunEvent.ZoneAdded(now, z.id(), z.from(), z.until().orElse(null)));
        for (String v : registered.keySet()) {
            if (tracking.containsKey(v) || out.containsKey(v)) {
                continue;
            }
            org.uavta.planning.travel.Airspace air = airspaceOf(v);
            Point at = sim.position(v);
            boolean crosses = air.inside(at);
            Point prev = at;
            for (WayPoint w : remaining.getOrDefault(v, List.of())) {
                crosses |= air.blocked(prev, w.point());
                prev = w.point();
            }
            if (crosses) {
                Point safe = air.outside(at);
                WayPoint hold = WayPoint.waitAt(safe, 100, now.plusSeconds(config.waitLoopSeconds()));
                remaining.put(v, new ArrayList<>(List.of(hold)));
                sim.replaceFlightPlan(v, now, List.of(hold));
                holding.put(v, safe);
                recorder.event(new RunEvent.VehicleHeld(now, v, z.id(), safe));
                LOG.info("{} held at {}: its way ahead crosses no-fly zone {}", v, safe, z.id());
            }
        }
        if (!model.openTasks().isEmpty() || pending != null) {
            reasons.add("no-fly zone " + z.id() + " added");
        }
    }

    /**
     * The operator ends a no-fly zone now; a replanning starts, whose paths may cross it.
     *
     * @throws IllegalArgumentException if there is no such zone
     */
    public void endZone(String zoneId) {
        AbsoluteTime now = sim.now();
        model.advanceTo(now);
        model.endZone(zoneId);
        sim.setNoFlyZones(model.zones());
        zonesEnded.add(zoneId);
        recorder.event(new RunEvent.ZoneEnded(now, zoneId));
        if (!model.openTasks().isEmpty()) {
            reasons.add("no-fly zone " + zoneId + " ended");
        }
    }

    @Override
    public void incursion(String vehicleId, String zoneId, AbsoluteTime at, Point where) {
        recorder.event(new RunEvent.Incursion(at, vehicleId, zoneId, where));
        LOG.warn("{} entered no-fly zone {} at {} ({})", vehicleId, zoneId, where, at);
    }

    /** The restricted airspace plans avoid now: the zones active now or later, grown by the clearance. */
    public org.uavta.planning.travel.Airspace airspace() {
        List<org.uavta.model.NoFlyZone> ahead = model.zonesAhead();
        double c = model.clearance();
        if (!ahead.equals(airspaceZones) || c != airspaceClearance) {
            airspaceZones = ahead;
            airspaceClearance = c;
            airspace = org.uavta.planning.travel.Airspace.ahead(model);
        }
        return airspace;
    }

    /** The restricted airspace vehicle {@code v} keeps out of: {@link #airspace()} grown by what its turn needs. */
    private org.uavta.planning.travel.Airspace airspaceOf(String v) {
        return airspace().forTurnRadius(registered.containsKey(v) ? registered.get(v).turnRadius() : 0);
    }

    /** Way-points as sent: any inside restricted airspace is moved out of it (and said so). */
    private List<WayPoint> keptOut(String v, List<WayPoint> wps) {
        org.uavta.planning.travel.Airspace air = airspaceOf(v);
        if (air.isEmpty()) {
            return wps;
        }
        List<WayPoint> out = new ArrayList<>(wps.size());
        for (WayPoint w : wps) {
            Point q = air.outside(w.point());
            if (q != w.point()) {
                recorder.event(new RunEvent.WayPointMoved(sim.now(), v, w.point(), q));
                LOG.warn("way-point {} of {} lies in restricted airspace; sent at {}", w.point(), v, q);
                w = w.at(q);
            }
            out.add(w);
        }
        return out;
    }

    /**
     * Ends the operation's planning: a replanning still under way is cancelled and recorded as
     * superseded, and this returns once its search has stopped and its planner processes are
     * gone. Call it when the run ends.
     */
    public void stop() {
        if (pending != null) {
            Pending p = pending;
            pending = null;
            p.cancellation().cancel();
            try {
                p.result().join();
            } catch (java.util.concurrent.CompletionException e) {
                LOG.warn("replanning {} failed while it was cancelled", p.generation(), e.getCause());
            }
            superseded(p);
        }
    }

    /**
     * Ends the run: {@link #stop()}, then every task not ended yet is recorded as left out,
     * with the reason the last applied plan gave, or why no plan did it.
     */
    public void finish() {
        stop();
        AbsoluteTime now = sim.now();
        Map<String, String> reasons = new LinkedHashMap<>();
        for (String id : recorder.unended()) {
            Optional<Unassigned> u = current.flatMap(pl -> pl.unassigned().stream().filter(x -> x.taskId().equals(id)).findFirst());
            String why;
            if (u.isPresent()) {
                why = "left out by the last plan: " + u.get().reason() + (u.get().detail().isEmpty() ? "" : " (" + u.get().detail() + ")");
            } else if (current.flatMap(pl -> pl.vehicleOf(id)).isPresent()) {
                why = "planned for " + current.get().vehicleOf(id).get() + "; the run ended first";
            } else {
                why = "the run ended before a plan held it";
            }
            reasons.put(id, why);
            recorder.ended(id, TaskOutcome.LEFT_OUT, now, why);
        }
        if (!reasons.isEmpty()) {
            recorder.event(new RunEvent.TasksLeftOut(now, reasons));
        }
    }

    // ------------------------------------------------------------------ time

    /**
     * Called by the simulation on its thread as time goes on: lets patrols grow, gives up
     * tasks whose window has passed, applies a plan that is due, and starts a replanning
     * when one is needed. In virtual time ({@link ControllerConfig#waitForPlans()}) it blocks
     * at a plan's t_offset until that plan is there.
     */
    public void tick(AbsoluteTime now) {
        List<Task> grown = model.advanceTo(now);
        if (!grown.isEmpty()) {
            created(grown);
            reasons.add(grown.size() + (grown.size() == 1 ? " new task" : " new tasks") + " (of new patrol periods, or of a mission"
                    + " decomposed again as the zones or the fleet changed)");
        }
        dropExpired(now);
        watchFleet(now);
        for (org.uavta.model.NoFlyZone z : model.zones()) {
            if (z.until().filter(u -> !u.isAfter(now)).isPresent() && zonesEnded.add(z.id())) {
                recorder.event(new RunEvent.ZoneEnded(now, z.id()));
                sim.setNoFlyZones(model.zones());
                if (!model.openTasks().isEmpty()) {
                    reasons.add("no-fly zone " + z.id() + " ended");
                }
            }
        }
        if (pending != null && !config.waitForPlans() && pending.result().isDone() && leadMeasured != pending.generation()) {
            leadMeasured = pending.generation();
            // a plan that came late: the next ones plan from as far ahead as it took; one in time halves that
            planLeadSeconds = now.secondsSince(pending.offset()) > LATE_S ? now.secondsSince(pending.requestedAt()) : planLeadSeconds / 2;
        }
        // a plan is applied at its offset; in real time a late one as soon as it is there; never one made before a zone was added
        if (pending != null && pending.worldVersion() == worldVersion && !pending.offset().isAfter(now)
                && (config.waitForPlans() || pending.result().isDone())) {
            apply(pending, pending.result().join(), now);
            pending = null;
        }
        // real time: a replanning still searching is not cut short by the next one (plans slower than t_rep would
        // never come); what happened meanwhile is planned once its plan is there, unless that plan can no longer apply
        boolean searching = pending != null && !config.waitForPlans() && !pending.result().isDone() && pending.worldVersion() == worldVersion;
        if (!reasons.isEmpty() && !searching) {
            replan(now, String.join("; ", reasons));
            reasons.clear();
        }
    }

    /**
     * Records as missed every open task whose window has closed (by more than
     * {@link RunRecord#LATE_TOLERANCE_S}), unless a vehicle is still flying it: that one ends
     * done late, or missed if it is abandoned.
     */
    private void dropExpired(AbsoluteTime now) {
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

    private void missed(AbsoluteTime now, List<String> ids, String why) {
        model.dropTasks(ids);
        for (String id : ids) {
            executingBy.remove(id);
            recorder.ended(id, TaskOutcome.MISSED, now, why);
        }
        recorder.event(new RunEvent.TasksMissed(now, ids, why));
        LOG.info("{} tasks missed: {} ({})", ids.size(), ids, why);
    }

    /** Whether the vehicle executing a task still has the way-point that ends it. */
    private boolean stillFlown(String taskId) {
        String v = executingBy.get(taskId);
        return v != null && remaining.getOrDefault(v, List.of()).stream().anyMatch(w -> w.endsTask().filter(taskId::equals).isPresent());
    }

    /** The vehicles in the operation where they are now, with the endurance they have left less their reserve. */
    private void refreshVehicles(AbsoluteTime now) {
        for (Vehicle v : registered.values()) {
            if (out.containsKey(v.id())) {
                continue;
            }
            double used = now.secondsSince(registeredAt.get(v.id()));
            double reserve = reserve(v);
            model.putVehicle(v.at(sim.position(v.id())).withRemaining(Math.max(0, v.tRem() - used - reserve)));
        }
    }

    /** The open tasks of missions with their own stability weight, and that weight. */
    private Map<String, Double> ownMoveWeights() {
        Map<String, Double> out = new HashMap<>();
        for (Task t : model.openTasks()) {
            model.mission(t.missionId()).map(OperationModel.MissionEntry::stability).filter(java.util.OptionalDouble::isPresent)
                    .ifPresent(w -> out.put(t.id(), w.getAsDouble()));
        }
        return out;
    }

    private void replan(AbsoluteTime now, String reason) {
        refreshVehicles(now);
        long gen = ++generation;
        AbsoluteTime offset = now.plusSeconds(Math.max(config.tRepSeconds(), LEAD_MARGIN * planLeadSeconds));
        ProblemPair built = ProblemFactory.build(model, current, offset, config.objective(), config.travel().avoiding(airspace()),
                "plan-" + gen, new HashSet<>(tracking.keySet()), Map.copyOf(holding));
        ProblemPair free = current.map(c -> ProblemFactory.withStability(built, c, config.stability(), ownMoveWeights())).orElse(built);
        // promises: a promise past its slack is renewed by the next plan
        promised.values().removeIf(at -> at.plusSeconds(config.commitSeconds()).isBefore(offset));
        Set<String> committed = new HashSet<>();
        ProblemPair pair = ProblemFactory.withPromises(free, Map.copyOf(promised), config.commitSeconds(), committed);
        recorder.event(new RunEvent.ReplanningStarted(now, gen, offset, reason));
        LOG.info("replanning {} at {} (plan from {}): {}", gen, now, offset, reason);
        if (pending != null) {
            // superseded: its search stops and its planner processes end now, before the new one runs
            Pending old = pending;
            old.cancellation().cancel();
            if (config.waitForPlans()) {
                // virtual time: wait for it to stop, so that runs repeat exactly
                old.result().join();
                superseded(old);
            } else {
                old.result().whenComplete((r, e) -> superseded(old));
            }
            pending = null;
        }
        Cancellation cancel = Cancellation.create();
        org.uavta.planning.SolveLimits limits = config.limits().withSeed(config.limits().seed() + gen).withCancellation(cancel);
        java.util.function.Consumer<Planner.Result> ready = r -> LOG.debug("plan {} is ready after {} ms", r.generation(),
                r.planningTime().toMillis());
        Set<String> broken = java.util.concurrent.ConcurrentHashMap.newKeySet();
        CompletableFuture<Planner.Result> f = planner.planAsync(gen, pair, limits, ready).thenCompose(r -> {
            // a promise no plan kept: planned again without the promises, each task it leaves promised anew
            Set<String> left = new HashSet<>(committed);
            left.retainAll(r.plan().map(pl -> pl.unassigned().stream().map(org.uavta.planning.Unassigned::taskId).toList())
                    .orElse(List.copyOf(committed)));
            if (left.isEmpty() || cancel.isCancelled()) {
                return CompletableFuture.completedFuture(r);
            }
            broken.addAll(left);
            LOG.warn("replanning {}: no plan keeps the promises of {}; planned without promises", gen, left);
            return planner.planAsync(gen, free, limits, ready);
        });
        pending = new Pending(gen, now, offset, reason, pair, cancel, f, worldVersion, broken);
    }

    /**
     * The promises of an applied plan: each task without a deadline that it plans, and that has
     * no promise yet (or one no plan could keep), is promised to end when this plan says.
     */
    private void promise(Plan plan, Set<String> broken) {
        promised.keySet().removeAll(broken);
        if (!Double.isFinite(config.commitSeconds())) {
            return;
        }
        for (String v : plan.routes().keySet()) {
            for (PlanElement.TaskStep s : plan.taskSteps(v)) {
                model.task(s.taskId()).filter(t -> !t.window().hasDeadline()).ifPresent(t -> promised.putIfAbsent(t.id(),
                        plan.timeline().toAbsolute(org.uavta.model.PlanTime.ofSeconds(s.end()))));
            }
        }
        promised.keySet().removeIf(id -> model.task(id).map(t -> !t.isOpen()).orElse(true));
    }

    /** Records a replanning that a newer one cancelled: nothing of its (cut short) search is kept. */
    private void superseded(Pending p) {
        recorder.replanning(new RunRecord.Replanning(p.generation(), p.requestedAt(), p.offset(), p.reason(), planner.backend().name(),
                Optional.empty(), Double.NaN, Double.NaN, java.time.Duration.ZERO, p.pair().interrupting(), Optional.empty(), false, true,
                List.of()));
        recorder.event(new RunEvent.PlanDiscarded(p.offset(), p.generation(), "a newer replanning started; this one was cancelled"));
    }

    /** Records a replanning; {@code discarded} says why its plan was not applied (null: it was). */
    private void record(Pending p, Planner.Result r, String discarded, AbsoluteTime at) {
        recorder.replanning(new RunRecord.Replanning(p.generation(), p.requestedAt(), p.offset(), p.reason(), planner.backend().name(),
                r.chosen(), r.cost(Variant.INTERRUPTING), r.cost(Variant.NON_INTERRUPTING), r.planningTime(),
                r.chosenProblem().orElse(p.pair().interrupting()), r.plan(), discarded == null, false,
                r.plan().map(Plan::unassigned).orElse(List.of())));
        if (discarded != null) {
            recorder.event(new RunEvent.PlanDiscarded(at, p.generation(), discarded));
        }
    }

    /** Real time: how much longer than its planning took a replanning plans ahead (the plan comes when it is due). */
    private static final double LEAD_MARGIN = 1.25;

    /** A plan that comes this much after its offset, s, is checked against what the fleet did since it was made. */
    private static final double LATE_S = 0.5;

    /**
     * What a plan that came late would undo: a task it plans that ended since it was made, or
     * that a vehicle has started since (or, in the interrupting plan, is flying): applied, it
     * would start again a task that is being flown, or give it to a second vehicle.
     */
    private List<String> overtaken(Pending p, Plan plan, Variant variant) {
        List<String> why = new ArrayList<>();
        for (String v : plan.routes().keySet()) {
            for (PlanElement.TaskStep s : plan.taskSteps(v)) {
                Optional<Task> t = model.task(s.taskId());
                String by = executingBy.get(s.taskId());
                if (t.isEmpty() || !t.get().isOpen()) {
                    why.add(s.taskId() + " ended");
                } else if (by != null && (variant == Variant.INTERRUPTING || !by.equals(p.pair().executingAtOffset().get(s.taskId())))) {
                    why.add(by + " is flying " + s.taskId());
                }
            }
        }
        return why;
    }

    private void apply(Pending p, Planner.Result r, AbsoluteTime now) {
        if (r.plan().isEmpty()) {
            record(p, r, "no plan was found", p.offset());
            LOG.warn("replanning {} found no plan; the vehicles go on with the current one", p.generation());
            return;
        }
        Plan plan = r.plan().get();
        Variant variant = r.chosen().orElseThrow();
        double late = now.secondsSince(p.offset());
        if (!config.waitForPlans() && late > LATE_S) {
            List<String> overtaken = overtaken(p, plan, variant);
            if (!overtaken.isEmpty()) {
                String why = String.format(java.util.Locale.ROOT, "it came %.1f s late (after its start) and the fleet has moved on: %s", late,
                        String.join(", ", overtaken.subList(0, Math.min(5, overtaken.size())))
                                + (overtaken.size() > 5 ? " and " + (overtaken.size() - 5) + " more" : ""));
                record(p, r, why, now);
                LOG.warn("plan {} discarded: {}", p.generation(), why);
                reasons.add("plan " + p.generation() + " came late");
                return;
            }
        }
        record(p, r, null, now);
        current = Optional.of(plan);
        if (!p.brokenPromises().isEmpty()) {
            recorder.event(new RunEvent.PromisesBroken(now, p.generation(), p.brokenPromises().stream().sorted().toList()));
        }
        promise(plan, p.brokenPromises());
        holding.clear();
        model.rebaseTo(plan.timeline());
        Set<String> planned = new HashSet<>();
        for (var route : plan.routes().entrySet()) {
            for (PlanElement.TaskStep s : plan.taskSteps(route.getKey())) {
                planned.add(s.taskId());
                recorder.planned(s.taskId(), route.getKey());
                if (model.task(s.taskId()).filter(t -> t.state() == TaskState.EXECUTING).isPresent()) {
                    // interrupted: it starts again as the new plan says
                    model.setState(s.taskId(), TaskState.PENDING);
                    executingBy.remove(s.taskId());
                    visitHoldStart.remove(s.taskId());
                }
            }
        }
        Map<String, String> keepExecuting = new HashMap<>(variant == Variant.NON_INTERRUPTING ? p.pair().executingAtOffset() : Map.of());
        // a task its vehicle is flying that the plan does not give anyone (the plan took it as done
        // by its start, or left it out): the vehicle finishes it; a plan never takes a started
        // task from its vehicle only to leave it out
        executingBy.forEach((task, v) -> {
            if (!planned.contains(task) && stillFlown(task)) {
                keepExecuting.putIfAbsent(task, v);
            }
        });
        abandon(now, plan, planned, keepExecuting);
        // a visit being measured that the new plan does not let its vehicle finish starts afresh when it is done again
        visitHoldStart.keySet().removeIf(t -> !keepExecuting.containsKey(t));
        for (String v : registered.keySet()) {
            if (tracking.containsKey(v) || out.containsKey(v)) {
                continue;
            }
            List<WayPoint> wps = new ArrayList<>();
            Point from = sim.position(v);
            for (var e : keepExecuting.entrySet()) {
                if (e.getValue().equals(v)) {
                    // the unchangeable part: the way-points up to the end of the task it finishes
                    List<WayPoint> rest = remaining.getOrDefault(v, List.of());
                    for (int k = 0; k < rest.size(); k++) {
                        WayPoint end = rest.get(k);
                        if (end.endsTask().filter(e.getKey()::equals).isPresent()) {
                            wps.addAll(rest.subList(0, k));
                            // the old plan's next task and hold, merged into this way-point, are not kept
                            boolean visit = end.startsTask().equals(end.endsTask());
                            wps.add(visit ? rest(end, p.offset()) : WayPoint.through(end.point(), end.height(), end.expectedAt())
                                    .withEnd(end.endsTask()));
                            from = end.point();
                            break;
                        }
                    }
                }
            }
            wps.addAll(wayPoints(plan, p.pair(), variant, v, from));
            wps = keptOut(v, wps);
            remaining.put(v, new ArrayList<>(wps));
            sim.replaceFlightPlan(v, p.offset(), wps);
        }
        recorder.event(new RunEvent.PlanApplied(now, p.generation(), variant.name().toLowerCase(java.util.Locale.ROOT)));
        Set<String> leftOut = new HashSet<>();
        plan.unassigned().stream().map(Unassigned::taskId).forEach(leftOut::add);
        boolean missing = model.openTasks().stream().anyMatch(t -> t.state() == TaskState.PENDING
                && !planned.contains(t.id()) && !leftOut.contains(t.id()) && !keepExecuting.containsKey(t.id()));
        if (missing) {
            reasons.add("tasks the plan assumed done are not done yet");
        }
    }

    /**
     * A task a vehicle is executing that the applied plan neither plans again nor lets it
     * finish is abandoned: said in the events, open again, or missed if its window has closed.
     */
    private void abandon(AbsoluteTime now, Plan plan, Set<String> planned, Map<String, String> keepExecuting) {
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

    /**
     * A visit's way-point as it is sent again with a new plan that starts at {@code from}: the
     * part of its hold already done by then is not held again.
     */
    private WayPoint rest(WayPoint visit, AbsoluteTime from) {
        AbsoluteTime began = visitHoldStart.get(visit.startsTask().orElseThrow());
        if (began == null || began.isAfter(from)) {
            return visit;
        }
        return visit.withHoldSeconds(Math.max(0, visit.holdSeconds() - from.secondsSince(began)));
    }

    /** A vehicle's way-points of a plan: along the planned turns of a fixed-wing under turn-aware travel. */
    private List<WayPoint> wayPoints(Plan plan, ProblemPair pair, Variant variant, String v, Point from) {
        Optional<org.uavta.planning.ProblemVehicle> pv = pair.get(variant).vehicle(v);
        double rho = pv.map(org.uavta.planning.ProblemVehicle::turnRadius).orElse(0.0);
        // the vehicle's own airspace: the zones grown by what its turn needs, as its plan was made in
        org.uavta.planning.travel.Airspace air = pair.get(variant).travel().airspace().forTurnRadius(rho);
        boolean turns = config.travel().turnAware() && rho > 0;
        if (!turns && air.isEmpty()) {
            return WayPoints.of(plan.route(v), plan.timeline(), from, this::heightOf, this::isVisit);
        }
        WayPoints.Curve curve = new WayPoints.Curve() {
            @Override
            public List<Point> between(Point a, double ha, Point b, double hb) {
                if (air.blocked(a, b)) {
                    // around the no-fly zones: a way-point at every corner of the planned path
                    List<Point> path = air.path(a, b).orElse(List.of(a, b));
                    return path.subList(1, path.size() - 1);
                }
                if (!turns || Double.isNaN(ha) || a.distanceTo(b) < 1e-6 && Double.isNaN(hb)) {
                    return List.of();   // the heading it leaves with is not known: it turns as it must
                }
                List<Point> pts = org.uavta.planning.travel.Dubins.between(a, ha, b, hb, rho).sample(CURVE_STEP_M);
                return pts.size() <= 2 ? List.of() : pts.subList(1, pts.size() - 1);
            }

            @Override
            public boolean turns() {
                return turns;
            }

            @Override
            public double flyByRadius() {
                return turns ? rho : 0;
            }

            @Override
            public boolean free(Point a, Point b) {
                return org.uavta.planning.travel.Approach.clearOf(air).test(a, b);
            }

            @Override
            public org.uavta.planning.travel.Approach approach() {
                return turns ? org.uavta.planning.travel.Approach.of(rho, pv.get().vMax()) : org.uavta.planning.travel.Approach.NONE;
            }
        };
        double heading = pv.map(org.uavta.planning.ProblemVehicle::startHeading).orElse(Double.NaN);
        return WayPoints.of(plan.route(v), plan.timeline(), from, turns ? heading : Double.NaN, this::heightOf, this::isVisit, curve);
    }

    /** Way-points along a planned turn are this far apart, metres. */
    private static final double CURVE_STEP_M = 10;

    private double heightOf(String taskId) {
        Optional<Task> t = model.task(taskId);
        if (t.isPresent() && t.get() instanceof FlightTask f) {
            return f.height();
        }
        if (t.isPresent() && t.get() instanceof VisitTask v) {
            return v.height();
        }
        return 100;
    }

    private boolean isVisit(String taskId) {
        return model.task(taskId).filter(t -> t instanceof VisitTask).isPresent();
    }
}
