package org.uavta.planning.pddl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.uavta.TestScenarios;

/**
 * The PDDL-level validator against KCL's VAL ({@code fixtures/val/verdicts.json}: 54 plans of
 * this project's own problems, as printed, epsilon-separated, broken four ways, and OPTIC's):
 * the same verdict, the same final value, the same kind of reason, on every case.
 */
class PddlValidatorTest {

    private static final Path VAL = TestScenarios.fixtures().resolve("val");

    static Stream<Arguments> verdicts() throws IOException {
        JsonNode root = new ObjectMapper().readTree(VAL.resolve("verdicts.json").toFile());
        List<Arguments> out = new ArrayList<>();
        for (JsonNode c : root.get("cases")) {
            out.add(Arguments.of(c.get("plan").asText(), c.get("domain").asText(), c.get("problem").asText(),
                    c.get("valValid").asBoolean(), c.get("valFinalValue").isNull() ? Double.NaN : c.get("valFinalValue").asDouble(),
                    c.get("valSays").asText()));
        }
        assertThat(out).hasSize(54);
        return out.stream();
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("verdicts")
    void agreesWithVal(String plan, String domain, String problem, boolean valid, double value, String says) throws IOException {
        PddlValidator.Verdict v = PddlValidator.validate(VAL.resolve(domain), VAL.resolve(problem), VAL.resolve(plan),
                PddlValidator.EPSILON);
        assertThat(v.valid()).as(plan + ": " + v.reason()).isEqualTo(valid);
        if (valid) {
            assertThat(v.finalValue().getAsDouble()).as(plan).isCloseTo(value, within(0.002));
        } else {
            assertThat(v.reason()).as(plan).startsWith(says);
        }
    }

    @Test
    void aMoveEndingWhereTheNextActionStartsIsOneHappeningAndFails() throws IOException {
        PddlValidator.Verdict v = PddlValidator.validate(VAL.resolve("tracking-straight/domain.pddl"),
                VAL.resolve("tracking-straight/problem-interrupting.pddl"), VAL.resolve("tracking-straight-native.plan"), 0.001);
        assertThat(v.reason()).isEqualTo("Plan failed to execute: (task-track uav_2 t1-track l1) - start has an unsatisfied"
                + " precondition (available uav_2) at time 6.009");
    }

    @Test
    void aTextItCannotReadIsRefusedByName() {
        assertThatThrownBy(() -> PddlValidator.validate("(define (domain d)", "(define (problem p))", List.of(), 0.001))
                .isInstanceOf(PddlValidator.UnreadableException.class).hasMessageContaining("ends inside a list");
        assertThatThrownBy(() -> PddlValidator.validate("(define (domain d))", "(define (problem p))",
                List.of("0.000: (fly uav_1 a b)  [1.000]"), 0.001))
                .hasMessageContaining("the domain has no action fly");
    }
}
