package org.uavta.serve;

import java.util.List;
import java.util.Map;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.uavta.control.RunEvent;
import org.uavta.model.NoFlyZone;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Task;

/** What the console's read routes answer, as JSON: the world, the fleet, the missions, tasks and zones, the replannings, the settings, an event. */
final class ConsoleViews {

    private static final ObjectMapper JSON = new ObjectMapper();

    private ConsoleViews() {
    }

    /** The operation's frame, its time, its origin on the earth and the tiles' attribution (if any). */
    static ObjectNode world(LiveOperation.World w, String tiles) {
        ObjectNode n = JSON.createObjectNode();
        n.put("scenario", w.scenario().name());
        n.put("now", w.sim().now().millis());
        n.put("xMin", w.scenario().world().xMin()).put("xMax", w.scenario().world().xMax());
        n.put("yMin", w.scenario().world().yMin()).put("yMax", w.scenario().world().yMax());
        // where the local frame lies on the Earth (the scenario's origin, or the default one), for the cursor's lon/lat
        n.putObject("frame").put("lat", w.scenario().frame().latitude()).put("lon", w.scenario().frame().longitude())
                .put("given", w.scenario().origin().isPresent());
        w.scenario().origin().ifPresent(o -> {
            n.putObject("origin").put("lat", o.latitude()).put("lon", o.longitude());
            if (tiles != null) {
                n.putObject("tiles").put("attribution", tiles.equals(Tiles.OSM) ? Tiles.OSM_ATTRIBUTION : "map tiles: "
                        + tiles.replaceAll("^(https?://[^/]+).*$", "$1"));
            }
        });
        return n;
    }

    /** The map tiles that cover the world, with their places in the local frame (none without tiles or an origin). */
    static ArrayNode tiles(LiveOperation.World w, String tiles) {
        ArrayNode out = JSON.createArrayNode();
        if (tiles != null && w.scenario().origin().isPresent()) {
            for (Tiles.Tile t : Tiles.covering(w.scenario().world(), w.scenario().origin().get(), tiles)) {
                out.addObject().put("url", t.url()).put("z", t.z()).put("x", t.x()).put("y", t.y())
                        .put("west", t.nw().x()).put("north", t.nw().y()).put("east", t.se().x()).put("south", t.se().y());
            }
        }
        return out;
    }

    static ArrayNode replannings(LiveOperation.World w) {
        ArrayNode out = JSON.createArrayNode();
        for (var r : w.recorder().replannings()) {
            ObjectNode n = out.addObject();
            n.put("generation", r.generation());
            n.put("at", r.requestedAt().millis());
            n.put("reason", r.reason());
            n.put("backend", r.backend());
            n.put("variant", r.chosen().map(v -> v.name().toLowerCase(java.util.Locale.ROOT)).orElse("none"));
            n.put("metric", r.plan().map(org.uavta.planning.Plan::thesisMetric).orElse(Double.NaN));
            n.put("planningMs", r.planningTime().toMillis());
            n.put("applied", r.applied());
            n.put("superseded", r.superseded());
            n.put("leftOut", r.unassigned().size());
        }
        return out;
    }

    static ObjectNode settings(org.uavta.control.ControllerConfig c) {
        ObjectNode n = JSON.createObjectNode();
        n.put("tRep", c.tRepSeconds());
        n.put("budgetMs", c.limits().wallClock().toMillis());
        n.put("iterations", c.limits().maxIterations());
        return n;
    }

    static ArrayNode fleet(LiveOperation.World w) {
        ArrayNode out = JSON.createArrayNode();
        Map<String, String> gone = w.controller().outOfOperation();
        for (var f : w.scenario().fleet()) {
            ObjectNode v = out.addObject();
            v.put("id", f.id());
            v.put("type", f.type());
            Point p = w.sim().position(f.id());
            v.put("x", p.x());
            v.put("y", p.y());
            v.put("tracking", w.controller().tracking().getOrDefault(f.id(), null));
            v.put("out", gone.getOrDefault(f.id(), null));
            v.put("vOpt", f.vehicle().vOpt());
            var st = w.controller().status(f.id(), w.sim().now());
            v.put("state", st.state());
            v.put("task", st.task().orElse(null));
            v.put("speed", w.sim().speed(f.id()));
            v.put("enduranceLeft", Double.isNaN(st.enduranceLeft()) ? null : Math.round(st.enduranceLeft() * 10) / 10.0);
            v.put("reserve", Math.round(st.reserve() * 10) / 10.0);
            if (st.heardAgo().isPresent()) {
                v.put("heardAgo", Math.round(st.heardAgo().getAsDouble() * 10) / 10.0);
            } else {
                v.putNull("heardAgo");
            }
        }
        return out;
    }

