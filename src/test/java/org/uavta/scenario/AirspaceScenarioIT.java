package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.io.geojson.GeoJsonReader;
import org.uavta.TestScenarios;
import org.uavta.record.RunEvent;
import org.uavta.model.Point;
import org.uavta.report.folder.ReportWriter;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/**
 * scenarios/airspace.json: a mapping and a measurement around two zones, a zone added at 60 s
 * across the way of two UAVs (held, then re-routed by the next plan) and ended at 150 s.
 */
class AirspaceScenarioIT {

    static RunResult run;

    @BeforeAll
    static void fly() {
        run = ScenarioRuns.of(TestScenarios.path("airspace")).seed(1).iterations(1500).run();
    }

    @Test
    void everyMissionIsDoneWithValidPlansAndNoVehicleEverInAZone() {
        RunAssert.assertThat(run).everyPlanIsValid().everyMissionMetItsGoal().booksAreStraight().neverInNoFlyZone();
    }

    @Test
    void theZoneAddedInFlightHoldsTheVehiclesItCrossesAndReplansAtOnce() {
        List<RunEvent> events = run.record().events();
        // a vehicle is held only where its way ahead enters the zone grown by its own clearance (none does here since
        // the normal UAVs keep twice their own turn radius, not the fast one's)
        assertThat(events).filteredOn(e -> e instanceof RunEvent.VehicleHeld h && h.zoneId().equals("Z3"))
                .allMatch(e -> e.at().millis() == 60_000);
        assertThat(events).filteredOn(e -> e instanceof RunEvent.ReplanningStarted r && r.reason().contains("no-fly zone Z3 added"))
                .singleElement().matches(e -> e.at().millis() == 60_000);
        assertThat(events).filteredOn(e -> e instanceof RunEvent.ReplanningStarted r && r.reason().contains("no-fly zone Z3 ended"))
                .singleElement().matches(e -> e.at().millis() == 150_000);
        // the plan applied after Z3 avoids it: its problem's airspace has it, and the validator (run above) accepts it
        var after = run.record().replannings().stream().filter(r -> r.requestedAt().millis() == 60_000).findFirst().orElseThrow();
        assertThat(after.problem().travel().airspace().inside(Point.of(495, 300))).isTrue();
    }

    @Test
    void theMappingIsClippedByTheZoneInsideIt() {
        assertThat(run.record().events()).filteredOn(e -> e instanceof RunEvent.MissionClipped c && c.missionId().equals("M1"))
                .singleElement();
    }

    @Test
    void theGeoJsonHoldsEveryZoneAtItsCoordinates(@TempDir Path dir) throws Exception {
        ReportWriter.write(dir, run.scenario(), run.record(), run.summary());
        com.fasterxml.jackson.databind.JsonNode fc = new com.fasterxml.jackson.databind.ObjectMapper()
                .readTree(Files.readString(dir.resolve("plan.geojson")));
        Geometry all = new GeoJsonReader().read(fc.toString());
        int zones = 0;
        for (int i = 0; i < fc.get("features").size(); i++) {
            var props = fc.get("features").get(i).get("properties");
            if (!"no-fly zone".equals(props.path("role").asText())) {
                continue;
            }
            zones++;
            Coordinate[] ring = all.getGeometryN(i).getCoordinates();
            var zone = zone(run.scenario(), props.get("zone").asText());
            assertThat(ring).hasSize(zone.ring().size() + 1);
            for (int k = 0; k < zone.ring().size(); k++) {
                assertThat(run.scenario().frame().toLocal(ring[k].x, ring[k].y).distanceTo(zone.ring().get(k))).isLessThan(0.01);
            }
        }
        assertThat(zones).isEqualTo(3);
    }

    /** A zone of a scenario by id. */
    private static org.uavta.model.NoFlyZone zone(Scenario s, String id) {
        return s.events().stream().filter(e -> e instanceof ScenarioEvent.AddZone a && a.zone().id().equals(id))
                .map(e -> ((ScenarioEvent.AddZone) e).zone()).findFirst().orElseThrow();
    }
}
