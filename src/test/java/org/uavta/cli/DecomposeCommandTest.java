package org.uavta.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.TestScenarios;

class DecomposeCommandTest {

    private static CommandLineTest.Run run(String... args) {
        return CommandLineTest.run(args);
    }

    @Test
    void printsTheTwelveMappingTasks() {
        CommandLineTest.Run r = run("decompose", TestScenarios.path("mapping").toString());
        assertThat(r.code()).isZero();
        assertThat(r.out()).contains("M1 (mapping, added at 6000 ms): 12 tasks");
        assertThat(r.out().lines().filter(l -> l.trim().startsWith("M1.s"))).hasSize(12);
    }

    @Test
    void printsJson() {
        CommandLineTest.Run r = run("decompose", "--json", TestScenarios.path("measurement").toString());
        assertThat(r.code()).isZero();
        assertThat(r.out().lines().filter(l -> l.contains("\"kind\" : \"visit\""))).hasSize(25);
    }

    @Test
    void badScenarioExitsTwoWithoutAStackTrace(@TempDir Path dir) throws Exception {
        Path p = dir.resolve("bad.json");
        Files.writeString(p, "{\"name\": \"bad\", \"spawnAt\": -1, \"fleet\": [], \"events\": 3}");
        CommandLineTest.Run r = run("decompose", p.toString());
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains(p + ": $.spawnAt: value -1 out of range: must be >= 0")
                .contains(p + ": $.fleet: the fleet needs at least one vehicle")
                .contains(p + ": $.events: expected an array, got 3")
                .contains("3 problems in " + p)
                .doesNotContain("Exception").doesNotContain("\tat ");
    }

    @Test
    void unknownFlagExitsTwo() {
        CommandLineTest.Run r = run("decompose", "--frobnicate", TestScenarios.path("mapping").toString());
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains("Unknown option: '--frobnicate'");
    }

    @Test
    void helpOfEveryCommand() {
        assertThat(run("--help").out()).contains("decompose");
        assertThat(run("decompose", "--help").out()).contains("SCENARIO");
    }
}
