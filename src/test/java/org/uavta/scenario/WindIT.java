package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.uavta.TestScenarios;
import org.uavta.model.Wind;
import org.uavta.planning.TravelModel;
import org.uavta.record.RunEvent;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/**
 * {@code scenarios/wind.json} (a west wind of 30 % of the slowest fixed-wing's v_opt, veering
 * and strengthening with gusts at 120 s) under the command line's defaults and the thesis'
 * straight lines; and the thesis' mapping and patrol in that wind from the four quarters: every
 * plan valid for the wind it was made in, the flights on time (drift p90 <= 1 s, max <= 3 s).
 */
class WindIT {

    @Test
    void theWindScenarioIsFlownOnTimeAndReplannedWhenTheWindChanges() {
        RunResult r = ScenarioRuns.of(TestScenarios.path("wind")).seed(1).iterations(1500).run();
        RunAssert.assertThat(r).everyPlanIsValid().everyMissionMetItsGoal().everyTaskFlownAsPlanned().noTaskFlownByTwoVehicles()
                .neverBelowReserve().driftAtMost(1.0, 3.0);
        assertThat(r.record().events()).filteredOn(RunEvent.WindChanged.class::isInstance).extracting(RunEvent::at)
                .extracting(t -> t.millis()).containsExactly(0L, 120_000L);
        assertThat(r.record().replannings()).anySatisfy(p -> {
            assertThat(p.reason()).startsWith("wind now 6.0 m/s from 0 deg");
            assertThat(p.requestedAt().millis()).isEqualTo(120_000L);
        });
        assertThat(r.record().replannings()).allSatisfy(p -> assertThat(p.problem().wind().isCalm()).isFalse());
        assertThat(r.summary().winds()).extracting(org.uavta.report.RunSummary.WindLine::atMs, org.uavta.report.RunSummary.WindLine::fromDeg)
                .containsExactly(org.assertj.core.groups.Tuple.tuple(0L, 270.0), org.assertj.core.groups.Tuple.tuple(120_000L, 0.0));
    }

    @Test
    void underTheThesisStraightLinesTooAndAcrossARestart() {
        RunResult straight = ScenarioRuns.of(TestScenarios.path("wind")).seed(1).iterations(1500).travel(TravelModel.STRAIGHT_LINE).run();
        // the straight lines leave the turns out, so how late a flight ends depends on which UAV
        // flies which strip in which order: at most 2.5 s from scratch, 4.3 s under the warm start
        RunAssert.assertThat(straight).everyPlanIsValid().everyMissionMetItsGoal().driftAtMost(1.0, 5.0);
        // resumed after the wind changed: the simulator and the plans have the new wind
        RunResult resumed = ScenarioRuns.of(TestScenarios.path("wind")).seed(1).iterations(1500).runWithRestartAt(Duration.ofSeconds(150));
        RunAssert.assertThat(resumed).everyPlanIsValid().everyMissionMetItsGoal().noTaskFlownByTwoVehicles().driftAtMost(1.0, 3.0);
        assertThat(resumed.record().replannings()).last().satisfies(p -> assertThat(p.problem().wind()).isEqualTo(new Wind(6, 0, 0.5)));
    }

    static Stream<Arguments> quarters() {
        return Stream.of("mapping", "patrol").flatMap(s -> List.of(0.0, 90.0, 180.0, 270.0).stream().map(d -> Arguments.of(s, d)));
    }

    @ParameterizedTest(name = "{0}, wind from {1} deg")
    @MethodSource("quarters")
    void theThesisScenariosInWindFromEachQuarterKeepToTheirPlans(String name, double from) throws Exception {
        Scenario s = ScenarioLoader.load(TestScenarios.path(name)).orElseThrow();
        double speed = 0.3 * s.slowestFixedWingSpeed().orElseThrow();
        RunResult r = ScenarioRuns.of(TestScenarios.path(name)).wind(Wind.of(speed, from)).seed(1).iterations(1500).run();
        RunAssert.assertThat(r).everyPlanIsValid().neverBelowReserve().driftAtMost(1.0, 3.0);
        assertThat(r.record().replannings()).allSatisfy(p -> assertThat(p.problem().wind()).isEqualTo(Wind.of(speed, from)));
    }
}
