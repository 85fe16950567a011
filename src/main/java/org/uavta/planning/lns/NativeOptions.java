package org.uavta.planning.lns;

/**
 * Tuning of the embedded planner. {@link #DEFAULT} is what the command line uses; other
 * settings start from it: {@code NativeOptions.builder().heat(8).tailNeighbours(0).build()}.
 *
 * @param minRemoved              fewest tasks a ruin removes
 * @param maxRemoved              most tasks a ruin removes
 * @param maxRemovedFraction      most tasks a ruin removes, as a fraction of the planned ones
 * @param maxStringLength         longest string the string removal cuts from one route
 * @param noise                   largest relative noise on insertion costs during recreation
 * @param startTemperature        simulated annealing: start temperature as a fraction of the first solution's objective
 * @param endTemperature          end temperature, same unit
 * @param regretConstructionLimit up to this many tasks the first solution is built by regret-2, above by greedy insertion
 * @param polishWithin            candidates within this fraction of the current cost get intra-route local search
 * @param scaleFrom               above this many tasks, temperatures and noise shrink as {@code scaleFrom / tasks}
 * @param polishUpTo              up to this many tasks candidates get local search during the search; above, only the
 *                                final best does
 * @param heatAbove               above this many tasks the temperatures are multiplied by {@code heat}
 * @param heat                    factor on the temperatures of instances above {@code heatAbove} tasks: {@code scaleFrom / tasks}
 *                                alone cools them far too much on the generated instances of 200 to 1000 tasks
 * @param intensifyFrom           for instances without local search during the search (above {@code polishUpTo}
 *                                tasks): from this fraction of the budget on, ruins remove at most
 *                                {@code intensifyMaxRemoved} tasks and recreation is greedy, about four times the
 *                                iterations per second of regret recreation; above 1 never
 * @param intensifyMaxRemoved     most tasks a ruin removes in that phase
 * @param smoothMakespan          for instances without local search during the search: the search weighs a
 *                                candidate by a log-sum-exp of the route ends instead of their maximum, smoothed
 *                                over this fraction of the first solution's makespan (the plans it returns are
 *                                still judged by the objective itself); 0 never
 * @param tailNeighbours          for instances without local search during the search: each candidate better than the
 *                                best so far is first improved by exchanging route tails (2-opt*), cutting after a task
 *                                and joining it to one of its this many nearest tasks in another route; 0 never
 * @param warmStart               whether the first plan starts from the problem's
 *                                {@link org.uavta.planning.PlanningProblem#initialRoutes()} (the plan being flown) and
 *                                inserts only the rest, instead of inserting every task afresh as the thesis' planner
 *                                does (the default: on; a problem without a plan being flown is solved the same either way)
 * @param warmTemperature         start temperature of a search that starts from a warm start, same unit as
 *                                {@code startTemperature} (at most it): the plan being flown is already good, and the
 *                                usual start temperature takes the search far from it before it cools
 */
