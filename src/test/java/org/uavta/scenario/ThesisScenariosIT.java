package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.uavta.TestScenarios;
import org.uavta.record.RunEvent;
import org.uavta.record.RunRecord;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;
import org.uavta.planning.PlanJson;
import org.uavta.planning.TravelModel;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/**
 * The six experiments of the thesis (chapter 8) flown in the bundled simulator, in virtual
 * time with a fixed seed, through the test API users get ({@link ScenarioRuns}, {@link RunAssert}):
 * under the command line's defaults (the embedded planner's warm start, turn-aware travel, fly-by
 * turns) with an iteration budget, under the thesis' straight lines, and under the command line's
 * own wall-clock limits, each with its thesis outcome.
 */
class ThesisScenariosIT {

    static RunResult run(String name, long seed) {
        return run(name, seed, TravelModel.TURN_AWARE);
    }

    static RunResult run(String name, long seed, TravelModel travel) {
        return ScenarioRuns.of(TestScenarios.path(name)).seed(seed).iterations(1500).travel(travel).run();
    }

    /** The six experiments of chapter 8. */
    private static final List<String> SIX = List.of("mapping", "tracking", "search", "patrol", "measurement", "replan");

    static Stream<Arguments> thesisScenarios() {
        return SIX.stream()
                .flatMap(n -> Stream.of(Arguments.of(n, TravelModel.TURN_AWARE), Arguments.of(n, TravelModel.STRAIGHT_LINE)));
    }

    @ParameterizedTest(name = "{0} {1}")
    @MethodSource("thesisScenarios")
    void everyMissionIsDoneAsPlannedWithValidPlans(String name, TravelModel travel) {
        RunAssert.assertThat(run(name, 1, travel))
                .everyPlanIsValid()
                .everyMissionMetItsGoal()
                .everyTaskFlownAsPlanned()
                .booksAreStraight()
                .neverInNoFlyZone();
    }

    @ParameterizedTest
    @MethodSource("bothTravelModels")
    void searchFliesInFormation(TravelModel travel) {
        assertFormation(run("search", 1, travel).record());
    }

    private static void assertFormation(RunRecord r) {
        List<Long> starts = r.tasksOf("S1").stream().map(t -> t.startedAt().orElseThrow().millis()).toList();
        assertThat(starts).hasSize(4).allSatisfy(s -> assertThat(s).isBetween(70_000L, 70_500L));
        assertThat(r.tasksOf("S1").stream().map(t -> t.doneBy().orElseThrow()).distinct()).hasSize(4);
    }

    static Stream<TravelModel> bothTravelModels() {
        return Stream.of(TravelModel.TURN_AWARE, TravelModel.STRAIGHT_LINE);
    }

    @ParameterizedTest
    @MethodSource("bothTravelModels")
    void trackingGivesT1ToUav2AndT2ToUav3WhoStayOnTarget(TravelModel travel) {
        assertTrackingOutcome(run("tracking", 1, travel));
    }

    private static void assertTrackingOutcome(RunResult run) {
        RunAssert.assertThat(run)
                .task("T1.track").wasDoneBy("UAV_2").completedBefore(40_000).and()
                .task("T2.track").wasDoneBy("UAV_3").completedBefore(40_000);
        assertStaysOnTarget(run.record(), "T1", "UAV_2", Point.of(-50, 200));
        assertStaysOnTarget(run.record(), "T2", "UAV_3", Point.of(100, -100));
    }

    private static void assertStaysOnTarget(RunRecord r, String mission, String uav, Point target) {
        AbsoluteTime reached = r.tasksOf(mission).get(0).completedAt().orElseThrow();
        assertThat(r.trajectories().get(uav).stream().filter(s -> s.at().isAfter(reached)))
                .isNotEmpty()
                .allSatisfy(s -> assertThat(s.point().distanceTo(target)).as("%s at %s", uav, s.at()).isLessThan(100));
        assertThat(r.events()).anyMatch(e -> e instanceof RunEvent.TrackingStarted t && t.vehicleId().equals(uav)
                && t.missionId().equals(mission));
    }

    @ParameterizedTest
    @MethodSource("bothTravelModels")
    void replanGivesT1ToTheCloserUavAndEveryLaterPatrolPeriodToTheOther(TravelModel travel) {
        String tracker = assertReplanOutcome(run("replan", 1, travel));
        if (travel == TravelModel.STRAIGHT_LINE) {
            assertThat(tracker).isEqualTo("UAV_2");
        }
    }

