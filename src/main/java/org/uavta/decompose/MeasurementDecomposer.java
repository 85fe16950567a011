package org.uavta.decompose;

import java.util.ArrayList;
import java.util.List;

import java.util.Locale;
import java.util.TreeSet;

import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.Polygon;
import org.uavta.model.DecompositionContext;
import org.uavta.model.MeasurementMission;
import org.uavta.model.MissionTooLargeException;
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
        double d = m.spacing();
        double x0 = m.area().minX();
        double y0 = m.area().minY();
        double maxX = m.area().maxX();
        double maxY = m.area().maxY();
        int limit = ctx.constants().maxTasksPerMission();
        double rowsD = Math.floor((maxY - y0) / d + 1e-9) + 1;
        double colsD = Math.floor((maxX - x0) / d + 1e-9) + 1;
        if (rowsD > 2.0 * limit || colsD > 2.0 * limit) {
            // too fine to walk row by row: say how many points the area would hold
            long about = (long) Math.min(Long.MAX_VALUE, Math.max(1, Math.round(poly.getArea() / (d * d))));
            throw MissionTooLargeException.perMission(m.id(), "spacing", about, ctx.constants(), String.format(Locale.ROOT,
                    "about %d grid points at spacing %s m over %.0f x %.0f m", about, d, maxX - x0, maxY - y0));
        }
        int rows = (int) rowsD - 1;
        int cols = (int) colsD - 1;
        // candidates per row: the grid points of the row inside the area grown by a millimetre,
        // each then checked exactly; the work follows the points, not the bounding box
        org.locationtech.jts.geom.Geometry grown = poly.buffer(1e-3);
        List<Task> out = new ArrayList<>();
        int n = 0;
        int inZones = 0;
        org.locationtech.jts.geom.prep.PreparedGeometry no = ctx.restricted().isEmpty() ? null
                : org.locationtech.jts.geom.prep.PreparedGeometryFactory.prepare(ctx.restricted());
        for (int r = 0; r <= rows; r++) {
            double y = y0 + r * d;
            LineString row = Geometry.FACTORY.createLineString(new Coordinate[]{new Coordinate(x0 - 1, y), new Coordinate(maxX + 1, y)});
            org.locationtech.jts.geom.Geometry cut = grown.intersection(row);
            TreeSet<Integer> columns = new TreeSet<>();
            for (int g = 0; g < cut.getNumGeometries(); g++) {
                Envelope e = cut.getGeometryN(g).getEnvelopeInternal();
                int from = Math.max(0, (int) Math.ceil((e.getMinX() - x0) / d - 1e-9));
                int to = Math.min(cols, (int) Math.floor((e.getMaxX() - x0) / d + 1e-9));
                for (int c = from; c <= to; c++) {
                    columns.add(c);
                }
            }
            for (int c : columns) {
                double x = x0 + c * d;
                if (poly.distance(Geometry.FACTORY.createPoint(new Coordinate(x, y))) <= ON_BOUNDARY) {
                    if (no != null && no.intersects(Geometry.FACTORY.createPoint(new Coordinate(x, y)))) {
                        inZones++;
                        continue;
                    }
                    n++;
                    if (n > limit) {
                        throw MissionTooLargeException.perMission(m.id(), "spacing", n, ctx.constants(),
                                "more than " + limit + " grid points at spacing " + d + " m");
                    }
                    out.add(new VisitTask(m.id() + ".v" + n, m.id(), org.uavta.model.Point.of(x, y), m.height(),
                            m.duration(), ctx.timeline(), TimeWindow.ALWAYS, TaskState.PENDING, m.requires()));
                }
            }
        }
        if (inZones > 0) {
            ctx.notes().accept(String.format(Locale.ROOT, "%d of %d grid points of mission %s dropped: inside a no-fly zone or its clearance",
                    inZones, inZones + n, m.id()));
        }
        return out;
    }
}
