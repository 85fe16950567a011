package org.uavta.planning.pddl;

/**
 * A problem too large to write as PDDL: its {@code distance} facts alone would pass
 * {@link ProblemBuilder#MAX_DISTANCE_FACTS}. Thrown before anything is written; the message
 * names the problem and the counts.
 */
public final class PddlTooLargeException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    PddlTooLargeException(String message) {
        super(message);
    }
}
