package org.uavta.model;

import java.util.List;
import java.util.Objects;

/**
 * What a {@link MissionDecomposer} may look at.
 *
 * @param fleet     the vehicles of the operation (their sensors fix swath widths, their speeds search deadlines)
 * @param timeline  the timeline on which task windows are written
 * @param now       current absolute time
 * @param addedAt   when the mission was added (patrol periods start there)
 * @param constants the operation's constants
 */
public record DecompositionContext(List<Vehicle> fleet, Timeline timeline, AbsoluteTime now, AbsoluteTime addedAt,
                                   Constants constants) {

    public DecompositionContext {
        fleet = List.copyOf(fleet);
        Objects.requireNonNull(timeline, "timeline");
        Objects.requireNonNull(now, "now");
        Objects.requireNonNull(addedAt, "addedAt");
        Objects.requireNonNull(constants, "constants");
    }
}
