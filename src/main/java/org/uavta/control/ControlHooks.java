package org.uavta.control;

import java.util.Optional;

import org.uavta.planning.Plan;

/** What the controller's parts ({@link FleetWatch}, {@link PlanApplication}) need of the controller they serve. */
interface ControlHooks {

    /** The simulator the controller commands. */
    Simulator sim();

    /** How the controller replans now. */
    ControllerConfig config();

    /** The plan being flown, if any. */
    Optional<Plan> current();

    /** A replanning is to start at the next tick, for {@code why}. */
    void replanBecause(String why);

    /** The world changed (a zone added, a vehicle left): a plan made before is not applied. */
    void worldChanged();
}
