package org.uavta.scenario;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.uavta.TestScenarios;
import org.uavta.planning.TravelModel;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;
import org.uavta.json.LoadResult;

/**
 * Every scenario of {@code scenarios/} flown under turn-aware travel keeps to its plans: over
 * all completions, completion minus planned end at most 1 s at the 90th percentile and 3 s at
 * the worst (what {@code uavta bench drift} prints, there with 3000 iterations).
 */
class TurnAwareDriftIT {

    static Stream<String> scenarios() throws IOException {
        try (Stream<Path> files = Files.list(TestScenarios.root().resolve("scenarios"))) {
            return files.filter(f -> f.toString().endsWith(".json"))
                    .filter(f -> ScenarioLoader.load(f) instanceof LoadResult.Loaded<?>)
                    .map(f -> f.getFileName().toString().replace(".json", "")).sorted().toList().stream();
        }
    }

    @ParameterizedTest
    @MethodSource("scenarios")
    void theFlightsKeepToTheirPlans(String name) {
        RunResult r = ScenarioRuns.of(TestScenarios.path(name)).seed(1).iterations(1500).travel(TravelModel.TURN_AWARE).run();
        RunAssert.assertThat(r).everyPlanIsValid().driftAtMost(1.0, 3.0);
    }
}
