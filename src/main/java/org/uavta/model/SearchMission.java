package org.uavta.model;

import java.util.Objects;

/**
 * Search of an area in formation: {@code S = [area, REZ, t_start]} (thesis 3.4.2).
 *
 * @param id    mission id
 * @param area  the area to search
 * @param rez   required resolution
 * @param start when the formation starts, absolute
 * @param requires what a UAV must carry to take its tasks ({@link Requirement#NONE}: any)
 */
public record SearchMission(String id, Area area, double rez, AbsoluteTime start, Requirement requires) implements Mission {

    /** The mission with no requirement on the payload. */
    public SearchMission(String id, Area area, double rez, AbsoluteTime start) {
        this(id, area, rez, start, Requirement.NONE);
    }

    public SearchMission {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(area, "area of mission " + id);
        Objects.requireNonNull(start, "start of mission " + id);
        if (!(rez > 0) || !Double.isFinite(rez)) {
            throw new IllegalArgumentException("rez (" + rez + ") of mission " + id + " must be > 0");
        }
    }

    @Override
    public String kind() {
        return "search";
    }

    @Override
    public SearchMission withRequires(Requirement r) {
        return new SearchMission(id, area, rez, start, r);
    }
}
