package org.uavta.planning.lns;

import java.util.SplittableRandom;

/**
 * Simulated annealing's acceptance (as jsprit's {@code SchrimpfAcceptance} and Timefold's
 * simulated annealing acceptor): a candidate better than the current solution is always taken,
 * a worse one with probability {@code exp(-(cand - cur) / T)}; the temperature falls
 * geometrically from {@code start} to {@code end} over the search's progress.
 *
 * @param start the temperature at progress 0, in cost units
 * @param end   the temperature at progress 1
 */
record Annealing(double start, double end) {

    /** The temperature at {@code progress} in [0, 1] (clamped above). */
    double temperature(double progress) {
        return start * Math.pow(end / start, Math.min(1.0, progress));
    }

    /** Whether the candidate is taken; the random draw happens only for a candidate that is not better. */
    boolean accepts(double candidate, double current, double temperature, SplittableRandom rng) {
        return candidate < current - 1e-9 || rng.nextDouble() < Math.exp(-(candidate - current) / temperature);
    }
}
