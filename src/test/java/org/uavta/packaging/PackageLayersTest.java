package org.uavta.packaging;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;

/**
 * The library's packages depend on each other in the data flow's order (docs/architecture.md),
 * with no cycle: each may use only the packages below it. Read from the sources (imports and
 * qualified names in code; comments are not dependencies).
 */
class PackageLayersTest {

    /** Each library package and the project's packages it may use. */
    private static final Map<String, Set<String>> MAY_USE = Map.of(
            "json", Set.of(),
            "model", Set.of(),
            "decompose", Set.of("model"),
            "planning", Set.of("json", "model"),
            "record", Set.of("json", "model", "planning"),
            "control", Set.of("json", "model", "planning", "record"),
            "sim", Set.of("model", "control"),
            "scenario", Set.of("json", "model", "decompose", "planning"),
            "operation", Set.of("json", "model", "decompose", "planning", "record", "control", "sim", "scenario"),
            "report", Set.of("json", "model", "planning", "record", "scenario"));

    private static final Pattern USE = Pattern.compile("\\borg\\.uavta\\.([a-z]+)\\b");
    private static final Pattern COMMENTS = Pattern.compile("/\\*.*?\\*/|//[^\\n]*", Pattern.DOTALL);

    @Test
    void everyPackageUsesOnlyThoseBelowIt() throws IOException {
        Map<String, Set<String>> wrong = new TreeMap<>();
        for (var e : MAY_USE.entrySet()) {
            Path dir = Path.of("src/main/java/org/uavta", e.getKey());
            assertThat(dir).isDirectory();
            try (Stream<Path> files = Files.list(dir)) {
                for (Path f : files.filter(p -> p.toString().endsWith(".java")).toList()) {
                    String code = COMMENTS.matcher(Files.readString(f)).replaceAll("");
                    Matcher m = USE.matcher(code);
                    while (m.find()) {
                        String used = m.group(1);
                        if (!used.equals(e.getKey()) && !e.getValue().contains(used)) {
                            wrong.computeIfAbsent(f.getFileName() + " (" + e.getKey() + ")", k -> new TreeSet<>()).add(used);
                        }
                    }
                }
            }
        }
        assertThat(wrong).as("packages used against the layers").isEmpty();
    }

    /** No source file of the library or the applications is over 500 lines (docs/architecture.md). */
    @Test
    void noSourceFileIsOver500Lines() throws IOException {
        Map<String, Integer> over = new TreeMap<>();
        try (Stream<Path> files = Files.walk(Path.of("src/main/java"))) {
            for (Path f : files.filter(p -> p.toString().endsWith(".java")).toList()) {
                int n = Files.readAllLines(f).size();
                if (n > 500) {
                    over.put(f.toString(), n);
                }
            }
        }
        assertThat(over).as("files over 500 lines").isEmpty();
    }

    /** The check sees a use, and not one in a comment. */
    @Test
    void aUseAgainstTheLayersIsSeen() {
        String code = COMMENTS.matcher("import org.uavta.control.Controller; // org.uavta.cli\n/* org.uavta.serve */").replaceAll("");
        Matcher m = USE.matcher(code);
        Set<String> used = new TreeSet<>();
        while (m.find()) {
            used.add(m.group(1));
        }
        assertThat(used).containsExactly("control");
    }
}
