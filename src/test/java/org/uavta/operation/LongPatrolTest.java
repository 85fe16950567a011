package org.uavta.operation;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.uavta.TestScenarios;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/**
 * A patrol whose period (600 s) is longer than the plan-ahead limit goes on to the scenario's
 * end: between two periods no task is open, and that must not end the run.
 */
class LongPatrolTest {

    @Test
    void aRunGoesOnWhileAPatrolDoes() {
        RunResult r = ScenarioRuns.of(TestScenarios.root().resolve("scenarios/jsbsim/patrol.json")).iterations(100).run();
        assertThat(r.record().tasks()).as("three periods of four segments").hasSize(12);
        assertThat(r.summary().missions()).allSatisfy(m -> assertThat(m.ok()).as(m.note()).isTrue());
    }
}
