package org.uavta.decompose;

import java.util.List;

import org.uavta.model.DecompositionContext;
import org.uavta.model.PayloadSensor;
import org.uavta.model.Requirement;
import org.uavta.model.Sensor;
import org.uavta.model.Vehicle;

/**
 * Swath geometry shared by mapping and search. The thesis assumes one camera for the whole
 * fleet. With several, the cameras that can fly the mission are those of the vehicles that meet
 * its requirement (and of the requirement's spectrum); if there are none, those of the whole
 * fleet (the tasks are then left out by the planner with the requirement named).
 *
 * <p>The rule for several widths: each candidate camera c gives swaths {@code rez * rH_c} wide,
 * which only vehicles with a camera of at least {@code rH_c} pixels across the track can fly at
 * the required resolution. The width chosen is the one with the largest coverage rate, the swath
 * width times the summed cruise speed of the vehicles that can fly it (ties: the narrower, which
 * more vehicles can fly). So one camera model gives the thesis' strips, and a wide camera on a
 * fast UAV wins only where it covers the area faster than the whole fleet flying narrow strips.
 * The strips then require a camera of at least that many pixels; the height follows from the
 * chosen camera's FOV.
 *
 * @param width    swath width in metres
 * @param height   flight height in metres
 * @param requires what the vehicle that flies a strip must carry
 */
record Coverage(double width, double height, Requirement requires) {

    static Coverage of(String missionId, double rez, Requirement mission, DecompositionContext ctx) {
        return of(missionId, rez, mission, ctx, null);
    }

    /**
     * The same for a search of {@code together} (null for a mapping): its strips are flown at
     * once, one vehicle each, so a width counts only if as many vehicles as it makes strips can
     * fly it (when no width qualifies, the rule above decides, and the planner leaves out what
     * cannot start together).
     */
    static Coverage of(String missionId, double rez, Requirement mission, DecompositionContext ctx, org.uavta.model.Area together) {
        List<Vehicle> fleet = ctx.fleet();
        if (fleet.isEmpty()) {
            throw new org.uavta.model.NoVehicleException("mission " + missionId
                    + " needs at least one vehicle in the operation: its sensor fixes the swath width");
        }
        List<Vehicle> capable = fleet.stream().filter(v -> mission.metBy(v.payload())).toList();
        Requirement wanted = mission.needsCamera() ? mission
                : new Requirement(java.util.Optional.of(PayloadSensor.CAMERA), java.util.Optional.empty(), java.util.OptionalDouble.empty(),
                java.util.Map.of());
        List<Vehicle> flyers = capable.stream().filter(v -> v.payload().sensors().stream().anyMatch(wanted::accepts)).toList();
        Requirement camera = wanted;
        if (flyers.isEmpty()) {
            // nobody can fly it: size the strips by any camera of the fleet; the planner leaves them out
            flyers = fleet.stream().filter(v -> !v.payload().cameras().isEmpty()).toList();
            camera = wanted.withoutSpectrum();
        }
        if (flyers.isEmpty()) {
            throw new IllegalArgumentException("mission " + missionId + " needs a camera in the fleet to size its swaths; no UAV carries one");
        }
        Requirement accepted = camera;
        Sensor best = null;
        double bestRate = -1;
        boolean bestFits = false;
        for (Vehicle v : flyers) {
            for (PayloadSensor c : v.payload().cameras()) {
                if (!accepted.accepts(c)) {
                    continue;
                }
                Sensor optics = c.optics().orElseThrow();
                double speeds = 0;
                int able = 0;
                for (Vehicle w : flyers) {
                    if (w.payload().cameras().stream().anyMatch(x -> accepted.accepts(x) && x.optics().orElseThrow().rH() >= optics.rH() - 1e-9)) {
                        speeds += w.vOpt();
                        able++;
                    }
                }
                double rate = optics.swathWidth(rez) * speeds;
                boolean fits = together == null || StripPlanner.stripCount(together, optics.swathWidth(rez)) <= able;
                boolean better = fits && !bestFits || fits == bestFits && (rate > bestRate + 1e-9 || (Math.abs(rate - bestRate) <= 1e-9
                        && (optics.rH() < best.rH() || optics.rH() == best.rH() && optics.fovH() < best.fovH())));
                if (best == null || better) {
                    best = optics;
                    bestRate = rate;
                    bestFits = fits;
                }
            }
        }
        double width = best.swathWidth(rez);
        Sensor chosen = best;
        // a strip is flown only by a camera at least as wide: said only when some capable camera is narrower
        boolean narrower = flyers.stream().flatMap(v -> v.payload().cameras().stream())
                .anyMatch(c -> accepted.accepts(c) && c.optics().orElseThrow().rH() < chosen.rH() - 1e-9);
        return new Coverage(width, best.heightForSwath(width), narrower ? mission.withMinPixelsAcross(best.rH()) : mission);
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
        List<Strip> all = StripPlanner.strips(area, cov.width());
        return ctx.restricted().isEmpty() ? all : clip(missionId, all, ctx);
    }

