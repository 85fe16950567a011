package org.uavta.scenario;

import java.util.Objects;

import org.uavta.model.AbsoluteTime;
import org.uavta.model.Mission;

/** A timed action of the operator in a scenario (the thesis' ScenarioPlayer). */
public sealed interface ScenarioEvent permits ScenarioEvent.AddMission, ScenarioEvent.SetWind, ScenarioEvent.EndMission, ScenarioEvent.AddZone,
        ScenarioEvent.EndZone, ScenarioEvent.Lose, ScenarioEvent.Land, ScenarioEvent.LinkLoss, ScenarioEvent.SetHome, ScenarioEvent.Rejoin {

    /** When it happens, absolute. */
    AbsoluteTime at();

    /**
     * The operator adds a mission.
     *
     * @param at       when
     * @param mission  the mission
     * @param priority  its priority for weighted objectives
     * @param stability the stability weight of its tasks (s per task moved to another vehicle), in place of the
     *                  operation's; empty for the operation's
     */
    record AddMission(AbsoluteTime at, Mission mission, double priority, java.util.OptionalDouble stability) implements ScenarioEvent {
        public AddMission {
            Objects.requireNonNull(at, "at");
            Objects.requireNonNull(mission, "mission");
            Objects.requireNonNull(stability, "stability");
        }

        /** With the operation's stability weight. */
        public AddMission(AbsoluteTime at, Mission mission, double priority) {
            this(at, mission, priority, java.util.OptionalDouble.empty());
        }
    }

    /**
     * The operator ends a mission.
     *
     * @param at        when
     * @param missionId the mission
     */
    record EndMission(AbsoluteTime at, String missionId) implements ScenarioEvent {
        public EndMission {
            Objects.requireNonNull(at, "at");
            Objects.requireNonNull(missionId, "missionId");
        }
    }

    /**
     * A no-fly zone becomes known (the scenario's {@code noFlyZones} at time 0, an {@code addZone} event later).
     *
     * @param at   when
     * @param zone the zone, with its active interval
     */
    record AddZone(AbsoluteTime at, org.uavta.model.NoFlyZone zone) implements ScenarioEvent {
        public AddZone {
            Objects.requireNonNull(at, "at");
            Objects.requireNonNull(zone, "zone");
        }
    }

    /**
     * The operator ends a no-fly zone.
     *
     * @param at     when
     * @param zoneId the zone
     */
    record EndZone(AbsoluteTime at, String zoneId) implements ScenarioEvent {
        public EndZone {
            Objects.requireNonNull(at, "at");
            Objects.requireNonNull(zoneId, "zoneId");
        }
    }

    /** A vehicle is lost at once (the simulator drops it and tells the controller). */
    record Lose(AbsoluteTime at, String vehicleId) implements ScenarioEvent {
        public Lose {
            Objects.requireNonNull(at, "at");
            Objects.requireNonNull(vehicleId, "vehicleId");
        }
    }

    /** A vehicle must land: it flies home and leaves the operation. */
    record Land(AbsoluteTime at, String vehicleId) implements ScenarioEvent {
        public Land {
            Objects.requireNonNull(at, "at");
            Objects.requireNonNull(vehicleId, "vehicleId");
        }
    }

    /** A vehicle's link is down for {@code seconds}: nothing is heard from it, commands to it are lost. */
    record LinkLoss(AbsoluteTime at, String vehicleId, double seconds) implements ScenarioEvent {
        public LinkLoss {
            Objects.requireNonNull(at, "at");
            Objects.requireNonNull(vehicleId, "vehicleId");
        }
    }

    /** A vehicle lost or landed before joins again, at a position with an endurance. */
    record Rejoin(AbsoluteTime at, org.uavta.model.Vehicle vehicle) implements ScenarioEvent {
        public Rejoin {
            Objects.requireNonNull(at, "at");
            Objects.requireNonNull(vehicle, "vehicle");
        }
    }

    /** A vehicle's home moves: where it flies when it is sent home (the operator's "set home"). */
    record SetHome(AbsoluteTime at, String vehicleId, org.uavta.model.Point home) implements ScenarioEvent {
        public SetHome {
            Objects.requireNonNull(at, "at");
            Objects.requireNonNull(vehicleId, "vehicleId");
            Objects.requireNonNull(home, "home");
        }
    }

    /**
     * The wind is now {@code wind} (the scenario's {@code wind} at time 0, an {@code addWind}
     * event later): the simulator flies in it and plans are made for it from then on.
     */
    record SetWind(AbsoluteTime at, org.uavta.model.Wind wind) implements ScenarioEvent {
        public SetWind {
            Objects.requireNonNull(at, "at");
            Objects.requireNonNull(wind, "wind");
        }
    }
}
