package org.uavta.scenario;

import java.util.Optional;

import org.uavta.decompose.StandardDecomposer;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.OperationModel;
import org.uavta.planning.Objective;
import org.uavta.planning.ProblemFactory;
import org.uavta.planning.ProblemPair;
import org.uavta.planning.TravelModel;
import org.uavta.planning.travel.Airspace;

/** Building an {@link OperationModel} from a scenario without simulating it. */
public final class ScenarioModels {

    private ScenarioModels() {
    }

    /**
     * The model of a scenario at {@code upTo}: the fleet at its starting positions and every
     * operator action up to and including that time applied, in order.
     *
     * @throws IllegalArgumentException when a mission cannot be decomposed
     */
    public static OperationModel at(Scenario s, AbsoluteTime upTo) {
        OperationModel model = new OperationModel(s.constants(), StandardDecomposer.standard());
        model.advanceTo(s.spawnAt().isAfter(upTo) ? upTo : s.spawnAt());
        s.fleet().forEach(f -> {
            model.putVehicle(f.vehicle());
            model.setHome(f.id(), f.home());
        });
        for (ScenarioEvent e : s.events()) {
            if (e.at().isAfter(upTo)) {
                break;
            }
            if (e.at().isAfter(model.now())) {
                model.advanceTo(e.at());
            }
            apply(model, e);
        }
        return model;
    }

    /** An operator action on the model, without flying: a mission or zone added or ended (vehicle faults do nothing here). */
    public static void apply(OperationModel model, ScenarioEvent e) {
        if (e instanceof ScenarioEvent.AddMission a) {
            model.addMission(a.mission(), a.priority(), a.stability());
        } else if (e instanceof ScenarioEvent.EndMission end) {
            model.removeMission(end.missionId());
        } else if (e instanceof ScenarioEvent.AddZone z) {
            model.addZone(z.zone());
        } else if (e instanceof ScenarioEvent.EndZone z) {
            model.endZone(z.zoneId());
        } else if (e instanceof ScenarioEvent.SetWind w) {
            model.setWind(w.wind());
        }
    }

    /**
     * The two problems of a scenario's first planning, without flying: the model after the
     * first operator action, the plan starting {@code tRepSeconds} later, vehicles where they spawn.
     *
     * @param name a name for the problems
     */
    public static ProblemPair firstPlanning(Scenario s, double tRepSeconds, Objective objective, String name) {
        return firstPlanning(s, tRepSeconds, objective, TravelModel.STRAIGHT_LINE, name);
    }

    /** The same under a travel model (kept out of the scenario's restricted airspace). */
    public static ProblemPair firstPlanning(Scenario s, double tRepSeconds, Objective objective, TravelModel travel, String name) {
        AbsoluteTime first = firstEvent(s);
        OperationModel model = at(s, first);
        return ProblemFactory.build(model, Optional.empty(), first.plusSeconds(tRepSeconds), objective,
                travel.avoiding(Airspace.ahead(model)), name);
    }

    /** The time of the first mission the operator adds (or ends), or the spawn time if there is none. */
    public static AbsoluteTime firstEvent(Scenario s) {
        return s.events().stream().filter(e -> e instanceof ScenarioEvent.AddMission || e instanceof ScenarioEvent.EndMission)
                .map(ScenarioEvent::at).findFirst().orElse(s.spawnAt());
    }
}
