package org.uavta;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Assumptions;

/** The Python of the tests that need one: {@code UAVTA_PYTHON}, else {@code .tools/venv} (which .ci/run makes). */
public final class TestPython {

    private TestPython() {
    }

    /** That Python, if it imports {@code module}; the test is skipped (with why) otherwise. */
    public static Path with(String module) throws Exception {
        String given = System.getenv("UAVTA_PYTHON");
        Path p = given != null ? Path.of(given) : Path.of(".tools", "venv", "bin", "python");
        Assumptions.assumeTrue(Files.isExecutable(p), "no Python at " + p + ": .ci/run installs it with " + module + "; skipped");
        Process check = new ProcessBuilder(p.toString(), "-c", "import " + module).redirectErrorStream(true).start();
        check.getInputStream().readAllBytes();
        Assumptions.assumeTrue(check.waitFor(60, TimeUnit.SECONDS) && check.exitValue() == 0,
                module + " is not installed for " + p + " (.ci/run installs it); skipped");
        return p;
    }
}
