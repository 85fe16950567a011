package org.uavta.planning.lns;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.uavta.model.Point;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.PlanValidator;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TestProblems;
import org.uavta.planning.TravelModel;
import org.uavta.planning.Violation;
import org.uavta.model.Timeline;

/** A hand-worked case of turn-aware travel: a fixed-wing's U-turn between two strips. */
class TurnAwareTest {

    @Test
    void aFixedWingPaysForItsUTurnsAndAStraightTimedPlanBreaksTheProblem() {
        // two strips flown east then west, 60 m apart: a fixed-wing of radius 30 m needs a half circle between them
        ProblemVehicle wing = new ProblemVehicle("W", Point.of(-100, 0), 0, Double.POSITIVE_INFINITY, 10, 30, 35,
                org.uavta.model.Payload.EMPTY, 30, 0);
        PlanningProblem.Builder b = PlanningProblem.builder("u-turn", Timeline.SIMULATION).vehicle(wing)
                .task(ProblemTask.flight("S1", "M", Point.of(0, 0), Point.of(300, 0)))
                .task(ProblemTask.flight("S2", "M", Point.of(300, 60), Point.of(0, 60)));
        PlanningProblem turns = b.travel(TravelModel.TURN_AWARE).build();
        PlanningProblem straight = turns.toBuilder().travel(TravelModel.STRAIGHT_LINE).build();
        Plan pt = TestProblems.solvedAndValid(turns, new NativeBackend().solve(turns, SolveLimits.iterations(200, 1)));
        Plan ps = TestProblems.solvedAndValid(straight, new NativeBackend().solve(straight, SolveLimits.iterations(200, 1)));
        List<PlanElement> route = pt.route("W");
        // move 100 m straight ahead, S1, the U-turn of pi * 30 m, S2
        PlanElement.Move uTurn = (PlanElement.Move) route.get(2);
        assertThat(uTurn.duration() * 30).isCloseTo(Math.PI * 30, within(1e-3));
        assertThat(((PlanElement.Move) route.get(0)).duration() * 30).isCloseTo(100, within(1e-3));
        assertThat(pt.thesisMetric() - ps.thesisMetric()).isCloseTo(2 * (Math.PI * 30 - 60) / 30, within(1e-3));
        assertThat(PlanValidator.validate(turns, ps)).extracting(Violation::rule).contains(Violation.Rule.DURATION);
    }
}
