package org.uavta.decompose;

import java.util.ArrayList;
import java.util.List;

import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Polygon;
import org.uavta.model.DecompositionContext;
import org.uavta.model.MeasurementMission;
import org.uavta.model.Task;
import org.uavta.model.TaskState;
import org.uavta.model.TimeWindow;
import org.uavta.model.VisitTask;

/**
 * Measurement (thesis 7.1.4): a square grid with origin at the lower-left corner of the
 * area's bounding box and spacing d; every grid point inside the area or on its boundary
 * becomes a visit of duration t at height h without a window. Task ids are
 * {@code <mission>.v<n>}, row by row from the bottom.
 */
public final class MeasurementDecomposer implements Decomposer<MeasurementMission> {

    private static final double ON_BOUNDARY = 1e-6;

    @Override
    public Class<MeasurementMission> missionType() {
        return MeasurementMission.class;
    }

    @Override
    public List<Task> decompose(MeasurementMission m, DecompositionContext ctx) {
        Polygon poly = Geometry.polygon(m.area());
        double x0 = m.area().minX();
        double y0 = m.area().minY();
        int cols = (int) Math.floor((m.area().maxX() - x0) / m.spacing() + 1e-9);
        int rows = (int) Math.floor((m.area().maxY() - y0) / m.spacing() + 1e-9);
        List<Task> out = new ArrayList<>();
        int n = 0;
        for (int r = 0; r <= rows; r++) {
            for (int c = 0; c <= cols; c++) {
                double x = x0 + c * m.spacing();
                double y = y0 + r * m.spacing();
                if (poly.distance(Geometry.FACTORY.createPoint(new Coordinate(x, y))) <= ON_BOUNDARY) {
                    n++;
                    out.add(new VisitTask(m.id() + ".v" + n, m.id(), org.uavta.model.Point.of(x, y), m.height(),
                            m.duration(), ctx.timeline(), TimeWindow.ALWAYS, TaskState.PENDING));
                }
            }
        }
        return out;
    }
}
