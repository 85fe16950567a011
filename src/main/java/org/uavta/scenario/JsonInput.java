package org.uavta.scenario;

import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.function.DoublePredicate;

import com.fasterxml.jackson.databind.JsonNode;
import org.uavta.json.InputProblem;

/**
 * Reading a JSON tree while collecting problems instead of throwing: every accessor reports
 * what is missing, of the wrong type or out of range under its JSON path and returns empty.
 */
final class JsonInput {

    private final String file;
    private final List<InputProblem> problems = new ArrayList<>();

    JsonInput(String file) {
        this.file = file;
    }

    String file() {
        return file;
    }

    List<InputProblem> problems() {
        return List.copyOf(problems);
    }

    boolean hasProblems() {
        return !problems.isEmpty();
    }

    void report(String path, String message) {
        problems.add(new InputProblem(file, path, message));
    }

    static String show(JsonNode n) {
        return n == null ? "nothing" : n.toString();
    }

    /** An object node, or a problem. */
    Optional<Obj> object(JsonNode n, String path) {
        if (n == null || !n.isObject()) {
            report(path, "expected an object, got " + show(n));
            return Optional.empty();
        }
        return Optional.of(new Obj(n, path));
    }

    /** Elements of an array node, or a problem. */
    Optional<List<JsonNode>> array(JsonNode n, String path) {
        if (n == null || !n.isArray()) {
            report(path, "expected an array, got " + show(n));
            return Optional.empty();
        }
        List<JsonNode> out = new ArrayList<>();
        n.elements().forEachRemaining(out::add);
        return Optional.of(out);
    }

    Optional<Double> number(JsonNode n, String path, DoublePredicate ok, String expectation) {
        if (n == null || !n.isNumber()) {
            report(path, "expected a number, got " + show(n));
            return Optional.empty();
        }
        double v = n.doubleValue();
        if (!Double.isFinite(v) || !ok.test(v)) {
            report(path, "value " + show(n) + " out of range: must be " + expectation);
            return Optional.empty();
        }
        return Optional.of(v);
    }

    Optional<Long> integer(JsonNode n, String path, long min) {
        if (n == null || !n.isIntegralNumber() || !n.canConvertToLong()) {
            report(path, "expected a whole number, got " + show(n));
            return Optional.empty();
        }
        long v = n.longValue();
        if (v < min) {
            report(path, "value " + v + " out of range: must be >= " + min);
            return Optional.empty();
        }
        return Optional.of(v);
    }

    Optional<String> text(JsonNode n, String path) {
        if (n == null || !n.isTextual()) {
            report(path, "expected a string, got " + show(n));
            return Optional.empty();
        }
        if (n.textValue().isBlank()) {
            report(path, "must not be blank");
            return Optional.empty();
        }
        return Optional.of(n.textValue());
    }

    /** The fields of one JSON object; reports unknown fields on {@link #done()}. */
    final class Obj {
        private final JsonNode node;
        private final String path;
        private final Set<String> known = new LinkedHashSet<>();

        private Obj(JsonNode node, String path) {
            this.node = node;
            this.path = path;
        }

        String path() {
            return path;
        }

        String path(String key) {
            return path + "." + key;
        }

        boolean has(String key) {
            known.add(key);
            return node.has(key) && !node.get(key).isNull();
        }

        /** The raw field, reporting it missing if {@code required}. */
        Optional<JsonNode> field(String key, boolean required) {
            known.add(key);
            JsonNode n = node.get(key);
            if (n == null || n.isNull()) {
                if (required) {
                    report(path(key), "missing field \"" + key + "\"");
                }
                return Optional.empty();
            }
            return Optional.of(n);
        }

        Optional<Double> number(String key, boolean required, DoublePredicate ok, String expectation) {
            return field(key, required).flatMap(n -> JsonInput.this.number(n, path(key), ok, expectation));
        }

        Optional<Long> integer(String key, boolean required, long min) {
            return field(key, required).flatMap(n -> JsonInput.this.integer(n, path(key), min));
        }

        Optional<String> text(String key, boolean required) {
            return field(key, required).flatMap(n -> JsonInput.this.text(n, path(key)));
        }

        /** Reports every field not asked for, naming the fields that are allowed. */
        void done() {
            for (Iterator<String> it = node.fieldNames(); it.hasNext(); ) {
                String k = it.next();
                if (!known.contains(k)) {
                    report(path(k), "unknown field \"" + k + "\" (known: " + String.join(", ", known) + ")");
                }
            }
        }
    }
}
