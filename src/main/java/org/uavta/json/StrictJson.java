package org.uavta.json;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectReader;
import com.fasterxml.jackson.databind.json.JsonMapper;

/**
 * How the project reads every JSON input (scenario and fleet files, console requests, the
 * planner configuration, journal lines, plans): a key given twice, or anything after the value,
 * is an error, where Jackson's defaults keep the last key and ignore what follows. It lives in
 * the lowest package that reads JSON, so that every reader above it shares the one
 * configuration.
 */
public final class StrictJson {

    /** Reads trees strictly; immutable, shared by every reader. */
    public static final ObjectReader READER = JsonMapper.builder()
            .enable(JsonParser.Feature.STRICT_DUPLICATE_DETECTION)
            .enable(DeserializationFeature.FAIL_ON_READING_DUP_TREE_KEY)
            .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
            .build()
            .reader();

    private StrictJson() {
    }

    /**
     * "not valid JSON (line L, column C): what" for a parser's error: Jackson's message without
     * its own location, and with "[Source: ...; line: L, column: C]" inside it (the start of an
     * unclosed array or object) shortened to "line: L, column: C".
     */
    public static String notValid(JsonProcessingException e) {
        JsonLocation loc = e.getLocation();
        String where = loc == null || loc.getLineNr() < 0 ? "" : " (line " + loc.getLineNr() + ", column " + loc.getColumnNr() + ")";
        return "not valid JSON" + where + ": " + inOurWords(
                e.getOriginalMessage().replaceAll("\\[Source: [^;\\]]*; (line: \\d+, column: \\d+)\\]", "$1"));
    }

    /** Jackson's read limits ({@code StreamReadConstraints}) said as what the input did, with the limit. */
    private static String inOurWords(String message) {
        java.util.regex.Matcher m = LIMIT.matcher(message);
        if (!m.find()) {
            return message;
        }
        String what = switch (m.group(1)) {
            case "Document nesting depth" -> "nested deeper than " + m.group(3) + " levels of arrays and objects";
            case "String value length" -> "a string of " + m.group(2) + " characters, more than the " + m.group(3) + " allowed";
            case "Number value length" -> "a number of " + m.group(2) + " digits, more than the " + m.group(3) + " allowed";
            case "Name length" -> "a field name of " + m.group(2) + " characters, more than the " + m.group(3) + " allowed";
            default -> m.group(1).toLowerCase(java.util.Locale.ROOT) + " " + m.group(2) + ", more than the " + m.group(3) + " allowed";
        };
        return what + " (a limit of the JSON reader)";
    }

    private static final java.util.regex.Pattern LIMIT = java.util.regex.Pattern.compile(
            "^([A-Z][a-z]+(?: [a-z]+)*) \\((\\d+)\\) exceeds the maximum allowed \\((\\d+), from `StreamReadConstraints\\.[^`]*`\\)");
}
