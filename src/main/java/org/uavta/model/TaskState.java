package org.uavta.model;

/** Progress of an elementary task. Every task ends in exactly one of the final states. */
public enum TaskState {
    /** Not started. */
    PENDING,
    /** A vehicle is executing it. */
    EXECUTING,
    /** Done (final; the run's record says whether it was done in time). */
    COMPLETED,
    /** Its window closed before it was done (final). */
    MISSED,
    /** Its mission was ended by the operator before it was done (final). */
    DROPPED;

    /** Whether the task may still be done: pending or executing. */
    public boolean isOpen() {
        return this == PENDING || this == EXECUTING;
    }
}
