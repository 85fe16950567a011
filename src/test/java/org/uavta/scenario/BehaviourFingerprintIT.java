package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.uavta.TestScenarios;
import org.uavta.record.RunEventJson;
import org.uavta.record.RunRecord;
import org.uavta.planning.PlanJson;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;

/**
 * The behaviour of every bundled scenario for a fixed seed and iteration budget, as one hash per
 * scenario: every replanning (its times, costs, choice, plan) and every event and task outcome.
 * A change of the code that must not change what it does (a refactoring) keeps every hash; a
 * change that should is recorded by writing the file again:
 * {@code mvn verify -Dit.test=BehaviourFingerprintIT -Dfingerprints.write=true}.
 */
class BehaviourFingerprintIT {

    private static final Path FILE = TestScenarios.root().resolve("src/test/resources/fingerprints.txt");

    static Map<String, String> fingerprints() throws IOException {
        Map<String, String> out = new LinkedHashMap<>();
        try (Stream<Path> files = Files.list(TestScenarios.path("mapping").getParent())) {
            for (Path f : files.filter(p -> p.toString().endsWith(".json") && !p.getFileName().toString().endsWith("-types.json"))
                    .sorted().toList()) {
                RunResult r = ScenarioRuns.of(f).seed(7).iterations(100).run();
                out.put(f.getFileName().toString().replace(".json", ""), hash(r.record()));
            }
        }
        return out;
    }

    static String hash(RunRecord r) {
        StringBuilder sb = new StringBuilder();
        for (RunRecord.Replanning rp : r.replannings()) {
            sb.append(String.format(Locale.ROOT, "R %d %d %d %s %.6f %.6f %s %s%n", rp.generation(), rp.requestedAt().millis(),
                    rp.offset().millis(), rp.chosen(), rp.costInterrupting(), rp.costNonInterrupting(), rp.applied(), rp.superseded()));
            rp.plan().ifPresent(p -> sb.append(PlanJson.write(p)).append('\n'));
        }
        r.events().forEach(e -> sb.append(RunEventJson.toTree(e)).append('\n'));
        r.tasks().values().forEach(t -> sb.append(t.taskId()).append(' ').append(t.outcome()).append(' ').append(t.endedAt()).append('\n'));
        try {
            byte[] d = MessageDigest.getInstance("SHA-256").digest(sb.toString().getBytes(StandardCharsets.UTF_8));
            return HexFormat.of().formatHex(d, 0, 12);
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException(e);
        }
    }

    @Test
    void everyScenarioBehavesAsRecorded() throws IOException {
        Map<String, String> now = fingerprints();
        StringBuilder text = new StringBuilder();
        now.forEach((k, v) -> text.append(k).append(' ').append(v).append('\n'));
        if (Boolean.getBoolean("fingerprints.write")) {
            Files.writeString(FILE, text.toString());
        }
        Map<String, String> recorded = new LinkedHashMap<>();
        for (String line : Files.readAllLines(FILE)) {
            String[] kv = line.trim().split(" ");
            if (kv.length == 2) {
                recorded.put(kv[0], kv[1]);
            }
        }
        assertThat(now).as("the behaviour of the bundled scenarios (seed 7, 100 iterations) against %s", FILE).isEqualTo(recorded);
    }
}
