package org.uavta.model;

import java.util.List;

/**
 * Turns a mission into elementary tasks (thesis 7.1). The operation model calls it when a
 * mission is added, again whenever time moves on for a mission that grows with time (patrol
 * periods, {@link Mission#growsWithTime()}), and again for every mission after the world it
 * depends on changed (a zone, the fleet); tasks whose id the model already holds are ignored,
 * so an implementation may return them again.
 */
@FunctionalInterface
public interface MissionDecomposer {

    /**
     * The elementary tasks of {@code mission} known at {@code context.now()}.
     *
     * @throws NoVehicleException       when it cannot be decomposed before a vehicle is there (a
     *                                  mapping with no vehicle to fix its swath): the model waits
     * @throws IllegalArgumentException when the mission cannot be decomposed for this fleet
     */
    List<Task> decompose(Mission mission, DecompositionContext context);
}
