package org.uavta.cli;

import java.util.Optional;

import org.uavta.model.AbsoluteTime;
import org.uavta.model.OperationModel;
import org.uavta.planning.Objective;
import org.uavta.planning.ProblemFactory;
import org.uavta.planning.ProblemPair;
import org.uavta.planning.TravelModel;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioModels;

/** The problems of a scenario's first planning: its first operator action, the plan starting t_rep later. */
final class FirstPlanning {

    private FirstPlanning() {
    }

    static ProblemPair of(Scenario s, double tRepSeconds, Objective objective) {
        AbsoluteTime first = ScenarioModels.firstEvent(s);
        OperationModel m = ScenarioModels.at(s, first);
        return ProblemFactory.build(m, Optional.empty(), first.plusSeconds(tRepSeconds), objective, TravelModel.STRAIGHT_LINE,
                s.name() + "-1");
    }
}
