package org.uavta;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;

/**
 * The repository stands alone: no source, build or CI file reads a folder beside the clone,
 * and the fixtures the tests read are inside it.
 */
class SelfContainedTest {

    /** A path that leaves the clone towards the development folder next to it. */
    private static final Pattern OUTSIDE = Pattern.compile("\\.\\./shared|shared/fixtures|resolve\\(\"shared\"\\)");

    @Test
    void noProjectFileNamesAFolderBesideTheClone() throws IOException {
        Path root = TestScenarios.root();
        List<Path> files = new ArrayList<>();
        try (Stream<Path> s = Files.walk(root.resolve("src"))) {
            s.filter(Files::isRegularFile).filter(p -> !p.startsWith(root.resolve("src/test/resources/fixtures")))
                    .filter(p -> !p.toString().endsWith(".png")).forEach(files::add);
        }
        for (String top : List.of("pom.xml", "modules/core/pom.xml", "modules/console/pom.xml", "modules/bench/pom.xml",
                "modules/cli/pom.xml", "uavta", ".ci/run", "pddl/install-lpg.sh", "pddl/solve.sh")) {
            if (Files.exists(root.resolve(top))) {
                files.add(root.resolve(top));
            }
        }
        List<String> hits = new ArrayList<>();
        for (Path f : files) {
            List<String> lines = Files.readAllLines(f, StandardCharsets.ISO_8859_1);
            for (int i = 0; i < lines.size(); i++) {
                if (OUTSIDE.matcher(lines.get(i)).find() && !f.endsWith("SelfContainedTest.java")) {
                    hits.add(root.relativize(f) + ":" + (i + 1) + ": " + lines.get(i).trim());
                }
            }
        }
        assertThat(hits).as("lines that read outside the repository").isEmpty();
    }

    @Test
    void theFixturesAreOnTheTestClassPath() {
        Path f = TestScenarios.fixtures();
        assertThat(f).startsWith(TestScenarios.root());
        assertThat(f.resolve("optic-project/search-slack.optic.txt")).isRegularFile();
        assertThat(f.resolve("lpg/tracking-n3.plan")).isRegularFile();
    }
}
