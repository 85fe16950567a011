package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.uavta.report.folder.ReportWriter;
import org.uavta.TestScenarios;
import org.uavta.record.RunEvent;
import org.uavta.report.RunSummary;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/**
 * scenarios/attrition.json: a tracking and a mapping while UAV_1, tracking, is lost at 60 s and
 * rejoins at 120 s, UAV_3 runs short of endurance and goes home, and UAV_4's link is down for 12 s.
 */
class AttritionScenarioIT {

    static RunResult run;

    @BeforeAll
    static void fly() {
        run = ScenarioRuns.of(TestScenarios.path("attrition")).seed(1).iterations(1500).run();
    }

    private static <T extends RunEvent> List<T> events(Class<T> kind) {
        return run.record().events().stream().filter(kind::isInstance).map(kind::cast).toList();
    }

    @Test
    void theMissionsAreMetWithValidPlansAndStraightBooks() {
        RunAssert.assertThat(run).everyPlanIsValid().everyMissionMetItsGoal().booksAreStraight().neverInNoFlyZone()
                .nothingPlannedForVehiclesOut().neverBelowReserve();
    }

    @Test
    void theLostTrackersTrackingIsHandedOverAndItsTasksAreDoneByOthers() {
        RunEvent.VehicleLost lost = events(RunEvent.VehicleLost.class).get(0);
        assertThat(lost.vehicleId()).isEqualTo("UAV_1");
        assertThat(lost.at().millis()).isEqualTo(60_000);
        assertThat(events(RunEvent.TrackingHandedOver.class)).singleElement()
                .matches(h -> h.fromVehicle().equals("UAV_1") && h.missionId().equals("T1") && h.at().millis() == 60_000);
        assertThat(run.record().tasks().get("T1.track.h1").doneBy()).isPresent();
        assertThat(run.record().events()).filteredOn(e -> e instanceof RunEvent.ReplanningStarted r && r.reason().contains("UAV_1 lost"))
                .singleElement().matches(e -> e.at().millis() == 60_000);
        for (String t : lost.returned()) {
            assertThat(run.record().tasks().get(t).doneBy()).as(t).isPresent();
        }
    }

    @Test
    void theShortEnduranceVehicleGoesHomeMidMissionAndLands() {
        RunEvent.VehicleSentHome home = events(RunEvent.VehicleSentHome.class).get(0);
        assertThat(home.vehicleId()).isEqualTo("UAV_3");
        assertThat(home.why()).startsWith("endurance:");
        long mappingDone = run.record().tasksOf("M1").stream().mapToLong(t -> t.completedAt().orElseThrow().millis()).max().orElseThrow();
        assertThat(home.at().millis()).isLessThan(mappingDone);
        assertThat(events(RunEvent.VehicleLanded.class)).singleElement()
                .matches(l -> l.vehicleId().equals("UAV_3") && l.where().equals(home.home()));
    }

    @Test
    void theLostVehicleRejoinsAndALinkLossTakesAVehicleOutUntilItIsHeardAgain() {
        assertThat(events(RunEvent.VehicleRejoined.class)).singleElement().matches(j -> j.at().millis() == 120_000);
        List<RunEvent.VehicleLost> lost = events(RunEvent.VehicleLost.class);
        assertThat(lost).hasSize(2);
        assertThat(lost.get(1).vehicleId()).isEqualTo("UAV_4");
        assertThat(lost.get(1).why()).startsWith("link lost");
        // 5 s of silence after the link went down at 150 s, within a step
        assertThat(lost.get(1).at().millis()).isBetween(155_000L, 155_200L);
        assertThat(events(RunEvent.LinkRestored.class)).singleElement().matches(k -> k.vehicleId().equals("UAV_4")
                && k.at().millis() == 162_000);
    }

    @Test
    void theSummaryTellsWhatHappenedToTheFleet() {
        List<RunSummary.FleetLine> fleet = run.summary().fleet();
        assertThat(fleet).extracting(RunSummary.FleetLine::what).anyMatch(w -> w.startsWith("lost"))
                .anyMatch(w -> w.startsWith("sent home")).anyMatch(w -> w.startsWith("landed")).anyMatch(w -> w.startsWith("rejoined"))
                .anyMatch(w -> w.contains("handed over")).anyMatch(w -> w.startsWith("heard again"));
    }

    /** The reports show it too: the timeline marks each fault on its UAV's row, the map where it happened. */
    @Test
    void theTimelineAndTheMapMarkTheFaults(@org.junit.jupiter.api.io.TempDir java.nio.file.Path dir) throws Exception {
        org.uavta.report.folder.ReportWriter.write(dir, run.scenario(), run.record(), run.summary());
        String timeline = java.nio.file.Files.readString(dir.resolve("timeline.svg"));
        for (String mark : List.of(">link lost<", ">link back<", ">sent home<", ">landed<", ">rejoined<",
                ">lost, T1 handed over (T1.track.h1)<")) {
            assertThat(timeline).as("timeline mark %s", mark).contains(mark);
        }
        String map = java.nio.file.Files.readString(dir.resolve("map.svg"));
        assertThat(map).contains(">UAV_1 lost 60 s<").contains(">UAV_3 landed ").contains(">UAV_1 rejoined 120 s<");
    }
}
