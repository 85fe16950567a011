package org.uavta.decompose;

import java.util.Comparator;
import java.util.List;

import org.uavta.model.DecompositionContext;
import org.uavta.model.Sensor;
import org.uavta.model.Vehicle;

/**
 * Swath geometry shared by mapping and search. The thesis assumes one sensor for the whole
 * fleet; with several, the one with the fewest pixels across the track fixes the swath so
 * that every vehicle meets the required resolution, and the height follows from its FOV.
 *
 * @param width  swath width in metres
 * @param height flight height in metres
 */
record Coverage(double width, double height) {

    static Coverage of(String missionId, double rez, DecompositionContext ctx) {
        List<Vehicle> fleet = ctx.fleet();
        if (fleet.isEmpty()) {
            throw new IllegalArgumentException("mission " + missionId
                    + " needs at least one vehicle in the operation: its sensor fixes the swath width");
        }
        Sensor s = fleet.stream().map(Vehicle::sensor)
                .min(Comparator.comparingDouble(Sensor::rH).thenComparingDouble(Sensor::fovH)).orElseThrow();
        double width = s.swathWidth(rez);
        return new Coverage(width, s.heightForSwath(width));
    }

    /**
     * The strips of an area at this coverage's width, refused before they are made when there
     * would be more than the operation allows for one mission.
     *
     * @throws MissionTooLargeException if the area needs more strips than {@code maxTasksPerMission}
     */
    static java.util.List<Strip> strips(String missionId, org.uavta.model.Area area, double rez, Coverage cov, DecompositionContext ctx) {
        double count = StripPlanner.stripCount(area, cov.width());
        if (count > ctx.constants().maxTasksPerMission()) {
            throw org.uavta.model.MissionTooLargeException.perMission(missionId, "rez", (long) Math.min(Long.MAX_VALUE, count),
                    ctx.constants(), String.format(java.util.Locale.ROOT, "strips %.3g m wide for rez %s over an area of %.3g m2",
                            cov.width(), rez, Geometry.polygon(area).getArea()));
        }
        return StripPlanner.strips(area, cov.width());
    }
}
