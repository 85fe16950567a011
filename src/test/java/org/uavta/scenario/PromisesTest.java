package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.junit.jupiter.api.Test;
import org.uavta.TestScenarios;
import org.uavta.record.RunEvent;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;
import org.uavta.json.LoadResult;

/**
 * A task without a deadline in a periodic operation: each patrol period replans, and the
 * thesis' metric puts the tracking last each time, so without promises it is never flown; with
 * them it ends at most the slack after the end its first plan promised.
 */
class PromisesTest {

    /** scenarios/replan.json with its tracking T1 added at 41.4 s and without a deadline. */
    static Scenario openEndedTracking() throws Exception {
        ObjectNode tree = (ObjectNode) new ObjectMapper().readTree(Files.readString(TestScenarios.path("replan")));
        for (JsonNode e : tree.withArray("events")) {
            if (e.path("add").path("id").asText().equals("T1")) {
                ((ObjectNode) e).put("at", 41_400);
                ((ObjectNode) e.get("add")).remove("deadline");
            }
        }
        return ((LoadResult.Loaded<Scenario>) ScenarioLoader.read("replan without T1's deadline", tree, null)).value();
    }

    @Test
    void withoutPromisesTheTrackingIsPostponedForEver() throws Exception {
        RunResult run = ScenarioRuns.of(openEndedTracking()).iterations(300).commit(Double.POSITIVE_INFINITY).run();
        RunAssert.assertThat(run).everyPlanIsValid().booksAreStraight();
        assertThat(run.record().tasks().get("T1.track").doneBy()).isEmpty();
        // planned in every plan after it came, flown in none
        assertThat(run.record().replannings().stream().filter(r -> r.applied() && r.requestedAt().millis() > 41_400)
                .allMatch(r -> r.plan().orElseThrow().vehicleOf("T1.track").isPresent())).isTrue();
    }

    @Test
    void aPromiseIsKeptWithinItsSlack() throws Exception {
        RunResult run = ScenarioRuns.of(openEndedTracking()).iterations(300).commit(30).run();
        RunAssert.assertThat(run).everyPlanIsValid().booksAreStraight().everyMissionMetItsGoal();
        // the first plan holding T1 promised its end: it is done at most 30 s after it
        var first = run.record().replannings().stream().filter(r -> r.applied()
                && r.plan().orElseThrow().vehicleOf("T1.track").isPresent()).findFirst().orElseThrow();
        var plan = first.plan().orElseThrow();
        double promisedS = plan.timeline().toAbsolute(org.uavta.model.PlanTime.ofSeconds(plan.route(plan.vehicleOf("T1.track").get())
                .stream().filter(e -> e instanceof org.uavta.planning.PlanElement.TaskStep t && t.taskId().equals("T1.track"))
                .findFirst().orElseThrow().end())).millis() / 1000.0;
        double doneS = run.record().events().stream().filter(e -> e instanceof RunEvent.TaskCompleted c && c.taskId().equals("T1.track"))
                .findFirst().orElseThrow().at().millis() / 1000.0;
        // a second of slack for the flight's drift from its plan
        assertThat(doneS).isLessThanOrEqualTo(promisedS + 30 + 1);
    }

    /**
     * With no slack at all, every replanning that would end a promised task later cannot keep the
     * promise: the controller plans again without the promises, and every goal is still met.
     */
    @Test
    void promisesNoPlanCanKeepGiveWay() {
        RunResult run = ScenarioRuns.of(TestScenarios.path("attrition")).seed(1).iterations(600).commit(0).run();
        RunAssert.assertThat(run).everyPlanIsValid().booksAreStraight().everyMissionMetItsGoal().nothingPlannedForVehiclesOut();
        // some applied plan was made without the promises
        assertThat(run.record().events()).anyMatch(e -> e instanceof RunEvent.PromisesBroken b && !b.taskIds().isEmpty());
    }
}
