package org.uavta.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.uavta.TestScenarios;
import org.uavta.record.Journal;

/**
 * The operation survives its process: {@code uavta run} of the attrition scenario in real time
 * (20x) with a journal is killed with SIGKILL at a random moment, then {@code uavta run --resume}
 * goes on from the journal. Every task ends exactly once, none done before the kill is done again,
 * and every mission meets its goal, as in an uninterrupted run.
 */
class KillResumeIT {

    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    private static Path jar() {
        Path jar = Path.of("target", "uavta.jar");
        assertThat(jar).as("the packaged jar (mvn package makes it before the integration tests)").exists();
        return jar;
    }

    private static String java() {
        return Path.of(System.getProperty("java.home"), "bin", "java").toString();
    }

    private Process start(String name, List<String> args) throws IOException {
        List<String> cmd = new ArrayList<>(List.of(java(), "-Xmx512m", "-jar", jar().toString()));
        cmd.addAll(args);
        return new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(dir.resolve(name + ".log").toFile()).start();
    }

    @ParameterizedTest
    @ValueSource(longs = {11, 22, 33, 44, 55})
    void aKilledRunResumesFromItsJournal(long seed) throws Exception {
        Path scenario = TestScenarios.path("attrition");
        Path journal = dir.resolve("journal.jsonl");
        // the kill: 2 to 12 s of wall clock into a run of 400 simulated seconds at 20x (20 s)
        long killAfterMs = 2_000 + new SplittableRandom(seed).nextLong(10_000);
        Process first = start("first", List.of("run", scenario.toString(), "--realtime", "--speed", "20", "--iterations", "300",
                "--seed", Long.toString(seed), "--journal", journal.toString(), "--fsync", "0", "--no-reports"));
        boolean ended = first.waitFor(killAfterMs, TimeUnit.MILLISECONDS);
        first.destroyForcibly();
        assertThat(first.waitFor(30, TimeUnit.SECONDS)).as("the killed run is gone").isTrue();
        assertThat(ended).as("the run was still going when killed (%s)", Files.readString(dir.resolve("first.log"))).isFalse();

        Journal.Read before = Journal.read(journal);
        Set<String> doneBefore = new HashSet<>();
        for (JsonNode e : before.ofType("TaskEnded")) {
            assertThat(doneBefore.add(e.path("taskId").asText())).as("ended once before the kill: %s", e).isTrue();
        }

        Path out = dir.resolve("resumed");
        // odd seeds resume with the journal alone (it holds the scenario), even ones with the scenario file beside it
        List<String> resume = new ArrayList<>(List.of("run", "--resume", journal.toString(), "--iterations", "300",
                "--seed", Long.toString(seed), "--out", out.toString()));
        if (seed % 2 == 0) {
            resume.add(1, scenario.toString());
        }
        Process second = start("second", resume);
        assertThat(second.waitFor(180, TimeUnit.SECONDS)).as("the resumed run ends").isTrue();
        String log = Files.readString(dir.resolve("second.log"));
        assertThat(second.exitValue()).as("exit code of the resumed run:%n%s", log).isZero();
        assertThat(log).contains("resume: ");

        JsonNode summary = JSON.readTree(out.resolve("summary.json").toFile());
        for (JsonNode m : summary.path("missions")) {
            assertThat(m.path("ok").asBoolean()).as("mission %s", m).isTrue();
        }
        Set<String> seen = new HashSet<>();
        for (JsonNode t : summary.path("tasks")) {
            assertThat(seen.add(t.path("id").asText())).as("one line per task").isTrue();
        }
        assertThat(seen).containsAll(doneBefore);
        // nothing done before the kill is done again after it
        List<String> doneAgain = new ArrayList<>();
        for (String line : Files.readAllLines(out.resolve("events.jsonl"))) {
            JsonNode e = JSON.readTree(line);
            // the resumed run's events hold what was done before at its own time, and what it did itself after the kill's last entry
            if (e.path("type").asText().equals("TaskCompleted") && doneBefore.contains(e.path("taskId").asText())
                    && e.path("at").asLong() > before.lastMillis()) {
                doneAgain.add(e.path("taskId").asText());
            }
        }
        assertThat(doneAgain).as("tasks done twice across the kill").isEmpty();
        // the journal now holds both runs, the second after its Resumed mark, and reads back whole
        Journal.Read after = Journal.read(journal);
        assertThat(after.ofType("Resumed")).hasSize(1);
        assertThat(after.entries().size()).isGreaterThan(before.entries().size());
    }
}
