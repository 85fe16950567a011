package org.uavta.cli;

import java.io.PrintWriter;

import picocli.CommandLine.Option;

/** The {@code --t-rep} option of the commands that plan: a plan starts t_rep after its replanning starts. */
final class TRepOption {

    @Option(names = "--t-rep", paramLabel = "SECONDS", defaultValue = "15",
            description = "a plan starts this long after its replanning starts (t_rep; default: ${DEFAULT-VALUE}, as in the thesis)")
    double seconds;

    /** Whether the value is usable; prints the problem otherwise. */
    boolean valid(PrintWriter err) {
        if (!(seconds >= 0) || !Double.isFinite(seconds)) {
            err.println("--t-rep: value " + seconds + " must be a number >= 0");
            return false;
        }
        return true;
    }
}
