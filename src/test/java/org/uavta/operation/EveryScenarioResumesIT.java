package org.uavta.operation;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.uavta.TestScenarios;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/**
 * Every bundled scenario, under the command line's defaults, stopped as by a crash at five moments
 * of its time and resumed from its journal alone: the resumed run reports the whole
 * operation with straight books, valid plans, no flight in a zone, nothing planned for a vehicle
 * out and no task flown by two vehicles at once.
 */
class EveryScenarioResumesIT {

    static Stream<Arguments> stops() throws IOException {
        List<Arguments> out = new ArrayList<>();
        try (Stream<Path> files = Files.list(TestScenarios.path("mapping").getParent())) {
            for (Path f : files.filter(p -> p.toString().endsWith(".json") && !p.getFileName().toString().endsWith("-types.json"))
                    .sorted().toList()) {
                String name = f.getFileName().toString().replace(".json", "");
                long end = TestScenarios.load(name).endAt().orElseThrow().millis();
                // moments off the simulator's 0.1 s steps too, as a kill comes
                for (double share : new double[]{0.1, 0.2, 0.35, 0.5, 0.75}) {
                    out.add(Arguments.of(name, Math.max(6_037, (long) (end * share) + 37)));
                }
            }
        }
        return out.stream();
    }

    @ParameterizedTest(name = "{0} stopped at {1} ms")
    @MethodSource("stops")
    void aStoppedRunOfEveryScenarioGoesOnFromItsJournal(String name, long stopMs) {
        RunResult r = ScenarioRuns.of(TestScenarios.path(name)).seed(7).iterations(150).runWithRestartAt(Duration.ofMillis(stopMs));
        RunAssert a = RunAssert.assertThat(r).booksAreStraight().neverInNoFlyZone().nothingPlannedForVehiclesOut()
                .noTaskFlownByTwoVehicles();
        if (!r.record().replannings().isEmpty()) {
            a.everyPlanIsValid();
        }
    }
}
