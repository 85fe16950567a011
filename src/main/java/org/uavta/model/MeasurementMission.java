package org.uavta.model;

import java.util.Objects;

/**
 * Measurements on a square grid over an area: {@code ME = [area, d, h, t]} (thesis 3.4.5).
 *
 * @param id       mission id
 * @param area     the area
 * @param spacing  grid spacing d in metres, &gt; 0
 * @param height   measurement height h in metres
 * @param duration duration t of one measurement in seconds, &gt; 0
 * @param requires what a UAV must carry to take its tasks ({@link Requirement#NONE}: any)
 */
public record MeasurementMission(String id, Area area, double spacing, double height, double duration, Requirement requires) implements Mission {

    /** The mission with no requirement on the payload. */
    public MeasurementMission(String id, Area area, double spacing, double height, double duration) {
        this(id, area, spacing, height, duration, Requirement.NONE);
    }

    public MeasurementMission {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(area, "area of mission " + id);
        if (!(spacing > 0) || !Double.isFinite(spacing)) {
            throw new IllegalArgumentException("spacing (" + spacing + ") of mission " + id + " must be > 0");
        }
        if (!(duration > 0) || !Double.isFinite(duration)) {
            throw new IllegalArgumentException("duration (" + duration + ") of mission " + id + " must be > 0");
        }
        if (!(height >= 0) || !Double.isFinite(height)) {
            throw new IllegalArgumentException("height (" + height + ") of mission " + id + " must be >= 0");
        }
    }

    @Override
    public String kind() {
        return "measurement";
    }

    @Override
    public MeasurementMission withRequires(Requirement r) {
        return new MeasurementMission(id, area, spacing, height, duration, r);
    }
}
