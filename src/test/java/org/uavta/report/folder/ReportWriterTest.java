package org.uavta.report.folder;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.scenario.ScenarioLoader;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/** The HTML report escapes every text it takes from the scenario. */
class ReportWriterTest {

    @TempDir
    Path dir;

    @Test
    void markupInAScenarioIsShownAsTextNeverRun() throws Exception {
        Path file = dir.resolve("x.json");
        Files.writeString(file, """
                {"name": "a\\"b<i>", "description": "<img src=x onerror=\\"alert('x')\\">&amp;",
                 "spawnAt": 0, "endAt": 20000,
                 "fleet": [{"id": "U<1>", "type": "fast", "position": [0, 0]}],
                 "events": [{"at": 0, "add": {"id": "T'1", "type": "tracking", "target": [40, 0], "vMin": 12, "vMax": 18}}]}
                """);
        RunResult r = ScenarioRuns.of(ScenarioLoader.load(file).orElseThrow()).iterations(50).run();
        Path out = dir.resolve("out");
        ReportWriter.write(out, r.scenario(), r.record(), r.summary());
        String html = Files.readString(out.resolve("report.html"));
        assertThat(html).doesNotContain("<img src=x").doesNotContain("<i>").doesNotContain("U<1>").doesNotContain("T'1")
                .contains("&lt;img src=x onerror=&quot;alert(&#39;x&#39;)&quot;&gt;&amp;amp;")
                .contains("<h1>a&quot;b&lt;i&gt;</h1>").contains("U&lt;1&gt;").contains("T&#39;1");
        assertThat(ReportWriter.esc("<>&\"'x")).isEqualTo("&lt;&gt;&amp;&quot;&#39;x");
    }

    /** An earlier run's folder, its autopilot missions too, is cleared for the next; a folder holding anything else is refused, untouched. */
    @Test
    void anEarlierRunsFolderIsClearedWithItsMissions() throws Exception {
        RunResult r = ScenarioRuns.of(org.uavta.TestScenarios.load("tracking")).iterations(50).run();
        Path out = dir.resolve("run");
        ReportWriter.write(out, r.scenario(), r.record(), r.summary());
        try (var m = Files.list(out.resolve("missions"))) {
            assertThat(m.map(p -> p.getFileName().toString())).isNotEmpty().allMatch(n -> n.matches("plan-\\d+-UAV_\\d\\.(plan|waypoints)"));
        }
        assertThat(ReportWriter.prepare(out)).isGreaterThan(10);
        try (var left = Files.list(out)) {
            assertThat(left).isEmpty();
        }
        ReportWriter.write(out, r.scenario(), r.record(), r.summary());
        Files.writeString(out.resolve("missions").resolve("notes.txt"), "mine");
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> ReportWriter.prepare(out)).hasMessageContaining("missions/notes.txt");
        assertThat(out.resolve("report.html")).exists();
    }

    @Test
    void theSummaryFileListsTheWindFromEachChangeOn() throws Exception {
        RunResult r = ScenarioRuns.of(org.uavta.TestScenarios.load("tracking")).wind(new org.uavta.model.Wind(1, 45, 0.5)).iterations(50).run();
        com.fasterxml.jackson.databind.JsonNode w = ReportWriter.summaryTree(r.summary()).path("winds");
        assertThat(w).hasSize(1);
        assertThat(w.get(0).path("atMs").asLong()).isZero();
        assertThat(w.get(0).path("from").asDouble()).isEqualTo(45.0);
        assertThat(w.get(0).path("gust").asDouble()).isEqualTo(0.5);
    }
}
