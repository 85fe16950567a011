package org.uavta.cli;

import java.io.PrintWriter;

import picocli.CommandLine.Option;

/** The {@code --t-rep} option of the commands that plan: a plan starts t_rep after its replanning starts. */
final class TRepOption {

    @Option(names = "--t-rep", paramLabel = "SECONDS", defaultValue = "15",
            description = "a plan starts this long after its replanning starts (t_rep; default: ${DEFAULT-VALUE}, as in the thesis)")
    double seconds;

    /**
     * The t_rep of a run paced to the wall clock at {@code speed} simulated seconds per second,
     * the option's value; when a planning may take longer than it (its whole {@code budget} of
     * wall time is {@code budget * speed} simulated seconds), says so on {@code o} with what to
     * pass instead: a plan that comes after its start meets tasks already being flown.
     */
    double paced(java.time.Duration budget, double speed, PrintWriter o) {
        double simulated = budget.toMillis() / 1000.0 * speed;
        if (simulated > seconds) {
            o.printf(java.util.Locale.ROOT, "t_rep: a planning may take its --budget of %.1f s, %.1f simulated s at --speed %s,"
                    + " more than --t-rep %s s: a plan may come after its start (pass --t-rep %.0f or a --budget of at most %.2f s)%n",
                    budget.toMillis() / 1000.0, simulated, trim(speed), trim(seconds), Math.ceil(simulated * 1.25), seconds / speed);
        }
        return seconds;
    }

    private static String trim(double v) {
        return v == Math.rint(v) ? String.valueOf((long) v) : String.valueOf(v);
    }

    /** Whether the value is usable; prints the problem otherwise. */
    boolean valid(PrintWriter err) {
        if (!(seconds >= 0) || !Double.isFinite(seconds)) {
            err.println("--t-rep: value " + seconds + " must be a number >= 0");
            return false;
        }
        return true;
    }
}
