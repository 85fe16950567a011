package org.uavta.model;

/**
 * A high-level mission the operator adds to an operation (thesis 3.4). Each is decomposed
 * into elementary {@link Task}s.
 */
public sealed interface Mission permits MappingMission, SearchMission, TrackingMission, PatrolMission, MeasurementMission {

    /** Unique id within the operation, e.g. {@code M1}. */
    String id();

    /** The kind of mission, as written in scenario files. */
    String kind();

    /** What a UAV must carry to take the mission's tasks. */
    Requirement requires();

    /** The same mission with another requirement. */
    Mission withRequires(Requirement r);

    /**
     * Whether its decomposition grows as time goes on (a patrol makes its periods within the
     * plan-ahead limit), so that the model decomposes it again whenever time moves; the others
     * are decomposed again only when the world changes (zones, the fleet).
     */
    default boolean growsWithTime() {
        return false;
    }

    /**
     * Priority used by objectives that weigh tasks (weighted completion time): tracking 10,
     * search 5, others 1, unless the operator gave one.
     */
    default double defaultPriority() {
        if (this instanceof TrackingMission) {
            return 10.0;
        }
        return this instanceof SearchMission ? 5.0 : 1.0;
    }

    /** The area of a mapping, search or measurement mission; empty for a patrol or a tracking. */
    default java.util.Optional<Area> coveredArea() {
        if (this instanceof MappingMission m) {
            return java.util.Optional.of(m.area());
        }
        if (this instanceof SearchMission m) {
            return java.util.Optional.of(m.area());
        }
        if (this instanceof MeasurementMission m) {
            return java.util.Optional.of(m.area());
        }
        return java.util.Optional.empty();
    }

    /** The points that place the mission: its area's vertices, its route, or its target. */
    default java.util.List<Point> geometry() {
        if (coveredArea().isPresent()) {
            return coveredArea().get().vertices();
        }
        if (this instanceof PatrolMission m) {
            return m.route();
        }
        return java.util.List.of(((TrackingMission) this).target());
    }
}
