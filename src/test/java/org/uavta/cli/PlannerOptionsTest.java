package org.uavta.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;

import org.junit.jupiter.api.Test;
import org.uavta.planning.SolveLimits;

import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;

/** The command line's planning defaults are the library's, so the suites that run those run what a user gets. */
class PlannerOptionsTest {

    @Command(name = "probe")
    static final class Probe {
        @Mixin
        PlannerOptionsMixin planning;
    }

    private static SolveLimits parsed(String... args) {
        Probe p = new Probe();
        new CommandLine(p).parseArgs(args);
        return p.planning.options.limits();
    }

    @Test
    void withNoOptionTheLimitsAreSolveLimitsCommandLine() {
        assertThat(parsed()).isEqualTo(SolveLimits.commandLine());
        assertThat(SolveLimits.commandLine().maxIterations()).as("no iteration budget").isEqualTo(Long.MAX_VALUE);
        assertThat(parsed("--budget", "5s", "--threads", "1")).isEqualTo(SolveLimits.commandLine()
                .withWallClock(Duration.ofSeconds(5)).withThreads(1));
    }
}
