package org.uavta.scenario;

import java.util.List;
import java.util.Objects;
import java.util.Optional;

import org.uavta.model.AbsoluteTime;
import org.uavta.model.Constants;

/**
 * A scenario: the world, the fleet and the operator's timed actions, as in the thesis'
 * experiments (chapter 8).
 *
 * @param name        short name
 * @param description what it shows
 * @param world       bounds of the world
 * @param constants   constants of the operation
 * @param spawnAt     when the fleet appears
 * @param fleet       the vehicles
 * @param events      the operator's actions, in time order
 * @param endAt       when the run stops at the latest; empty: when every task is done
 * @param origin      where the local frame's origin is on the Earth, if the scenario says
 * @param source      the JSON it was read from, self-contained (its {@code uavTypes} written in
 *                    place), if it was read from JSON: what an operation journal records of it
 */
public record Scenario(String name, String description, WorldBounds world, Constants constants, AbsoluteTime spawnAt,
                       List<FleetEntry> fleet, List<ScenarioEvent> events, Optional<AbsoluteTime> endAt, Optional<GeoFrame> origin,
                       Optional<com.fasterxml.jackson.databind.JsonNode> source) {

    /** A scenario made in code, not read from JSON. */
    public Scenario(String name, String description, WorldBounds world, Constants constants, AbsoluteTime spawnAt,
                    List<FleetEntry> fleet, List<ScenarioEvent> events, Optional<AbsoluteTime> endAt, Optional<GeoFrame> origin) {
        this(name, description, world, constants, spawnAt, fleet, events, endAt, origin, Optional.empty());
    }

    /** A scenario placed nowhere in particular ({@link GeoFrame#DEFAULT} for its maps). */
    public Scenario(String name, String description, WorldBounds world, Constants constants, AbsoluteTime spawnAt,
                    List<FleetEntry> fleet, List<ScenarioEvent> events, Optional<AbsoluteTime> endAt) {
        this(name, description, world, constants, spawnAt, fleet, events, endAt, Optional.empty());
    }

    /** Every no-fly zone its events add, in order, each ending where an event removes it. */
    public List<org.uavta.model.NoFlyZone> zones() {
        java.util.Map<String, org.uavta.model.NoFlyZone> zs = new java.util.LinkedHashMap<>();
        for (ScenarioEvent e : events) {
            if (e instanceof ScenarioEvent.AddZone a) {
                zs.put(a.zone().id(), a.zone());
            } else if (e instanceof ScenarioEvent.EndZone end && zs.containsKey(end.zoneId())) {
                zs.put(end.zoneId(), zs.get(end.zoneId()).endingAt(end.at()));
            }
        }
        return List.copyOf(zs.values());
    }

    /** The v_opt of its slowest fixed-wing (a vehicle that cannot hover); empty when it has none. */
    public java.util.OptionalDouble slowestFixedWingSpeed() {
        return fleet.stream().map(FleetEntry::vehicle).filter(v -> !v.canHover()).mapToDouble(org.uavta.model.Vehicle::vOpt).min();
    }

    /** The wind of its events: each change, in order ({@link ScenarioEvent.SetWind}); empty for still air throughout. */
    public List<ScenarioEvent.SetWind> winds() {
        return events.stream().filter(ScenarioEvent.SetWind.class::isInstance).map(ScenarioEvent.SetWind.class::cast).toList();
    }

    /**
     * This scenario with {@code wind} blowing throughout in place of its own (its wind and its
     * {@code addWind} events): what a study of a scenario in wind flies. Its source says so too.
     */
    public Scenario withWind(org.uavta.model.Wind wind) {
        List<ScenarioEvent> es = new java.util.ArrayList<>();
        es.add(new ScenarioEvent.SetWind(AbsoluteTime.ZERO, wind));
        events.stream().filter(e -> !(e instanceof ScenarioEvent.SetWind)).forEach(es::add);
        Optional<com.fasterxml.jackson.databind.JsonNode> src = source.map(n -> {
            com.fasterxml.jackson.databind.node.ObjectNode o = (com.fasterxml.jackson.databind.node.ObjectNode) n.deepCopy();
            o.putObject("wind").put("speed", wind.speed()).put("from", wind.fromDeg()).put("gust", wind.gust());
            if (o.path("events").isArray()) {
                com.fasterxml.jackson.databind.node.ArrayNode kept = o.arrayNode();
                o.path("events").forEach(e -> {
                    if (!e.has("addWind")) {
                        kept.add(e);
                    }
                });
                o.set("events", kept);
            }
            return o;
        });
        return new Scenario(name, description, world, constants, spawnAt, fleet, es, endAt, origin, src);
    }

    /** The frame that places it on the Earth: its origin, or {@link GeoFrame#DEFAULT}. */
    public GeoFrame frame() {
        return origin.orElse(GeoFrame.DEFAULT);
    }

    public Scenario {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(description, "description");
        Objects.requireNonNull(world, "world");
        Objects.requireNonNull(constants, "constants");
        Objects.requireNonNull(spawnAt, "spawnAt");
        fleet = List.copyOf(fleet);
        events = List.copyOf(events);
        Objects.requireNonNull(endAt, "endAt");
        Objects.requireNonNull(origin, "origin");
        source = source.map(com.fasterxml.jackson.databind.JsonNode::deepCopy);
    }

    /** The JSON it was read from (a copy), if any. */
    @Override
    public Optional<com.fasterxml.jackson.databind.JsonNode> source() {
        return source.map(com.fasterxml.jackson.databind.JsonNode::deepCopy);
    }
}
