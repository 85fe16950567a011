package org.uavta.planning;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;
import org.uavta.planning.lns.NativeBackend;

class PlanJsonTest {

    @Test
    void plansRoundTripUnchanged() {
        for (String sc : new String[]{"mapping", "tracking", "patrol", "measurement", "search"}) {
            PlanningProblem p = TestProblems.firstPlanning(sc).interrupting();
            Plan plan = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(200, 1)));
            String json = PlanJson.write(plan);
            Plan back = PlanJson.read(json);
            assertThat(back).isEqualTo(plan);
            assertThat(PlanJson.write(back)).isEqualTo(json);
        }
    }

    @Test
    void badPlanJsonNamesThePath() {
        assertThatThrownBy(() -> PlanJson.read("{\"offsetMs\": 0, \"routes\": {\"U\": [{\"type\": \"fly\", \"start\": 0, \"duration\": 1}]}}"))
                .hasMessage("$.routes.U[0].type: unknown element type \"fly\" (known: task, move, wait)");
        assertThatThrownBy(() -> PlanJson.read("{\"routes\": {}}")).hasMessage("$.offsetMs: missing field \"offsetMs\"");
        assertThatThrownBy(() -> PlanJson.read("{\"offsetMs\": 0, \"offsetMs\": 5, \"routes\": {}}"))
                .hasMessageStartingWith("$: not valid JSON (line 1, column ").hasMessageContaining("Duplicate field 'offsetMs'");
        assertThatThrownBy(() -> PlanJson.read("{\"offsetMs\": 0, \"routes\": {}} []"))
                .hasMessageStartingWith("$: not valid JSON (line 1, column ").hasMessageContaining("Trailing token");
    }
}
