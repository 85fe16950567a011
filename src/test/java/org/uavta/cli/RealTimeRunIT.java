package org.uavta.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Real-time mode: the simulation is paced to the wall clock and the plan arrives while the UAV flies. */
class RealTimeRunIT {

    @Test
    void aShortTrackingRunTakesItsSimulatedTimeOnTheWallClock(@TempDir Path dir) throws Exception {
        Path s = dir.resolve("short.json");
        Files.writeString(s, """
                {"name": "short", "spawnAt": 0, "endAt": 4000,
                 "fleet": [{"id": "UAV_1", "type": "fast", "position": [0, 0]}],
                 "events": [{"at": 0, "add": {"id": "T1", "type": "tracking", "target": [40, 0], "vMin": 12, "vMax": 18}}]}
                """);
        long t0 = System.nanoTime();
        CommandLineTest.Run r = CommandLineTest.run("run", s.toString(), "--realtime", "--t-rep", "0.5", "--budget", "300ms",
                "--no-reports");
        double wall = (System.nanoTime() - t0) / 1e9;
        assertThat(r.code()).as(r.out() + r.err()).isZero();
        assertThat(r.out()).contains("T1     tracking      1 / 1   tasks  done");
        assertThat(wall).isBetween(3.8, 8.0);
    }
}
