package org.uavta.packaging;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.spi.ToolProvider;

import org.junit.jupiter.api.Test;
import org.w3c.dom.Element;

/**
 * The library a program embeds holds none of the command line, the console or the bench: the
 * jar of the module {@code uavta-core}, read by the JDK's {@code jdeps}, refers to no class of
 * picocli, JFreeChart or Javalin and to no package of the other modules, and to nothing outside the
 * JDK but the libraries its dependency tree holds; that tree (what a project depending on
 * {@code uavta-core} gets, as Maven resolves it) is Jackson, JTS, SLF4J, proj4j, JGraphT and
 * Commons Math with what they bring.
 */
class CoreJarIT {

    /** What a project that depends on the library gets (artifact ids). */
    private static final Set<String> LIBRARY_DEPENDENCIES = Set.of("jackson-databind", "jts-core", "slf4j-api", "proj4j",
            "jgrapht-core", "commons-math3");
    /** Those and what they bring (artifact ids): the whole tree. */
    private static final Set<String> LIBRARY_TREE = Set.of("jackson-databind", "jackson-core", "jackson-annotations", "jts-core",
            "slf4j-api", "proj4j", "jgrapht-core", "jheaps", "apfloat", "commons-math3");
    /** The packages (prefixes) those libraries hold. */
    private static final List<String> LIBRARY_PACKAGES = List.of("com.fasterxml.jackson.", "org.locationtech.jts.",
            "org.slf4j", "org.locationtech.proj4j", "org.jgrapht", "org.apache.commons.math3.");
    /** What the core must never need. */
    private static final List<String> FORBIDDEN = List.of("picocli", "org.jfree", "io.javalin", "org.uavta.cli", "org.uavta.serve",
            "org.uavta.bench", "org.uavta.report.folder");

    /** The direct dependencies of the module uavta-core: the six libraries, none optional. */
    @Test
    void theLibraryModuleDependsOnItsSixLibrariesOnly() throws Exception {
        Set<String> reached = new TreeSet<>();
        for (Element d : Pom.children(Pom.child(Pom.module("core"), "dependencies"), "dependency")) {
            String scope = Pom.text(d, "scope", "compile");
            if (scope.equals("compile") || scope.equals("runtime")) {
                assertThat(Pom.text(d, "optional", "false")).as("optional " + Pom.text(d, "artifactId", "")).isEqualTo("false");
                reached.add(Pom.text(d, "artifactId", ""));
            }
        }
        assertThat(reached).as("the dependencies of uavta-core").isEqualTo(new TreeSet<>(LIBRARY_DEPENDENCIES));
    }

    /**
     * The whole tree a project depending on uavta-core gets (its runtime class path as Maven
     * resolved it for this build): the six libraries and what they bring, nothing of the command
     * line, the console or the bench.
     */
    @Test
    void theDependencyTreeOfTheLibraryHoldsNoneOfTheCommandLineNorTheConsole() {
        String classPath = property("uavta.core.classpath");
        Set<String> jars = new TreeSet<>();
        for (String entry : classPath.split(java.io.File.pathSeparator)) {
            if (!entry.isBlank()) {
                jars.add(Path.of(entry).getFileName().toString().replaceAll("-\\d[^-]*(-SNAPSHOT)?\\.jar$", ""));
            }
        }
        assertThat(jars).as("the library's runtime class path").isNotEmpty()
                .noneMatch(j -> j.contains("picocli") || j.contains("jfree") || j.contains("javalin") || j.contains("jetty")
                        || j.contains("logback") || j.startsWith("uavta-"))
                .isEqualTo(new TreeSet<>(LIBRARY_TREE));
    }

    @Test
    void theCoreJarNeedsNothingButTheJdkAndItsDependencies() throws Exception {
        Path jar = Path.of(property("uavta.core.jar"));
        assertThat(jar).as("the jar of uavta-core (mvn package builds it)").isRegularFile();
        try (java.util.jar.JarFile j = new java.util.jar.JarFile(jar.toFile())) {
            assertThat(j.stream().map(java.util.zip.ZipEntry::getName).toList()).as("the core jar's entries")
                    .anyMatch(n -> n.startsWith("org/uavta/planning/"))
                    .noneMatch(n -> FORBIDDEN.stream().anyMatch(f -> n.startsWith(f.replace('.', '/') + "/")))
                    .noneMatch(n -> n.startsWith("console/") || n.equals("uavta-logback.xml"));
        }
        ToolProvider jdeps = ToolProvider.findFirst("jdeps").orElseThrow(() -> new AssertionError("this JDK has no jdeps"));
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int rc = jdeps.run(new PrintWriter(out), new PrintWriter(err), "-verbose:package", "--multi-release", "17", jar.toString());
        assertThat(rc).as(err.toString()).isZero();
        Set<String> outside = new TreeSet<>();
        List<String> forbidden = new ArrayList<>();
        int edges = 0;
        for (String line : out.toString().split("\n")) {
            String[] parts = line.trim().split("\\s+");
            if (parts.length < 3 || !parts[0].startsWith("org.uavta") || !parts[1].equals("->")) {
                continue;
            }
            edges++;
            String to = parts[2];
            if (FORBIDDEN.stream().anyMatch(to::startsWith)) {
                forbidden.add(line.trim());
            }
            if (line.contains("not found")) {
                outside.add(to);
            }
        }
        assertThat(edges).as("jdeps listed the core's package dependencies").isGreaterThan(50);
        assertThat(forbidden).as("references the core must not have").isEmpty();
        assertThat(outside).as("packages outside the JDK the core refers to").allSatisfy(p ->
                assertThat(LIBRARY_PACKAGES.stream().anyMatch(p::startsWith)).as(p + " is in a library dependency").isTrue());
        assertThat(outside).as("it does use its libraries").anyMatch(p -> p.startsWith("com.fasterxml.jackson."));
    }

    /** What the build of uavta-core passes to this test (modules/core/pom.xml). */
    private static String property(String name) {
        String v = System.getProperty(name);
        if (v == null || v.startsWith("${")) {
            throw new AssertionError("no system property " + name + ": run this test with mvn verify");
        }
        return v;
    }
}
