package org.uavta.decompose;

import java.util.List;

import org.uavta.model.DecompositionContext;
import org.uavta.model.Mission;
import org.uavta.model.Task;

/**
 * Decomposition of one type of mission.
 *
 * @param <M> the mission type
 */
public interface Decomposer<M extends Mission> {

    /** The mission type this decomposer handles. */
    Class<M> missionType();

    /**
     * The elementary tasks of {@code mission} at {@code context.now()}, in a stable order
     * and with stable ids (calling again later returns the same tasks and maybe more).
     */
    List<Task> decompose(M mission, DecompositionContext context);
}