    /** Pieces of a strip shorter than this are not flown, metres. */
    static final double MIN_PIECE = 1.0;
    /** How far a piece's end cut at a zone's edge is pulled back from it, metres. */
    static final double EDGE_BACK = 0.01;

    /**
     * The strips cut where they cross restricted airspace: each becomes the pieces of its centre
     * line outside, in order along it; what is cut away is said in the context's notes.
     */
    static List<Strip> clip(String missionId, List<Strip> strips, DecompositionContext ctx) {
        org.locationtech.jts.geom.Geometry no = ctx.restricted();
        org.locationtech.jts.geom.prep.PreparedGeometry prep = org.locationtech.jts.geom.prep.PreparedGeometryFactory.prepare(no);
        List<Strip> out = new java.util.ArrayList<>();
        double before = 0;
        double after = 0;
        int cut = 0;
        for (Strip s : strips) {
            before += s.length();
            org.locationtech.jts.geom.LineString line = Geometry.FACTORY.createLineString(new org.locationtech.jts.geom.Coordinate[]{
                    new org.locationtech.jts.geom.Coordinate(s.a().x(), s.a().y()), new org.locationtech.jts.geom.Coordinate(s.b().x(), s.b().y())});
            if (!prep.intersects(line)) {
                out.add(s);
                after += s.length();
                continue;
            }
            cut++;
            org.locationtech.jts.geom.Geometry free = line.difference(no);
            List<Strip> pieces = new java.util.ArrayList<>();
            for (int g = 0; g < free.getNumGeometries(); g++) {
                org.locationtech.jts.geom.Coordinate[] cs = free.getGeometryN(g).getCoordinates();
                if (cs.length < 2) {
                    continue;
                }
                org.uavta.model.Point a = org.uavta.model.Point.of(cs[0].x, cs[0].y);
                org.uavta.model.Point b = org.uavta.model.Point.of(cs[cs.length - 1].x, cs[cs.length - 1].y);
                // keep the strip's direction
                if (s.a().distanceTo(a) > s.a().distanceTo(b)) {
                    org.uavta.model.Point t = a;
                    a = b;
                    b = t;
                }
                // an end cut at a zone's edge is pulled back a centimetre, off the edge that rounding may put it beyond
                double len = a.distanceTo(b);
                if (len >= MIN_PIECE) {
                    org.uavta.model.Point a0 = a;
                    org.uavta.model.Point b0 = b;
                    double ux = (b0.x() - a0.x()) / len;
                    double uy = (b0.y() - a0.y()) / len;
                    if (a0.distanceTo(s.a()) > EDGE_BACK) {
                        a = org.uavta.model.Point.of(a0.x() + ux * EDGE_BACK, a0.y() + uy * EDGE_BACK);
                    }
                    if (b0.distanceTo(s.b()) > EDGE_BACK) {
                        b = org.uavta.model.Point.of(b0.x() - ux * EDGE_BACK, b0.y() - uy * EDGE_BACK);
                    }
                    pieces.add(new Strip(s.index(), a, b, s.width()));
                }
            }
            pieces.sort(java.util.Comparator.comparingDouble(x -> s.a().distanceTo(x.a())));
            for (Strip x : pieces) {
                out.add(x);
                after += x.length();
            }
        }
        if (cut > 0) {
            ctx.notes().accept(String.format(java.util.Locale.ROOT,
                    "%d of %d strips of mission %s cut by no-fly zones: %.0f of %.0f m of centre line left out", cut, strips.size(),
                    missionId, before - after, before));
        }
        return out;
    }
}
