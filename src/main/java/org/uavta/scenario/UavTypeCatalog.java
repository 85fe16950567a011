package org.uavta.scenario;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import com.fasterxml.jackson.databind.JsonNode;
import org.uavta.model.Sensor;

/**
 * The UAV types a fleet may use, read from a file such as {@code config/uav-types.json}:
 * <pre>{@code
 * {"types": {"fast": {"vMin": 10, "vOpt": 30, "vMax": 35, "endurance": 3600,
 *            "sensor": {"fovV": 70, "fovH": 70, "rV": 480, "rH": 640, "fps": 30}}}}
 * }</pre>
 */
public final class UavTypeCatalog {

    /** Where the bundled catalogue (a copy of {@code config/uav-types.json}) lies on the class path. */
    public static final String BUNDLED = "/config/uav-types.json";

    private final Map<String, UavType> types;

    /** A catalogue of these types (at least one). */
    public UavTypeCatalog(Map<String, UavType> types) {
        if (types.isEmpty()) {
            throw new IllegalArgumentException("a catalogue needs at least one type");
        }
        this.types = Map.copyOf(new LinkedHashMap<>(types));
        this.order = List.copyOf(types.keySet());
    }

    private final List<String> order;

    /** The type of that name. */
    public Optional<UavType> type(String name) {
        return Optional.ofNullable(types.get(name));
    }

    /** The type names in file order. */
    public List<String> names() {
        return order;
    }

    /** The catalogue bundled in the jar (Table 8.1 of the thesis). */
    public static UavTypeCatalog bundled() {
        try (InputStream in = UavTypeCatalog.class.getResourceAsStream(BUNDLED)) {
            if (in == null) {
                throw new IllegalStateException("the bundled UAV catalogue " + BUNDLED + " is missing from the class path");
            }
            LoadResult<UavTypeCatalog> r = read("classpath:" + BUNDLED, Json.MAPPER.readTree(in));
            if (r instanceof LoadResult.Loaded<UavTypeCatalog> l) {
                return l.value();
            }
            throw new IllegalStateException("the bundled UAV catalogue is invalid: " + ((LoadResult.Rejected<?>) r).problems());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Reads a catalogue file. */
    public static LoadResult<UavTypeCatalog> load(Path file) {
        String name = file.toString();
        return Json.readTree(file).map(tree -> read(name, tree), problems -> new LoadResult.Rejected<>(problems));
    }

    static LoadResult<UavTypeCatalog> read(String file, JsonNode tree) {
        JsonInput in = new JsonInput(file);
        Map<String, UavType> types = new LinkedHashMap<>();
        in.object(tree, "$").ifPresent(root -> {
            root.field("types", true).flatMap(t -> in.object(t, root.path("types"))).ifPresent(obj -> {
                for (var e : tree.get("types").properties()) {
                    obj.has(e.getKey()); // marks the type name as a known field
                    readType(in, e.getKey(), e.getValue(), obj.path(e.getKey())).ifPresent(u -> types.put(u.name(), u));
                }
                if (tree.get("types").isEmpty()) {
                    in.report(obj.path(), "at least one UAV type is needed");
                }
            });
            root.done();
        });
        if (in.hasProblems()) {
            return new LoadResult.Rejected<>(in.problems());
        }
        return new LoadResult.Loaded<>(new UavTypeCatalog(types));
    }

    private static Optional<UavType> readType(JsonInput in, String name, JsonNode n, String path) {
        return in.object(n, path).flatMap(o -> {
            var vMin = o.number("vMin", true, v -> v >= 0, ">= 0 m/s");
            var vOpt = o.number("vOpt", true, v -> v > 0, "> 0 m/s");
            var vMax = o.number("vMax", true, v -> v > 0, "> 0 m/s");
            var endurance = o.number("endurance", true, v -> v > 0, "> 0 s");
            Optional<Sensor> sensor = o.field("sensor", true).flatMap(s -> readSensor(in, s, o.path("sensor")));
            o.done();
            if (vMin.isEmpty() || vOpt.isEmpty() || vMax.isEmpty() || endurance.isEmpty() || sensor.isEmpty()) {
                return Optional.empty();
            }
            try {
                return Optional.of(new UavType(name, vMin.get(), vOpt.get(), vMax.get(), endurance.get(), sensor.get()));
            } catch (IllegalArgumentException e) {
                in.report(path, e.getMessage());
                return Optional.empty();
            }
        });
    }

    static Optional<Sensor> readSensor(JsonInput in, JsonNode n, String path) {
        return in.object(n, path).flatMap(o -> {
            var fovV = o.number("fovV", true, v -> v > 0 && v < 180, "in (0, 180) degrees");
            var fovH = o.number("fovH", true, v -> v > 0 && v < 180, "in (0, 180) degrees");
            var rV = o.number("rV", true, v -> v > 0, "> 0 px");
            var rH = o.number("rH", true, v -> v > 0, "> 0 px");
            var fps = o.number("fps", true, v -> v > 0, "> 0");
            o.done();
            if (fovV.isEmpty() || fovH.isEmpty() || rV.isEmpty() || rH.isEmpty() || fps.isEmpty()) {
                return Optional.empty();
            }
            return Optional.of(new Sensor(fovV.get(), fovH.get(), rV.get(), rH.get(), fps.get()));
        });
    }

    /** Reads a catalogue from a path, throwing on problems; for tests and tools. */
    static UavTypeCatalog loadOrThrow(Path file) throws InvalidInputException {
        if (!Files.isRegularFile(file)) {
            throw new InvalidInputException(List.of(new InputProblem(file.toString(), "$", "no such file")));
        }
        return load(file).orElseThrow();
    }
}
