package org.uavta.model;

import java.util.Objects;
import java.util.Optional;

/**
 * One sensor a UAV carries (thesis 2.2): a kind from an open set ({@code camera}, {@code gas},
 * {@code lidar}, ...) and, for a camera, its spectrum and optics.
 *
 * @param kind     the kind, lower case, e.g. {@code camera}
 * @param spectrum a camera's spectrum, e.g. {@code visible} or {@code ir}; empty for other kinds
 * @param optics   a camera's field of view, resolution and frame rate; empty for other kinds
 */
public record PayloadSensor(String kind, Optional<String> spectrum, Optional<Sensor> optics) {

    /** The kind of a camera. */
    public static final String CAMERA = "camera";

    public PayloadSensor {
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(spectrum, "spectrum");
        Objects.requireNonNull(optics, "optics");
        if (kind.isBlank()) {
            throw new IllegalArgumentException("a sensor needs a kind");
        }
        if (kind.equals(CAMERA) != optics.isPresent() || kind.equals(CAMERA) != spectrum.isPresent()) {
            throw new IllegalArgumentException("a camera, and only a camera, has a spectrum and optics (sensor kind " + kind + ")");
        }
    }

    /** A camera of a spectrum. */
    public static PayloadSensor camera(String spectrum, Sensor optics) {
        return new PayloadSensor(CAMERA, Optional.of(spectrum), Optional.of(optics));
    }

    /** A sensor that is not a camera. */
    public static PayloadSensor of(String kind) {
        return new PayloadSensor(kind, Optional.empty(), Optional.empty());
    }

    /** Whether it is a camera. */
    public boolean isCamera() {
        return optics.isPresent();
    }

    /** E.g. {@code camera ir 640 px} or {@code gas}. */
    public String describe() {
        return isCamera() ? CAMERA + " " + spectrum.orElseThrow() + " " + Math.round(optics.orElseThrow().rH()) + " px" : kind;
    }
}
