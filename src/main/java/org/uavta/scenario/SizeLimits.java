package org.uavta.scenario;

import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import org.uavta.model.Constants;

/** The size limits of a scenario's constants (events, zones, points), checked on its raw tree. */
final class SizeLimits {

    private SizeLimits() {
    }

    /**
     * Whether the raw file keeps the size limits of its constants (events, zones, points of a
     * polygon or route), checked on the tree before anything is built, so that a huge input is
     * refused in milliseconds; reports each one it breaks.
     */
    static boolean kept(JsonInput in, JsonNode tree, Constants c) {
        boolean ok = true;
        JsonNode events = tree.path("events");
        if (events.isArray() && events.size() > c.maxEvents()) {
            in.report("$.events", String.format(java.util.Locale.ROOT, "%,d events, more than the %,d a scenario may hold"
                    + " (constants.maxEvents)", events.size(), c.maxEvents()));
            return false;
        }
        JsonNode declared = tree.path("noFlyZones");
        int zones = declared.isArray() ? declared.size() : 0;
        List<String> polygons = new ArrayList<>();
        List<JsonNode> shapes = new ArrayList<>();
        for (int i = 0; i < zones; i++) {
            polygons.add("$.noFlyZones[" + i + "].area");
            shapes.add(declared.get(i).path("area"));
        }
        for (int i = 0; events.isArray() && i < events.size(); i++) {
            JsonNode e = events.get(i);
            if (e.has("addZone")) {
                zones++;
                polygons.add("$.events[" + i + "].addZone.area");
                shapes.add(e.path("addZone").path("area"));
            }
            for (String k : List.of("area", "route")) {
                polygons.add("$.events[" + i + "].add." + k);
                shapes.add(e.path("add").path(k));
            }
        }
        if (zones > c.maxZones()) {
            in.report("$.noFlyZones", String.format(java.util.Locale.ROOT, "%,d no-fly zones (declared and added), more than the %,d an"
                    + " operation may have (constants.maxZones)", zones, c.maxZones()));
            ok = false;
        }
        for (int i = 0; i < shapes.size(); i++) {
            if (shapes.get(i).isArray() && shapes.get(i).size() > c.maxVertices()) {
                in.report(polygons.get(i), String.format(java.util.Locale.ROOT, "%,d points, more than the %,d a polygon or route may have"
                        + " (constants.maxVertices)", shapes.get(i).size(), c.maxVertices()));
                ok = false;
            }
        }
        return ok;
    }
}
