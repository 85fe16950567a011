package org.uavta.decompose;

import java.util.List;

import org.uavta.model.DecompositionContext;
import org.uavta.model.PlanTime;
import org.uavta.model.Task;
import org.uavta.model.TaskState;
import org.uavta.model.TimeWindow;
import org.uavta.model.TrackTask;
import org.uavta.model.TrackingMission;

/**
 * Tracking (thesis 7.1): one track task at the target's last known position, its deadline
 * converted to plan-relative time. The task id is {@code <mission>.track}.
 */
public final class TrackingDecomposer implements Decomposer<TrackingMission> {

    @Override
    public Class<TrackingMission> missionType() {
        return TrackingMission.class;
    }

    @Override
    public List<Task> decompose(TrackingMission m, DecompositionContext ctx) {
        PlanTime deadline = m.deadline().map(ctx.timeline()::toPlan).orElse(PlanTime.NEVER);
        TimeWindow w = new TimeWindow(ctx.timeline().toPlan(ctx.addedAt()), deadline);
        return List.of(new TrackTask(m.id() + ".track", m.id(), m.target(), m.vMin(), m.vMax(),
                ctx.timeline(), w, TaskState.PENDING, m.requires()));
    }
}
