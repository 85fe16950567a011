package org.uavta.decompose;

import java.util.ArrayList;
import java.util.List;

import org.uavta.model.DecompositionContext;
import org.uavta.model.FlightTask;
import org.uavta.model.PlanTime;
import org.uavta.model.SearchMission;
import org.uavta.model.Task;
import org.uavta.model.TaskState;
import org.uavta.model.TimeWindow;
import org.uavta.model.Vehicle;

/**
 * Search (thesis 7.1.2): the strips of mapping, each one flight A to B only, all in the same
 * direction, starting together at {@code t_start}; the deadline is the delay plus the time
 * the slowest vehicle that may fly it (the slowest of the fleet when none may) needs for the strip, over the ground in the
 * wind known when the mission is decomposed (in still air where that vehicle makes no way on it). Task ids are
 * {@code <mission>.s<strip>}.
 */
public final class SearchDecomposer implements Decomposer<SearchMission> {

    @Override
    public Class<SearchMission> missionType() {
        return SearchMission.class;
    }

    @Override
    public List<Task> decompose(SearchMission m, DecompositionContext ctx) {
        Coverage cov = Coverage.of(m.id(), m.rez(), m.requires(), ctx, m.area());
        // the windows are as long as the slowest vehicle that may fly a strip needs
        double slowest = ctx.fleet().stream().filter(v -> cov.requires().metBy(v.payload())).mapToDouble(Vehicle::vOpt).min()
                .orElseGet(() -> ctx.fleet().stream().mapToDouble(Vehicle::vOpt).min().orElseThrow());
        PlanTime delay = ctx.timeline().toPlan(m.start());
        List<Task> out = new ArrayList<>();
        int stripNo = 0;
        for (Strip s : Coverage.strips(m.id(), m.area(), m.rez(), cov, ctx)) {
            stripNo++;
            double g = ctx.wind().isCalm() ? slowest : ctx.wind().groundSpeed(slowest, s.a().headingTo(s.b()));
            TimeWindow w = new TimeWindow(delay, delay.plus(s.length() / (Double.isNaN(g) ? slowest : g)));
            out.add(new FlightTask(m.id() + ".s" + stripNo, m.id(), s.a(), s.b(), cov.height(), false,
                    ctx.timeline(), w, TaskState.PENDING, cov.requires()));
        }
        return out;
    }
}
