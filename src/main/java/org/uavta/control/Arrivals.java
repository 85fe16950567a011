package org.uavta.control;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.SplittableRandom;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;
import org.uavta.model.Task;
import org.uavta.model.TrackTask;
import org.uavta.model.WayPoint;
import org.uavta.record.RunEvent;
import org.uavta.record.RunRecorder;

/**
 * What the controller does when a vehicle reaches a way-point: the tasks it starts and completes
 * (a visit from its hold's start), a vehicle home landed, one that completed a track task
 * tracking from then on (way-points drawn around the target, seeded), one whose plan ran out
 * holding where it is.
 */
final class Arrivals {

    private static final Logger LOG = LoggerFactory.getLogger(Arrivals.class);

    private final FleetState fleet;
    private final TaskProgress progress;
    private final AirspaceGuard guard;
    private final RunRecorder recorder;
    private final ControlHooks hooks;
    private final SplittableRandom rng;

    Arrivals(FleetState fleet, TaskProgress progress, AirspaceGuard guard, RunRecorder recorder, ControlHooks hooks, long seed) {
        this.fleet = fleet;
        this.progress = progress;
        this.guard = guard;
        this.recorder = recorder;
        this.hooks = hooks;
        this.rng = new SplittableRandom(seed);
    }

    /** A vehicle reached a way-point (arrived, or done holding there). */
    void reached(WayPointEvent e) {
        String v = e.vehicleId();
        WayPoint wp = e.wayPoint();
        if (!fleet.has(v)) {
            return;
        }
        FleetState.VehicleState vs = fleet.of(v);
        if (vs.goingHome) {
            if (wp.endsTask().filter(FleetWatch.HOME::equals).isPresent()) {
                vs.goingHome = false;
                hooks.sim().land(v);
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
            double r = hooks.config().trackingRadius() * Math.sqrt(rng.nextDouble());
            WayPoint next = WayPoint.tracking(Point.of(c.x() + r * Math.cos(ang), c.y() + r * Math.sin(ang)), wp.height());
            append(v, next);
        } else if (rest.isEmpty()) {
            append(v, WayPoint.waitAt(hooks.sim().position(v), wp.height(), hooks.sim().now().plusSeconds(hooks.config().waitLoopSeconds())));
        }
    }

    private void append(String v, WayPoint wp) {
        WayPoint sent = guard.keptOut(v, List.of(wp), hooks.sim().now()).get(0);
        fleet.of(v).remaining.add(sent);
        hooks.sim().appendWayPoints(v, List.of(sent));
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
            hooks.sim().replaceFlightPlan(vehicle, at, List.of());
        }
    }
}
