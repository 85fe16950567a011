package org.uavta.report;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.uavta.record.RunRecord;
import org.uavta.model.WayPoint;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.NoFlyZone;
import org.uavta.model.Point;
import org.uavta.model.Vehicle;
import org.uavta.scenario.FleetEntry;
import org.uavta.scenario.GeoFrame;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioEvent;

/**
 * A vehicle's way-points as a MAVLink mission an autopilot loads: as a QGroundControl plan file
 * ({@code .plan}, JSON) and in the plain-text {@code QGC WPL 110} format (ArduPilot, PX4 and most
 * ground stations read both; pymavlink's {@code mavwp.MAVWPLoader} the text one).
 *
 * <p>MAVLink missions are not timed, so the plan's times become speeds and hold times: before a leg
 * whose planned ground speed differs from the one before, a {@code MAV_CMD_DO_CHANGE_SPEED} (178,
 * ground speed); a way-point where the plan holds (a visit's measurement, a wait for a time window)
 * becomes {@code MAV_CMD_NAV_LOITER_TIME} (19) for a fixed-wing, circling at its turn radius, and a
 * {@code MAV_CMD_NAV_WAYPOINT} (16) with a hold time for a vehicle that hovers; every other
 * way-point a {@code MAV_CMD_NAV_WAYPOINT} flown through; the last item a {@code
 * MAV_CMD_NAV_LOITER_UNLIM} (17) where the last way-point is, since a vehicle holds there when it
 * has no way-point left. Positions are WGS84 latitude and
 * longitude from the scenario's frame, altitudes relative to home ({@code
 * MAV_FRAME_GLOBAL_RELATIVE_ALT}, 3). The mission starts in flight where the vehicle is when the
 * plan is sent (no take-off or landing item): an autopilot switched to its mission mode flies it
 * from item 1. No-fly zones go into the plan file's geofence as exclusion polygons (the text format
 * has no geofence).
 *
 * @param vehicleId the vehicle
 * @param fixedWing whether it is a fixed-wing (it loiters where the plan holds)
 * @param home      its home, latitude, longitude (degrees) and altitude 0
 * @param items     the mission's items in order, item 1 first
 * @param fences    the no-fly zones as rings of latitude/longitude pairs
 * @param cruise    its planned cruise speed (v_opt), m/s
 */
