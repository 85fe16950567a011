package org.uavta.planning.lns;

import java.util.SplittableRandom;

/**
 * The ways a recreation inserts the removed tasks (jsprit's {@code BestInsertion} and
 * {@code RegretInsertion}), each with the share of iterations it is drawn for, in one place.
 */
enum RecreateStrategy {

    /** Regret-2: the task whose best insertion is most ahead of its second best goes first. */
    REGRET_2(2, 0.5),
    /** Regret-3: the same over the best three. */
    REGRET_3(3, 0.25),
    /** Greedy: the tasks in random order, each at its best place. */
    GREEDY(1, 0.25);

    private final int k;
    private final double share;

    RecreateStrategy(int k, double share) {
        this.k = k;
        this.share = share;
    }

    /** k of regret-k; 1 for greedy insertion. */
    int k() {
        return k;
    }

    /** A strategy drawn by its share (one {@code nextDouble}; the strategies in declaration order). */
    static RecreateStrategy draw(SplittableRandom rng) {
        double x = rng.nextDouble();
        double upTo = 0;
        for (RecreateStrategy s : values()) {
            upTo += s.share;
            if (x < upTo) {
                return s;
            }
        }
        return GREEDY;
    }
}
