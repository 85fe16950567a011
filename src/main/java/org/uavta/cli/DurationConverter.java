package org.uavta.cli;

import java.time.Duration;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import picocli.CommandLine;

/** Reads durations written as {@code 15s}, {@code 500ms}, {@code 2m} or {@code 1.5s}. */
final class DurationConverter implements CommandLine.ITypeConverter<Duration> {

    private static final Pattern P = Pattern.compile("^(\\d+(?:\\.\\d+)?)(ms|s|m|h)$");

    @Override
    public Duration convert(String value) {
        Matcher m = P.matcher(value.trim());
        if (!m.matches()) {
            throw new CommandLine.TypeConversionException("'" + value + "' is not a duration (write e.g. 500ms, 15s, 2m)");
        }
        double n = Double.parseDouble(m.group(1));
        double ms = switch (m.group(2)) {
            case "ms" -> n;
            case "s" -> n * 1000;
            case "m" -> n * 60_000;
            default -> n * 3_600_000;
        };
        if (ms < 1) {
            throw new CommandLine.TypeConversionException("'" + value + "' is shorter than a millisecond");
        }
        return Duration.ofMillis(Math.round(ms));
    }
}
