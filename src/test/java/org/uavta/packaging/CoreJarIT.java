package org.uavta.packaging;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.spi.ToolProvider;
import java.util.stream.Stream;

import javax.xml.parsers.DocumentBuilderFactory;

import org.junit.jupiter.api.Test;
import org.w3c.dom.Element;
import org.w3c.dom.Node;
import org.w3c.dom.NodeList;

/**
 * The library a program embeds holds none of the command line, the console or the bench: the
 * {@code core} jar, read by the JDK's {@code jdeps}, refers to no class of picocli, JFreeChart or
 * Javalin and to no package left out of it, and to nothing outside the JDK but the libraries its
 * dependency tree holds; that tree (what a project depending on this one gets: the dependencies
 * neither optional nor test-scoped) is Jackson, JTS, SLF4J, proj4j, JGraphT and Commons Math.
 */
class CoreJarIT {

    /** What a project that depends on the library gets (artifact ids). */
    private static final Set<String> LIBRARY_DEPENDENCIES = Set.of("jackson-databind", "jts-core", "slf4j-api", "proj4j",
            "jgrapht-core", "commons-math3");
    /** The packages (prefixes) those libraries hold. */
    private static final List<String> LIBRARY_PACKAGES = List.of("com.fasterxml.jackson.", "org.locationtech.jts.",
            "org.slf4j", "org.locationtech.proj4j", "org.jgrapht", "org.apache.commons.math3.");
    /** What the core must never need. */
    private static final List<String> FORBIDDEN = List.of("picocli", "org.jfree", "io.javalin", "org.uavta.cli", "org.uavta.serve",
            "org.uavta.bench", "org.uavta.report.folder");

    @Test
    void theDependencyTreeOfTheLibraryHoldsNoneOfTheCommandLineNorTheConsole() throws Exception {
        var doc = DocumentBuilderFactory.newInstance().newDocumentBuilder().parse(Path.of("pom.xml").toFile());
        Element project = doc.getDocumentElement();
        Set<String> reached = new TreeSet<>();
        for (Node n = project.getFirstChild(); n != null; n = n.getNextSibling()) {
            if (n instanceof Element e && e.getTagName().equals("dependencies")) {
                NodeList deps = e.getElementsByTagName("dependency");
                for (int i = 0; i < deps.getLength(); i++) {
                    Element d = (Element) deps.item(i);
                    String scope = text(d, "scope", "compile");
                    boolean optional = Boolean.parseBoolean(text(d, "optional", "false"));
                    if (!optional && (scope.equals("compile") || scope.equals("runtime"))) {
                        reached.add(text(d, "artifactId", ""));
                    }
                }
            }
        }
        assertThat(reached).as("the dependencies a project using the library gets").isEqualTo(new TreeSet<>(LIBRARY_DEPENDENCIES));
    }

    @Test
    void theCoreJarNeedsNothingButTheJdkAndItsDependencies() throws Exception {
        Path jar;
        try (Stream<Path> s = Files.list(Path.of("target"))) {
            jar = s.filter(p -> p.getFileName().toString().endsWith("-core.jar")).findFirst()
                    .orElseThrow(() -> new AssertionError("no target/*-core.jar: mvn package builds it"));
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

    private static String text(Element d, String tag, String otherwise) {
        for (Node n = d.getFirstChild(); n != null; n = n.getNextSibling()) {
            if (n instanceof Element e && e.getTagName().equals(tag)) {
                return e.getTextContent().trim();
            }
        }
        return otherwise;
    }
}
