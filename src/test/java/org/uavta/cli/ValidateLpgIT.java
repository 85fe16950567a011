package org.uavta.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.TestScenarios;
import org.uavta.planning.pddl.LpgIT;

/** {@code uavta pddl}, the real LPG-td run by hand, {@code uavta validate}: the round trip of a planning experiment. */
class ValidateLpgIT {

    private static String cli(String... args) {
        CommandLineTest.Run r = CommandLineTest.run(args);
        assertThat(r.code()).as("uavta %s: %s%s", String.join(" ", args), r.out(), r.err()).isZero();
        return r.out();
    }

    @Test
    void aPlanOfLpgRunByHandOnTheFilesOfUavtaPddlIsValidatedByUavtaValidate(@TempDir Path dir) throws Exception {
        // what a user does: write the files, run the planner through the thesis' ulimit wrapper, check its plan
        String scenario = TestScenarios.path("tracking").toString();
        cli("pddl", scenario, "--out", dir.toString());
        Path binary = LpgIT.lpg().orElseThrow().path();
        Process p = new ProcessBuilder(List.of("bash", TestScenarios.root().resolve("pddl/solve.sh").toString(), "20", "4000000",
                binary.toString(), "-o", "domain.pddl", "-f", "problem-interrupting.pddl", "-n", "1", "-seed", "1", "-out", "plan"))
                .directory(dir.toFile()).redirectErrorStream(true).redirectOutput(dir.resolve("lpg.log").toFile()).start();
        try {
            assertThat(p.waitFor(30, TimeUnit.SECONDS)).as("LPG-td ended within 30 s").isTrue();
        } finally {
            p.descendants().forEach(ProcessHandle::destroyForcibly);
            p.destroyForcibly();
        }
        Path plan = Files.exists(dir.resolve("plan")) ? dir.resolve("plan") : dir.resolve("plan_1.SOL");
        assertThat(plan).as("LPG-td's plan file; its log:\n%s", Files.readString(dir.resolve("lpg.log"))).exists();
        // LPG-td separates dependent actions by less than OPTIC's 0.001 s: VAL's rule at 0.001 rejects its plan, at 0.0001 not
        CommandLineTest.Run strict = CommandLineTest.run("validate", scenario, plan.toString());
        assertThat(strict.code()).as(strict.out()).isEqualTo(Main.EXIT_FAILED);
        assertThat(strict.out()).contains("EPSILON").contains("PDDL semantics (VAL's rules, epsilon 0.001 s): Plan failed to execute");
        String out = cli("validate", scenario, plan.toString(), "--epsilon", "0.0001");
        assertThat(out).contains("against the interrupting problem of tracking").contains("2 of 2 tasks planned").endsWith("valid" + System.lineSeparator());
    }
}
