package org.uavta.control;

import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;

import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;
import org.uavta.model.Vehicle;
import org.uavta.model.WayPoint;

/**
 * What the controller knows of each vehicle, in one place: how it registered and when, the
 * endurance it took off with, the way-points it still has, what it tracks, where it holds, why it
 * is out of the operation, when it was last heard and whether it is on its way home. The
 * controller is its only writer; it is not thread-safe.
 */
public final class FleetState {

    /** One vehicle's state. */
    static final class VehicleState {
        Vehicle description;
        AbsoluteTime registeredAt;
        List<WayPoint> remaining = new ArrayList<>();
        /** The tracking mission it holds and the target it tracks (null: none). */
        String trackingMission;
        Point trackTarget;
        /** Where it holds out of a zone just added, until the next plan (null: it does not). */
        Point holding;
        /** Why it is out of the operation (null: it is in). */
        String outWhy;
        /** When it was last heard before its silence took it out (null: not out for silence). */
        AbsoluteTime silentSince;
        /** When it was last heard (null: its simulator reports no telemetry). */
        AbsoluteTime lastHeard;
        boolean goingHome;

        VehicleState(Vehicle description, AbsoluteTime at) {
            this.description = description;
            this.registeredAt = at;
        }
    }

    private final Map<String, VehicleState> vehicles = new LinkedHashMap<>();
    /** The endurance each took off with, s, where it is not the one it registered with (a resumed run's); may precede its registration. */
    private final Map<String, Double> fullEndurance = new LinkedHashMap<>();

    /**
     * Registers a vehicle at {@code at}, or registers it again (a rejoin): then its fault state,
     * its flight home and its way-points are cleared and it holds where it is until the next plan.
     *
     * @return whether it had registered before
     */
    boolean register(Vehicle description, AbsoluteTime at) {
        VehicleState s = vehicles.get(description.id());
        if (s == null) {
            vehicles.put(description.id(), new VehicleState(description, at));
            return false;
        }
        s.description = description;
        s.registeredAt = at;
        fullEndurance.remove(description.id());
        s.outWhy = null;
        s.silentSince = null;
        s.goingHome = false;
        s.lastHeard = at;
        s.remaining = new ArrayList<>();
        s.holding = description.position();
        return true;
    }

    /** Whether the vehicle has registered. */
    public boolean has(String id) {
        return vehicles.containsKey(id);
    }

    /** The state of a registered vehicle. */
    VehicleState of(String id) {
        VehicleState s = vehicles.get(id);
        if (s == null) {
            throw new IllegalArgumentException("no vehicle " + id);
        }
        return s;
    }

    /** The registered vehicles' ids, in registration order. */
    public List<String> ids() {
        return List.copyOf(vehicles.keySet());
    }

    /** The vehicles as they registered, in registration order. */
    public List<Vehicle> descriptions() {
        return vehicles.values().stream().map(s -> s.description).toList();
    }

    Collection<VehicleState> states() {
        return vehicles.values();
    }

    /** The vehicle as it registered (last), if it did. */
    public Optional<Vehicle> description(String id) {
        return Optional.ofNullable(vehicles.get(id)).map(s -> s.description);
    }

    /** Whether the vehicle is out of the operation (lost, link lost, gone home). */
    public boolean isOut(String id) {
        VehicleState s = vehicles.get(id);
        return s != null && s.outWhy != null;
    }

    /** The vehicles out of the operation, with why, in registration order. */
    public Map<String, String> out() {
        return each(s -> s.outWhy);
    }

    /** The vehicles that track, with the mission each tracks for. */
    public Map<String, String> tracking() {
        return each(s -> s.trackingMission);
    }

    /** Whether the vehicle tracks. */
    public boolean tracks(String id) {
        VehicleState s = vehicles.get(id);
        return s != null && s.trackingMission != null;
    }

    /** The vehicles that hold out of a zone until the next plan, and where. */
    public Map<String, Point> holding() {
        return each(s -> s.holding);
    }

    /** Per vehicle that has one (not null), {@code what} of its state, in registration order. */
    private <T> Map<String, T> each(java.util.function.Function<VehicleState, T> what) {
        Map<String, T> m = new LinkedHashMap<>();
        vehicles.forEach((id, s) -> {
            T t = what.apply(s);
            if (t != null) {
                m.put(id, t);
            }
        });
        return m;
    }

    /** Whether a vehicle is on its way home. */
    public boolean anyGoingHome() {
        return vehicles.values().stream().anyMatch(s -> s.goingHome);
    }

    /** The way-points a vehicle still has (the live list). */
    List<WayPoint> remaining(String id) {
        VehicleState s = vehicles.get(id);
        return s == null ? new ArrayList<>() : s.remaining;
    }

    /** The endurance the vehicle has left at {@code now}, s (NaN for one not registered). */
    public double enduranceLeft(String id, AbsoluteTime now) {
        VehicleState s = vehicles.get(id);
        return s == null ? Double.NaN : Math.max(0, s.description.tRem() - now.secondsSince(s.registeredAt));
    }

    /** The endurance it keeps in reserve, s: {@code share} of the endurance it took off with. */
    double reserve(String id, double share) {
        return share * fullEndurance.getOrDefault(id, of(id).description.tRem());
    }

    /** Sets the endurance a vehicle took off with, before or after it registers (a resumed run's: its reserve is a share of that). */
    void setFullEndurance(String id, double seconds) {
        fullEndurance.put(Objects.requireNonNull(id, "id"), seconds);
    }
}
