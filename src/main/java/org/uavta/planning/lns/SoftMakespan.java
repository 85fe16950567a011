package org.uavta.planning.lns;

/**
 * The makespan as the search sees it on large instances: a log-sum-exp over the route ends,
 * {@code ref + t ln sum_r exp((end_r - ref) / t)}, instead of their maximum. Each route near
 * the makespan then carries its share of the makespan's weight, so shortening one of them
 * (filling a wait, shedding a task) pays before the last one does.
 */
final class SoftMakespan {

    /** Smoothing in seconds. */
    final double t;
    /** Reference end (the makespan when {@link #of} was called); keeps the exponentials bounded. */
    double ref;
    /** Sum over non-empty routes of {@code exp((end - ref) / t)}. */
    double sum;

    SoftMakespan(double t) {
        this.t = t;
    }

    /** Sets the reference and the sum for solution {@code s}. */
    SoftMakespan of(Solution s) {
        ref = s.makespan();
        double x = 0;
        for (Route r : s.routes) {
            x += own(r);
        }
        sum = x;
        return this;
    }

    /** Route {@code r}'s term of the sum. */
    double own(Route r) {
        return r.n > 0 ? term(r.endTime) : 0.0;
    }

    double term(double end) {
        return Math.exp((end - ref) / t);
    }

    /** The smoothed makespan. */
    double value() {
        return sum > 0 ? ref + t * Math.log(sum) : 0.0;
    }

    /** The smoothed makespan when one route's term {@code old} becomes {@code now}. */
    double with(double old, double now) {
        return ref + t * Math.log(Math.max(Double.MIN_NORMAL, sum - old + now));
    }

    /** Call after route {@code r} changed from end term {@code old}. */
    void changed(double old, Route r) {
        sum += own(r) - old;
    }
}
