package org.uavta.planning;

/** How tasks executing at the start of a new plan are treated (thesis 7.3.1). */
public enum Variant {
    /** Executing tasks go back into the problem and their vehicles are free at once. */
    INTERRUPTING,
    /** Executing tasks count as done; their vehicles start at the task's end, when it ends. */
    NON_INTERRUPTING
}
