package org.uavta.decompose;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.uavta.model.AbsoluteTime;
import org.uavta.model.DecompositionContext;
import org.uavta.model.MissionTooLargeException;
import org.uavta.model.FlightTask;
import org.uavta.model.PatrolMission;
import org.uavta.model.Task;
import org.uavta.model.TaskState;
import org.uavta.model.TimeWindow;

/**
 * Patrol (thesis 7.1.3): a reversible flight for each pair of consecutive way-points in each
 * period, with the period's start and end as delay and deadline. Periods start at the time
 * the mission was added, every {@code t_period} seconds; those that start before
 * {@code t_limit = now + PLAN_AHEAD_LIMIT} exist; those that ended before now are not made again.
 * Task ids are {@code <mission>.k<period>.s<segment>},
 * the period counted from 0 and the segment from 1.
 */
public final class PatrolDecomposer implements Decomposer<PatrolMission> {

    @Override
    public Class<PatrolMission> missionType() {
        return PatrolMission.class;
    }

    @Override
    public List<Task> decompose(PatrolMission m, DecompositionContext ctx) {
        AbsoluteTime limit = ctx.now().plusSeconds(ctx.constants().planAheadLimit());
        // periods that ended before now are in the model already, or were given up: start at the current one
        long first = Math.max(0, periodAt(m, ctx.addedAt(), ctx.now()));
        double periods = Math.ceil(limit.secondsSince(ctx.addedAt()) / m.period()) - first;
        double count = periods * m.segments();
        if (count > ctx.constants().maxTasksPerMission()) {
            throw MissionTooLargeException.perMission(m.id(), "period", (long) Math.min(Long.MAX_VALUE, count), ctx.constants(),
                    String.format(Locale.ROOT, "%d segments in each of %.0f periods of %s s within planAheadLimit %s s",
                            m.segments(), periods, m.period(), ctx.constants().planAheadLimit()));
        }
        List<Task> out = new ArrayList<>();
        for (long k = first; ; k++) {
            AbsoluteTime start = ctx.addedAt().plusSeconds(k * m.period());
            if (!start.isBefore(limit)) {
                break;
            }
            AbsoluteTime end = ctx.addedAt().plusSeconds((k + 1) * m.period());
            TimeWindow w = new TimeWindow(ctx.timeline().toPlan(start), ctx.timeline().toPlan(end));
            for (int s = 0; s < m.segments(); s++) {
                out.add(new FlightTask(m.id() + ".k" + k + ".s" + (s + 1), m.id(), m.route().get(s), m.route().get(s + 1),
                        m.height(), true, ctx.timeline(), w, TaskState.PENDING, m.requires()));
            }
        }
        return out;
    }

    /** Index of the period that contains {@code t}, for a patrol added at {@code addedAt}. */
    public static long periodAt(PatrolMission m, AbsoluteTime addedAt, AbsoluteTime t) {
        return (long) Math.floor(t.secondsSince(addedAt) / m.period());
    }
}
