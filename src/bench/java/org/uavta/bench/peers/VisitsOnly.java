package org.uavta.bench.peers;

import org.uavta.planning.PlanningProblem;
import org.uavta.planning.TaskKind;

/** What jsprit can express: visits with windows, vehicles with speeds, start times and endurance. */
final class VisitsOnly {

    private VisitsOnly() {
    }

    static boolean expressible(PlanningProblem p) {
        return !p.tasks().isEmpty() && p.tasks().stream().allMatch(t -> t.kind() == TaskKind.VISIT)
                && p.objective().name().equals("makespan+move-time");
    }
}
