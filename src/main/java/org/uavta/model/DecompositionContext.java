package org.uavta.model;

import java.util.List;
import java.util.Objects;
import java.util.function.Consumer;

import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;

/**
 * What a {@link MissionDecomposer} may look at.
 *
 * @param fleet      the vehicles of the operation (their sensors fix swath widths, their speeds search deadlines)
 * @param timeline   the timeline on which task windows are written
 * @param now        current absolute time
 * @param addedAt    when the mission was added (patrol periods start there)
 * @param constants  the operation's constants
 * @param restricted where no UAV may fly: the no-fly zones active now or later, grown by the clearance
 *                   (an empty geometry for none); coverage is clipped to what lies outside
 * @param notes      told, in one line each, what the decomposition left out and why (clipped strips,
 *                   dropped measurement points)
 * @param wind       the wind known now (a search's windows are as long as its strips take in it)
 */
public record DecompositionContext(List<Vehicle> fleet, Timeline timeline, AbsoluteTime now, AbsoluteTime addedAt,
                                   Constants constants, Geometry restricted, Consumer<String> notes, Wind wind) {

    /** No restricted airspace. */
    public static final Geometry UNRESTRICTED = new GeometryFactory().createGeometryCollection();

    public DecompositionContext {
        fleet = List.copyOf(fleet);
        Objects.requireNonNull(timeline, "timeline");
        Objects.requireNonNull(now, "now");
        Objects.requireNonNull(addedAt, "addedAt");
        Objects.requireNonNull(constants, "constants");
        Objects.requireNonNull(restricted, "restricted");
        Objects.requireNonNull(notes, "notes");
        Objects.requireNonNull(wind, "wind");
    }

    /** A context in still air. */
    public DecompositionContext(List<Vehicle> fleet, Timeline timeline, AbsoluteTime now, AbsoluteTime addedAt, Constants constants,
                                Geometry restricted, Consumer<String> notes) {
        this(fleet, timeline, now, addedAt, constants, restricted, notes, Wind.CALM);
    }

    /** A context with no restricted airspace, whose notes go nowhere. */
    public DecompositionContext(List<Vehicle> fleet, Timeline timeline, AbsoluteTime now, AbsoluteTime addedAt, Constants constants) {
        this(fleet, timeline, now, addedAt, constants, UNRESTRICTED, s -> {
        });
    }
}
