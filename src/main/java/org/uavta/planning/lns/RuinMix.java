package org.uavta.planning.lns;

import java.util.EnumMap;
import java.util.Map;
import java.util.SplittableRandom;

/**
 * How often each {@link RuinStrategy} is drawn: integer weights, in one place (jsprit's
 * {@code SearchStrategyManager} keeps its strategies' weights the same way).
 */
final class RuinMix {

    /** Every strategy alike: instances whose search polishes candidates as it goes. */
    static final RuinMix ALL = new RuinMix(Map.of(RuinStrategy.RANDOM, 1, RuinStrategy.RADIAL, 1, RuinStrategy.WORST, 1,
            RuinStrategy.STRING, 1, RuinStrategy.ROUTE, 1, RuinStrategy.MAKESPAN, 1));

    /**
     * Large instances (no local search during the search): no random or worst removal, makespan
     * removal twice as often (docs/history.md has the measurements behind it).
     */
    static final RuinMix LARGE = new RuinMix(Map.of(RuinStrategy.RADIAL, 1, RuinStrategy.STRING, 1, RuinStrategy.ROUTE, 1,
            RuinStrategy.MAKESPAN, 2));

    private final EnumMap<RuinStrategy, Integer> weights;
    private final int total;

    RuinMix(Map<RuinStrategy, Integer> weights) {
        this.weights = new EnumMap<>(weights);
        int t = 0;
        for (int w : this.weights.values()) {
            if (w < 0) {
                throw new IllegalArgumentException("ruin weights must be >= 0, got " + weights);
            }
            t += w;
        }
        if (t == 0) {
            throw new IllegalArgumentException("ruin weights must not all be 0");
        }
        this.total = t;
    }

    /** A strategy drawn by weight (one {@code nextInt}; the strategies in declaration order). */
    RuinStrategy draw(SplittableRandom rng) {
        int x = rng.nextInt(total);
        for (Map.Entry<RuinStrategy, Integer> e : weights.entrySet()) {
            x -= e.getValue();
            if (x < 0) {
                return e.getKey();
            }
        }
        throw new IllegalStateException("weights " + weights + " do not add up to " + total);
    }

    @Override
    public String toString() {
        return weights.toString();
    }
}
