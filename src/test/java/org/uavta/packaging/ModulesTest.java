package org.uavta.packaging;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.PathMatcher;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.w3c.dom.Element;
import org.w3c.dom.Node;

/**
 * The four Maven modules share one source tree and each compiles its packages of it
 * (docs/architecture.md): every source, test and resource file belongs to exactly one module, so
 * that a new package or file is never left out of the build nor compiled twice, and each module
 * depends only on the modules before it in the data flow.
 */
class ModulesTest {

    /** The modules in the data flow's order, and the modules each may depend on. */
    private static final Map<String, Set<String>> MAY_USE = Map.of(
            "core", Set.of(),
            "console", Set.of("uavta-core"),
            "bench", Set.of("uavta-core", "uavta-console"),
            "cli", Set.of("uavta-core", "uavta-console", "uavta-bench"));

    @Test
    void everySourceFileIsCompiledByExactlyOneModule() throws Exception {
        assertThat(notInOne(owners(List.of("src/main/java", "src/bench/java"), "includes", null)))
                .as("source files not compiled by exactly one module, and the modules compiling them").isEmpty();
    }

    @Test
    void everyTestIsCompiledByExactlyOneModule() throws Exception {
        assertThat(notInOne(owners(List.of("src/test/java", "src/bench/test/java"), "testIncludes", "testExcludes")))
                .as("tests not compiled by exactly one module, and the modules compiling them").isEmpty();
    }

    @Test
    void everyResourceIsInExactlyOneModule() throws Exception {
        Map<String, List<String>> owners = new TreeMap<>();
        for (String f : files(List.of("src/main/resources"))) {
            List<String> in = new ArrayList<>();
            for (String m : MAY_USE.keySet()) {
                for (Element r : Pom.children(Pom.child(Pom.module(m), "build", "resources"), "resource")) {
                    if (Pom.text(r, "directory", "").endsWith("/src/main/resources") && matches(patterns(r, "includes"), f)) {
                        in.add(m);
                    }
                }
            }
            owners.put(f, in);
        }
        assertThat(owners).as("resources").isNotEmpty();
        assertThat(notInOne(owners)).as("resources not in exactly one module, and the modules holding them").isEmpty();
    }

    @Test
    void eachModuleDependsOnlyOnTheModulesBeforeIt() throws Exception {
        for (var e : MAY_USE.entrySet()) {
            Set<String> uses = new TreeSet<>();
            for (Element d : Pom.children(Pom.child(Pom.module(e.getKey()), "dependencies"), "dependency")) {
                if (Pom.text(d, "groupId", "").equals("org.uavta") && !Pom.text(d, "scope", "").equals("test")) {
                    uses.add(Pom.text(d, "artifactId", ""));
                }
            }
            assertThat(e.getValue()).as("the modules uavta-%s may use", e.getKey()).containsAll(uses);
        }
    }

    /** Each file under the roots (relative to its root) and the modules whose patterns take it. */
    private static Map<String, List<String>> owners(List<String> roots, String includes, String excludes) throws Exception {
        Map<String, List<String>> owners = new TreeMap<>();
        for (String f : files(roots)) {
            List<String> in = new ArrayList<>();
            for (String m : MAY_USE.keySet()) {
                Element compiler = compiler(Pom.module(m));
                if (matches(patterns(compiler, includes), f) && (excludes == null || !matches(patterns(compiler, excludes), f))) {
                    in.add(m);
                }
            }
            owners.put(f, in);
        }
        assertThat(owners).as("files under %s", roots).hasSizeGreaterThan(5);
        return owners;
    }

    private static Map<String, List<String>> notInOne(Map<String, List<String>> owners) {
        Map<String, List<String>> out = new TreeMap<>(owners);
        out.values().removeIf(modules -> modules.size() == 1);
        return out;
    }

    private static List<String> files(List<String> roots) throws Exception {
        List<String> out = new ArrayList<>();
        for (String root : roots) {
            Path dir = Path.of(root);
            try (Stream<Path> s = Files.walk(dir)) {
                s.filter(Files::isRegularFile).filter(p -> !root.endsWith("java") || p.toString().endsWith(".java"))
                        .forEach(p -> out.add(dir.relativize(p).toString()));
            }
        }
        return out;
    }

    private static boolean matches(List<String> patterns, String file) {
        for (String p : patterns) {
            PathMatcher m = FileSystems.getDefault().getPathMatcher("glob:" + p);
            if (m.matches(Path.of(file))) {
                return true;
            }
        }
        return false;
    }

    private static Element compiler(Element project) {
        for (Element p : Pom.children(Pom.child(project, "build", "plugins"), "plugin")) {
            if (Pom.text(p, "artifactId", "").equals("maven-compiler-plugin")) {
                return Pom.child(p, "configuration");
            }
        }
        throw new AssertionError("no maven-compiler-plugin in the module's build");
    }

    private static List<String> patterns(Element parent, String tag) {
        List<String> out = new ArrayList<>();
        Element list = Pom.child(parent, tag);
        if (list != null) {
            for (Node n = list.getFirstChild(); n != null; n = n.getNextSibling()) {
                if (n instanceof Element e) {
                    out.add(e.getTextContent().trim());
                }
            }
        }
        return out;
    }
}
