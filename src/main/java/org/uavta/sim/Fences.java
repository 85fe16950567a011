package org.uavta.sim;

import java.util.List;
import java.util.Set;

import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.prep.PreparedGeometry;
import org.locationtech.jts.geom.prep.PreparedGeometryFactory;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.NoFlyZone;
import org.uavta.model.Point;

/** The no-fly zones as the bundled simulator checks them: each with its interval and its prepared polygon. */
final class Fences {

    private static final GeometryFactory GEOMETRY = new GeometryFactory();

    private record Fence(NoFlyZone zone, PreparedGeometry area) {
    }

    /** A vehicle that entered a zone, and where. */
    record Entry(String vehicleId, String zoneId, Point where) {
    }

    private final List<Fence> fences;

    Fences(List<NoFlyZone> zones) {
        this.fences = zones.stream().map(z -> new Fence(z, PreparedGeometryFactory.prepare(z.polygon()))).toList();
    }

    /**
     * Vehicle {@code id} at {@code p} at time {@code t}: each active zone it is inside now and was
     * not in ({@code inZones}, updated) is an entry.
     */
    void check(String id, Point p, Set<String> inZones, AbsoluteTime t, List<Entry> entries) {
        if (fences.isEmpty()) {
            return;
        }
        org.locationtech.jts.geom.Point at = GEOMETRY.createPoint(new Coordinate(p.x(), p.y()));
        for (Fence f : fences) {
            boolean in = f.zone().activeAt(t) && f.area().containsProperly(at);
            if (in && inZones.add(f.zone().id())) {
                entries.add(new Entry(id, f.zone().id(), p));
            } else if (!in) {
                inZones.remove(f.zone().id());
            }
        }
    }
}
