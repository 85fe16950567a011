package org.uavta.planning;

import java.util.ArrayList;
import java.util.List;

import org.uavta.model.Point;
import org.uavta.planning.travel.Airspace;

/** Which tasks of a problem restricted airspace forbids; see {@link PlanningProblem#leftOutByAirspace()}. */
final class AirspaceRules {

    private AirspaceRules() {
    }

    static List<Unassigned> leftOut(PlanningProblem p) {
        Airspace air = p.travel().airspace();
        if (air.isEmpty()) {
            return List.of();
        }
        List<Unassigned> out = new ArrayList<>();
        List<ProblemTask> open = new ArrayList<>();
        for (ProblemTask t : p.tasks()) {
            String why = forbidden(air, t);
            if (why == null && !p.vehicles().isEmpty() && p.vehicles().stream().noneMatch(v -> p.airspaceAllows(v, t))) {
                // outside the least clearance, but inside every vehicle's own (fixed-wings' turns)
                why = p.vehicles().stream().map(v -> forbidden(p.travel().airspace(v), t)).filter(java.util.Objects::nonNull)
                        .min(java.util.Comparator.comparingInt(String::length)).orElseThrow() + " for every vehicle of the problem";
            }
            if (why != null) {
                out.add(new Unassigned(t.id(), Unassigned.Reason.IN_NO_FLY_ZONE, why));
            } else {
                open.add(t);
            }
        }
        List<Point> starts = p.vehicles().stream().map(ProblemVehicle::start).toList();
        List<Point> entries = new ArrayList<>();
        for (ProblemTask t : open) {
            entries.add(t.a());
            entries.add(t.b());
        }
        boolean[] ok = air.reachable(starts, entries);
        for (int i = 0; i < open.size(); i++) {
            ProblemTask t = open.get(i);
            boolean reach = ok[2 * i] || t.reversible() && ok[2 * i + 1];
            if (!reach) {
                out.add(new Unassigned(t.id(), Unassigned.Reason.NO_PATH, starts.isEmpty() ? "there is no vehicle"
                        : "no path outside the no-fly zones joins it to any vehicle's start"));
            }
        }
        return List.copyOf(out);
    }

    /** Why airspace forbids a task, or null. */
    static String forbidden(Airspace air, ProblemTask t) {
        if (air.inside(t.a())) {
            return "its " + (t.kind() == TaskKind.FLIGHT ? "start " : "place ") + t.a() + " lies inside a no-fly zone or its clearance ("
                    + air.clearance() + " m)";
        }
        if (air.inside(t.b())) {
            return "its end " + t.b() + " lies inside a no-fly zone or its clearance (" + air.clearance() + " m)";
        }
        if (t.kind() == TaskKind.FLIGHT && air.blocked(t.a(), t.b())) {
            return "its flight " + t.a() + " -> " + t.b() + " crosses a no-fly zone or its clearance (" + air.clearance() + " m)";
        }
        return null;
    }
}
