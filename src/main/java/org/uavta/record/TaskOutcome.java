package org.uavta.record;

/** How an elementary task ended in a run; each task ends exactly once. */
public enum TaskOutcome {
    /** Completed within its window. */
    DONE,
    /** Completed after its deadline: done, but it counts as missed for its mission's goal. */
    DONE_LATE,
    /** Its window closed before it was done. */
    MISSED,
    /** Its mission was ended by the operator before it was done. */
    DROPPED,
    /** The run ended before it was done, its window still open; the reason says why it was not done. */
    LEFT_OUT
}
