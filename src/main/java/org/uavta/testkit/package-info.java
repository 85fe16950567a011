/**
 * A small API for users' own JUnit suites: run a scenario in the bundled simulator with a
 * fixed seed and iteration budget, and assert on what happened, fluently:
 * <pre>{@code
 * RunResult run = ScenarioRuns.of(Path.of("scenarios/tracking.json")).seed(1).iterations(1500).run();
 * RunAssert.assertThat(run)
 *         .everyPlanIsValid()
 *         .everyMissionMetItsGoal()
 *         .everyTaskFlownAsPlanned();
 * RunAssert.assertThat(run).task("T1.track").wasDoneBy("UAV_2").completedBefore(40_000);
 * RunAssert.assertThat(run).mission("T2").completedBefore(40_000);
 * RunAssert.assertThat(run).replanning(1).costAtMost(40.0);
 * }</pre>
 * Failures are {@link java.lang.AssertionError}s that say what was expected and what happened.
 * {@link org.uavta.testkit.InstanceGenerator} and {@link org.uavta.testkit.RandomOperations} make
 * reproducible random planning problems and operations for experiments of one's own.
 */
package org.uavta.testkit;
