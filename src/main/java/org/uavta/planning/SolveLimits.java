package org.uavta.planning;

import java.time.Duration;
import java.util.Objects;

/**
 * How long a backend may search. The search stops at whichever limit comes first. Tests use
 * an iteration budget and a seed, so that results repeat; the command line uses wall-clock
 * budgets.
 *
 * @param wallClock     wall-clock budget
 * @param maxIterations iteration budget of an iterative search ({@code Long.MAX_VALUE} for none)
 * @param stallIterations stop when this many iterations in a row bring no improvement ({@code Long.MAX_VALUE} for never)
 * @param seed          seed of every random choice
 * @param threads       how many threads a backend may use (independent searches; 1 for one)
 * @param cancellation  a stop that may be requested before any limit is reached
 * @param target        stop at a plan that leaves out no task a vehicle could do and whose objective is at most this
 *                      (Timefold's best score limit; {@code -inf} for none); backends other than the embedded
 *                      planner may ignore it
 */
public record SolveLimits(Duration wallClock, long maxIterations, long stallIterations, long seed, int threads,
                          Cancellation cancellation, double target) {

    /** The limits, with no cancellation. */
    public SolveLimits(Duration wallClock, long maxIterations, long stallIterations, long seed, int threads) {
        this(wallClock, maxIterations, stallIterations, seed, threads, Cancellation.NEVER);
    }

    /** The limits, with no target. */
    public SolveLimits(Duration wallClock, long maxIterations, long stallIterations, long seed, int threads, Cancellation cancellation) {
        this(wallClock, maxIterations, stallIterations, seed, threads, cancellation, Double.NEGATIVE_INFINITY);
    }

    public SolveLimits {
        Objects.requireNonNull(wallClock, "wallClock");
        Objects.requireNonNull(cancellation, "cancellation");
        if (wallClock.isNegative() || wallClock.isZero()) {
            throw new IllegalArgumentException("wallClock (" + wallClock + ") must be positive");
        }
        if (maxIterations < 0 || stallIterations < 1) {
            throw new IllegalArgumentException("maxIterations (" + maxIterations + ") must be >= 0 and stallIterations ("
                    + stallIterations + ") >= 1");
        }
        if (threads < 1) {
            throw new IllegalArgumentException("threads (" + threads + ") must be >= 1");
        }
        if (Double.isNaN(target)) {
            throw new IllegalArgumentException("target must be a number or -inf, got NaN");
        }
    }

    /** The command line's wall-clock budget of each planning, in seconds ({@code --budget}). */
    public static final int DEFAULT_BUDGET_S = 2;

    /** The command line's stall limit ({@code --stall}). */
    public static final long DEFAULT_STALL = 2000;

    /** The command line's independent search threads ({@code --threads}). */
    public static final int DEFAULT_THREADS = 2;

    /**
     * What {@code uavta run}, {@code serve} and {@code plan} use unless told otherwise: the budget
     * {@link #DEFAULT_BUDGET_S}, the stall limit {@link #DEFAULT_STALL}, {@link #DEFAULT_THREADS}
     * threads, seed 1 and no iteration budget. A search's schedule follows the wall clock under
     * these limits, so two runs need not give the same plan.
     */
    public static SolveLimits commandLine() {
        return wallClock(Duration.ofSeconds(DEFAULT_BUDGET_S)).withStall(DEFAULT_STALL).withThreads(DEFAULT_THREADS);
    }

    /** A wall-clock budget only, seed 1, {@link #DEFAULT_THREADS} threads. */
    public static SolveLimits wallClock(Duration d) {
        return new SolveLimits(d, Long.MAX_VALUE, Long.MAX_VALUE, 1, DEFAULT_THREADS);
    }

    /** An iteration budget (with a generous wall-clock cap), one thread, reproducible. */
    public static SolveLimits iterations(long iterations, long seed) {
        return new SolveLimits(Duration.ofMinutes(10), iterations, Long.MAX_VALUE, seed, 1);
    }

    /** The same limits with another wall-clock budget. */
    public SolveLimits withWallClock(Duration d) {
        return new SolveLimits(d, maxIterations, stallIterations, seed, threads, cancellation, target);
    }

    /** The same limits with another seed. */
    public SolveLimits withSeed(long s) {
        return new SolveLimits(wallClock, maxIterations, stallIterations, s, threads, cancellation, target);
    }

    /** The same limits with another thread count. */
    public SolveLimits withThreads(int n) {
        return new SolveLimits(wallClock, maxIterations, stallIterations, seed, n, cancellation, target);
    }

    /** The same limits with a stall limit. */
    public SolveLimits withStall(long n) {
        return new SolveLimits(wallClock, maxIterations, n, seed, threads, cancellation, target);
    }

    /** The same limits, stopped at the first plan that plans every task it can at an objective of at most {@code t}. */
    public SolveLimits withTarget(double t) {
        return new SolveLimits(wallClock, maxIterations, stallIterations, seed, threads, cancellation, t);
    }

    /** The same limits with another iteration budget. */
    public SolveLimits withIterations(long n) {
        return new SolveLimits(wallClock, n, stallIterations, seed, threads, cancellation, target);
    }

    /** The same limits, stopped early when {@code c} is cancelled. */
    public SolveLimits withCancellation(Cancellation c) {
        return new SolveLimits(wallClock, maxIterations, stallIterations, seed, threads, c, target);
    }
}
