package org.uavta.serve;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import com.fasterxml.jackson.annotation.JsonInclude;
import org.uavta.record.RunEvent;
import org.uavta.model.NoFlyZone;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Task;

/**
 * What the console's read routes answer: records that Jackson writes as the JSON the page reads
 * (the world, the fleet, the missions, tasks and zones, the replannings, the settings, an event).
 * A component that may be missing is left out of the JSON ({@code NON_NULL}) where the page tests
 * for its presence, and written as {@code null} where the page reads it as "not known".
 */
final class ConsoleViews {

    private ConsoleViews() {
    }

    /** A point of the local frame, {@code [x, y]} metres. */
    private static double[] xy(Point p) {
        return new double[]{p.x(), p.y()};
    }

    private static List<double[]> xy(List<Point> ps) {
        return ps.stream().map(ConsoleViews::xy).toList();
    }

    private static Double tenth(double v) {
        return Double.isFinite(v) ? Math.round(v * 10) / 10.0 : null;
    }

    /** Where the local frame lies on the Earth; {@code given}: the scenario's own origin, not the default one. */
    record Frame(double lat, double lon, boolean given) {
    }

    record LatLon(double lat, double lon) {
    }

    record Attribution(String attribution) {
    }

    /** {@code GET /api/world}. */
    record World(String scenario, long now, double xMin, double xMax, double yMin, double yMax, Frame frame,
                 @JsonInclude(JsonInclude.Include.NON_NULL) LatLon origin, @JsonInclude(JsonInclude.Include.NON_NULL) Attribution tiles) {
    }

    /** The operation's frame, its time, its origin on the earth and the tiles' attribution (if any). */
    static World world(LiveOperation.World w, String tiles) {
        var world = w.scenario().world();
        var frame = w.scenario().frame();
        var origin = w.scenario().origin();
        Attribution a = origin.isPresent() && tiles != null ? new Attribution(tiles.equals(Tiles.OSM) ? Tiles.OSM_ATTRIBUTION
                : "map tiles: " + tiles.replaceAll("^(https?://[^/]+).*$", "$1")) : null;
        return new World(w.scenario().name(), w.sim().now().millis(), world.xMin(), world.xMax(), world.yMin(), world.yMax(),
                new Frame(frame.latitude(), frame.longitude(), origin.isPresent()),
                origin.map(o -> new LatLon(o.latitude(), o.longitude())).orElse(null), a);
    }

    /** A map tile and where it lies in the local frame. */
    record Tile(String url, int z, int x, int y, double west, double north, double east, double south) {
    }

    /** The map tiles that cover the world, with their places in the local frame (none without tiles or an origin). */
    static List<Tile> tiles(LiveOperation.World w, String tiles) {
        if (tiles == null || w.scenario().origin().isEmpty()) {
            return List.of();
        }
        return Tiles.covering(w.scenario().world(), w.scenario().origin().get(), tiles).stream()
                .map(t -> new Tile(t.url(), t.z(), t.x(), t.y(), t.nw().x(), t.nw().y(), t.se().x(), t.se().y())).toList();
    }

    /** A replanning; {@code metric} null when it kept no plan. */
    record Replanning(long generation, long at, String reason, String backend, String variant, Double metric, long planningMs,
                      boolean applied, boolean superseded, int leftOut) {
    }

    static List<Replanning> replannings(LiveOperation.World w) {
        return w.recorder().replannings().stream().map(r -> new Replanning(r.generation(), r.requestedAt().millis(), r.reason(),
                r.backend(), r.chosen().map(v -> v.name().toLowerCase(java.util.Locale.ROOT)).orElse("none"),
                r.plan().map(org.uavta.planning.Plan::thesisMetric).orElse(null), r.planningTime().toMillis(), r.applied(),
                r.superseded(), r.unassigned().size())).toList();
    }

    /** {@code GET} and {@code PUT /api/settings}. */
    record Settings(double tRep, long budgetMs, long iterations) {
    }

    static Settings settings(org.uavta.control.ControllerConfig c) {
        return new Settings(c.tRepSeconds(), c.limits().wallClock().toMillis(), c.limits().maxIterations());
    }

