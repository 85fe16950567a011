package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.TestScenarios;
import org.uavta.json.LoadResult;
import org.uavta.model.Wind;
import org.uavta.planning.Objective;
import org.uavta.planning.ProblemPair;

/** The wind of scenario files: {@code wind} and {@code addWind}, their one-line errors, and the problems made in it. */
class WindInputTest {

    @TempDir
    Path dir;

    private LoadResult<Scenario> load(String wind, String events) throws IOException {
        Path p = dir.resolve("w.json");
        Files.writeString(p, """
                {"name": "w", "spawnAt": 0, %s
                 "fleet": [{"id": "U1", "type": "fast", "position": [0, 0]}],
                 "events": %s}
                """.formatted(wind.isEmpty() ? "" : "\"wind\": " + wind + ",", events));
        return ScenarioLoader.load(p);
    }

    private List<String> problems(String wind, String events) throws IOException {
        LoadResult<Scenario> r = load(wind, events);
        assertThat(r).isInstanceOf(LoadResult.Rejected.class);
        String file = dir.resolve("w.json").toString();
        return ((LoadResult.Rejected<Scenario>) r).problems().stream().map(x -> x.toString().substring(file.length() + 2)).toList();
    }

    @Test
    void theWindAndItsChangesBecomeTimedEventsTheStartingOneFirst() throws Exception {
        Scenario s = load("{\"speed\": 5, \"from\": 270}", """
                [{"at": 1000, "add": {"id": "M1", "type": "mapping", "area": [0, 0, 200, 200], "rez": 0.2}},
                 {"at": 0, "add": {"id": "M0", "type": "mapping", "area": [0, 0, 200, 200], "rez": 0.2}},
                 {"at": 60000, "addWind": {"speed": 8, "from": 300.5, "gust": 1.5}}]""").orElseThrow();
        assertThat(s.winds()).extracting(ScenarioEvent.SetWind::wind).containsExactly(Wind.of(5, 270), new Wind(8, 300.5, 1.5));
        assertThat(s.events().get(0)).isInstanceOf(ScenarioEvent.SetWind.class);
        assertThat(s.winds().get(1).at().millis()).isEqualTo(60_000);
    }

    @Test
    void aWindOutOfRangeOrIncompleteIsRefusedWithItsPathAndValue() throws IOException {
        assertThat(problems("{\"speed\": -2, \"from\": 90}", "[]")).singleElement().asString()
                .startsWith("$.wind.speed: ").contains("-2");
        assertThat(problems("{\"speed\": 2, \"from\": 360}", "[]")).singleElement().asString()
                .startsWith("$.wind.from: ").contains("360");
        assertThat(problems("{\"speed\": 2}", "[]")).singleElement().asString().startsWith("$.wind.from: ");
        assertThat(problems("{\"speed\": 2, \"from\": 0, \"gusts\": 1}", "[]")).singleElement().asString().startsWith("$.wind.gusts: ");
        assertThat(problems("", "[{\"at\": 5, \"addWind\": {\"speed\": 99, \"from\": 0}}]")).singleElement().asString()
                .startsWith("$.events[0].addWind.speed: ").contains("99");
        assertThat(problems("", "[{\"at\": 5, \"addWind\": {\"speed\": 1, \"from\": 0}, \"end\": \"M1\"}]")).singleElement().asString()
                .startsWith("$.events[0]: an event needs exactly one of").contains("\"addWind\"");
    }

    @Test
    void theFirstPlanningOfTheWindScenarioIsMadeForItsWind() {
        ProblemPair pair = org.uavta.scenario.ScenarioModels.firstPlanning(TestScenarios.load("wind"), 15, Objective.THESIS, "w");
        assertThat(pair.interrupting().wind()).isEqualTo(Wind.of(4.5, 270));
        assertThat(pair.nonInterrupting().wind()).isEqualTo(Wind.of(4.5, 270));
        // a scenario flown in another wind says so in its source too
        Scenario calm = TestScenarios.load("wind").withWind(Wind.CALM);
        assertThat(calm.winds()).extracting(ScenarioEvent.SetWind::wind).containsExactly(Wind.CALM);
        assertThat(calm.source().orElseThrow().path("wind").path("speed").asDouble()).isZero();
        assertThat(calm.source().orElseThrow().path("events").toString()).doesNotContain("addWind");
    }
}
