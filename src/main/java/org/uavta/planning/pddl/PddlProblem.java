package org.uavta.planning.pddl;

import java.util.List;
import java.util.Map;
import java.util.Optional;

import org.uavta.model.Point;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.Unassigned;

/**
 * A planning problem written as PDDL, with the map from its names back to the model.
 *
 * @param source    the problem it was written from
 * @param text      the PDDL problem file
 * @param left      tasks left out of the PDDL (their window is over before the plan starts)
 * @param locations the point of every location name
 * @param headings  the heading of every location name under turn-aware travel (a pose: a
 *                  flight's direction at its ends, a fixed-wing's own at its start), NaN for any
 * @param names     the names of vehicles and tasks
 */
public record PddlProblem(PlanningProblem source, String text, List<Unassigned> left, Map<String, Point> locations,
                          Map<String, Double> headings, PddlNamesView names) {

    /** Lookup of model ids by PDDL name. */
    public interface PddlNamesView {
        /** The vehicle id of a PDDL vehicle name. */
        Optional<String> vehicle(String name);

        /** The task id of a PDDL task name. */
        Optional<String> task(String name);

        /** The PDDL name of a vehicle id. */
        String vehicleName(String id);

        /** The PDDL name of a task id. */
        String taskName(String id);
    }

    public PddlProblem {
        left = List.copyOf(left);
        locations = Map.copyOf(locations);
        headings = Map.copyOf(headings);
    }

    /**
     * The PDDL location of a point (within {@link ProblemBuilder#SAME_PLACE}) with a heading
     * ({@code NaN}: a location of any heading), if the problem has it.
     */
    public Optional<String> locationName(Point p, double heading) {
        return locations.entrySet().stream().filter(e -> e.getValue().distanceTo(p) < ProblemBuilder.SAME_PLACE
                        && ProblemBuilder.sameHeading(headings.getOrDefault(e.getKey(), Double.NaN), heading))
                .map(Map.Entry::getKey).sorted().findFirst();
    }

    /** A PDDL location of a point (within {@link ProblemBuilder#SAME_PLACE}) whatever its heading, the first by name, if any. */
    public Optional<String> locationName(Point p) {
        return locations.entrySet().stream().filter(e -> e.getValue().distanceTo(p) < ProblemBuilder.SAME_PLACE)
                .map(Map.Entry::getKey).sorted().findFirst();
    }

    /** The point of a PDDL location name (any case). */
    public Optional<Point> location(String name) {
        return Optional.ofNullable(locations.get(name.toLowerCase(java.util.Locale.ROOT)));
    }
}
