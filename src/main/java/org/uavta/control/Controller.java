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

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Mission;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Task;
import org.uavta.model.TaskState;
import org.uavta.model.TrackTask;
import org.uavta.model.Vehicle;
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


    private final OperationModel model;
    private final Planner planner;
    private ControllerConfig config;
    private final RunRecorder recorder;
    private final SplittableRandom rng;
    private Simulator sim;
    /** Each vehicle's state, in one place. */
    private final FleetState fleet = new FleetState();
    private final FlightPlans flightPlans;
    private final TaskProgress progress;
    private Optional<Plan> current = Optional.empty();
    private final ReplanPipeline pipeline;
    private final List<String> reasons = new ArrayList<>();
    /** Counts the zones added and the vehicles lost or sent home: a plan made before the last is not applied. */
    private int worldVersion;
    private final AirspaceGuard guard;
    private final FleetWatch watch;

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
        this.flightPlans = new FlightPlans(model);
        this.guard = new AirspaceGuard(model, fleet, recorder);
        this.pipeline = new ReplanPipeline(model, planner, recorder);
        this.progress = new TaskProgress(model, fleet, recorder);
        this.watch = new FleetWatch(model, fleet, progress, pipeline, guard, recorder, new FleetWatch.Hooks() {
            @Override
            public Simulator sim() {
                return sim;
            }

            @Override
            public ControllerConfig config() {
                return Controller.this.config;
            }

            @Override
            public Optional<Plan> current() {
                return current;
            }

            @Override
            public void replanBecause(String why) {
                reasons.add(why);
            }

            @Override
            public void worldChanged() {
                worldVersion++;
            }
        });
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
        return Map.copyOf(fleet.tracking());
    }

    /** Whether a vehicle is still on its way home. */
    public boolean homeward() {
        return fleet.anyGoingHome();
    }

    /** When the plan of the replanning under way is to start (its t_offset), if one is under way. */
    public Optional<AbsoluteTime> planDue() {
        return pipeline.pending().map(ReplanPipeline.Pending::offset);
    }

    /** Whether the plan of the replanning under way is there (waiting for its offset or, late, for the next tick). */
    public boolean planInHand() {
        return pipeline.inHand();
    }

    /** Whether a replanning is under way or due. */
    public boolean busy() {
        return pipeline.pending().isPresent() || !reasons.isEmpty();
    }

    // ------------------------------------------------------------------ simulator side

    @Override
    public void vehicleRegistered(Vehicle description) {
        String id = description.id();
        boolean again = fleet.register(description, sim.now());
        model.putVehicle(description);
        if (model.home(id).isEmpty()) {
            model.setHome(id, description.position());
        }
        if (!again) {
            recorder.event(new RunEvent.VehicleRegistered(sim.now(), id));
            return;
        }
        // its fault state and flight home are cleared; the plan being flown knows nothing of it: the next one starts
        // it where it is (FleetState.register)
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
            fleet.of(v).trackingMission = t.getKey();
            fleet.of(v).trackTarget = t.getValue();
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
        watch.outBeforeRestart(vehicleId, why);
    }

    /**
     * A vehicle whose link was down when the run stopped is out again in the resumed run, as
     * lost for its silence since {@code since}, until it is heard ({@code LinkRestored}).
     *
     * @throws IllegalArgumentException for a vehicle that is not registered
     */
    public void unheardBeforeRestart(String vehicleId, AbsoluteTime since) {
        watch.unheardBeforeRestart(vehicleId, since);
    }

    /** A resumed run numbers its replannings on from the last one journaled before its restart. */
    public void continueGenerations(long last) {
        pipeline.continueFrom(last);
    }

    /**
     * The endurance a resumed run's vehicle had when it took off, s: its reserve is a share of
     * that, not of the endurance it has left when it registers again after the restart.
     */
    public void setFullEndurance(String vehicleId, double seconds) {
        if (!(seconds >= 0)) {
            throw new IllegalArgumentException("endurance (" + seconds + ") of " + vehicleId + " must be >= 0");
        }
        fleet.setFullEndurance(Objects.requireNonNull(vehicleId, "vehicleId"), seconds);
    }

    /** The endurance a vehicle has left at {@code now}, s (NaN for one not registered). */
    public double enduranceLeft(String vehicleId, AbsoluteTime now) {
        return fleet.enduranceLeft(vehicleId, now);
    }

    /** Where a vehicle goes home to (default: where it registered first). */
    public void setHome(String vehicleId, Point home) {
        model.setHome(Objects.requireNonNull(vehicleId, "vehicleId"), Objects.requireNonNull(home, "home"));
    }

    /** The vehicles out of the operation (lost, link lost, gone home), with why. */
    public Map<String, String> outOfOperation() {
        return Map.copyOf(fleet.out());
    }

    @Override
    public void vehicleLost(String vehicleId, AbsoluteTime at) {
        watch.vehicleLost(vehicleId, at);
    }

    @Override
    public void heard(String vehicleId, AbsoluteTime at) {
        watch.heard(vehicleId, at);
    }

    /**
     * Sends a vehicle home now, whatever the plan says (it lands, or its endurance is down to the
     * flight home and the reserve): it takes no more tasks, flies home around the no-fly zones,
     * lands there and leaves the operation.
     *
     * @throws IllegalArgumentException for a vehicle that is not in the operation
     */
    public void sendHome(String vehicleId, String why) {
        watch.sendHome(vehicleId, why);
    }

    @Override
    public void wayPointReached(WayPointEvent e) {
        String v = e.vehicleId();
        WayPoint wp = e.wayPoint();
        if (!fleet.has(v)) {
            return;
        }
        FleetState.VehicleState vs = fleet.of(v);
        if (vs.goingHome) {
            if (wp.endsTask().filter(FleetWatch.HOME::equals).isPresent()) {
                vs.goingHome = false;
                sim.land(v);
                recorder.event(new RunEvent.VehicleLanded(e.arrivedAt(), v, wp.point()));
                LOG.info("{} landed at {}", v, wp.point());
            }
            return;
        }
        if (vs.outWhy != null) {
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
                progress.holdBegan(wp.startsTask().get(), e.holdStart());
            }
            return;
        }
        List<WayPoint> rest = vs.remaining;
        int i = rest.indexOf(wp);
        if (i >= 0) {
            rest.subList(0, i + 1).clear();
        }
        if (visit) {
            AbsoluteTime began = progress.holdEnded(wp.startsTask().get(), e.holdStart());
            progress.start(wp.startsTask().get(), v, began.isAfter(e.holdStart()) ? e.holdStart() : began);
            complete(wp.endsTask().get(), v, e.doneAt());
        } else {
            wp.endsTask().ifPresent(t -> complete(t, v, e.arrivedAt()));
            wp.startsTask().ifPresent(t -> progress.start(t, v, e.doneAt()));
        }
        if (vs.trackingMission != null && (wp.tracking() || wp.endsTask().isPresent())) {
            Point c = vs.trackTarget;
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
        fleet.of(v).remaining.add(sent);
        sim.appendWayPoints(v, List.of(sent));
    }

    /** A vehicle completed a task; one that completes a track task tracks from now on. */
    private void complete(String taskId, String vehicle, AbsoluteTime at) {
        Optional<Task> t = progress.complete(taskId, vehicle, at);
        if (t.isPresent() && t.get() instanceof TrackTask k) {
            fleet.of(vehicle).trackingMission = k.missionId();
            fleet.of(vehicle).trackTarget = k.at();
            recorder.event(new RunEvent.TrackingStarted(at, k.missionId(), vehicle));
            // the vehicle now tracks: nothing else is planned for it
            fleet.of(vehicle).remaining = new ArrayList<>();
            sim.replaceFlightPlan(vehicle, at, List.of());
        }
    }

    private void created(List<Task> tasks) {
        progress.created(tasks);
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
            progress.stop(t.id());
            recorder.ended(t.id(), TaskOutcome.DROPPED, now, "mission " + missionId + " ended by the operator");
        }
        recorder.event(new RunEvent.MissionEnded(now, missionId, dropped.stream().map(Task::id).toList()));
        for (String v : fleet.tracking().keySet()) {
            if (fleet.of(v).trackingMission.equals(missionId)) {
                fleet.of(v).trackingMission = null;
                fleet.of(v).trackTarget = null;
                WayPoint hold = WayPoint.waitAt(sim.position(v), 100, now.plusSeconds(config.waitLoopSeconds()));
                fleet.of(v).remaining = new ArrayList<>(List.of(hold));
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
        guard.holdOutOf(z, now, sim, config.waitLoopSeconds());
        if (!model.openTasks().isEmpty() || pipeline.pending().isPresent()) {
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
        guard.ended(zoneId, now);
        if (!model.openTasks().isEmpty()) {
            reasons.add("no-fly zone " + zoneId + " ended");
        }
    }

    @Override
    public void incursion(String vehicleId, String zoneId, AbsoluteTime at, Point where) {
        recorder.event(new RunEvent.Incursion(at, vehicleId, zoneId, where));
        LOG.warn("{} entered no-fly zone {} at {} ({})", vehicleId, zoneId, where, at);
    }

    /** The restricted airspace plans avoid now: the zones active now or later, grown by the fleet's least clearance. */
    public org.uavta.planning.travel.Airspace airspace() {
        return guard.airspace();
    }

    private org.uavta.planning.travel.Airspace airspaceOf(String v) {
        return guard.of(v);
    }

    private List<WayPoint> keptOut(String v, List<WayPoint> wps) {
        return guard.keptOut(v, wps, sim.now());
    }

    /**
     * Ends the operation's planning: a replanning still under way is cancelled and recorded as
     * superseded, and this returns once its search has stopped and its planner processes are
     * gone. Call it when the run ends.
     */
    public void stop() {
        pipeline.stop();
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
        progress.dropExpired(now, current);
        watch.watchFleet(now);
        for (String z : guard.endsPassed(now)) {
            sim.setNoFlyZones(model.zones());
            if (!model.openTasks().isEmpty()) {
                reasons.add("no-fly zone " + z + " ended");
            }
        }
        // a plan is applied at its offset; in real time a late one as soon as it is there; never one made before a zone was added
        pipeline.due(now, config, worldVersion).ifPresent(p -> apply(p, p.result().join(), now));
        // real time: a replanning still searching is not cut short by the next one; what happened meanwhile is
        // planned once its plan is there, unless that plan can no longer apply
        if (!reasons.isEmpty() && !pipeline.searching(config, worldVersion)) {
            replan(now, String.join("; ", reasons));
            reasons.clear();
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
        watch.refreshVehicles(now);
        pipeline.start(now, reason, config, current, (gen, offset) -> ProblemFactory.build(model, current, offset, config.objective(),
                config.travel().avoiding(airspace()), "plan-" + gen, new HashSet<>(fleet.tracking().keySet()), Map.copyOf(fleet.holding())),
                ownMoveWeights(), worldVersion);
    }

    /**
     * What a plan that came late would undo: a task it plans that ended since it was made, or
     * that a vehicle has started since (or, in the interrupting plan, is flying): applied, it
     * would start again a task that is being flown, or give it to a second vehicle.
     */
    private List<String> overtaken(ReplanPipeline.Pending p, Plan plan, Variant variant) {
        List<String> why = new ArrayList<>();
        for (String v : plan.routes().keySet()) {
            for (PlanElement.TaskStep s : plan.taskSteps(v)) {
                Optional<Task> t = model.task(s.taskId());
                String by = progress.executor(s.taskId()).orElse(null);
                if (t.isEmpty() || !t.get().isOpen()) {
                    why.add(s.taskId() + " ended");
                } else if (by != null && (variant == Variant.INTERRUPTING || !by.equals(p.pair().executingAtOffset().get(s.taskId())))) {
                    why.add(by + " is flying " + s.taskId());
                }
            }
        }
        return why;
    }

    private void apply(ReplanPipeline.Pending p, Planner.Result r, AbsoluteTime now) {
        if (r.plan().isEmpty()) {
            pipeline.record(p, r, "no plan was found", p.offset());
            LOG.warn("replanning {} found no plan; the vehicles go on with the current one", p.generation());
            return;
        }
        Plan plan = r.plan().get();
        Variant variant = r.chosen().orElseThrow();
        if (discardedAsLate(p, r, plan, variant, now)) {
            return;
        }
        pipeline.record(p, r, null, now);
        current = Optional.of(plan);
        if (!p.brokenPromises().isEmpty()) {
            recorder.event(new RunEvent.PromisesBroken(now, p.generation(), p.brokenPromises().stream().sorted().toList()));
        }
        pipeline.promise(plan, p.brokenPromises(), config);
        fleet.states().forEach(x -> x.holding = null);
        model.rebaseTo(plan.timeline());
        Set<String> planned = interruptPlanned(plan);
        Map<String, String> keepExecuting = new HashMap<>(variant == Variant.NON_INTERRUPTING ? p.pair().executingAtOffset() : Map.of());
        // a task its vehicle is flying that the plan does not give anyone (the plan took it as done
        // by its start, or left it out): the vehicle finishes it; a plan never takes a started
        // task from its vehicle only to leave it out
        progress.executing().forEach((task, v) -> {
            if (!planned.contains(task) && progress.stillFlown(task)) {
                keepExecuting.putIfAbsent(task, v);
            }
        });
        progress.abandon(now, plan, planned, keepExecuting);
        // a visit being measured that the new plan does not let its vehicle finish starts afresh when it is done again
        progress.keepHoldsOf(keepExecuting.keySet());
        for (String v : fleet.ids()) {
            if (!fleet.tracks(v) && !fleet.isOut(v)) {
                send(p, plan, variant, v, keepExecuting);
            }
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
     * Real time: a plan that came after its start and would undo what the fleet did since
     * ({@link #overtaken}) is recorded as discarded, and a replanning starts; true then.
     */
    private boolean discardedAsLate(ReplanPipeline.Pending p, Planner.Result r, Plan plan, Variant variant, AbsoluteTime now) {
        double late = now.secondsSince(p.offset());
        if (config.waitForPlans() || late <= ReplanPipeline.LATE_S) {
            return false;
        }
        List<String> overtaken = overtaken(p, plan, variant);
        if (overtaken.isEmpty()) {
            return false;
        }
        String why = String.format(java.util.Locale.ROOT, "it came %.1f s late (after its start) and the fleet has moved on: %s", late,
                String.join(", ", overtaken.subList(0, Math.min(5, overtaken.size())))
                        + (overtaken.size() > 5 ? " and " + (overtaken.size() - 5) + " more" : ""));
        pipeline.record(p, r, why, now);
        LOG.warn("plan {} discarded: {}", p.generation(), why);
        reasons.add("plan " + p.generation() + " came late");
        return true;
    }

    /** The tasks a plan gives to vehicles, recorded so; one being executed is interrupted: it starts again as the plan says. */
    private Set<String> interruptPlanned(Plan plan) {
        Set<String> planned = new HashSet<>();
        for (var route : plan.routes().entrySet()) {
            for (PlanElement.TaskStep s : plan.taskSteps(route.getKey())) {
                planned.add(s.taskId());
                recorder.planned(s.taskId(), route.getKey());
                if (model.task(s.taskId()).filter(t -> t.state() == TaskState.EXECUTING).isPresent()) {
                    model.setState(s.taskId(), TaskState.PENDING);
                    progress.stop(s.taskId());
                }
            }
        }
        return planned;
    }

    /**
     * Sends vehicle {@code v} its way-points of an applied plan, from the plan's offset: the
     * way-points it still has up to the end of a task it finishes (the unchangeable part), then
     * its part of the plan, kept out of restricted airspace.
     */
    private void send(ReplanPipeline.Pending p, Plan plan, Variant variant, String v, Map<String, String> keepExecuting) {
        List<WayPoint> wps = new ArrayList<>();
        Point from = sim.position(v);
        for (var e : keepExecuting.entrySet()) {
            if (!e.getValue().equals(v)) {
                continue;
            }
            List<WayPoint> rest = fleet.remaining(v);
            for (int k = 0; k < rest.size(); k++) {
                WayPoint end = rest.get(k);
                if (end.endsTask().filter(e.getKey()::equals).isPresent()) {
                    wps.addAll(rest.subList(0, k));
                    // the old plan's next task and hold, merged into this way-point, are not kept
                    boolean visit = end.startsTask().equals(end.endsTask());
                    wps.add(visit ? progress.rest(end, p.offset()) : WayPoint.through(end.point(), end.height(), end.expectedAt())
                            .withEnd(end.endsTask()));
                    from = end.point();
                    break;
                }
            }
        }
        wps.addAll(wayPoints(plan, p.pair(), variant, v, from));
        wps = keptOut(v, wps);
        fleet.of(v).remaining = new ArrayList<>(wps);
        sim.replaceFlightPlan(v, p.offset(), wps);
    }


    /** A vehicle's way-points of a plan: along the planned turns of a fixed-wing under turn-aware travel. */
    private List<WayPoint> wayPoints(Plan plan, ProblemPair pair, Variant variant, String v, Point from) {
        return flightPlans.of(plan, pair.get(variant), v, from, config.travel().turnAware());
    }
}
