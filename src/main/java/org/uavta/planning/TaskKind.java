package org.uavta.planning;

/** The three kinds of elementary task (thesis 3.5). */
public enum TaskKind {
    /** Fly from A to B (or B to A when reversible). */
    FLIGHT,
    /** Stay at a point for a duration. */
    VISIT,
    /** Reach a target and track it; nothing may follow on that vehicle. */
    TRACK
}
