package org.uavta.control;

import java.util.ArrayList;
import java.util.List;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Task;
import org.uavta.model.TaskState;
import org.uavta.model.TrackTask;
import org.uavta.model.Vehicle;
import org.uavta.model.WayPoint;
import org.uavta.record.RunEvent;
import org.uavta.record.RunRecorder;

/**
 * The controller's watch over the fleet: vehicles lost, unheard for the link timeout and heard
 * again, sent home (by the operator, a landing, or the failsafe when the endurance left is down
 * to the flight home and the reserve), down when their endurance runs out, out again after a
 * restart. A vehicle taken out gives back its tasks and hands its tracking over; a plan made
 * before is not applied, and a replanning starts.
 */
final class FleetWatch {

    private static final Logger LOG = LoggerFactory.getLogger(FleetWatch.class);

    /** The end marker of the way-point home: no task has this id. */
    static final String HOME = "#home";

    private final OperationModel model;
    private final FleetState fleet;
    private final TaskProgress progress;
    private final ReplanPipeline pipeline;
    private final AirspaceGuard guard;
    private final RunRecorder recorder;
    private final ControlHooks hooks;

    FleetWatch(OperationModel model, FleetState fleet, TaskProgress progress, ReplanPipeline pipeline, AirspaceGuard guard,
               RunRecorder recorder, ControlHooks hooks) {
        this.model = model;
        this.fleet = fleet;
        this.progress = progress;
        this.pipeline = pipeline;
        this.guard = guard;
        this.recorder = recorder;
        this.hooks = hooks;
    }

    /**
     * A vehicle that was out of the operation when the run stopped is out again in the resumed
     * run (recorded as lost, with {@code why}).
     *
     * @throws IllegalArgumentException for a vehicle that is not registered
     */
    void outBeforeRestart(String vehicleId, String why) {
        if (!fleet.has(vehicleId)) {
            throw new IllegalArgumentException("no vehicle " + vehicleId);
        }
        if (!fleet.isOut(vehicleId)) {
            hooks.sim().land(vehicleId);
            takeOut(vehicleId, hooks.sim().now(), why);
        }
    }

    /**
     * A vehicle whose link was down when the run stopped is out again in the resumed run, as
     * lost for its silence since {@code since}, until it is heard ({@code LinkRestored}).
     *
     * @throws IllegalArgumentException for a vehicle that is not registered
     */
    void unheardBeforeRestart(String vehicleId, AbsoluteTime since) {
        if (!fleet.has(vehicleId)) {
            throw new IllegalArgumentException("no vehicle " + vehicleId);
        }
        if (!fleet.isOut(vehicleId)) {
            fleet.of(vehicleId).silentSince = since;
            takeOut(vehicleId, hooks.sim().now(), "link lost before the restart, not heard since");
        }
    }

    /** The endurance a vehicle keeps in reserve, s: the scenario's share of its endurance at take-off. */
    private double reserve(Vehicle v) {
        return fleet.reserve(v.id(), model.constants().enduranceReserve());
    }

    void vehicleLost(String vehicleId, AbsoluteTime at) {
        if (fleet.has(vehicleId) && !fleet.isOut(vehicleId)) {
            takeOut(vehicleId, at, "lost");
        }
    }

