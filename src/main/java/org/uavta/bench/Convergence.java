package org.uavta.bench;

import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * The results of the same search after a short and after a long budget, one run of each per
 * seed, and what they say about "after the short budget within a target of what the search
 * reaches after the long one".
 *
 * <p>On the wall clock a seed does not fix a run: the annealing's schedule follows the clock, so
 * the short and the long run of one seed part after their first iterations, and their results
 * are two independent draws (the correlation is printed to show it). Two readings are therefore
 * reported. Per seed: each short result against the long result of the same seed, which fails
 * whenever one long draw is lucky. Against the search: each short result against the mean of the
 * long results (what the search reaches with the long budget), and the mean gap with an
 * approximate 95 % interval (normal approximation over the seeds).
 *
 * @param shortRuns metric of each seed's run with the short budget
 * @param longRuns  metric of each seed's run with the long budget, same order
 */
public record Convergence(double[] shortRuns, double[] longRuns) {

    public Convergence {
        if (shortRuns.length != longRuns.length || shortRuns.length == 0) {
            throw new IllegalArgumentException("need as many long runs as short runs, at least one: " + shortRuns.length
                    + " and " + longRuns.length);
        }
        shortRuns = shortRuns.clone();
        longRuns = longRuns.clone();
    }

    @Override
    public double[] shortRuns() {
        return shortRuns.clone();
    }

    @Override
    public double[] longRuns() {
        return longRuns.clone();
    }

    /** How many per cent {@code shortRun} lies above {@code longRun}. */
    public static double gapPercent(double shortRun, double longRun) {
        return 100 * (shortRun / longRun - 1);
    }

    /** Per-cent gap of each seed's short run over its own long run. */
    public double[] pairedGaps() {
        double[] g = new double[shortRuns.length];
        for (int i = 0; i < g.length; i++) {
            g[i] = gapPercent(shortRuns[i], longRuns[i]);
        }
        return g;
    }

    /** Per-cent gap of the mean short result over the mean long result. */
    public double meanGap() {
        return gapPercent(mean(shortRuns), mean(longRuns));
    }

    /**
     * Half-width, in per cent of the long mean, of an approximate 95 % interval of {@link #meanGap()}
     * (1.96 standard errors of the difference of two independent means); NaN for one seed.
     */
    public double meanGapHalfWidth() {
        int n = shortRuns.length;
        if (n < 2) {
            return Double.NaN;
        }
        double se = Math.sqrt(variance(shortRuns) / n + variance(longRuns) / n);
        return 100 * 1.96 * se / mean(longRuns);
    }

    /** Pearson correlation of the seeds' short and long results; NaN when either does not vary. */
    public double correlation() {
        double ma = mean(shortRuns);
        double mb = mean(longRuns);
        double sab = 0;
        double saa = 0;
        double sbb = 0;
        for (int i = 0; i < shortRuns.length; i++) {
            double a = shortRuns[i] - ma;
            double b = longRuns[i] - mb;
            sab += a * b;
            saa += a * a;
            sbb += b * b;
        }
        return saa > 0 && sbb > 0 ? sab / Math.sqrt(saa * sbb) : Double.NaN;
    }

    /** How many seeds' short runs are within {@code target} per cent of their own long run. */
    public long pairedWithin(double target) {
        return Arrays.stream(pairedGaps()).filter(g -> g <= target).count();
    }

    /** How many short runs are within {@code target} per cent of the mean of the long runs. */
    public long withinOfLongMean(double target) {
        double limit = mean(longRuns) * (1 + target / 100);
        return Arrays.stream(shortRuns).filter(a -> a <= limit).count();
    }

    /** The summary lines the bench prints, {@code shortLabel} and {@code longLabel} naming the budgets ("10 s"). */
    public List<String> summary(String shortLabel, String longLabel, double target) {
        int n = shortRuns.length;
        double[] g = pairedGaps();
        double worstShort = Arrays.stream(shortRuns).max().orElseThrow();
        String paired = String.format(Locale.ROOT, "convergence over %d seeds: %s is %.2f %% above %s on average (%.2f to %.2f %%); "
                        + "%d of %d within %.0f %%", n, shortLabel, Arrays.stream(g).average().orElseThrow(), longLabel,
                Arrays.stream(g).min().orElseThrow(), Arrays.stream(g).max().orElseThrow(), pairedWithin(target), n, target);
        if (n < 2) {
            return List.of(paired);
        }
        return List.of(paired,
                String.format(Locale.ROOT, "  %s: mean %.2f, sd %.2f; %s: mean %.2f, sd %.2f; correlation of a seed's two results %.2f",
                        shortLabel, mean(shortRuns), Math.sqrt(variance(shortRuns)), longLabel, mean(longRuns),
                        Math.sqrt(variance(longRuns)), correlation()),
                String.format(Locale.ROOT, "  against the search: mean %s %.2f %% above mean %s (95 %% interval %.2f to %.2f %%); "
                                + "%d of %d runs of %s within %.0f %% of the %s mean (worst %.2f %%)",
                        shortLabel, meanGap(), longLabel, meanGap() - meanGapHalfWidth(), meanGap() + meanGapHalfWidth(),
                        withinOfLongMean(target), n, shortLabel, target, longLabel, gapPercent(worstShort, mean(longRuns))));
    }

    private static double mean(double[] x) {
        return Arrays.stream(x).average().orElseThrow();
    }

    /** Sample variance (n - 1); 0 for one value. */
    private static double variance(double[] x) {
        if (x.length < 2) {
            return 0.0;
        }
        double m = mean(x);
        double s = 0;
        for (double v : x) {
            s += (v - m) * (v - m);
        }
        return s / (x.length - 1);
    }
}
