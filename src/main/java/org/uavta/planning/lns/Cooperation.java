package org.uavta.planning.lns;

import java.util.concurrent.Phaser;

/**
 * Meetings of the parallel searches: every {@link #interval} iterations each search hands in
 * a copy of its best solution, waits for the others, and a search whose best is worse than
 * the best handed in goes on from that one. The meetings fall on iteration counts and ties go
 * to the lowest search, so an iteration budget gives the same result on every run.
 */
final class Cooperation {

    private final Phaser phaser;
    private final long interval;
    /** Hand-ins by meeting parity: a search that runs ahead writes the other half. */
    private final HandIn[][] slots;

    Cooperation(int parties, long interval) {
        if (parties < 1 || interval < 1) {
            throw new IllegalArgumentException("parties " + parties + ", interval " + interval);
        }
        this.phaser = new Phaser(parties);
        this.interval = interval;
        this.slots = new HandIn[2][parties];
    }

    /** Whether the search is due at a meeting after this many iterations. */
    boolean due(long iterations) {
        return iterations % interval == 0;
    }

    /** The best solution handed in at a meeting, when it was found, and its cost. */
    record HandIn(Solution solution, double cost, long foundNanos) {
    }

    /**
     * Hands in {@code best} (copied) at the meeting after {@code iterations}, waits for the other
     * searches still running, and returns the best hand-in if it beats {@code bestCost}, else
     * null. The returned solution is shared: read it, never change it.
     */
    HandIn meet(int party, long iterations, Solution best, double bestCost, long foundNanos) {
        int half = (int) ((iterations / interval) & 1);
        slots[half][party] = new HandIn(best.copy(), bestCost, foundNanos);
        phaser.arriveAndAwaitAdvance();
        HandIn winner = null;
        for (HandIn h : slots[half]) {
            if (h != null && (winner == null || h.cost() < winner.cost() - 1e-9)) {
                winner = h;
            }
        }
        return winner != null && winner.cost() < bestCost - 1e-9 ? winner : null;
    }

    /** The search stops; the others no longer wait for it. */
    void leave() {
        phaser.arriveAndDeregister();
    }
}