    static ArrayNode missions(OperationModel m) {
        ArrayNode out = JSON.createArrayNode();
        for (var e : m.missions()) {
            ObjectNode n = out.addObject();
            n.put("id", e.mission().id());
            n.put("kind", e.mission().kind());
            n.put("addedAt", e.addedAt().millis());
            n.put("priority", e.priority());
            e.stability().ifPresent(x -> n.put("stability", x));
            if (e.mission() instanceof org.uavta.model.TrackingMission t && t.deadline().isPresent()) {
                n.put("deadline", t.deadline().get().millis());
            }
            List<Task> ts = m.tasksOf(e.mission().id());
            n.put("tasks", ts.size());
            n.put("done", ts.stream().filter(t -> t.state() == org.uavta.model.TaskState.COMPLETED).count());
            ArrayNode g = n.putArray("geometry");
            e.mission().geometry().forEach(p -> g.addArray().add(p.x()).add(p.y()));
        }
        return out;
    }

    static ArrayNode tasks(LiveOperation.World w) {
        ArrayNode out = JSON.createArrayNode();
        OperationModel m = w.model();
        java.util.Map<String, String> planned = new java.util.HashMap<>();
        w.controller().currentPlan().ifPresent(p -> p.routes().keySet().forEach(v -> p.taskSteps(v).forEach(s -> planned.put(s.taskId(), v))));
        java.util.Set<String> open = new java.util.HashSet<>();
        for (Task t : m.tasks()) {
            open.add(t.id());
            ObjectNode n = out.addObject();
            n.put("id", t.id());
            n.put("mission", t.missionId());
            n.put("state", t.state().name());
            var rec = w.recorder().task(t.id());
            String status = switch (t.state()) {
                case COMPLETED -> rec.flatMap(ConsoleViews::outcome).orElse("done");
                case EXECUTING -> "flying";
                default -> planned.containsKey(t.id()) ? "planned" : "pending";
            };
            n.put("status", status);
            n.put("vehicle", t.state() == org.uavta.model.TaskState.PENDING ? planned.get(t.id())
                    : rec.flatMap(r -> r.doneBy().or(r::plannedFor)).orElse(planned.get(t.id())));
            n.put("x", t.start().x());
            n.put("y", t.start().y());
            if (t instanceof org.uavta.model.FlightTask f) {
                n.putArray("to").add(f.b().x()).add(f.b().y());
            }
        }
        return out;
    }

    /** How a task's record says it ended, as the page names it. */
    private static java.util.Optional<String> outcome(org.uavta.control.RunRecord.TaskRecord r) {
        return r.outcome().map(o -> switch (o) {
            case DONE -> "done";
            case DONE_LATE -> "late";
            case MISSED -> "missed";
            case DROPPED -> "dropped";
            case LEFT_OUT -> "left out";
        });
    }

    /** By vehicle: the path the last plan sent it, as its way-points (the planned turns as flown), from where it was. */
    static ObjectNode paths(LiveOperation.World w) {
        ObjectNode out = JSON.createObjectNode();
        for (var f : w.scenario().fleet()) {
            w.recorder().lastFlightPlan(f.id()).ifPresent(fp -> {
                ArrayNode line = out.putArray(f.id());
                line.addArray().add(fp.from().x()).add(fp.from().y());
                fp.wayPoints().forEach(p -> line.addArray().add(p.point().x()).add(p.point().y()));
            });
        }
        return out;
    }

    /** By vehicle: the flown track, at most {@code most} points each. */
    static ObjectNode tracks(LiveOperation.World w, int most) {
        ObjectNode out = JSON.createObjectNode();
        w.recorder().tracks(most).forEach((v, pts) -> {
            ArrayNode line = out.putArray(v);
            pts.forEach(p -> line.addArray().add(p.x()).add(p.y()));
        });
        return out;
    }

    static ArrayNode zones(OperationModel m) {
        ArrayNode out = JSON.createArrayNode();
        for (NoFlyZone z : m.zones()) {
            ObjectNode n = out.addObject();
            n.put("id", z.id());
            n.put("active", z.activeAt(m.now()));
            ArrayNode r = n.putArray("ring");
            z.ring().forEach(p -> r.addArray().add(p.x()).add(p.y()));
        }
        return out;
    }

    static ObjectNode event(RunEvent e) {
        ObjectNode n = JSON.createObjectNode();
        n.put("type", org.uavta.control.RunEventJson.type(e));
        n.put("at", e.at().millis());
        n.put("text", e.toString());
        alert(e).ifPresent(a -> n.put("alert", a));
        return n;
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
}
