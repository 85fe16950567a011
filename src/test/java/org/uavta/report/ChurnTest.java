package org.uavta.report;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.report.folder.ReportWriter;
import org.uavta.TestScenarios;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/** Churn between consecutive plans, worked out by hand, and in a run's summary. */
class ChurnTest {

    @TempDir
    Path dir;

    private static PlanElement.TaskStep visit(String id, double start) {
        return new PlanElement.TaskStep(id, Point.of(0, 0), Point.of(0, 0), start, 5);
    }

    @Test
    void movedAndShiftedTasksAreCountedOverTheTasksBothPlansHold() {
        Plan a = new Plan(Timeline.startingAt(AbsoluteTime.ofSeconds(100)), Map.of(
                "V1", List.of(visit("T1", 0), visit("T2", 20)), "V2", List.of(visit("T3", 5))), List.of());
        // 10 s later: T1 done, T2 moved to V2, T3 starts at 107 instead of 105 (kept), T4 is new
        Plan b = new Plan(Timeline.startingAt(AbsoluteTime.ofSeconds(110)), Map.of(
                "V2", List.of(visit("T3", -3 + 0.0), visit("T2", 10)), "V1", List.of(visit("T4", 0))), List.of());
        assertThat(Churn.between(a, b)).isEqualTo(new Churn(2, 1, 0));
        // T3 at 120 instead of 105: shifted by more than 10 s
        Plan c = new Plan(Timeline.startingAt(AbsoluteTime.ofSeconds(110)), Map.of("V2", List.of(visit("T3", 10))), List.of());
        assertThat(Churn.between(a, c)).isEqualTo(new Churn(1, 0, 1));
    }

    /** ... and summary.json says it per replanning, as the summary does. */
    @Test
    void everyAppliedReplanningOfARunSaysHowMuchItChanged() throws Exception {
        RunResult r = ScenarioRuns.of(TestScenarios.path("operation-16")).seed(1).iterations(300).run();
        RunSummary summary = r.summary();
        List<RunSummary.ReplanningLine> applied = summary.replannings().stream().filter(RunSummary.ReplanningLine::applied).toList();
        assertThat(applied.get(0).churn()).isEqualTo(Churn.NONE);
        assertThat(applied.subList(1, applied.size())).anySatisfy(l -> assertThat(l.churn().common()).isPositive())
                .allSatisfy(l -> assertThat(l.churn().moved() + l.churn().shifted()).isLessThanOrEqualTo(l.churn().common()));

        ReportWriter.write(dir, r.scenario(), r.record(), summary);
        JsonNode written = new ObjectMapper().readTree(dir.resolve("summary.json").toFile()).get("replannings");
        assertThat(written).hasSize(summary.replannings().size());
        for (int i = 0; i < written.size(); i++) {
            Churn c = summary.replannings().get(i).churn();
            JsonNode n = written.get(i).get("churn");
            assertThat(new Churn(n.get("common").asInt(), n.get("moved").asInt(), n.get("shifted").asInt())).as("replanning %d", i)
                    .isEqualTo(c);
        }
    }
}
