package org.uavta.model;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.OptionalDouble;

/**
 * What a UAV must carry to take a mission's tasks (thesis 2.1: requirements on UAV capabilities
 * constrain which UAVs may take a task).
 *
 * @param sensor          a sensor kind it must carry, if any
 * @param spectrum        a camera of this spectrum, if any (implies a camera)
 * @param minPixelsAcross a camera with at least this many pixels across the track, if any: a
 *                        mapping strip sized for a wide camera cannot be flown with a narrower one
 * @param equipment       named equipment with the least value each must have (1 for a flag)
 */
public record Requirement(Optional<String> sensor, Optional<String> spectrum, OptionalDouble minPixelsAcross,
                          Map<String, Double> equipment) {

    /** No requirement: every vehicle qualifies. */
    public static final Requirement NONE = new Requirement(Optional.empty(), Optional.empty(), OptionalDouble.empty(), Map.of());

    public Requirement {
        Objects.requireNonNull(sensor, "sensor");
        Objects.requireNonNull(spectrum, "spectrum");
        Objects.requireNonNull(minPixelsAcross, "minPixelsAcross");
        equipment = Collections.unmodifiableMap(new LinkedHashMap<>(equipment));
        if (spectrum.isPresent() && sensor.filter(k -> !k.equals(PayloadSensor.CAMERA)).isPresent()) {
            throw new IllegalArgumentException("a spectrum goes with a camera, not with sensor " + sensor.get());
        }
    }

    /** Whether nothing is required. */
    public boolean isNone() {
        return sensor.isEmpty() && spectrum.isEmpty() && minPixelsAcross.isEmpty() && equipment.isEmpty();
    }

    /** Whether it asks for a camera (by kind, spectrum or resolution). */
    public boolean needsCamera() {
        return sensor.filter(PayloadSensor.CAMERA::equals).isPresent() || spectrum.isPresent() || minPixelsAcross.isPresent();
    }

    /** The same, also asking for a camera of at least {@code px} pixels across the track. */
    public Requirement withMinPixelsAcross(double px) {
        return new Requirement(sensor, spectrum, OptionalDouble.of(px), equipment);
    }

    /** The same without the spectrum (any camera). */
    public Requirement withoutSpectrum() {
        return new Requirement(sensor.or(() -> spectrum.map(x -> PayloadSensor.CAMERA)), Optional.empty(), minPixelsAcross, equipment);
    }

    /** Whether a sensor qualifies for this requirement's sensor part. */
    public boolean accepts(PayloadSensor s) {
        if (needsCamera()) {
            return s.isCamera() && (spectrum.isEmpty() || s.spectrum().equals(spectrum))
                    && (minPixelsAcross.isEmpty() || s.optics().orElseThrow().rH() >= minPixelsAcross.getAsDouble() - 1e-9);
        }
        return sensor.isEmpty() || s.kind().equals(sensor.get());
    }

    /** Whether a payload meets it. */
    public boolean metBy(Payload p) {
        if ((sensor.isPresent() || needsCamera()) && p.sensors().stream().noneMatch(this::accepts)) {
            return false;
        }
        for (Map.Entry<String, Double> e : equipment.entrySet()) {
            Double have = p.equipment().get(e.getKey());
            if (have == null || have < e.getValue() - 1e-9) {
                return false;
            }
        }
        return true;
    }

    /** E.g. {@code camera ir}, {@code gas}, {@code radioRangeM >= 2000}; {@code none}. */
    public String describe() {
        List<String> parts = new ArrayList<>();
        if (needsCamera()) {
            parts.add(PayloadSensor.CAMERA + spectrum.map(x -> " " + x).orElse("")
                    + (minPixelsAcross.isPresent() ? " >= " + Math.round(minPixelsAcross.getAsDouble()) + " px" : ""));
        } else {
            sensor.ifPresent(parts::add);
        }
        equipment.forEach((k, v) -> parts.add(v == 1.0 ? k : k + " >= " + (v == Math.rint(v) ? Long.toString(v.longValue()) : v)));
        return parts.isEmpty() ? "none" : String.join(", ", parts);
    }
}
