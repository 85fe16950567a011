package org.uavta.cli;

import java.io.PrintWriter;

import picocli.CommandLine.Option;

/** The {@code --commit} option of the commands that fly: how long past its first promise a task without a deadline may end. */
final class CommitOption {

    @Option(names = "--commit", paramLabel = "SECONDS", defaultValue = "120",
            description = {"a task without a deadline must end at most SECONDS after the end the first plan holding it promised,",
                "so that no replanning postpones it for ever (default: ${DEFAULT-VALUE}; none: no promises, the thesis' controller)"})
    String value;

    /** The seconds ({@code +inf} for none), or NaN after printing why the value is not usable. */
    double seconds(PrintWriter err) {
        if (value.equals("none")) {
            return Double.POSITIVE_INFINITY;
        }
        try {
            double s = Double.parseDouble(value);
            if (s >= 0 && Double.isFinite(s)) {
                return s;
            }
        } catch (NumberFormatException e) {
            // said below
        }
        err.println("--commit: value \"" + value + "\" must be a number of seconds >= 0, or none");
        return Double.NaN;
    }
}
