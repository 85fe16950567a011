package org.uavta.planning.pddl;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.uavta.TestScenarios;

/** Every transcript in src/test/resources/fixtures/ read to the right outcome and plan. */
class PlannerOutputFixturesTest {

    private static List<String> lines(String file) throws IOException {
        return Files.readAllLines(TestScenarios.fixtures().resolve(file));
    }

    private static OpticBackend.Verdict optic(String file, int exit) throws IOException {
        List<String> l = lines("optic/" + file);
        return OpticBackend.classify(OpticTranscript.parse(l), exit, false, l);
    }

    @Test
    void anytimeTwoPlansKeepsTheSecondAndIsFinished() throws IOException {
        OpticTranscript t = OpticTranscript.parse(lines("optic/anytime-two-plans.txt"));
        assertThat(t.plans()).extracting(OpticTranscript.Candidate::metric).containsExactly(47.333, 26.668);
        assertThat(t.plans().get(0).actions()).hasSize(7);
        assertThat(t.best().orElseThrow().actions()).containsExactly(
                "0.000: (move uav1 s1 a)  [3.333]",
                "3.334: (task-flight uav1 t1 a b)  [6.666]",
                "5.001: (move uav2 s2 c)  [5.333]",
                "10.335: (task-flight uav2 t2 c d)  [6.666]",
                "17.002: (task-track uav2 t3 d)  [1.000]");
        assertThat(t.finalSolution()).isTrue();
        // "Problem Unsolvable" after a plan only means no better plan: not a failure
        assertThat(optic("anytime-two-plans.txt", 0)).isInstanceOfSatisfying(OpticBackend.HasPlan.class, h -> {
            assertThat(h.finished()).isTrue();
            assertThat(h.plan().metric()).isEqualTo(26.668);
            assertThat(h.plansFound()).isEqualTo(2);
        });
    }

    @Test
    void singlePlan() throws IOException {
        assertThat(optic("single-plan.txt", 0)).isInstanceOfSatisfying(OpticBackend.HasPlan.class, h -> {
            assertThat(h.plan().metric()).isEqualTo(13.333);
            assertThat(h.plansFound()).isEqualTo(1);
            assertThat(h.finished()).isTrue();
        });
    }

    @Test
    void killedByTheCpuLimitKeepsTheLastOfFourPlans() throws IOException {
        OpticTranscript t = OpticTranscript.parse(lines("optic/patrol-time-windows.txt"));
        assertThat(t.plans()).hasSize(4);
        assertThat(t.finalSolution()).isFalse();
        assertThat(t.best().orElseThrow().metric()).isEqualTo(83.276);
        assertThat(t.best().orElseThrow().actions()).hasSize(10)
                .first().isEqualTo("0.000: (move uav1 s1 w2)  [7.189]");
        assertThat(optic("patrol-time-windows.txt", 137)).isInstanceOfSatisfying(OpticBackend.HasPlan.class,
                h -> assertThat(h.finished()).isFalse());
    }

    @Test
    void unsolvableSyntaxErrorAndCrash() throws IOException {
        assertThat(optic("unsolvable.txt", 0)).isInstanceOfSatisfying(OpticBackend.NoPlan.class, n -> {
            assertThat(n.kind()).isEqualTo(OpticBackend.NoPlan.Kind.UNSOLVABLE);
            assertThat(n.lines().get(0)).contains("deemed unsolvable");
        });
        assertThat(optic("syntax-error.txt", 0)).isInstanceOfSatisfying(OpticBackend.NoPlan.class, n -> {
            assertThat(n.kind()).isEqualTo(OpticBackend.NoPlan.Kind.CRASHED);
            assertThat(n.lines().get(0)).isEqualTo("p-syntax.pddl: line: 7: Error: Syntax error in problem definition.");
        });
        assertThat(optic("zero-length-move-crash.txt", 139)).isInstanceOfSatisfying(OpticBackend.NoPlan.class, n -> {
            assertThat(n.kind()).isEqualTo(OpticBackend.NoPlan.Kind.CRASHED);
            assertThat(n.exitStatus()).isEqualTo(139);
            assertThat(n.lines()).anyMatch(l -> l.startsWith("Fatal internal error: have a duration-dependent effect"));
        });
    }

    @Test
    void lpgPlanFilesAndTheirMetric() throws IOException {
        Path dir = TestScenarios.fixtures().resolve("lpg");
        List<String> best = Files.readAllLines(dir.resolve("no-windows.plan"));
        assertThat(best.stream().filter(PddlPlanReader::isAction)).hasSize(7);
        assertThat(best).contains("; MetricValue 48.00");
        List<String> track = Files.readAllLines(dir.resolve("tracking-n3.plan"));
        assertThat(track.stream().filter(PddlPlanReader::isAction)).containsExactly(
                "0.0002:   (MOVE UAV2 S2 P1) [6.0093])",
                "0.0002:   (MOVE UAV3 S3 P2) [13.3333])",
                "13.3338:   (TASK-TRACK UAV3 T2 P2) [1.0000])",
                "6.0098:   (TASK-TRACK UAV2 T1 P1) [1.0000])");
        assertThat(Files.readAllLines(dir.resolve("patrol.plan")).stream().filter(PddlPlanReader::isAction)).isNotEmpty();
    }

    @Test
    void lpgPicksThePlanFileOrTheNewestSolution(@org.junit.jupiter.api.io.TempDir Path dir) throws IOException {
        assertThat(LpgBackend.planFile(dir)).isEmpty();
        Files.writeString(dir.resolve("plan_1.SOL"), "x");
        Files.writeString(dir.resolve("plan_3.SOL"), "x");
        Files.writeString(dir.resolve("plan_2.SOL"), "x");
        assertThat(LpgBackend.planFile(dir)).contains(dir.resolve("plan_3.SOL"));
        Files.writeString(dir.resolve("plan"), "x");
        assertThat(LpgBackend.planFile(dir)).contains(dir.resolve("plan"));
    }
}
