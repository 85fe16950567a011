package org.uavta.decompose;

import java.util.ArrayList;
import java.util.List;

import org.uavta.model.DecompositionContext;
import org.uavta.model.FlightTask;
import org.uavta.model.MappingMission;
import org.uavta.model.MissionTooLargeException;
import org.uavta.model.Task;
import org.uavta.model.TaskState;
import org.uavta.model.TimeWindow;

/**
 * Mapping (thesis 7.1.1): strips of width {@code REZ * R_h} at height
 * {@code width / (2 tan(FOV_h / 2))}, each cut into {@code max(1, floor(length /
 * FLIGHT_LENGTH))} equal reversible flights without a window. Task ids are
 * {@code <mission>.s<strip>.p<part>}, strips and parts counted from 1.
 */
public final class MappingDecomposer implements Decomposer<MappingMission> {

    @Override
    public Class<MappingMission> missionType() {
        return MappingMission.class;
    }

    @Override
    public List<Task> decompose(MappingMission m, DecompositionContext ctx) {
        Coverage cov = Coverage.of(m.id(), m.rez(), m.requires(), ctx);
        List<Strip> strips = Coverage.strips(m.id(), m.area(), m.rez(), cov, ctx);
        double total = strips.stream().mapToDouble(s -> Math.max(1, Math.floor(s.length() / ctx.constants().flightLength()))).sum();
        if (total > ctx.constants().maxTasksPerMission()) {
            throw MissionTooLargeException.perMission(m.id(), "area", (long) Math.min(Long.MAX_VALUE, total), ctx.constants(),
                    strips.size() + " strips cut into flights of " + ctx.constants().flightLength() + " m");
        }
        List<Task> out = new ArrayList<>();
        int stripNo = 0;
        for (Strip s : strips) {
            stripNo++;
            int parts = Math.max(1, (int) Math.floor(s.length() / ctx.constants().flightLength()));
            for (int p = 0; p < parts; p++) {
                out.add(new FlightTask(m.id() + ".s" + stripNo + ".p" + (p + 1), m.id(),
                        s.at((double) p / parts), s.at((double) (p + 1) / parts), cov.height(), true,
                        ctx.timeline(), TimeWindow.ALWAYS, TaskState.PENDING, cov.requires()));
            }
        }
        return out;
    }
}
