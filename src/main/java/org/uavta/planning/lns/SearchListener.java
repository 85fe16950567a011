package org.uavta.planning.lns;

/**
 * Watches a {@link LnsSearch} without living in it (jsprit's algorithm listeners): told of each
 * iteration's ruin and recreation, and of each new best candidate once the tail exchange has made
 * it a local optimum. Called on the search's thread; it must not change what it is given.
 */
interface SearchListener {

    /** A listener that does nothing. */
    SearchListener NONE = new SearchListener() {
    };

    /**
     * One iteration.
     *
     * @param iteration    its number, from 0
     * @param removed      how many tasks the ruin removed
     * @param recreation   how they were inserted again
     * @param intensifying whether the search was in its intensification phase
     */
    default void iteration(long iteration, int removed, RecreateStrategy recreation, boolean intensifying) {
    }

    /** A candidate better than the best so far, after the tail exchange's descent from the routes it changed. */
    default void descended(Solution candidate) {
    }
}
