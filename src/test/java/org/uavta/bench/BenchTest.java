package org.uavta.bench;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.OptionalDouble;

import org.junit.jupiter.api.Test;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.Objective;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanningBackend;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.Sequences;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.Unassigned;
import org.uavta.planning.lns.NativeBackend;

/** The table's rows for plans that cannot be compared: tasks left out, rules broken. */
class BenchTest {

    private static final double INF = Double.POSITIVE_INFINITY;

    private static final PlanningProblem TWO_VISITS = PlanningProblem.builder("two", Timeline.SIMULATION)
            .objective(Objective.THESIS)
            .vehicle(new ProblemVehicle("U", Point.of(0, 0), 0, INF, 0, 10, 12))
            .task(ProblemTask.visit("A", "M", Point.of(100, 0), 5))
            .task(ProblemTask.visit("B", "M", Point.of(200, 0), 5))
            .build();

    /** A backend that returns a fixed plan. */
    private record Fixed(String name, Plan plan) implements PlanningBackend {
        @Override
        public PlanningOutcome solve(PlanningProblem problem, SolveLimits limits) {
            return new PlanningOutcome.Solved(name, Duration.ZERO, plan, plan.cost(problem), true, Duration.ZERO, Duration.ZERO, 1);
        }
    }

    @Test
    void aPlanThatLeavesATaskOutOrBreaksARuleGetsNoRatio() {
        Plan leavesOut = Sequences.toPlan(TWO_VISITS, Map.of("U", List.of(new Sequences.Step("A", false))),
                List.of(new Unassigned("B", Unassigned.Reason.CONFLICT, "left out")));
        // A, B, then A again: a task done twice
        Plan twice = Sequences.toPlan(TWO_VISITS, Map.of("U", List.of(new Sequences.Step("A", false),
                new Sequences.Step("B", false), new Sequences.Step("A", false))), List.of());
        StringWriter s = new StringWriter();
        List<BenchRow> rows = Bench.run(List.of(new BenchInstance("two", TWO_VISITS, OptionalDouble.of(50.0))),
                List.of(new NativeBackend(), new Fixed("short", leavesOut), new Fixed("twice", twice)),
                SolveLimits.iterations(100, 1), new PrintWriter(s));
        assertThat(rows.get(0).violations()).isZero();
        assertThat(rows.get(1).violations()).isZero();
        assertThat(rows.get(1).unassigned()).isEqualTo(1);
        assertThat(rows.get(2).violations()).isPositive();
        assertThat(s.toString())
                .containsPattern("\\| native +\\| solved +\\|.*\\| +50\\.00 \\| +50\\.00 \\| 1\\.0000 +\\|")
                .containsPattern("\\| short +\\| solved +\\|.*\\| 25\\.00 \\(1 left\\) \\| +50\\.00 \\| - +\\|")
                .containsPattern("\\| twice +\\| solved +\\|.*INVALID \\| +50\\.00 \\| - +\\|");
    }
}
