package org.uavta.testkit;

import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.uavta.TestScenarios;

/** The test API fails when it should, with messages that say what happened. */
class RunAssertTest {

    static RunResult tracking;

    @BeforeAll
    static void run() {
        tracking = ScenarioRuns.of(TestScenarios.path("tracking")).seed(1).iterations(300).run();
    }

    @Test
    void passesOnTheTruth() {
        RunAssert.assertThat(tracking).everyPlanIsValid().everyMissionMetItsGoal().everyTaskFlownAsPlanned()
                .task("T1.track").wasDoneBy("UAV_2").completedBefore(40_000).and()
                .mission("T2").metItsGoal().completedBefore(40_000).and()
                .replanning(1).wasApplied().costAtMost(46);
    }

    @Test
    void failsOnAWrongVehicleATimeAndACost() {
        assertThatThrownBy(() -> RunAssert.assertThat(tracking).task("T1.track").wasDoneBy("UAV_1"))
                .isInstanceOf(AssertionError.class).hasMessage("task T1.track: expected to be done by UAV_1, but it was done by UAV_2");
        assertThatThrownBy(() -> RunAssert.assertThat(tracking).task("T1.track").completedBefore(10_000))
                .isInstanceOf(AssertionError.class).hasMessageStartingWith("task T1.track: expected to be completed by 10000 ms, but it was completed at");
        assertThatThrownBy(() -> RunAssert.assertThat(tracking).replanning(1).costAtMost(1))
                .isInstanceOf(AssertionError.class).hasMessageStartingWith("replanning 1: expected a cost of at most 1.000, got");
        assertThatThrownBy(() -> RunAssert.assertThat(tracking).task("nope"))
                .isInstanceOf(AssertionError.class).hasMessageStartingWith("no task nope in the run");
        assertThatThrownBy(() -> RunAssert.assertThat(tracking).replanning(9))
                .isInstanceOf(AssertionError.class).hasMessage("no replanning 9 (there were 1)");
    }

    @Test
    void aMissionCutShortFails() {
        RunResult cut = ScenarioRuns.of(TestScenarios.path("mapping")).iterations(300).until(java.time.Duration.ofSeconds(40)).run();
        assertThatThrownBy(() -> RunAssert.assertThat(cut).everyMissionMetItsGoal())
                .isInstanceOf(AssertionError.class).hasMessageContaining("mission M1 (mapping) failed");
    }
}