    /**
     * A vehicle: where it is, what it does and what it has left; {@code tracking}, {@code out},
     * {@code task}, {@code enduranceLeft} and {@code heardAgo} are null when they do not apply or are
     * not known.
     */
    record Vehicle(String id, String type, double x, double y, String tracking, String out, double vOpt, String state, String task,
                   double speed, Double enduranceLeft, Double reserve, Double heardAgo) {
    }

    static List<Vehicle> fleet(LiveOperation.World w) {
        List<Vehicle> out = new ArrayList<>();
        Map<String, String> gone = w.controller().outOfOperation();
        for (var f : w.scenario().fleet()) {
            Point p = w.sim().position(f.id());
            var st = w.controller().status(f.id(), w.sim().now());
            out.add(new Vehicle(f.id(), f.type(), p.x(), p.y(), w.controller().tracking().get(f.id()), gone.get(f.id()), f.vehicle().vOpt(),
                    st.state(), st.task().orElse(null), w.sim().speed(f.id()), tenth(st.enduranceLeft()), tenth(st.reserve()),
                    st.heardAgo().isPresent() ? tenth(st.heardAgo().getAsDouble()) : null));
        }
        return out;
    }

    /** A mission and how far it is. */
    record MissionView(String id, String kind, long addedAt, double priority, @JsonInclude(JsonInclude.Include.NON_NULL) Double stability,
                       @JsonInclude(JsonInclude.Include.NON_NULL) Long deadline, int tasks, long done, List<double[]> geometry) {
    }

    static List<MissionView> missions(OperationModel m) {
        List<MissionView> out = new ArrayList<>();
        for (var e : m.missions()) {
            Long deadline = e.mission() instanceof org.uavta.model.TrackingMission t && t.deadline().isPresent()
                    ? t.deadline().get().millis() : null;
            List<Task> ts = m.tasksOf(e.mission().id());
            out.add(new MissionView(e.mission().id(), e.mission().kind(), e.addedAt().millis(), e.priority(),
                    e.stability().isPresent() ? e.stability().getAsDouble() : null, deadline, ts.size(),
                    ts.stream().filter(t -> t.state() == org.uavta.model.TaskState.COMPLETED).count(), xy(e.mission().geometry())));
        }
        return out;
    }

    /** A task: its state in the model, its status as the page colours it, its vehicle (null: none yet), where it is. */
    record TaskView(String id, String mission, String state, String status, String vehicle, double x, double y,
                    @JsonInclude(JsonInclude.Include.NON_NULL) double[] to) {
    }

    static List<TaskView> tasks(LiveOperation.World w) {
        List<TaskView> out = new ArrayList<>();
        OperationModel m = w.model();
        Map<String, String> planned = new java.util.HashMap<>();
        w.controller().currentPlan().ifPresent(p -> p.routes().keySet().forEach(v -> p.taskSteps(v).forEach(s -> planned.put(s.taskId(), v))));
        for (Task t : m.tasks()) {
            var rec = w.recorder().task(t.id());
            String status = switch (t.state()) {
                case COMPLETED -> rec.flatMap(ConsoleViews::outcome).orElse("done");
                case EXECUTING -> "flying";
                default -> planned.containsKey(t.id()) ? "planned" : "pending";
            };
            String vehicle = t.state() == org.uavta.model.TaskState.PENDING ? planned.get(t.id())
                    : rec.flatMap(r -> r.doneBy().or(r::plannedFor)).orElse(planned.get(t.id()));
            out.add(new TaskView(t.id(), t.missionId(), t.state().name(), status, vehicle, t.start().x(), t.start().y(),
                    t instanceof org.uavta.model.FlightTask f ? xy(f.b()) : null));
        }
        return out;
    }

    /** How a task's record says it ended, as the page names it. */
    private static java.util.Optional<String> outcome(org.uavta.record.RunRecord.TaskRecord r) {
        return r.outcome().map(o -> switch (o) {
            case DONE -> "done";
            case DONE_LATE -> "late";
            case MISSED -> "missed";
            case DROPPED -> "dropped";
            case LEFT_OUT -> "left out";
        });
    }

