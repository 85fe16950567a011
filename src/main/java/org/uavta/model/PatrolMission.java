package org.uavta.model;

import java.util.List;
import java.util.Objects;

/**
 * Periodic patrol of a route: {@code P = [(wp_1 ... wp_n), h, t_period]} (thesis 3.4.4). Each
 * segment between consecutive way-points must be flown once in every period; periods start
 * when the mission is added.
 *
 * @param id      mission id
 * @param route   at least two way-points; consecutive ones distinct
 * @param height  flight height in metres
 * @param period  length of a period in seconds, &gt; 0
 * @param requires what a UAV must carry to take its tasks ({@link Requirement#NONE}: any)
 */
public record PatrolMission(String id, List<Point> route, double height, double period, Requirement requires) implements Mission {

    /** The mission with no requirement on the payload. */
    public PatrolMission(String id, List<Point> route, double height, double period) {
        this(id, route, height, period, Requirement.NONE);
    }

    public PatrolMission {
        Objects.requireNonNull(id, "id");
        route = List.copyOf(Objects.requireNonNull(route, "route of mission " + id));
        if (route.size() < 2) {
            throw new IllegalArgumentException("route of mission " + id + " needs at least 2 way-points, got " + route.size());
        }
        for (int i = 1; i < route.size(); i++) {
            if (route.get(i - 1).distanceTo(route.get(i)) == 0) {
                throw new IllegalArgumentException("way-points " + (i - 1) + " and " + i + " of mission " + id + " coincide");
            }
        }
        if (!(period > 0) || !Double.isFinite(period)) {
            throw new IllegalArgumentException("period (" + period + ") of mission " + id + " must be > 0 s");
        }
        if (!(height >= 0) || !Double.isFinite(height)) {
            throw new IllegalArgumentException("height (" + height + ") of mission " + id + " must be >= 0");
        }
    }

    /** Number of segments (elementary flights) per period. */
    public int segments() {
        return route.size() - 1;
    }

    @Override
    public String kind() {
        return "patrol";
    }

    @Override
    public PatrolMission withRequires(Requirement r) {
        return new PatrolMission(id, route, height, period, r);
    }

    @Override
    public boolean growsWithTime() {
        return true;
    }
}
