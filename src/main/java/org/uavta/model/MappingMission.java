package org.uavta.model;

import java.util.Objects;

/**
 * Mapping of an area at a required resolution: {@code M = [area, REZ]} (thesis 3.4.1).
 *
 * @param id   mission id
 * @param area the area to map
 * @param rez  required resolution; swath width = rez * R_h metres
 * @param requires what a UAV must carry to take its tasks ({@link Requirement#NONE}: any)
 */
public record MappingMission(String id, Area area, double rez, Requirement requires) implements Mission {

    /** The mission with no requirement on the payload. */
    public MappingMission(String id, Area area, double rez) {
        this(id, area, rez, Requirement.NONE);
    }

    public MappingMission {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(area, "area of mission " + id);
        if (!(rez > 0) || !Double.isFinite(rez)) {
            throw new IllegalArgumentException("rez (" + rez + ") of mission " + id + " must be > 0");
        }
    }

    @Override
    public String kind() {
        return "mapping";
    }

    @Override
    public MappingMission withRequires(Requirement r) {
        return new MappingMission(id, area, rez, r);
    }
}
