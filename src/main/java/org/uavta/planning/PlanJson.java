package org.uavta.planning;

import java.io.IOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.json.StrictJson;

/**
 * Plans as JSON, and back; reading a plan back gives an equal plan.
 * <pre>{@code
 * {"offsetMs": 21000,
 *  "routes": {"UAV_1": [{"type": "move", "from": [500, -200], "to": [-450, -387.5], "start": 0, "duration": 31.9},
 *                       {"type": "task", "task": "M1.s1.p1", "from": [...], "to": [...], "start": 31.9, "duration": 7.8},
 *                       {"type": "wait", "at": [...], "start": 39.7, "duration": 2}]},
 *  "unassigned": [{"task": "T9.track", "reason": "NO_CAPABLE_VEHICLE", "detail": "..."}]}
 * }</pre>
 */
public final class PlanJson {

    private static final ObjectMapper MAPPER = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    private PlanJson() {
    }

    /** The plan as a JSON tree. */
    public static ObjectNode toTree(Plan plan) {
        ObjectNode root = MAPPER.createObjectNode();
        root.put("offsetMs", plan.timeline().offset().millis());
        ObjectNode routes = root.putObject("routes");
        plan.routes().forEach((vid, elements) -> {
            ArrayNode arr = routes.putArray(vid);
            for (PlanElement e : elements) {
                ObjectNode n = arr.addObject();
                if (e instanceof PlanElement.TaskStep t) {
                    n.put("type", "task");
                    n.put("task", t.taskId());
                    point(n.putArray("from"), t.from());
                    point(n.putArray("to"), t.to());
                } else if (e instanceof PlanElement.Move m) {
                    n.put("type", "move");
                    point(n.putArray("from"), m.from());
                    point(n.putArray("to"), m.to());
                } else {
                    n.put("type", "wait");
                    point(n.putArray("at"), e.from());
                }
                n.put("start", e.start());
                n.put("duration", e.duration());
            }
        });
        ArrayNode un = root.putArray("unassigned");
        for (Unassigned u : plan.unassigned()) {
            un.addObject().put("task", u.taskId()).put("reason", u.reason().name()).put("detail", u.detail());
        }
        return root;
    }

    /** The plan as indented JSON text. */
    public static String write(Plan plan) {
        try {
            return MAPPER.writeValueAsString(toTree(plan));
        } catch (IOException e) {
            throw new IllegalStateException("cannot write a plan as JSON", e);
        }
    }

    /**
     * Reads a plan written by {@link #write}.
     *
     * @throws IllegalArgumentException naming the JSON path of the first problem
     */
    public static Plan read(String json) {
        JsonNode root;
        try {
            root = StrictJson.READER.readTree(json);
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException("$: " + StrictJson.notValid(e), e);
        }
        return fromTree(root);
    }

    /**
     * Reads a plan from a JSON tree.
     *
     * @throws IllegalArgumentException naming the JSON path of the first problem
     */
    public static Plan fromTree(JsonNode root) {
        Timeline tl = Timeline.startingAt(AbsoluteTime.ofMillis(require(root, "offsetMs", "$").asLong()));
        Map<String, List<PlanElement>> routes = new LinkedHashMap<>();
        JsonNode rs = require(root, "routes", "$");
        for (Map.Entry<String, JsonNode> e : rs.properties()) {
            List<PlanElement> list = new ArrayList<>();
            int i = 0;
            for (JsonNode n : e.getValue()) {
                String p = "$.routes." + e.getKey() + "[" + i++ + "]";
                double start = number(n, "start", p);
                double duration = number(n, "duration", p);
                String type = require(n, "type", p).asText();
                list.add(switch (type) {
                    case "task" -> new PlanElement.TaskStep(require(n, "task", p).asText(), point(n, "from", p), point(n, "to", p), start, duration);
                    case "move" -> new PlanElement.Move(point(n, "from", p), point(n, "to", p), start, duration);
                    case "wait" -> new PlanElement.Wait(point(n, "at", p), start, duration);
                    default -> throw new IllegalArgumentException(p + ".type: unknown element type \"" + type + "\" (known: task, move, wait)");
                });
            }
            routes.put(e.getKey(), list);
        }
        List<Unassigned> un = new ArrayList<>();
        JsonNode us = root.get("unassigned");
        if (us != null) {
            int i = 0;
            for (JsonNode n : us) {
                String p = "$.unassigned[" + i++ + "]";
                String reason = require(n, "reason", p).asText();
                try {
                    un.add(new Unassigned(require(n, "task", p).asText(), Unassigned.Reason.valueOf(reason),
                            n.path("detail").asText("")));
                } catch (IllegalArgumentException ex) {
                    throw new IllegalArgumentException(p + ".reason: unknown reason \"" + reason + "\"", ex);
                }
            }
        }
        return new Plan(tl, routes, un);
    }

    private static JsonNode require(JsonNode n, String key, String path) {
        JsonNode v = n == null ? null : n.get(key);
        if (v == null || v.isNull()) {
            throw new IllegalArgumentException(path + "." + key + ": missing field \"" + key + "\"");
        }
        return v;
    }

    private static double number(JsonNode n, String key, String path) {
        JsonNode v = require(n, key, path);
        if (!v.isNumber()) {
            throw new IllegalArgumentException(path + "." + key + ": expected a number, got " + v);
        }
        return v.doubleValue();
    }

    private static Point point(JsonNode n, String key, String path) {
        JsonNode v = require(n, key, path);
        if (!v.isArray() || v.size() != 2 || !v.get(0).isNumber() || !v.get(1).isNumber()) {
            throw new IllegalArgumentException(path + "." + key + ": expected a point [x, y], got " + v);
        }
        return Point.of(v.get(0).doubleValue(), v.get(1).doubleValue());
    }

    private static void point(ArrayNode arr, Point p) {
        arr.add(p.x());
        arr.add(p.y());
    }
}