    /** By vehicle: the path the last plan sent it, as its way-points (the planned turns as flown), from where it was. */
    static Map<String, List<double[]>> paths(LiveOperation.World w) {
        Map<String, List<double[]>> out = new LinkedHashMap<>();
        for (var f : w.scenario().fleet()) {
            w.recorder().lastFlightPlan(f.id()).ifPresent(fp -> {
                List<double[]> line = new ArrayList<>(List.of(xy(fp.from())));
                fp.wayPoints().forEach(p -> line.add(xy(p.point())));
                out.put(f.id(), line);
            });
        }
        return out;
    }

    /** By vehicle: the flown track, at most {@code most} points each. */
    static Map<String, List<double[]>> tracks(LiveOperation.World w, int most) {
        Map<String, List<double[]>> out = new LinkedHashMap<>();
        w.recorder().tracks(most).forEach((v, pts) -> out.put(v, xy(pts)));
        return out;
    }

    /** A no-fly zone, active now or later. */
    record Zone(String id, boolean active, List<double[]> ring) {
    }

    static List<Zone> zones(OperationModel m) {
        return m.zones().stream().map(z -> new Zone(z.id(), z.activeAt(m.now()), xy(z.ring()))).toList();
    }

    /** An event as the page's log shows it; {@code alert} only for those that need attention. */
    record Event(String type, long at, String text, @JsonInclude(JsonInclude.Include.NON_NULL) String alert) {
    }

    static Event event(RunEvent e) {
        return new Event(org.uavta.record.RunEventJson.type(e), e.at().millis(), e.toString(), alert(e).orElse(null));
    }

    /** What an operator must see of an event, in words, for the alert bar; empty for the events that need no attention. */
    static java.util.Optional<String> alert(RunEvent e) {
        String text = null;
        if (e instanceof RunEvent.TasksMissed m) {
            text = m.taskIds().size() + " task(s) missed (" + m.why() + "): " + ids(m.taskIds());
        } else if (e instanceof RunEvent.TasksLeftOut l && !l.reasons().isEmpty()) {
            text = l.reasons().size() + " task(s) left out of the plan: " + l.reasons().entrySet().stream().limit(3)
                    .map(x -> x.getKey() + " (" + x.getValue() + ")").collect(java.util.stream.Collectors.joining(", "))
                    + (l.reasons().size() > 3 ? ", ..." : "");
        } else if (e instanceof RunEvent.TaskCompleted c && c.late()) {
            text = c.taskId() + " done late by " + c.vehicleId();
        } else if (e instanceof RunEvent.VehicleHeld h) {
            text = h.vehicleId() + " holds out of zone " + h.zoneId() + " until the next plan";
        } else if (e instanceof RunEvent.Incursion i) {
            text = i.vehicleId() + " entered no-fly zone " + i.zoneId();
        } else if (e instanceof RunEvent.VehicleLost l) {
            text = l.vehicleId() + " lost (" + l.why() + ")" + (l.returned().isEmpty() ? "" : ": " + l.returned().size() + " task(s) replanned");
        } else if (e instanceof RunEvent.VehicleSentHome h) {
            text = h.vehicleId() + " sent home (" + h.why() + ")";
        } else if (e instanceof RunEvent.PlanDiscarded d && !d.why().equals(RunEvent.PlanDiscarded.SUPERSEDED)) {
            text = "plan " + d.generation() + " discarded: " + d.why();
        } else if (e instanceof RunEvent.PromisesBroken b && !b.taskIds().isEmpty()) {
            text = "plan " + b.generation() + " puts off " + b.taskIds().size() + " task(s) past their promised end: " + ids(b.taskIds());
        }
        return java.util.Optional.ofNullable(text);
    }

    private static String ids(java.util.List<String> ids) {
        return ids.stream().limit(5).collect(java.util.stream.Collectors.joining(", ")) + (ids.size() > 5 ? ", ..." : "");
    }

    /** The wind plans are made for: m/s, degrees it blows from (clockwise from north), gusts m/s. */
    record WindView(double speed, double from, double gust) {
    }

    static WindView wind(org.uavta.model.Wind w) {
        return new WindView(w.speed(), w.fromDeg(), w.gust());
    }
}