public record AutopilotMission(String vehicleId, boolean fixedWing, double[] home, List<Item> items, List<List<double[]>> fences,
                               double cruise) {

    /** {@code MAV_CMD_NAV_WAYPOINT}. */
    public static final int NAV_WAYPOINT = 16;
    /** {@code MAV_CMD_NAV_LOITER_TIME}. */
    public static final int NAV_LOITER_TIME = 19;
    /** {@code MAV_CMD_NAV_LOITER_UNLIM}: the hold after the last way-point. */
    public static final int NAV_LOITER_UNLIM = 17;
    /** {@code MAV_CMD_DO_CHANGE_SPEED}. */
    public static final int DO_CHANGE_SPEED = 178;
    /** {@code MAV_FRAME_GLOBAL}: the home item of the text format. */
    public static final int FRAME_GLOBAL = 0;
    /** {@code MAV_FRAME_GLOBAL_RELATIVE_ALT}. */
    public static final int FRAME_GLOBAL_RELATIVE_ALT = 3;
    /** {@code MAV_FRAME_MISSION}: a command with no position. */
    public static final int FRAME_MISSION = 2;

    /** {@link Item#index()} of a change of speed. */
    public static final int SPEED = -1;
    /** {@link Item#index()} of the hold after the last way-point. */
    public static final int FINAL_HOLD = -2;

    /** Speeds that differ by less than this (m/s) need no change of speed. */
    static final double SPEED_STEP = 0.1;
    /** A hold shorter than this (s) is flown through. */
    static final double MIN_HOLD = 0.05;
    /** A way-point flown through is reached this close, metres (the bundled simulator's accept radius). */
    static final double ACCEPT_RADIUS = 5;

    private static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    /**
     * One mission item.
     *
     * @param command   the {@code MAV_CMD}
     * @param frame     the {@code MAV_FRAME}
     * @param params    params 1 to 4
     * @param latitude  degrees (0 for a command with no position)
     * @param longitude degrees
     * @param altitude  metres above home
     * @param index     the way-point it stands for (its place in the way-points sent), {@link #SPEED} for a change
     *                  of speed, {@link #FINAL_HOLD} for the hold after the last way-point
     */
    public record Item(int command, int frame, double[] params, double latitude, double longitude, double altitude, int index) {
        public Item {
            Objects.requireNonNull(params, "params");
            if (params.length != 4) {
                throw new IllegalArgumentException("a mission item has 4 params besides its position, not " + params.length);
            }
            params = params.clone();
        }

        @Override
        public double[] params() {
            return params.clone();
        }

        /** Whether it is a position the vehicle flies to (not a command such as a change of speed). */
        public boolean isPosition() {
            return index >= 0;
        }
    }

    public AutopilotMission {
        Objects.requireNonNull(vehicleId, "vehicleId");
        home = home.clone();
        items = List.copyOf(items);
        fences = List.copyOf(fences);
    }

    /**
     * The mission of {@code wayPoints}, sent to {@code vehicle} at {@code sentAt} while it was at {@code from}.
     *
     * @param home  the vehicle's home, in the local frame
     * @param zones the no-fly zones in force when it was sent
     */
    public static AutopilotMission of(Vehicle vehicle, List<WayPoint> wayPoints, AbsoluteTime sentAt, Point from, Point home,
                                      GeoFrame frame, List<NoFlyZone> zones) {
        boolean fixedWing = !vehicle.canHover();
        List<Item> items = new ArrayList<>();
        double t = 0;   // seconds after sentAt
        Point at = from;
        double speed = Double.NaN;
        for (int k = 0; k < wayPoints.size(); k++) {
            WayPoint wp = wayPoints.get(k);
            double d = at.distanceTo(wp.point());
            // the simulator's rule: on time for the way-point's expected time, else at v_opt; within [v_min, v_max]
            double legSpeed = vehicle.vOpt();
            if (wp.expectedAt().isPresent()) {
                double left = wp.expectedAt().get().secondsSince(sentAt) - t;
                legSpeed = left <= 0 ? vehicle.vMax() : d / left;
            }
            legSpeed = Math.max(Math.max(vehicle.vMin(), 0.5), Math.min(vehicle.vMax(), legSpeed));
            if (d > ACCEPT_RADIUS && (Double.isNaN(speed) || Math.abs(legSpeed - speed) >= SPEED_STEP)) {
                speed = round(legSpeed, 1);
                items.add(new Item(DO_CHANGE_SPEED, FRAME_MISSION, new double[] {1, speed, -1, 0}, 0, 0, 0, SPEED));
            }
            t += d / Math.max(legSpeed, 1e-9);
            double arrive = t;
            if (wp.notBefore().isPresent()) {
                t = Math.max(t, wp.notBefore().get().secondsSince(sentAt));
            }
            t += wp.holdSeconds();
            double hold = t - arrive;
            double[] ll = frame.toLonLat(wp.point());
            double alt = wp.height();
            if (hold >= MIN_HOLD && fixedWing) {
                // param 3: the loiter's radius (positive: clockwise); param 4: leave it on the line to the next way-point
                items.add(new Item(NAV_LOITER_TIME, FRAME_GLOBAL_RELATIVE_ALT, new double[] {round(hold, 1), 0,
                        round(Math.max(vehicle.turnRadius(), ACCEPT_RADIUS), 1), 1}, ll[1], ll[0], alt, k));
            } else {
                // param 1: hold, s; param 2: accept radius, m; param 3: 0 (through the way-point); param 4: yaw, 0 (the autopilot's own yaw behaviour)
                items.add(new Item(NAV_WAYPOINT, FRAME_GLOBAL_RELATIVE_ALT, new double[] {hold >= MIN_HOLD ? round(hold, 1) : 0,
                        ACCEPT_RADIUS, 0, 0}, ll[1], ll[0], alt, k));
            }
            at = wp.point();
        }
        // after its last way-point a vehicle holds where it is (the Simulator port's rule; ArduPlane would fly home)
        double[] last = frame.toLonLat(at);
        double lastHeight = wayPoints.isEmpty() ? 100 : wayPoints.get(wayPoints.size() - 1).height();
        items.add(new Item(NAV_LOITER_UNLIM, FRAME_GLOBAL_RELATIVE_ALT, new double[] {0, 0,
                fixedWing ? round(Math.max(vehicle.turnRadius(), ACCEPT_RADIUS), 1) : 0, 0}, last[1], last[0], lastHeight, FINAL_HOLD));
        double[] h = frame.toLonLat(home);
        List<List<double[]>> fences = new ArrayList<>();
        for (NoFlyZone z : zones) {
            List<double[]> ring = new ArrayList<>();
            for (Point p : z.ring()) {
                double[] q = frame.toLonLat(p);
                ring.add(new double[] {q[1], q[0]});
            }
            fences.add(ring);
        }
        return new AutopilotMission(vehicle.id(), fixedWing, new double[] {h[1], h[0], 0}, items, fences, vehicle.vOpt());
    }

    /**
     * The mission of way-points a run sent: the vehicle as the scenario gives it (its fleet, or the
     * rejoin that brought it), its home, and the zones in force when they were sent; empty for a
     * vehicle the scenario does not know.
     */
    public static java.util.Optional<AutopilotMission> of(Scenario s, RunRecord.FlightPlan f) {
        java.util.Optional<FleetEntry> entry = s.fleet().stream().filter(e -> e.id().equals(f.vehicleId())).findFirst();
        java.util.Optional<Vehicle> vehicle = entry.map(FleetEntry::vehicle).or(() -> s.events().stream()
                .filter(e -> e instanceof ScenarioEvent.Rejoin r && r.vehicle().id().equals(f.vehicleId()))
                .map(e -> ((ScenarioEvent.Rejoin) e).vehicle()).findFirst());
        if (vehicle.isEmpty()) {
            return java.util.Optional.empty();
        }
        Point home = entry.map(FleetEntry::home).orElse(vehicle.get().position());
        return java.util.Optional.of(of(vehicle.get(), f.wayPoints(), f.at(), f.from(), home, s.frame(), zonesAt(s, f.at())));
    }

    /** The scenario's no-fly zones in force at {@code t}. */
    public static List<NoFlyZone> zonesAt(Scenario s, AbsoluteTime t) {
        return s.zones().stream().filter(z -> z.activeAt(t)).toList();
    }

    /** {@code name} made safe for a file: characters other than letters, digits, '_', '.' and '-' become '_'. */
    public static String fileName(String name) {
        return name.replaceAll("[^A-Za-z0-9_.-]", "_");
    }

    /**
     * Writes each of {@code plans} as {@code plan-K-VEHICLE.plan} and {@code plan-K-VEHICLE.waypoints}
     * into {@code dir} (created if missing), K the plan's generation; a vehicle the scenario does not
     * know is left out. Returns the files written.
     */
    public static List<java.nio.file.Path> writeAll(java.nio.file.Path dir, Scenario s, List<RunRecord.FlightPlan> plans)
            throws java.io.IOException {
        List<java.nio.file.Path> out = new ArrayList<>();
        if (plans.isEmpty()) {
            return out;
        }
        java.nio.file.Files.createDirectories(dir);
        for (RunRecord.FlightPlan f : plans) {
            java.util.Optional<AutopilotMission> m = of(s, f);
            if (m.isEmpty()) {
                continue;
            }
            String name = fileName("plan-" + f.generation() + "-" + f.vehicleId());
            out.add(java.nio.file.Files.writeString(dir.resolve(name + ".plan"), m.get().qgcPlan(), java.nio.charset.StandardCharsets.UTF_8));
            out.add(java.nio.file.Files.writeString(dir.resolve(name + ".waypoints"), m.get().wpl(), java.nio.charset.StandardCharsets.UTF_8));
        }
        return out;
    }

    /** The items that stand for way-points, in order. */
    public List<Item> positions() {
        return items.stream().filter(Item::isPosition).toList();
    }

    /**
     * The mission as a QGroundControl plan file (JSON): ArduPilot firmware ({@code firmwareType} 3),
     * {@code vehicleType} 1 (fixed-wing) or 2 (quadrotor), the zones as exclusion polygons.
     */
    public String qgcPlan() {
        ObjectNode root = JSON.createObjectNode();
        root.put("fileType", "Plan");
        ObjectNode fence = root.putObject("geoFence");
        fence.putArray("circles");
        ArrayNode polygons = fence.putArray("polygons");
        for (List<double[]> ring : fences) {
            ObjectNode poly = polygons.addObject();
            poly.put("inclusion", false);
            ArrayNode pts = poly.putArray("polygon");
            ring.forEach(p -> pts.addArray().add(p[0]).add(p[1]));
            poly.put("version", 1);
        }
        fence.put("version", 2);
        root.put("groundStation", "QGroundControl");
        ObjectNode mission = root.putObject("mission");
        mission.put("cruiseSpeed", cruise);
        mission.put("firmwareType", 3);
        mission.put("hoverSpeed", fixedWing ? 0 : cruise);
        ArrayNode arr = mission.putArray("items");
        for (int i = 0; i < items.size(); i++) {
            Item it = items.get(i);
            ObjectNode o = arr.addObject();
            o.put("autoContinue", true);
            o.put("command", it.command());
            o.put("doJumpId", i + 1);
            o.put("frame", it.frame());
            ArrayNode p = o.putArray("params");
            for (double v : it.params) {
                p.add(v);
            }
            p.add(it.latitude()).add(it.longitude()).add(it.altitude());
            o.put("type", "SimpleItem");
        }
        mission.putArray("plannedHomePosition").add(home[0]).add(home[1]).add(home[2]);
        mission.put("vehicleType", fixedWing ? 1 : 2);
        mission.put("version", 2);
        ObjectNode rally = root.putObject("rallyPoints");
        rally.putArray("points");
        rally.put("version", 2);
        root.put("version", 1);
        try {
            return JSON.writeValueAsString(root) + "\n";
        } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }

    /**
     * The mission in the {@code QGC WPL 110} text format: item 0 is home (absolute frame), then
     * the items, tab-separated, item 1 current.
     */
    public String wpl() {
        StringBuilder b = new StringBuilder("QGC WPL 110\n");
        line(b, 0, false, FRAME_GLOBAL, NAV_WAYPOINT, new double[] {0, 0, 0, 0}, home[0], home[1], home[2]);
        for (int i = 0; i < items.size(); i++) {
            Item it = items.get(i);
            line(b, i + 1, i == 0, it.frame(), it.command(), it.params, it.latitude(), it.longitude(), it.altitude());
        }
        return b.toString();
    }

    private static void line(StringBuilder b, int seq, boolean current, int frame, int command, double[] p, double lat, double lon,
                             double alt) {
        b.append(seq).append('\t').append(current ? 1 : 0).append('\t').append(frame).append('\t').append(command);
        for (double v : p) {
            b.append('\t').append(num(v));
        }
        b.append('\t').append(String.format(Locale.ROOT, "%.8f", lat)).append('\t').append(String.format(Locale.ROOT, "%.8f", lon))
                .append('\t').append(num(alt)).append("\t1\n");
    }

    private static String num(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v) : String.format(Locale.ROOT, "%.3f", v);
    }

    private static double round(double v, int decimals) {
        double f = Math.pow(10, decimals);
        return Math.round(v * f) / f;
    }
}
