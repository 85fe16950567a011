package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.uavta.TestScenarios;
import org.uavta.record.RunEvent;
import org.uavta.record.RunRecord;
import org.uavta.record.TaskOutcome;
import org.uavta.report.RunSummary;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/**
 * {@code scenarios/operation-16.json}: 16 UAVs and 8 missions of every kind over 900 s, two of
 * them ended by the operator. Long operations keep their books straight: every plan is valid,
 * every task ends exactly once and the record, the events, the model and the summary agree.
 */
class Operation16IT {

    private static final RunResult RUN = ScenarioRuns.of(TestScenarios.path("operation-16")).seed(1).iterations(1500).run();

    @Test
    void everyPlanIsValidAndTheBooksAgree() {
        RunAssert.assertThat(RUN).everyPlanIsValid().booksAreStraight().neverInNoFlyZone();
        assertThat(RUN.record().tasks()).hasSizeGreaterThan(150);
    }

    @Test
    void theEndedMissionsAreReportedAsEndedWithWhatWasDoneBefore() {
        RunSummary s = RUN.summary();
        RunSummary.MissionLine t1 = s.missions().stream().filter(m -> m.id().equals("T1")).findFirst().orElseThrow();
        assertThat(t1.endedMs()).contains(420_000L);
        assertThat(t1.done()).isEqualTo(1);
        assertThat(t1.note()).startsWith("ended by the operator at 420.0 s with 1 of 1 tasks done");
        RunSummary.MissionLine p1 = s.missions().stream().filter(m -> m.id().equals("P1")).findFirst().orElseThrow();
        assertThat(p1.endedMs()).contains(600_000L);
        assertThat(p1.dropped()).isPositive();
        assertThat(p1.note()).startsWith("ended by the operator at 600.0 s with " + p1.done() + " of ");
        // nothing of P1 is planned after its end
        for (RunRecord.Replanning rp : RUN.record().replannings()) {
            if (!rp.requestedAt().isBefore(org.uavta.model.AbsoluteTime.ofMillis(600_000))) {
                assertThat(rp.problem().tasks()).noneMatch(t -> t.missionId().equals("P1"));
            }
        }
    }

    @Test
    void everyTaskThatIsNotDoneSaysWhy() {
        List<RunSummary.TaskLine> notDone = RUN.summary().tasks().stream().filter(t -> t.outcome() != TaskOutcome.DONE).toList();
        assertThat(notDone).isNotEmpty().allSatisfy(t -> assertThat(t.reason()).as(t.id()).isNotBlank());
        assertThat(RUN.record().events()).filteredOn(e -> e instanceof RunEvent.TasksLeftOut).hasSize(1);
    }
}
