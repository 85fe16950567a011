package org.uavta.control;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.NoFlyZone;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Vehicle;
import org.uavta.planning.travel.Airspace;
import org.uavta.model.WayPoint;
import org.uavta.record.RunEvent;
import org.uavta.record.RunRecorder;

/**
 * The controller's airspace guard: the restricted airspace plans avoid now (made again only when
 * the zones ahead or the fleet's clearance change), each vehicle's own (grown by what its turn
 * needs), no way-point sent inside it, the vehicles a zone just added would cross held outside,
 * and the zones' ends noticed once.
 */
final class AirspaceGuard {

    private static final Logger LOG = LoggerFactory.getLogger(AirspaceGuard.class);

    private final OperationModel model;
    private final FleetState fleet;
    private final RunRecorder recorder;
    /** Zones whose end has been recorded. */
    private final Set<String> ended = new HashSet<>();
    private List<NoFlyZone> zones = List.of();
    private double clearance = Double.NaN;
    private Airspace airspace = Airspace.NONE;

    AirspaceGuard(OperationModel model, FleetState fleet, RunRecorder recorder) {
        this.model = model;
        this.fleet = fleet;
        this.recorder = recorder;
    }

    /** The restricted airspace plans avoid now: the zones active now or later, grown by the fleet's least clearance. */
    Airspace airspace() {
        List<NoFlyZone> ahead = model.zonesAhead();
        double c = model.clearance();
        if (!ahead.equals(zones) || c != clearance) {
            zones = ahead;
            clearance = c;
            airspace = Airspace.ahead(model);
        }
        return airspace;
    }

    /** The restricted airspace vehicle {@code v} keeps out of: {@link #airspace()} grown by what its turn needs. */
    Airspace of(String v) {
        return airspace().forTurnRadius(fleet.description(v).map(Vehicle::turnRadius).orElse(0.0));
    }

    /** Way-points as sent to {@code v} at {@code now}: any inside its restricted airspace is moved out of it (and said so). */
    List<WayPoint> keptOut(String v, List<WayPoint> wps, AbsoluteTime now) {
        Airspace air = of(v);
        if (air.isEmpty()) {
            return wps;
        }
        List<WayPoint> out = new ArrayList<>(wps.size());
        for (WayPoint w : wps) {
            Point q = air.outside(w.point());
            if (q != w.point()) {
                recorder.event(new RunEvent.WayPointMoved(now, v, w.point(), q));
                LOG.warn("way-point {} of {} lies in restricted airspace; sent at {}", w.point(), v, q);
                w = w.at(q);
            }
            out.add(w);
        }
        return out;
    }

    /**
     * Holds every vehicle whose way ahead enters zone {@code z} (just added), grown by its own
     * clearance, outside it until the next plan.
     */
    void holdOutOf(NoFlyZone z, AbsoluteTime now, Simulator sim, double waitLoopSeconds) {
        for (String v : fleet.ids()) {
            if (fleet.tracks(v) || fleet.isOut(v)) {
                continue;
            }
            Airspace air = of(v);
            Point at = sim.position(v);
            boolean crosses = air.inside(at);
            Point prev = at;
            for (WayPoint w : fleet.remaining(v)) {
                crosses |= air.blocked(prev, w.point());
                prev = w.point();
            }
            if (crosses) {
                Point safe = air.outside(at);
                WayPoint hold = WayPoint.waitAt(safe, FlightPlans.DEFAULT_HEIGHT, now.plusSeconds(waitLoopSeconds));
                fleet.of(v).remaining = new ArrayList<>(List.of(hold));
                sim.replaceFlightPlan(v, now, List.of(hold));
                fleet.of(v).holding = safe;
                recorder.event(new RunEvent.VehicleHeld(now, v, z.id(), safe));
                LOG.info("{} held at {}: its way ahead crosses no-fly zone {}", v, safe, z.id());
            }
        }
    }

    /** A zone the operator ended: its end is recorded now, and not again when its time passes. */
    void ended(String zoneId, AbsoluteTime now) {
        ended.add(zoneId);
        recorder.event(new RunEvent.ZoneEnded(now, zoneId));
    }

    /** The zones whose end has passed by {@code now} and was not recorded yet: recorded now. */
    List<String> endsPassed(AbsoluteTime now) {
        List<String> out = new ArrayList<>();
        for (NoFlyZone z : model.zones()) {
            if (z.until().filter(u -> !u.isAfter(now)).isPresent() && ended.add(z.id())) {
                recorder.event(new RunEvent.ZoneEnded(now, z.id()));
                out.add(z.id());
            }
        }
        return out;
    }
}
