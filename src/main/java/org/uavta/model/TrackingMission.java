package org.uavta.model;

import java.util.Objects;
import java.util.Optional;

/**
 * Tracking of a moving target: {@code T = [x, y, v_min, v_max, t_deadline]} (thesis 3.4.3).
 * It lasts until the operator ends it.
 *
 * @param id       mission id
 * @param target   last known position of the target
 * @param vMin     estimated minimal speed of the target, m/s
 * @param vMax     estimated maximal speed of the target, m/s
 * @param deadline until when the target can be found at that position, absolute; empty for none
 * @param requires what a UAV must carry to take its tasks ({@link Requirement#NONE}: any)
 */
public record TrackingMission(String id, Point target, double vMin, double vMax, Optional<AbsoluteTime> deadline, Requirement requires)
        implements Mission {

    /** The mission with no requirement on the payload. */
    public TrackingMission(String id, Point target, double vMin, double vMax, Optional<AbsoluteTime> deadline) {
        this(id, target, vMin, vMax, deadline, Requirement.NONE);
    }

    public TrackingMission {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(target, "target of mission " + id);
        Objects.requireNonNull(deadline, "deadline of mission " + id);
        if (!(vMin >= 0) || !(vMax >= vMin) || !Double.isFinite(vMax)) {
            throw new IllegalArgumentException("target speeds of mission " + id + " must satisfy 0 <= vMin ("
                    + vMin + ") <= vMax (" + vMax + ")");
        }
    }

    @Override
    public String kind() {
        return "tracking";
    }

    @Override
    public TrackingMission withRequires(Requirement r) {
        return new TrackingMission(id, target, vMin, vMax, deadline, r);
    }
}
