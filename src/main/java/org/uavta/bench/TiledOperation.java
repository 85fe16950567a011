package org.uavta.bench;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.uavta.json.LoadResult;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioLoader;

/**
 * A larger operation made of copies of a scenario side by side: each copy's fleet, missions and
 * operator actions shifted east by {@code spacing} metres from the one before, the ids suffixed
 * by the copy's letter, and as many fast UAVs as needed to reach the fleet size added in the
 * middle. Reproducible, and read back by the scenario loader, so it is checked as a file is.
 */
public final class TiledOperation {

    private TiledOperation() {
    }

    /**
     * {@code copies} copies of {@code base} (read from JSON) {@code spacing} m apart, with a fleet of {@code fleet} UAVs.
     *
     * @throws IllegalArgumentException if the base has no JSON source, or the fleet is smaller than the copies' fleets
     */
    public static Scenario of(Scenario base, String name, int copies, double spacing, int fleet) {
        ObjectNode src = (ObjectNode) base.source().orElseThrow(() -> new IllegalArgumentException("scenario " + base.name()
                + " was made in code: no JSON to copy"));
        ObjectNode out = src.deepCopy();
        out.put("name", name);
        out.put("description", copies + " copies of " + base.name() + " side by side, " + spacing + " m apart, " + fleet + " UAVs");
        ArrayNode uavs = out.putArray("fleet");
        ArrayNode events = out.putArray("events");
        double first = -spacing * (copies - 1) / 2;
        for (int c = 0; c < copies; c++) {
            String tag = String.valueOf((char) ('a' + c));
            double dx = first + c * spacing;
            for (JsonNode f : src.path("fleet")) {
                ObjectNode g = ((ObjectNode) f).deepCopy();
                g.put("id", g.path("id").asText() + tag);
                shiftPoint(g, "position", dx);
                shiftPoint(g, "home", dx);
                uavs.add(g);
            }
            for (JsonNode e : src.path("events")) {
                ObjectNode g = ((ObjectNode) e).deepCopy();
                if (g.has("add")) {
                    ObjectNode m = (ObjectNode) g.get("add");
                    m.put("id", m.path("id").asText() + tag);
                    shiftPoint(m, "target", dx);
                    shiftPoints(m, "route", dx);
                    JsonNode area = m.get("area");
                    if (area != null && area.size() == 4 && area.get(0).isNumber()) {
                        ArrayNode box = (ArrayNode) area;
                        box.set(0, box.get(0).asDouble() + dx);
                        box.set(2, box.get(2).asDouble() + dx);
                    } else {
                        shiftPoints(m, "area", dx);
                    }
                } else if (g.has("end")) {
                    g.put("end", g.path("end").asText() + tag);
                }
                events.add(g);
            }
        }
        for (int k = uavs.size(); k < fleet; k++) {
            uavs.addObject().put("id", "X" + (k + 1)).put("type", "fast").putArray("position").add(0).add(-400 + (40 * k) % 800);
        }
        if (uavs.size() > fleet) {
            throw new IllegalArgumentException("the copies' fleets hold " + uavs.size() + " UAVs, more than " + fleet);
        }
        var world = base.world();
        out.putObject("world").put("xMin", world.xMin() + first).put("xMax", world.xMax() - first).put("yMin", world.yMin())
                .put("yMax", world.yMax());
        LoadResult<Scenario> r = ScenarioLoader.read(name, out, null);
        if (r instanceof LoadResult.Rejected<Scenario> rej) {
            throw new IllegalArgumentException(name + ": " + rej.problems());
        }
        return ((LoadResult.Loaded<Scenario>) r).value();
    }

    private static void shiftPoint(ObjectNode o, String key, double dx) {
        JsonNode p = o.get(key);
        if (p instanceof ArrayNode a && a.size() == 2) {
            a.set(0, a.get(0).asDouble() + dx);
        }
    }

    private static void shiftPoints(ObjectNode o, String key, double dx) {
        JsonNode ps = o.get(key);
        if (ps instanceof ArrayNode a) {
            for (JsonNode p : a) {
                if (p instanceof ArrayNode q && q.size() == 2) {
                    q.set(0, q.get(0).asDouble() + dx);
                }
            }
        }
    }
}
