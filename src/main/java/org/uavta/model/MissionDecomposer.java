package org.uavta.model;

import java.util.List;

/**
 * Turns a mission into elementary tasks (thesis 7.1). The operation model calls it when a
 * mission is added and again whenever time moves on, so that missions that grow with time
 * (patrol periods) can add tasks; tasks whose id the model already holds are ignored, so an
 * implementation may return them again.
 */
@FunctionalInterface
public interface MissionDecomposer {

    /**
     * The elementary tasks of {@code mission} known at {@code context.now()}.
     *
     * @throws IllegalArgumentException when the mission cannot be decomposed for this fleet
     *                                  (for example a mapping mission with no vehicle)
     */
    List<Task> decompose(Mission mission, DecompositionContext context);
}
