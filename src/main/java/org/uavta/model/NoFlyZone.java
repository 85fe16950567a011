package org.uavta.model;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;

import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.buffer.BufferOp;
import org.locationtech.jts.operation.buffer.BufferParameters;
import org.locationtech.jts.operation.valid.IsValidOp;

/**
 * Restricted airspace: a simple polygon (local metres) no UAV may enter while the zone is
 * active, from {@code from} until {@code until} (for ever when empty).
 *
 * @param id    unique among the operation's zones
 * @param ring  the polygon's vertices, not closed (the first is not repeated)
 * @param from  when it becomes active
 * @param until when it stops being active, if ever
 */
public record NoFlyZone(String id, List<Point> ring, AbsoluteTime from, Optional<AbsoluteTime> until) {

    private static final GeometryFactory FACTORY = new GeometryFactory();

    /**
     * @throws IllegalArgumentException if the ring has fewer than 3 vertices, is not a valid
     *                                  simple polygon (the JTS reason is given), or the interval is empty
     */
    public NoFlyZone {
        Objects.requireNonNull(id, "id");
        ring = List.copyOf(ring);
        Objects.requireNonNull(from, "from");
        Objects.requireNonNull(until, "until");
        if (ring.size() > 1 && ring.get(0).equals(ring.get(ring.size() - 1))) {
            ring = ring.subList(0, ring.size() - 1);
        }
        if (ring.size() < 3) {
            throw new IllegalArgumentException("no-fly zone " + id + " needs at least 3 vertices, got " + ring.size());
        }
        Optional<String> bad = invalidity(ring);
        if (bad.isPresent()) {
            throw new IllegalArgumentException("no-fly zone " + id + " is not a simple polygon: " + bad.get());
        }
        if (until.isPresent() && !until.get().isAfter(from)) {
            throw new IllegalArgumentException("no-fly zone " + id + " ends (" + until.get() + ") before it begins (" + from + ")");
        }
    }

    /** A zone active for ever from time 0. */
    public static NoFlyZone always(String id, List<Point> ring) {
        return new NoFlyZone(id, ring, AbsoluteTime.ZERO, Optional.empty());
    }

    /** Why this ring is no valid polygon (JTS's validity reason and where), or empty if it is one. */
    public static Optional<String> invalidity(List<Point> ring) {
        IsValidOp op = new IsValidOp(polygonOf(ring));
        if (op.isValid()) {
            return Optional.empty();
        }
        var e = op.getValidationError();
        return Optional.of(e.getMessage() + " at (" + e.getCoordinate().x + ", " + e.getCoordinate().y + ")");
    }

    /** The zone as a JTS polygon. */
    public Polygon polygon() {
        return polygonOf(ring);
    }

    /** Whether it is active at {@code t}: from {@code from} (included) to {@code until} (excluded). */
    public boolean activeAt(AbsoluteTime t) {
        return !t.isBefore(from) && until.map(t::isBefore).orElse(true);
    }

    /** Whether it is active at {@code t} or becomes active later. */
    public boolean activeFrom(AbsoluteTime t) {
        return until.map(t::isBefore).orElse(true);
    }

    /** The same zone, ending at {@code t} (or not at all if it had not begun by then). */
    public NoFlyZone endingAt(AbsoluteTime t) {
        AbsoluteTime end = t.isAfter(from) ? t : from.plusMillis(1);
        return new NoFlyZone(id, ring, from, Optional.of(until.filter(u -> u.isBefore(end)).orElse(end)));
    }

    /**
     * A polygon grown by {@code clearance} metres with a mitred buffer (bevelled beyond a mitre
     * ratio of 2): every edge of the grown polygon lies exactly the clearance away, never closer.
     */
    public static Geometry grow(Polygon p, double clearance) {
        if (clearance == 0) {
            return p;
        }
        BufferParameters bp = new BufferParameters();
        bp.setJoinStyle(BufferParameters.JOIN_MITRE);
        bp.setMitreLimit(2.0);
        return BufferOp.bufferOp(p, clearance, bp);
    }

    private static Polygon polygonOf(List<Point> ring) {
        List<Coordinate> cs = new ArrayList<>();
        for (Point p : ring) {
            cs.add(new Coordinate(p.x(), p.y()));
        }
        if (!cs.isEmpty() && !cs.get(0).equals2D(cs.get(cs.size() - 1))) {
            cs.add(cs.get(0));
        }
        while (cs.size() < 4) {
            cs.add(cs.get(0));
        }
        return FACTORY.createPolygon(cs.toArray(Coordinate[]::new));
    }
}