    /** Checks replan's thesis outcome on {@code run}; returns the UAV that tracked T1. */
    private static String assertReplanOutcome(RunResult run) {
        RunRecord r = run.record();
        // the thesis: the UAV closer to T1 tracks it (UAV_2 there) and the other takes over the whole
        // patrol; closer where the plan that gives T1 a UAV starts (t_rep after T1 appears at 60 s),
        // the positions its planner is given
        Point target = Point.of(300, -200);
        RunRecord.Replanning takes = r.replannings().stream()
                .filter(rp -> rp.applied() && rp.plan().flatMap(p -> p.vehicleOf("T1.track")).isPresent()).findFirst().orElseThrow();
        java.util.function.Function<String, Double> away = uav -> takes.problem().vehicles().stream()
                .filter(v -> v.id().equals(uav)).findFirst().orElseThrow().start().distanceTo(target);
        double d1 = away.apply("UAV_1");
        double d2 = away.apply("UAV_2");
        String tracker = r.tasksOf("T1").get(0).doneBy().orElseThrow();
        // where both loiter at the same way-point then (a circle's width apart at most), they are
        // equally close and either is the thesis' outcome
        var fast = org.uavta.scenario.UavTypeCatalog.bundled().type("fast").orElseThrow();
        double loiterWidth = 2 * fast.vOpt() / Math.toRadians(fast.turnRateDegPerS());
        if (Math.abs(d1 - d2) > loiterWidth) {
            assertThat(tracker).as("the UAV closer to T1 at %s (UAV_1 %.0f m, UAV_2 %.0f m away)", takes.offset(), d1, d2)
                    .isEqualTo(d1 < d2 ? "UAV_1" : "UAV_2");
        }
        String patroller = tracker.equals("UAV_1") ? "UAV_2" : "UAV_1";
        RunAssert.assertThat(run).task("T1.track").completedBefore(100_000).and()
                .mission("P1").metItsGoal();
        assertStaysOnTarget(r, "T1", tracker, target);
        AbsoluteTime tracked = r.tasksOf("T1").get(0).completedAt().orElseThrow();
        List<RunRecord.TaskRecord> later = r.tasksOf("P1").stream()
                .filter(t -> t.startedAt().filter(s -> s.isAfter(tracked)).isPresent()).toList();
        assertThat(later).isNotEmpty().allSatisfy(t -> assertThat(t.doneBy()).as(t.taskId()).contains(patroller));
        // every segment of every period that began after T1 appeared and ended before the run did was flown
        for (RunRecord.TaskRecord t : r.tasksOf("P1")) {
            int k = Integer.parseInt(t.taskId().replaceAll("^P1\\.k(\\d+)\\..*$", "$1"));
            double start = 6 + 50.0 * k;
            double end = start + 50;
            if (start >= 60 && end * 1000 <= r.end().millis()) {
                assertThat(t.completedAt()).as("segment %s", t.taskId()).isPresent();
            }
        }
        assertThat(r.events()).noneMatch(e -> e instanceof RunEvent.TasksMissed);
        return tracker;
    }

    static Stream<Arguments> underTheCommandLinesLimits() {
        return SIX.stream()
                .flatMap(n -> Stream.of(1L, 2L, 3L).map(seed -> Arguments.of(n, seed)));
    }

    /**
     * The six under the limits {@code uavta run} uses by default (its wall-clock budget, two
     * threads, the stall limit) instead of an iteration budget: what a user gets. The search then
     * follows the wall clock and a run need not repeat, so each is flown with three seeds and
     * checked for its thesis outcome, not for numbers.
     */
    @ParameterizedTest(name = "{0} seed {1}")
    @MethodSource("underTheCommandLinesLimits")
    void underTheCommandLinesOwnLimitsEveryThesisOutcomeHolds(String name, long seed) {
        RunResult run = ScenarioRuns.of(TestScenarios.path(name)).seed(seed).commandLineLimits().run();
        RunAssert.assertThat(run)
                .everyPlanIsValid()
                .everyMissionMetItsGoal()
                .everyTaskFlownAsPlanned()
                .booksAreStraight()
                .neverInNoFlyZone();
        switch (name) {
            case "tracking" -> assertTrackingOutcome(run);
            case "search" -> assertFormation(run.record());
            case "replan" -> assertReplanOutcome(run);
            default -> { }
        }
    }

    @Test
    void theSameSeedGivesTheSameRecordTwice() {
        for (String name : List.of("patrol", "replan")) {
            RunResult a = run(name, 3);
            RunResult b = run(name, 3);
            RunAssert.assertThat(a).everyPlanIsValid();
            RunAssert.assertThat(b).everyPlanIsValid();
            assertThat(fingerprint(a.record())).as(name).isEqualTo(fingerprint(b.record()));
        }
    }

    private static String fingerprint(RunRecord r) {
        return r.events().stream().map(Object::toString).collect(Collectors.joining("\n")) + "\n"
                + r.replannings().stream().map(rp -> rp.generation() + " " + rp.costInterrupting() + " " + rp.costNonInterrupting()
                + " " + rp.plan().map(PlanJson::write).orElse("-")).collect(Collectors.joining("\n")) + "\n"
                + r.trajectories();
    }

    @org.junit.jupiter.params.ParameterizedTest
    @ValueSource(strings = {"measurement", "measurement-49", "measurement-81", "mapping", "search", "tracking"})
    void withTurnAwareTravelTheFlightsKeepToTheirPlans(String name) {
        // the straight-line plans of the measurement grids run up to 28 s late on the fixed-wings (bench drift)
        RunResult r = ScenarioRuns.of(TestScenarios.path(name)).seed(1).iterations(1500).travel(org.uavta.planning.TravelModel.TURN_AWARE)
                .run();
        RunAssert.assertThat(r).everyPlanIsValid().everyMissionMetItsGoal().booksAreStraight().driftAtMost(1.0, 3.0);
    }
}