    void heard(String vehicleId, AbsoluteTime at) {
        if (!fleet.has(vehicleId)) {
            return;
        }
        FleetState.VehicleState vs = fleet.of(vehicleId);
        vs.lastHeard = at;
        AbsoluteTime since = vs.silentSince;
        vs.silentSince = null;
        if (since != null && !vs.goingHome) {
            // back: it takes tasks again from where it is, with the endurance it has left
            vs.outWhy = null;
            Vehicle v = vs.description;
            double used = at.secondsSince(vs.registeredAt);
            Point where = hooks.sim().position(vehicleId);
            model.putVehicle(v.at(where).withRemaining(Math.max(0, v.tRem() - used)));
            // what it flew while unheard is not known to the plan: it holds where it is until the next plan
            WayPoint hold = WayPoint.waitAt(where, 100, at.plusSeconds(hooks.config().waitLoopSeconds()));
            vs.remaining = new ArrayList<>(List.of(hold));
            hooks.sim().replaceFlightPlan(vehicleId, at, List.of(hold));
            vs.holding = where;
            double gap = at.secondsSince(since);
            recorder.event(new RunEvent.LinkRestored(at, vehicleId, gap));
            LOG.info("{} heard again after {} s", vehicleId, gap);
            if (!model.openTasks().isEmpty()) {
                hooks.replanBecause(vehicleId + " heard again");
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
        hooks.worldChanged();
        List<String> returned = new ArrayList<>();
        for (var e : progress.executing().entrySet()) {
            if (e.getValue().equals(v)) {
                progress.stop(e.getKey());
                if (model.task(e.getKey()).filter(Task::isOpen).isPresent()) {
                    model.setState(e.getKey(), TaskState.PENDING);
                    returned.add(e.getKey());
                }
            }
        }
        hooks.current().ifPresent(pl -> pl.taskSteps(v).forEach(s -> {
            if (model.task(s.taskId()).filter(Task::isOpen).isPresent() && !returned.contains(s.taskId())) {
                returned.add(s.taskId());
            }
        }));
        FleetState.VehicleState vs = fleet.of(v);
        String mission = vs.trackingMission;
        Point target = vs.trackTarget;
        vs.trackingMission = null;
        vs.trackTarget = null;
        if (mission != null && model.mission(mission).isPresent()) {
            Task done = model.tasksOf(mission).stream().filter(t -> t instanceof TrackTask).reduce((a, b) -> b).orElseThrow();
            Task fresh = model.handOverTracking(done.id(), target);
            progress.created(List.of(fresh));
            recorder.event(new RunEvent.TrackingHandedOver(now, mission, v, fresh.id()));
            LOG.info("tracking of {} held by {} handed over: new task {}", mission, v, fresh.id());
        }
        // what it was to do is promised anew by the plan that gives it to another
        pipeline.forgetPromises(returned);
        return returned;
    }

    private void takeOut(String v, AbsoluteTime now, String why) {
        fleet.of(v).outWhy = why;
        List<String> returned = release(v, now);
        fleet.of(v).remaining = new ArrayList<>();
        recorder.event(new RunEvent.VehicleLost(now, v, why, returned));
        LOG.warn("{} out of the operation ({}); {} tasks go back to the problem", v, why, returned.size());
        hooks.replanBecause(v + " " + why);
    }

    /**
     * Sends a vehicle home now, whatever the plan says (it lands, or its endurance is down to the
     * flight home and the reserve): it takes no more tasks, flies home around the no-fly zones,
     * lands there and leaves the operation.
     *
     * @throws IllegalArgumentException for a vehicle that is not in the operation
     */
    void sendHome(String vehicleId, String why) {
        if (!fleet.has(vehicleId) || fleet.isOut(vehicleId)) {
            throw new IllegalArgumentException("vehicle " + vehicleId + " is not in the operation");
        }
        AbsoluteTime now = hooks.sim().now();
        fleet.of(vehicleId).goingHome = true;
        fleet.of(vehicleId).outWhy = "gone home: " + why;
        List<String> returned = release(vehicleId, now);
        Point home = model.home(vehicleId).orElseThrow();
        List<WayPoint> wps = FlightPlans.home(guard.of(vehicleId), hooks.sim().position(vehicleId), home, HOME);
        fleet.of(vehicleId).remaining = new ArrayList<>(wps);
        hooks.sim().replaceFlightPlan(vehicleId, now, wps);
        recorder.event(new RunEvent.VehicleSentHome(now, vehicleId, why, home, returned));
        LOG.info("{} sent home to {}: {}", vehicleId, home, why);
        if (!model.openTasks().isEmpty() || pipeline.pending().isPresent()) {
            hooks.replanBecause(vehicleId + " sent home (" + why + ")");
        }
    }

    /**
     * The failsafe: a vehicle whose remaining endurance is down to its flight home (around the
     * zones, at v_opt) plus its reserve goes home, whatever the plan says; and a vehicle heard
     * from before that is not heard for the link timeout is taken as lost.
     */
    void watchFleet(AbsoluteTime now) {
        for (Vehicle v : fleet.descriptions()) {
            String id = v.id();
            FleetState.VehicleState vs = fleet.of(id);
            if (vs.goingHome && v.tRem() - now.secondsSince(vs.registeredAt) <= 0) {
                // on its way home with no endurance left: it is down where it is, not flying on
                hooks.sim().land(id);
                vs.goingHome = false;
                vs.outWhy = null;
                takeOut(id, now, "down: its endurance ran out");
                continue;
            }
            if (vs.outWhy != null) {
                continue;
            }
            AbsoluteTime heard = vs.lastHeard;
            if (heard != null && now.secondsSince(heard) > hooks.config().linkTimeoutSeconds()) {
                vs.silentSince = heard;
                takeOut(id, now, String.format(java.util.Locale.ROOT, "link lost: nothing heard for %.1f s", now.secondsSince(heard)));
                continue;
            }
            double left = v.tRem() - now.secondsSince(vs.registeredAt);
            if (!Double.isFinite(left)) {
                continue;
            }
            if (left <= 0) {
                // no endurance left: it is down where it is, not flying on
                hooks.sim().land(id);
                vs.goingHome = false;
                takeOut(id, now, "down: its endurance ran out");
                continue;
            }
            Point at = hooks.sim().position(id);
            Point h = model.home(id).orElseThrow();
            double home = HomeFlight.seconds(v, at, h, guard.of(id), model.wind());
            double reserve = reserve(v);
            if (left <= home + reserve) {
                sendHome(id, Double.isInfinite(home)
                        ? String.format(java.util.Locale.ROOT, "the wind (%s) leaves it no way home at v_opt; %.0f s of endurance left",
                        model.wind(), left)
                        : String.format(java.util.Locale.ROOT, "endurance: %.0f s left, %.0f s to fly home and %.0f s of reserve",
                        left, home, reserve));
            }
        }
    }

    /** The vehicles in the operation where they are now, with the endurance they have left less their reserve. */
    void refreshVehicles(AbsoluteTime now) {
        for (Vehicle v : fleet.descriptions()) {
            if (fleet.isOut(v.id())) {
                continue;
            }
            double used = now.secondsSince(fleet.of(v.id()).registeredAt);
            double reserve = reserve(v);
            model.putVehicle(v.at(hooks.sim().position(v.id())).withRemaining(Math.max(0, v.tRem() - used - reserve)));
        }
    }
}