public record NativeOptions(int minRemoved, int maxRemoved, double maxRemovedFraction, int maxStringLength, double noise,
                            double startTemperature, double endTemperature, int regretConstructionLimit,
                            double polishWithin, int scaleFrom, int polishUpTo, int heatAbove, double heat,
                            double intensifyFrom, int intensifyMaxRemoved, double smoothMakespan, int tailNeighbours,
                            boolean warmStart, double warmTemperature) {

    /** The defaults, chosen on the thesis' grids and the generated instances (docs/history.md says how). */
    public static final NativeOptions DEFAULT = new Builder().minRemoved(2).maxRemoved(30).maxRemovedFraction(0.4)
            .maxStringLength(10).noise(0.15).startTemperature(0.01).endTemperature(0.0001).regretConstructionLimit(400)
            .polishWithin(0.0).scaleFrom(25).polishUpTo(200).heatAbove(100).heat(16.0).intensifyFrom(0.35).intensifyMaxRemoved(15)
            .smoothMakespan(0.03).tailNeighbours(24).warmStart(true)
            .warmTemperature(0.001).build();

    /** {@link #DEFAULT} without the warm start: every replanning from scratch, as the thesis' planner. */
    public static final NativeOptions FROM_SCRATCH = DEFAULT.toBuilder().warmStart(false).build();

    public NativeOptions {
        if (minRemoved < 1 || maxRemoved < minRemoved) {
            throw new IllegalArgumentException("need 1 <= minRemoved (" + minRemoved + ") <= maxRemoved (" + maxRemoved + ")");
        }
        if (!(maxRemovedFraction > 0 && maxRemovedFraction <= 1)) {
            throw new IllegalArgumentException("maxRemovedFraction (" + maxRemovedFraction + ") must lie in (0, 1]");
        }
        if (!(heat > 0) || heatAbove < 0) {
            throw new IllegalArgumentException("need heat (" + heat + ") > 0 and heatAbove (" + heatAbove + ") >= 0");
        }
        if (!(intensifyFrom >= 0) || intensifyMaxRemoved < minRemoved) {
            throw new IllegalArgumentException("need intensifyFrom (" + intensifyFrom + ") >= 0 and intensifyMaxRemoved ("
                    + intensifyMaxRemoved + ") >= minRemoved (" + minRemoved + ")");
        }
        if (!(smoothMakespan >= 0) || Double.isInfinite(smoothMakespan)) {
            throw new IllegalArgumentException("smoothMakespan (" + smoothMakespan + ") must be finite and >= 0");
        }
        if (tailNeighbours < 0 || tailNeighbours > Instance.NEIGHBOURS) {
            throw new IllegalArgumentException("tailNeighbours (" + tailNeighbours + ") must lie in 0.." + Instance.NEIGHBOURS);
        }
        if (scaleFrom < 1) {
            throw new IllegalArgumentException("scaleFrom (" + scaleFrom + ") must be >= 1");
        }
        if (!(warmTemperature > 0) || warmTemperature > startTemperature) {
            throw new IllegalArgumentException("warmTemperature (" + warmTemperature + ") must lie in (0, startTemperature "
                    + startTemperature + "]");
        }
        if (maxStringLength < 1 || noise < 0 || !(startTemperature > 0) || !(endTemperature > 0) || endTemperature > startTemperature) {
            throw new IllegalArgumentException("bad options: maxStringLength " + maxStringLength + ", noise " + noise
                    + ", temperatures " + startTemperature + " -> " + endTemperature);
        }
    }

    /** A builder that starts from {@link #DEFAULT}. */
    public static Builder builder() {
        return DEFAULT.toBuilder();
    }

    /** A builder that starts from these options. */
    public Builder toBuilder() {
        Builder b = new Builder();
        b.minRemoved = minRemoved;
        b.maxRemoved = maxRemoved;
        b.maxRemovedFraction = maxRemovedFraction;
        b.maxStringLength = maxStringLength;
        b.noise = noise;
        b.startTemperature = startTemperature;
        b.endTemperature = endTemperature;
        b.regretConstructionLimit = regretConstructionLimit;
        b.polishWithin = polishWithin;
        b.scaleFrom = scaleFrom;
        b.polishUpTo = polishUpTo;
        b.heatAbove = heatAbove;
        b.heat = heat;
        b.intensifyFrom = intensifyFrom;
        b.intensifyMaxRemoved = intensifyMaxRemoved;
        b.smoothMakespan = smoothMakespan;
        b.tailNeighbours = tailNeighbours;
        b.warmStart = warmStart;
        b.warmTemperature = warmTemperature;
        return b;
    }

    /** The same options with another intensification phase (see {@link #intensifyFrom()}). */
    public NativeOptions withIntensify(double from, int cap) {
        return toBuilder().intensifyFrom(from).intensifyMaxRemoved(cap).build();
    }

    /** The same options with another smoothing of the makespan (see {@link #smoothMakespan()}). */
    public NativeOptions withSmoothMakespan(double fraction) {
        return toBuilder().smoothMakespan(fraction).build();
    }

    /** The same options with another tail exchange for new best candidates (see {@link #tailNeighbours()}). */
    public NativeOptions withTailExchange(int neighbours) {
        return toBuilder().tailNeighbours(neighbours).build();
    }

    /** Options by name; {@link #build()} checks them all at once. */
    public static final class Builder {
        private int minRemoved;
        private int maxRemoved;
        private double maxRemovedFraction;
        private int maxStringLength;
        private double noise;
        private double startTemperature;
        private double endTemperature;
        private int regretConstructionLimit;
        private double polishWithin;
        private int scaleFrom;
        private int polishUpTo;
        private int heatAbove;
        private double heat;
        private double intensifyFrom;
        private int intensifyMaxRemoved;
        private double smoothMakespan;
        private int tailNeighbours;
        private boolean warmStart;
        private double warmTemperature;

        private Builder() {
        }

        /** See {@link NativeOptions#minRemoved()}. */
        public Builder minRemoved(int value) {
            this.minRemoved = value;
            return this;
        }

        /** See {@link NativeOptions#maxRemoved()}. */
        public Builder maxRemoved(int value) {
            this.maxRemoved = value;
            return this;
        }

        /** See {@link NativeOptions#maxRemovedFraction()}. */
        public Builder maxRemovedFraction(double value) {
            this.maxRemovedFraction = value;
            return this;
        }

        /** See {@link NativeOptions#maxStringLength()}. */
        public Builder maxStringLength(int value) {
            this.maxStringLength = value;
            return this;
        }

        /** See {@link NativeOptions#noise()}. */
        public Builder noise(double value) {
            this.noise = value;
            return this;
        }

        /** See {@link NativeOptions#startTemperature()}. */
        public Builder startTemperature(double value) {
            this.startTemperature = value;
            return this;
        }

        /** See {@link NativeOptions#endTemperature()}. */
        public Builder endTemperature(double value) {
            this.endTemperature = value;
            return this;
        }

        /** See {@link NativeOptions#regretConstructionLimit()}. */
        public Builder regretConstructionLimit(int value) {
            this.regretConstructionLimit = value;
            return this;
        }

        /** See {@link NativeOptions#polishWithin()}. */
        public Builder polishWithin(double value) {
            this.polishWithin = value;
            return this;
        }

        /** See {@link NativeOptions#scaleFrom()}. */
        public Builder scaleFrom(int value) {
            this.scaleFrom = value;
            return this;
        }

        /** See {@link NativeOptions#polishUpTo()}. */
        public Builder polishUpTo(int value) {
            this.polishUpTo = value;
            return this;
        }

        /** See {@link NativeOptions#heatAbove()}. */
        public Builder heatAbove(int value) {
            this.heatAbove = value;
            return this;
        }

        /** See {@link NativeOptions#heat()}. */
        public Builder heat(double value) {
            this.heat = value;
            return this;
        }

        /** See {@link NativeOptions#intensifyFrom()}. */
        public Builder intensifyFrom(double value) {
            this.intensifyFrom = value;
            return this;
        }

        /** See {@link NativeOptions#intensifyMaxRemoved()}. */
        public Builder intensifyMaxRemoved(int value) {
            this.intensifyMaxRemoved = value;
            return this;
        }

        /** See {@link NativeOptions#smoothMakespan()}. */
        public Builder smoothMakespan(double value) {
            this.smoothMakespan = value;
            return this;
        }

        /** See {@link NativeOptions#tailNeighbours()}. */
        public Builder tailNeighbours(int value) {
            this.tailNeighbours = value;
            return this;
        }

        /** See {@link NativeOptions#warmStart()}. */
        public Builder warmStart(boolean value) {
            this.warmStart = value;
            return this;
        }

        /** See {@link NativeOptions#warmTemperature()}. */
        public Builder warmTemperature(double value) {
            this.warmTemperature = value;
            return this;
        }

        /**
         * The options.
         *
         * @throws IllegalArgumentException naming the value out of range
         */
        public NativeOptions build() {
            return new NativeOptions(minRemoved, maxRemoved, maxRemovedFraction, maxStringLength, noise, startTemperature,
                    endTemperature, regretConstructionLimit, polishWithin, scaleFrom, polishUpTo, heatAbove,
                    heat, intensifyFrom, intensifyMaxRemoved, smoothMakespan, tailNeighbours,
                    warmStart, warmTemperature);
        }
    }
}
