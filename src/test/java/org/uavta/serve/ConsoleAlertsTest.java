package org.uavta.serve;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.uavta.record.RunEvent;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;

/** The events that need the operator get an alert in words; routine ones none. */
class ConsoleAlertsTest {

    private static final AbsoluteTime T = AbsoluteTime.ofSeconds(30);

    @Test
    void whatNeedsTheOperatorIsSaidInWords() throws Exception {
        assertThat(ConsoleViews.alert(new RunEvent.TasksMissed(T, List.of("T1.track"), "its window closed"))).hasValue(
                "1 task(s) missed (its window closed): T1.track");
        assertThat(ConsoleViews.alert(new RunEvent.TasksLeftOut(T, Map.of("M1.s1", "ENDURANCE")))).hasValue(
                "1 task(s) left out of the plan: M1.s1 (ENDURANCE)");
        assertThat(ConsoleViews.alert(new RunEvent.Incursion(T, "UAV_2", "Z1", Point.of(0, 0)))).hasValue("UAV_2 entered no-fly zone Z1");
        assertThat(ConsoleViews.alert(new RunEvent.VehicleHeld(T, "UAV_4", "Z2", Point.of(0, 0)))).hasValue(
                "UAV_4 holds out of zone Z2 until the next plan");
        assertThat(ConsoleViews.alert(new RunEvent.VehicleLost(T, "UAV_3", "link lost", List.of("a", "b")))).hasValue(
                "UAV_3 lost (link lost): 2 task(s) replanned");
        assertThat(ConsoleViews.alert(new RunEvent.TaskCompleted(T, "V1", "UAV_1", true))).hasValue("V1 done late by UAV_1");
        assertThat(ConsoleViews.alert(new RunEvent.PlanDiscarded(T, 4, "it came 12.0 s late"))).hasValue("plan 4 discarded: it came 12.0 s late");
        assertThat(wire(ConsoleViews.event(new RunEvent.TasksMissed(T, List.of("x"), "w"))).path("alert").asText()).contains("missed");
    }

    @Test
    void routineEventsRaiseNone() throws Exception {
        assertThat(ConsoleViews.alert(new RunEvent.TaskStarted(T, "V1", "UAV_1"))).isEmpty();
        assertThat(ConsoleViews.alert(new RunEvent.TaskCompleted(T, "V1", "UAV_1", false))).isEmpty();
        assertThat(ConsoleViews.alert(new RunEvent.PlanDiscarded(T, 3, RunEvent.PlanDiscarded.SUPERSEDED))).isEmpty();
        assertThat(ConsoleViews.alert(new RunEvent.TasksLeftOut(T, Map.of()))).isEmpty();
        assertThat(wire(ConsoleViews.event(new RunEvent.TaskStarted(T, "V1", "UAV_1"))).has("alert")).isFalse();
    }

    /** The event as the page gets it. */
    private static com.fasterxml.jackson.databind.JsonNode wire(ConsoleViews.Event e) throws Exception {
        com.fasterxml.jackson.databind.ObjectMapper m = new com.fasterxml.jackson.databind.ObjectMapper();
        com.fasterxml.jackson.databind.JsonNode n = m.readTree(m.writeValueAsString(e));
        assertThat(n.path("type").asText()).isNotEmpty();
        assertThat(n.path("at").isIntegralNumber()).isTrue();
        return n;
    }
}
