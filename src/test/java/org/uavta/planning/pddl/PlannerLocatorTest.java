package org.uavta.planning.pddl;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;

/** Planner paths from flags, configuration and the environment. */
class PlannerLocatorTest {

    /** Planners run in a folder of their own: a relative path given by the user means the working folder's. */
    @Test
    void aRelativePathIsResolvedAgainstTheWorkingFolder() {
        PlannerLocator.Location l = PlannerLocator.locate("tools/lpg", null, "UAVTA_LPG", Map.of(), List.of(), "lpg").orElseThrow();
        assertThat(l.path()).isAbsolute().isEqualTo(Path.of("tools/lpg").toAbsolutePath().normalize());
        assertThat(l.found()).isFalse();
        assertThat(l.how()).isEqualTo("flag");
        PlannerLocator.Location e = PlannerLocator.locate(null, null, "UAVTA_LPG", Map.of("UAVTA_LPG", "./x/../lpg"), List.of(), "lpg")
                .orElseThrow();
        assertThat(e.path()).isEqualTo(Path.of("lpg").toAbsolutePath());
    }
}
