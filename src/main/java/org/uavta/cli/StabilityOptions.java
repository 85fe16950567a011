package org.uavta.cli;

import java.io.PrintWriter;

import org.uavta.planning.Stability;

import picocli.CommandLine.Option;

/** The stability options of the commands that fly: what a replanning does to keep the plan being flown. */
final class StabilityOptions {

    @Option(names = "--stability", paramLabel = "W", defaultValue = "0",
            description = {"charge each replanning's search W s per task it gives another vehicle than the plan being flown,",
                "for tasks that plan starts within --stability-horizon (default: ${DEFAULT-VALUE}, none)"})
    double weight;

    @Option(names = "--stability-shift", paramLabel = "W", defaultValue = "0",
            description = {"charge W s per such task that starts more than --stability-shift-after later than that plan",
                "starts it (default: ${DEFAULT-VALUE}, none)"})
    double shiftWeight;

    @Option(names = "--stability-shift-after", paramLabel = "SECONDS", defaultValue = "" + Stability.SHIFT_AFTER_S,
            description = "how much later than planned a task may start without --stability-shift's charge (default: ${DEFAULT-VALUE})")
    double shiftAfter;

    @Option(names = "--stability-horizon", paramLabel = "SECONDS", defaultValue = "" + Stability.HORIZON_S,
            description = "how far after a new plan's start the tasks kept start in the plan being flown (default: ${DEFAULT-VALUE})")
    double horizon;

    @Option(names = "--stability-price", paramLabel = "PERCENT", defaultValue = "0",
            description = {"after each replanning's search, give such tasks back to the vehicle the plan being flown gives them",
                "for at most PERCENT of the objective (default: ${DEFAULT-VALUE}, none)"})
    double pricePercent;

    /** Whether the values are usable; prints which one is not. */
    boolean valid(PrintWriter err) {
        return inRange("--stability", weight, 1e6, " s per task", err) && inRange("--stability-shift", shiftWeight, 1e6, " s per task", err)
                && inRange("--stability-shift-after", shiftAfter, 1e7, " s", err) && inRange("--stability-horizon", horizon, 1e7, " s", err)
                && inRange("--stability-price", pricePercent, 100, " %", err);
    }

    private static boolean inRange(String flag, double v, double max, String unit, PrintWriter err) {
        if (v >= 0 && v <= max) {
            return true;
        }
        err.println(flag + ": value " + v + " out of range: must be in [0, " + (long) max + "]" + unit);
        return false;
    }

    /** The settings (checked by {@link #valid}). */
    Stability stability() {
        return new Stability(weight, shiftWeight, shiftAfter, horizon, pricePercent / 100);
    }
}
