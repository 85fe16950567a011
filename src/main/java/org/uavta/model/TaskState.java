package org.uavta.model;

/** Progress of an elementary task. */
public enum TaskState {
    /** Not started. */
    PENDING,
    /** A vehicle is executing it. */
    EXECUTING,
    /** Done. */
    COMPLETED
}
