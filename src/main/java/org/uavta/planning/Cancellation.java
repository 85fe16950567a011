package org.uavta.planning;

import java.util.concurrent.atomic.AtomicBoolean;

/**
 * A request to stop a search that is no longer wanted (a newer replanning superseded it),
 * shared by whoever may ask and the backend that listens; thread-safe. The embedded planner
 * stops at its next iteration and returns its best plan so far; a PDDL planner's process
 * group is ended as at its deadline.
 */
public final class Cancellation {

    /** A cancellation nobody can request: the default of {@link SolveLimits}. */
    public static final Cancellation NEVER = new Cancellation(false);

    private final AtomicBoolean cancelled = new AtomicBoolean();
    private final boolean cancellable;

    private Cancellation(boolean cancellable) {
        this.cancellable = cancellable;
    }

    /** A fresh cancellation, not yet requested. */
    public static Cancellation create() {
        return new Cancellation(true);
    }

    /**
     * Requests the stop; later calls do nothing.
     *
     * @throws UnsupportedOperationException on {@link #NEVER}
     */
    public void cancel() {
        if (!cancellable) {
            throw new UnsupportedOperationException("Cancellation.NEVER cannot be cancelled");
        }
        cancelled.set(true);
    }

    /** Whether the stop was requested. */
    public boolean isCancelled() {
        return cancelled.get();
    }

    @Override
    public String toString() {
        return cancellable ? (isCancelled() ? "cancelled" : "not cancelled") : "never";
    }
}
