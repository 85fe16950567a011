package org.uavta.control;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.OptionalDouble;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Mission;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Task;
import org.uavta.model.Vehicle;
import org.uavta.planning.Plan;
import org.uavta.planning.Planner;
import org.uavta.planning.ProblemFactory;
import org.uavta.planning.Unassigned;
import org.uavta.model.WayPoint;
import org.uavta.record.RunEvent;
import org.uavta.record.RunRecorder;
import org.uavta.record.TaskOutcome;

/**
 * The controller (thesis 6.3): holds the model, the planner and the current plan; registers
 * vehicles; adds and ends missions for the operator and replans on each change, and when
 * patrols need their next periods; applies the newest plan as way-points; follows way-point
 * completion.
 *
 * <p>It is the facade of its parts, each of which owns one kind of state: {@link FleetState}
 * (each vehicle), {@link TaskProgress} (who executes what), {@link ReplanPipeline} (the
 * replanning under way, promises), {@link AirspaceGuard} (the airspace plans avoid),
 * {@link FleetWatch} (losses, silence, the flight home), {@link PlanApplication} (applying a
 * plan), {@link Arrivals} (way-points reached); the controller itself holds the plan being flown,
 * the reasons to replan and the world version (docs/architecture.md).
 *
 * <p>Threads: every method is called on the simulation thread. Planning runs on the
 * planner's threads; a result is applied on the simulation thread by {@link #tick}, at its
 * plan's start (t_offset), and only if no newer replanning has started.
 */
public final class Controller implements SimulationListener {

    private static final Logger LOG = LoggerFactory.getLogger(Controller.class);

    private final OperationModel model;
    private ControllerConfig config;
    private final RunRecorder recorder;
    private Simulator sim;
    /** Each vehicle's state, in one place. */
    private final FleetState fleet = new FleetState();
    private final TaskProgress progress;
    private Optional<Plan> current = Optional.empty();
    private final ReplanPipeline pipeline;
    private final List<String> reasons = new ArrayList<>();
    /** Counts the zones added and the vehicles lost or sent home: a plan made before the last is not applied. */
    private int worldVersion;
    private final AirspaceGuard guard;
    private final FleetWatch watch;
    private final PlanApplication application;
    private final Arrivals arrivals;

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
        this.config = Objects.requireNonNull(config, "config");
        this.recorder = Objects.requireNonNull(recorder, "recorder");
        this.guard = new AirspaceGuard(model, fleet, recorder);
        this.pipeline = new ReplanPipeline(model, Objects.requireNonNull(planner, "planner"), recorder);
        this.progress = new TaskProgress(model, fleet, recorder);
        ControlHooks hooks = new ControlHooks() {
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
        };
        this.watch = new FleetWatch(model, fleet, progress, pipeline, guard, recorder, hooks);
        this.application = new PlanApplication(model, fleet, progress, pipeline, guard, recorder, hooks);
        this.arrivals = new Arrivals(fleet, progress, guard, recorder, hooks, config.seed());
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

    /** A vehicle's status at {@code now}: its state, its task, its endurance and reserve, how long ago it was heard. */
    public VehicleStatus status(String vehicleId, AbsoluteTime now) {
        FleetState.VehicleState s = fleet.has(vehicleId) ? fleet.of(vehicleId) : null;
        if (s == null) {
            return new VehicleStatus(vehicleId, "not registered", Optional.empty(), Optional.empty(), Double.NaN, 0, OptionalDouble.empty());
        }
        Optional<String> task = progress.executing().entrySet().stream().filter(e -> e.getValue().equals(vehicleId))
                .map(Map.Entry::getKey).sorted().findFirst();
        String state = s.outWhy != null ? "out" : s.goingHome ? "going home" : s.holding != null ? "held"
                : s.trackingMission != null ? "tracking" : s.remaining.isEmpty() ? "idle" : "flying";
        OptionalDouble heard = s.lastHeard == null ? OptionalDouble.empty() : OptionalDouble.of(Math.max(0, now.secondsSince(s.lastHeard)));
        return new VehicleStatus(vehicleId, state, Optional.ofNullable(s.outWhy), task, fleet.enduranceLeft(vehicleId, now),
                fleet.reserve(vehicleId, model.constants().enduranceReserve()), heard);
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
        arrivals.reached(e);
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
     * The wind is now {@code w}: plans are made for it from now on, like after a zone change (a
     * replanning starts at once, a plan made before is not applied); gusts alone change no plan.
     */
    public void setWind(org.uavta.model.Wind w) {
        AbsoluteTime now = sim.now();
        model.advanceTo(now);
        boolean steady = w.speed() != model.wind().speed() || w.fromDeg() != model.wind().fromDeg();
        if (!w.equals(model.wind())) {
            model.setWind(w);
            recorder.event(new RunEvent.WindChanged(now, w.speed(), w.fromDeg(), w.gust()));
        }
        if (steady) {
            worldVersion++;
            if (!model.openTasks().isEmpty() || pipeline.pending().isPresent()) {
                reasons.add("wind now " + w);
            }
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

    /**
     * Ends the operation's planning: a replanning still under way is cancelled and recorded as
     * superseded, and this returns once its search has stopped and its planner processes are
     * gone. Call it when the run ends.
     */
    public void stop() {
        pipeline.stop(sim == null ? AbsoluteTime.ZERO : sim.now());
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


    private void replan(AbsoluteTime now, String reason) {
        watch.refreshVehicles(now);
        pipeline.start(now, reason, config, current, (gen, offset) -> ProblemFactory.build(model, current, offset, config.objective(),
                config.travel().avoiding(airspace()), "plan-" + gen, new HashSet<>(fleet.tracking().keySet()), Map.copyOf(fleet.holding())),
                model.ownMoveWeights(), worldVersion);
    }

    private void apply(ReplanPipeline.Pending p, Planner.Result r, AbsoluteTime now) {
        application.apply(p, r, now).ifPresent(plan -> current = Optional.of(plan));
    }
}
