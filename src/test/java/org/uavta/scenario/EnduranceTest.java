package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.TestScenarios;
import org.uavta.record.RunEvent;
import org.uavta.record.RunRecord;
import org.uavta.testkit.ScenarioRuns;

/** Endurance as it is flown: counted from the vehicle's appearance, the reserve kept on the way home, and none left is down. */
class EnduranceTest {

    @TempDir
    Path dir;

    @Test
    void aVehicleRegistersWhenItAppearsAndItsEnduranceCountsFromThen() {
        RunRecord r = ScenarioRuns.of(TestScenarios.path("mapping")).iterations(100).until(java.time.Duration.ofSeconds(20)).run().record();
        assertThat(r.events()).filteredOn(e -> e instanceof RunEvent.VehicleRegistered).isNotEmpty()
                .allSatisfy(e -> assertThat(e.at().millis()).isEqualTo(5000));
    }

    @Test
    void aVehicleSentHomeLandsWithItsReserveLeft() {
        // attrition: UAV_3 has 120 s from its appearance at 5 s and a reserve of 12 s
        RunRecord r = ScenarioRuns.of(TestScenarios.path("attrition")).iterations(300).run().record();
        RunEvent landed = r.events().stream().filter(e -> e instanceof RunEvent.VehicleLanded l && l.vehicleId().equals("UAV_3"))
                .findFirst().orElseThrow();
        double left = 120 - (landed.at().millis() - 5000) / 1000.0;
        assertThat(left).as("endurance left when UAV_3 landed").isGreaterThanOrEqualTo(12);
    }

    @Test
    void aVehicleWhoseEnduranceRunsOutIsDownNotFlyingOn() throws Exception {
        // 8 s of endurance and a home 900 m away: sent home at once, it cannot get there
        Path p = dir.resolve("short.json");
        Files.writeString(p, """
                {"name": "short", "spawnAt": 5000, "endAt": 60000,
                 "fleet": [{"id": "UAV_1", "type": "fast", "position": [0, 0], "endurance": 8, "home": [900, 0]},
                           {"id": "UAV_2", "type": "fast", "position": [0, 100]}],
                 "events": [{"at": 6000, "add": {"id": "M1", "type": "mapping", "area": [-200, -200, 0, 0], "rez": 0.2}}]}
                """);
        RunRecord r = ScenarioRuns.of(p).iterations(100).run().record();
        RunEvent.VehicleLost down = r.events().stream().filter(e -> e instanceof RunEvent.VehicleLost l && l.vehicleId().equals("UAV_1"))
                .map(e -> (RunEvent.VehicleLost) e).findFirst().orElseThrow();
        assertThat(down.why()).isEqualTo("down: its endurance ran out");
        assertThat(down.at().millis()).isBetween(13_000L, 13_200L);
        assertThat(r.trajectories().get("UAV_1")).allSatisfy(s -> assertThat(s.at().millis()).isLessThanOrEqualTo(down.at().millis()));
    }
}
