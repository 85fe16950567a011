package org.uavta.scenario;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import com.fasterxml.jackson.databind.JsonNode;
import org.uavta.model.Payload;
import org.uavta.model.PayloadSensor;
import org.uavta.model.Sensor;
import org.uavta.model.Vehicle;
import org.uavta.json.InputProblem;
import org.uavta.json.InvalidInputException;
import org.uavta.json.Json;
import org.uavta.json.LoadResult;

/**
 * The UAV types a fleet may use, read from a file such as {@code config/uav-types.json}:
 * <pre>{@code
 * {"types": {"fast": {"vMin": 10, "vOpt": 30, "vMax": 35, "endurance": 3600,
 *            "sensor": {"fovV": 70, "fovH": 70, "rV": 480, "rH": 640, "fps": 30}}}}
 * }</pre>
 * A type gives either {@code sensor} (one visible-light camera, the thesis' form) or
 * {@code payload}: {@code {"sensors": [{"kind": "camera", "spectrum": "ir", "fovV": ..., ...},
 * {"kind": "gas"}], "equipment": {"radioRangeM": 2000, "pressureSensor": true}}}.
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
            LoadResult<UavTypeCatalog> r = read("classpath:" + BUNDLED, org.uavta.json.StrictJson.READER.readTree(in));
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
            double turnRate = o.number("turnRateDegPerS", false, v -> v > 0 && v <= 720, "in (0, 720] deg/s").orElse(Vehicle.DEFAULT_TURN_RATE);
            Optional<String> jsbsim = o.text("jsbsim", false);
            if (jsbsim.isPresent() && !jsbsim.get().matches("[A-Za-z0-9][A-Za-z0-9_.-]{0,63}")) {
                in.report(o.path("jsbsim"), "value \"" + jsbsim.get() + "\" is not the name of a JSBSim aircraft (letters, digits, _ . -)");
                jsbsim = Optional.empty();
            }
            if (jsbsim.isPresent() && vMin.isPresent() && vMin.get() == 0) {
                in.report(o.path("jsbsim"), "a type that hovers (vMin 0) is not flown by JSBSim: only fixed-wings are");
            }
            boolean hasSensor = o.has("sensor");
            boolean hasPayload = o.has("payload");
            Optional<Payload> payload;
            if (hasSensor == hasPayload) {
                in.report(path, "a UAV type needs exactly one of \"sensor\" (one visible camera) or \"payload\" (sensors and equipment)");
                o.field("sensor", false);
                o.field("payload", false);
                payload = Optional.empty();
            } else if (hasSensor) {
                payload = o.field("sensor", true).flatMap(s -> readSensor(in, s, o.path("sensor"))).map(Payload::camera);
            } else {
                payload = o.field("payload", true).flatMap(p -> readPayload(in, p, o.path("payload")));
            }
            o.done();
            if (vMin.isEmpty() || vOpt.isEmpty() || vMax.isEmpty() || endurance.isEmpty() || payload.isEmpty()) {
                return Optional.empty();
            }
            try {
                return Optional.of(new UavType(name, vMin.get(), vOpt.get(), vMax.get(), endurance.get(), payload.get(), turnRate, jsbsim));
            } catch (IllegalArgumentException e) {
                in.report(path, e.getMessage());
                return Optional.empty();
            }
        });
    }

    /** Spectra a camera may have. */
    public static final List<String> SPECTRA = List.of("visible", "ir", "nir", "thermal", "uv", "multispectral");

    /** A payload: {@code {"sensors": [...], "equipment": {...}}}; also read for a fleet entry that overrides its type's. */
    static Optional<Payload> readPayload(JsonInput in, JsonNode n, String path) {
        return in.object(n, path).flatMap(o -> {
            List<PayloadSensor> sensors = new ArrayList<>();
            boolean ok = true;
            Optional<List<JsonNode>> items = o.field("sensors", true).flatMap(a -> in.array(a, o.path("sensors")));
            if (items.isPresent()) {
                for (int i = 0; i < items.get().size(); i++) {
                    Optional<PayloadSensor> s = readPayloadSensor(in, items.get().get(i), o.path("sensors") + "[" + i + "]");
                    ok &= s.isPresent();
                    s.ifPresent(sensors::add);
                }
            }
            Map<String, Double> equipment = o.field("equipment", false).map(e -> readEquipment(in, e, o.path("equipment"), false))
                    .orElse(Map.of());
            o.done();
            return ok && items.isPresent() && equipment != null ? Optional.of(new Payload(sensors, equipment)) : Optional.empty();
        });
    }

    private static Optional<PayloadSensor> readPayloadSensor(JsonInput in, JsonNode n, String path) {
        return in.object(n, path).flatMap(o -> {
            Optional<String> kind = o.text("kind", true);
            if (kind.isEmpty()) {
                o.done();
                return Optional.empty();
            }
            if (!kind.get().matches("[a-z][a-z0-9-]*")) {
                in.report(o.path("kind"), "sensor kind \"" + kind.get() + "\" must be lower-case letters, digits and dashes");
                o.done();
                return Optional.empty();
            }
            if (!kind.get().equals(PayloadSensor.CAMERA)) {
                o.done();
                return Optional.of(PayloadSensor.of(kind.get()));
            }
            String spectrum = o.text("spectrum", false).orElse("visible");
            if (!SPECTRA.contains(spectrum)) {
                in.report(o.path("spectrum"), "unknown spectrum \"" + spectrum + "\" (known: " + String.join(", ", SPECTRA) + ")");
                spectrum = null;
            }
            Optional<Sensor> optics = opticsOf(in, o);
            o.done();
            String sp = spectrum;
            return sp == null ? Optional.empty() : optics.map(x -> PayloadSensor.camera(sp, x));
        });
    }

    /**
     * Equipment: named numbers or flags ({@code true} is 1, {@code false} 0); null after
     * reporting a bad value. {@code atLeast}: a requirement's minima, where {@code false} makes no sense.
     */
    static Map<String, Double> readEquipment(JsonInput in, JsonNode n, String path, boolean atLeast) {
        Optional<JsonInput.Obj> obj = in.object(n, path);
        if (obj.isEmpty()) {
            return null;
        }
        Map<String, Double> out = new LinkedHashMap<>();
        boolean ok = true;
        for (var e : n.properties()) {
            obj.get().has(e.getKey());
            String p = path + "." + e.getKey();
            JsonNode v = e.getValue();
            if (v.isBoolean() && !(atLeast && !v.booleanValue())) {
                out.put(e.getKey(), v.booleanValue() ? 1.0 : 0.0);
            } else if (v.isNumber() && Double.isFinite(v.doubleValue())) {
                out.put(e.getKey(), v.doubleValue());
            } else {
                in.report(p, "expected " + (atLeast ? "true or a least value" : "true, false or a number") + ", got " + JsonInput.show(v));
                ok = false;
            }
        }
        obj.get().done();
        return ok ? out : null;
    }

    static Optional<Sensor> readSensor(JsonInput in, JsonNode n, String path) {
        return in.object(n, path).flatMap(o -> {
            Optional<Sensor> s = opticsOf(in, o);
            o.done();
            return s;
        });
    }

    /** The sensor kinds, spectra and equipment names the types of this catalogue carry. */
    public java.util.Set<String> sensorKinds() {
        java.util.Set<String> out = new java.util.TreeSet<>();
        types.values().forEach(t -> t.payload().sensors().forEach(s -> out.add(s.kind())));
        return out;
    }

    /** The equipment names the types of this catalogue declare. */
    public java.util.Set<String> equipmentNames() {
        java.util.Set<String> out = new java.util.TreeSet<>();
        types.values().forEach(t -> out.addAll(t.payload().equipment().keySet()));
        return out;
    }

    private static Optional<Sensor> opticsOf(JsonInput in, JsonInput.Obj o) {
        var fovV = o.number("fovV", true, v -> v > 0 && v < 180, "in (0, 180) degrees");
        var fovH = o.number("fovH", true, v -> v > 0 && v < 180, "in (0, 180) degrees");
        var rV = o.number("rV", true, v -> v > 0, "> 0 px");
        var rH = o.number("rH", true, v -> v > 0, "> 0 px");
        var fps = o.number("fps", true, v -> v > 0, "> 0");
        if (fovV.isEmpty() || fovH.isEmpty() || rV.isEmpty() || rH.isEmpty() || fps.isEmpty()) {
            return Optional.empty();
        }
        return Optional.of(new Sensor(fovV.get(), fovH.get(), rV.get(), rH.get(), fps.get()));
    }

    /** Reads a catalogue from a path, throwing on problems; for tests and tools. */
    static UavTypeCatalog loadOrThrow(Path file) throws InvalidInputException {
        if (!Files.isRegularFile(file)) {
            throw new InvalidInputException(List.of(new InputProblem(file.toString(), "$", "no such file")));
        }
        return load(file).orElseThrow();
    }
}
