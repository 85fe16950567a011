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

    /**
     * A method or constructor: modifiers, a return type (none for a constructor), a name and its
     * parameters opening on the line; not a type, a call, an assignment or a statement.
     */
    private static final Pattern METHOD = Pattern.compile(
            "^\\s*(?:(?:public|protected|private|static|final|synchronized|default|abstract)\\s+)*(?:<[^>]+>\\s+)?"
                    + "(?:[\\w.<>\\[\\],? ]+\\s+)?\\w+\\s*\\([^;]*$");
    private static final Pattern NOT_A_METHOD = Pattern.compile("^\\s*(?:.*\\b(?:class|record|interface|enum|new|return|throw)\\b.*"
            + "|(?:if|for|while|switch|catch|try|else|do|synchronized)\\b.*|.*=.*|.*->.*|@.*)$");

    /**
     * The lines of each method of {@code lines} (from its declaration to its closing brace, an
     * anonymous class or lambda inside it counted in it), by the line it starts at.
     */
    static Map<Integer, Integer> methodLengths(java.util.List<String> lines) {
        Map<Integer, Integer> out = new TreeMap<>();
        for (int i = 0; i < lines.size(); i++) {
            String l = lines.get(i);
            if (!METHOD.matcher(l).matches() || NOT_A_METHOD.matcher(l).matches()) {
                continue;
            }
            int j = i;
            while (j < lines.size() && !lines.get(j).contains("{") && !lines.get(j).contains(";")) {
                j++;
            }
            if (j == lines.size() || !lines.get(j).contains("{") || lines.get(j).contains(";") && lines.get(j).indexOf(';') < lines.get(j).indexOf('{')) {
                continue;   // an abstract or interface method
            }
            int depth = 0;
            int k = j;
            for (; k < lines.size(); k++) {
                String code = lines.get(k).replaceAll("\"(?:[^\"\\\\]|\\\\.)*\"|'(?:[^'\\\\]|\\\\.)'|//.*$", "");
                depth += code.chars().filter(c -> c == '{').count() - code.chars().filter(c -> c == '}').count();
                if (depth <= 0) {
                    break;
                }
            }
            out.put(i + 1, k - i + 1);
            i = k;
        }
        return out;
    }

    /** No method of the library, the applications or the peers' adapters is over 80 lines (docs/architecture.md). */
    @Test
    void noMethodIsOver80Lines() throws IOException {
        Map<String, Integer> over = new TreeMap<>();
        for (String root : java.util.List.of("src/main/java", "src/bench/java")) {
            try (Stream<Path> files = Files.walk(Path.of(root))) {
                for (Path f : files.filter(p -> p.toString().endsWith(".java")).toList()) {
                    methodLengths(Files.readAllLines(f)).forEach((line, n) -> {
                        if (n > 80) {
                            over.put(f + ":" + line, n);
                        }
                    });
                }
            }
        }
        assertThat(over).as("methods over 80 lines").isEmpty();
    }

    /** The method scan measures a method with a string brace, an anonymous class and a lambda inside, and no type or call. */
    @Test
    void theMethodScanSeesMethodsOnly() {
        java.util.List<String> code = java.util.List.of(
                "final class A {",
                "    private final int x = f(1);",
                "    public record R(int a, int b) {",
                "    }",
                "    static int f(int a,",
                "                 int b) {",
                "        String s = \"{\";",
                "        Runnable r = new Runnable() {",
                "            public void run() {",
                "            }",
                "        };",
                "        return a;",
                "    }",
                "    abstract void g();",
                "    A() {",
                "    }",
                "}");
        assertThat(methodLengths(code)).containsExactly(Map.entry(5, 9), Map.entry(15, 2));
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
