package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.record.RunEvent;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Area;
import org.uavta.model.Constants;
import org.uavta.model.NoFlyZone;
import org.uavta.model.Point;
import org.uavta.model.TrackingMission;
import org.uavta.planning.travel.Airspace;
import org.uavta.report.folder.ReportWriter;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/**
 * The controller never sends a way-point into restricted airspace: a target tracked 30 m from a
 * zone's edge gets tracking way-points drawn within 40 m of it, some of which fall inside the zone
 * or its 20 m clearance; those are moved out (said in the events) and no vehicle enters the zone.
 */
class KeptOutOfZonesIT {

    @TempDir
    Path dir;

    @Test
    void trackingWayPointsNearAZoneAreMovedOutAndNoVehicleEntersIt() throws Exception {
        UavTypeCatalog types = UavTypeCatalog.bundled();
        UavType slow = types.type("slow").orElseThrow();
        NoFlyZone zone = NoFlyZone.always("Z", Area.rectangle(0, 0, 200, 200).vertices());
        Scenario s = new Scenario("kept-out", "tracking beside a zone", WorldBounds.THESIS, Constants.DEFAULT, AbsoluteTime.ofMillis(1000),
                List.of(new FleetEntry("slow", slow.vehicle("U1", Point.of(400, 100), slow.endurance()))),
                List.of(new ScenarioEvent.AddZone(AbsoluteTime.ZERO, zone),
                        new ScenarioEvent.AddMission(AbsoluteTime.ofMillis(2000),
                                new TrackingMission("T1", Point.of(230, 100), 2, 5, Optional.empty()), 10)),
                Optional.of(AbsoluteTime.ofMillis(400_000)));
        RunResult r = ScenarioRuns.of(s).seed(3).iterations(200).run();
        RunAssert.assertThat(r).everyPlanIsValid().neverInNoFlyZone();
        List<RunEvent.WayPointMoved> moved = r.record().events().stream().filter(e -> e instanceof RunEvent.WayPointMoved)
                .map(e -> (RunEvent.WayPointMoved) e).toList();
        assertThat(moved).as("tracking way-points drawn into the zone or its clearance").isNotEmpty();
        Airspace air = Airspace.of(List.of(zone.polygon()), Constants.DEFAULT.clearanceFor(List.of(s.fleet().get(0).vehicle())));
        for (RunEvent.WayPointMoved m : moved) {
            assertThat(air.inside(m.from())).isTrue();
            assertThat(air.inside(m.to())).as("moved to %s", m.to()).isFalse();
        }
        // the map draws the zone
        ReportWriter.write(dir, r.scenario(), r.record(), r.summary());
        assertThat(Files.readString(dir.resolve("map.svg"))).contains("no-fly Z");
    }
}
