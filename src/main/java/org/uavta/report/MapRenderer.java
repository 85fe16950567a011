package org.uavta.report;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.uavta.record.RunRecord;
import org.uavta.model.Area;
import org.uavta.model.MappingMission;
import org.uavta.model.MeasurementMission;
import org.uavta.model.Mission;
import org.uavta.model.PatrolMission;
import org.uavta.model.Point;
import org.uavta.model.SearchMission;
import org.uavta.model.TrackingMission;
import org.uavta.planning.PlanElement;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.TaskKind;
import org.uavta.scenario.FleetEntry;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioEvent;

/**
 * Draws the map of a run, like the thesis' plan figures: the world, mission areas and their
 * strips or points, patrol routes, targets, and each UAV's planned path (dashed) and flown
 * trajectory (solid) in its own colour, with a legend.
 */
public final class MapRenderer {

    private final Scenario scenario;
    private final RunRecord record;
    private final double x0;
    private final double y0;
    private final double x1;
    private final double y1;

    /** A renderer of this run; the view is the world, widened to hold every path. */
    public MapRenderer(Scenario s, RunRecord r) {
        this.scenario = s;
        this.record = r;
        double ax = s.world().xMin();
        double bx = s.world().xMax();
        double ay = s.world().yMin();
        double by = s.world().yMax();
        for (List<RunRecord.Sample> tr : r.trajectories().values()) {
            for (RunRecord.Sample p : tr) {
                ax = Math.min(ax, p.point().x());
                bx = Math.max(bx, p.point().x());
                ay = Math.min(ay, p.point().y());
                by = Math.max(by, p.point().y());
            }
        }
        double m = 0.03 * Math.max(bx - ax, by - ay);
        x0 = ax - m;
        x1 = bx + m;
        y0 = ay - m;
        y1 = by + m;
    }

    /** Trajectory samples further apart than this are not joined (the vehicle was gone between), ms. */
    static final long GAP_MS = 5_000;

    /**
     * No-fly zones hatched in red with their id and active interval, the clearance paths keep
     * from them as a dashed outline.
     */
    private void drawZones(Graphics2D g, int width) {
        List<org.uavta.model.NoFlyZone> zs = scenario.zones();
        if (zs.isEmpty()) {
            return;
        }
        Color red = new Color(200, 30, 30);
        double clearance = scenario.constants().clearanceFor(scenario.fleet().stream().map(FleetEntry::vehicle).toList());
        for (org.uavta.model.NoFlyZone z : zs) {
            Path2D shape = outline(z.ring(), width);
            java.awt.Shape clip = g.getClip();
            g.clip(shape);
            g.setColor(new Color(200, 30, 30, 90));
            g.setStroke(new BasicStroke(1f));
            java.awt.Rectangle b = shape.getBounds();
            for (int d = -b.height; d < b.width; d += 8) {
                g.draw(new Line2D.Double(b.x + d, b.y + b.height, b.x + d + b.height, b.y));
            }
            g.setClip(clip);
            g.setColor(red);
            g.setStroke(new BasicStroke(1.8f));
            g.draw(shape);
            org.locationtech.jts.geom.Geometry grown = org.uavta.model.NoFlyZone.grow(z.polygon(), clearance);
            if (clearance > 0 && grown instanceof org.locationtech.jts.geom.Polygon gp) {
                List<Point> ring = java.util.Arrays.stream(gp.getExteriorRing().getCoordinates()).map(c -> Point.of(c.x, c.y)).toList();
                g.setColor(Palette.light(red, 150));
                g.setStroke(new BasicStroke(1f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 1f, new float[]{4f, 4f}, 0f));
                g.draw(outline(ring, width));
            }
            Point c = z.ring().get(0);
            g.setColor(red);
            String when = z.from().millis() > 0 || z.until().isPresent()
                    ? String.format(Locale.ROOT, " %.0f-%s s", z.from().millis() / 1000.0,
                    z.until().map(u -> String.format(Locale.ROOT, "%.0f", u.millis() / 1000.0)).orElse(""))
                    : "";
            g.drawString("no-fly " + z.id() + when, (float) sx(c.x(), width) + 3, (float) sy(c.y(), width) - 3);
        }
    }

    /** Where a vehicle was at {@code t}: its last trajectory sample up to then, if any. */
    private java.util.Optional<Point> where(String vehicle, org.uavta.model.AbsoluteTime t) {
        Point at = null;
        for (RunRecord.Sample s : record.trajectories().getOrDefault(vehicle, List.of())) {
            if (s.at().isAfter(t)) {
                break;
            }
            at = s.point();
        }
        return java.util.Optional.ofNullable(at);
    }

    /** Losses (a cross), returns home (a square at home) and rejoins (a ring), in the vehicle's colour, labelled. */
    private void drawFleetEvents(Graphics2D g, int width) {
        List<FleetEntry> fleet = scenario.fleet();
        for (org.uavta.record.RunEvent e : record.events()) {
            String v;
            Point p;
            String label;
            int shape;
            if (e instanceof org.uavta.record.RunEvent.VehicleLost l) {
                v = l.vehicleId();
                p = where(v, l.at()).orElse(null);
                label = l.why().startsWith("link") ? "link lost" : "lost";
                shape = 0;
            } else if (e instanceof org.uavta.record.RunEvent.VehicleLanded l) {
                v = l.vehicleId();
                p = l.where();
                label = "landed";
                shape = 1;
            } else if (e instanceof org.uavta.record.RunEvent.VehicleRejoined j) {
                v = j.vehicleId();
                p = j.where();
                label = "rejoined";
                shape = 2;
            } else {
                continue;
            }
            if (p == null) {
                continue;
            }
            int idx = 0;
            for (int k = 0; k < fleet.size(); k++) {
                if (fleet.get(k).id().equals(v)) {
                    idx = k;
                }
            }
            double x = sx(p.x(), width);
            double y = sy(p.y(), width);
            g.setColor(Palette.color(idx));
            g.setStroke(new BasicStroke(2.2f));
            if (shape == 0) {
                g.draw(new Line2D.Double(x - 6, y - 6, x + 6, y + 6));
                g.draw(new Line2D.Double(x - 6, y + 6, x + 6, y - 6));
            } else if (shape == 1) {
                g.draw(new Rectangle2D.Double(x - 5, y - 5, 10, 10));
            } else {
                g.draw(new java.awt.geom.Ellipse2D.Double(x - 6, y - 6, 12, 12));
            }
            g.drawString(String.format(Locale.ROOT, "%s %s %.0f s", v, label, e.at().millis() / 1000.0), (float) x + 8, (float) y + 4);
        }
    }

    private Path2D outline(List<Point> ring, int width) {
        Path2D p = new Path2D.Double();
        p.moveTo(sx(ring.get(0).x(), width), sy(ring.get(0).y(), width));
        for (Point q : ring.subList(1, ring.size())) {
            p.lineTo(sx(q.x(), width), sy(q.y(), width));
        }
        p.closePath();
        return p;
    }

    /** Height in pixels for a drawing {@code width} pixels wide (legend strip included). */
    public int height(int width) {
        return (int) Math.round(width * (y1 - y0) / (x1 - x0)) + 64;
    }

    private double sx(double x, int w) {
        return (x - x0) / (x1 - x0) * w;
    }

    private double sy(double y, int w) {
        return 44 + (y1 - y) / (x1 - x0) * w;
    }

    /** Draws the map onto {@code g}, {@code width} pixels wide and {@link #height} high. */
    public void draw(Graphics2D g, int width) {
        int h = height(width);
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(Color.WHITE);
        g.fill(new Rectangle2D.Double(0, 0, width, h));
        Font base = new Font(Font.SANS_SERIF, Font.PLAIN, Math.max(11, width / 90));
        g.setFont(base.deriveFont(Font.BOLD, base.getSize2D() * 1.3f));
        g.setColor(Color.DARK_GRAY);
        g.drawString(String.format(Locale.ROOT, "%s: run of %.0f s", scenario.name(), record.end().millis() / 1000.0), 10, 22);
        g.setFont(base);
        g.drawString(scenario.description(), 10, 38);
        grid(g, width);
        Map<String, Mission> missions = new LinkedHashMap<>();
        for (ScenarioEvent e : scenario.events()) {
            if (e instanceof ScenarioEvent.AddMission a) {
                missions.put(a.mission().id(), a.mission());
            }
        }
        drawZones(g, width);
        for (Mission m : missions.values()) {
            drawMission(g, width, m);
        }
        drawTasks(g, width);
        List<FleetEntry> fleet = scenario.fleet();
        List<ExecutedPlan.Piece> pieces = ExecutedPlan.of(record);
        for (int i = 0; i < fleet.size(); i++) {
            String id = fleet.get(i).id();
            Color c = Palette.color(i);
            g.setColor(Palette.light(c, 200));
            g.setStroke(new BasicStroke(2f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND, 1f, new float[]{8f, 6f}, 0f));
            List<ExecutedPlan.Piece> mine = pieces.stream().filter(p -> p.vehicleId().equals(id)).toList();
            for (int k = 0; k < mine.size(); k++) {
                ExecutedPlan.Piece p = mine.get(k);
                if (p.element() instanceof PlanElement.Wait) {
                    continue;
                }
                List<Point> line = ExecutedPlan.line(record, mine, k);
                Path2D path = new Path2D.Double();
                path.moveTo(sx(line.get(0).x(), width), sy(line.get(0).y(), width));
                for (Point q : line.subList(1, line.size())) {
                    path.lineTo(sx(q.x(), width), sy(q.y(), width));
                }
                g.draw(path);
            }
            List<RunRecord.Sample> tr = record.trajectories().getOrDefault(id, List.of());
            if (!tr.isEmpty()) {
                Path2D path = new Path2D.Double();
                path.moveTo(sx(tr.get(0).point().x(), width), sy(tr.get(0).point().y(), width));
                for (int k = 1; k < tr.size(); k++) {
                    RunRecord.Sample s = tr.get(k);
                    // a gap in the samples (the vehicle was lost or had landed): no line across it
                    boolean gap = s.at().millis() - tr.get(k - 1).at().millis() > GAP_MS;
                    if (gap) {
                        path.moveTo(sx(s.point().x(), width), sy(s.point().y(), width));
                    } else {
                        path.lineTo(sx(s.point().x(), width), sy(s.point().y(), width));
                    }
                }
                g.setColor(c);
                g.setStroke(new BasicStroke(1.6f));
                g.draw(path);
            }
            Point start = fleet.get(i).vehicle().position();
            double px = sx(start.x(), width);
            double py = sy(start.y(), width);
            Path2D tri = new Path2D.Double();
            tri.moveTo(px, py - 8);
            tri.lineTo(px - 7, py + 6);
            tri.lineTo(px + 7, py + 6);
            tri.closePath();
            g.setColor(c);
            g.fill(tri);
            g.setColor(Color.BLACK);
            g.drawString(id, (float) px + 9, (float) py + 4);
        }
        drawFleetEvents(g, width);
        legend(g, width, h, fleet);
    }

    private void grid(Graphics2D g, int w) {
        g.setStroke(new BasicStroke(0.5f));
        g.setColor(new Color(235, 235, 235));
        for (double x = Math.ceil(x0 / 200) * 200; x <= x1; x += 200) {
            g.draw(new Line2D.Double(sx(x, w), sy(y0, w), sx(x, w), sy(y1, w)));
        }
        for (double y = Math.ceil(y0 / 200) * 200; y <= y1; y += 200) {
            g.draw(new Line2D.Double(sx(x0, w), sy(y, w), sx(x1, w), sy(y, w)));
        }
        g.setColor(Color.GRAY);
        g.setStroke(new BasicStroke(1.2f));
        g.draw(new Rectangle2D.Double(sx(scenario.world().xMin(), w), sy(scenario.world().yMax(), w),
                sx(scenario.world().xMax(), w) - sx(scenario.world().xMin(), w),
                sy(scenario.world().yMin(), w) - sy(scenario.world().yMax(), w)));
        g.setColor(Color.GRAY);
        g.drawString(String.format(Locale.ROOT, "world %.0f x %.0f m, grid 200 m", scenario.world().xMax() - scenario.world().xMin(),
                scenario.world().yMax() - scenario.world().yMin()), (float) sx(scenario.world().xMin(), w) + 4,
                (float) sy(scenario.world().yMin(), w) - 4);
    }

    private static Color missionColor(Mission m) {
        if (m instanceof MappingMission) {
            return new Color(0x4E79A7);
        }
        if (m instanceof SearchMission) {
            return new Color(0xF28E2B);
        }
        if (m instanceof MeasurementMission) {
            return new Color(0x59A14F);
        }
        if (m instanceof TrackingMission) {
            return new Color(0xE15759);
        }
        return new Color(0x7F7F7F);
    }

    private void drawMission(Graphics2D g, int w, Mission m) {
        Color c = missionColor(m);
        Area area = m.coveredArea().orElse(null);
        if (area != null) {
            Path2D poly = new Path2D.Double();
            List<Point> v = area.vertices();
            poly.moveTo(sx(v.get(0).x(), w), sy(v.get(0).y(), w));
            for (Point p : v.subList(1, v.size())) {
                poly.lineTo(sx(p.x(), w), sy(p.y(), w));
            }
            poly.closePath();
            g.setColor(Palette.light(c, 40));
            g.fill(poly);
            g.setColor(c);
            g.setStroke(new BasicStroke(1.5f));
            g.draw(poly);
            g.drawString(m.id() + " " + m.kind(), (float) sx(area.minX(), w) + 4, (float) sy(area.maxY(), w) + 14);
        } else if (m instanceof PatrolMission p) {
            g.setColor(c);
            g.setStroke(new BasicStroke(3f));
            Path2D route = new Path2D.Double();
            route.moveTo(sx(p.route().get(0).x(), w), sy(p.route().get(0).y(), w));
            for (Point q : p.route().subList(1, p.route().size())) {
                route.lineTo(sx(q.x(), w), sy(q.y(), w));
            }
            g.setColor(Palette.light(c, 110));
            g.draw(route);
            g.setColor(c);
            g.drawString(m.id() + " patrol, " + (int) p.period() + " s", (float) sx(p.route().get(0).x(), w) + 6,
                    (float) sy(p.route().get(0).y(), w) - 8);
        } else if (m instanceof TrackingMission t) {
            double px = sx(t.target().x(), w);
            double py = sy(t.target().y(), w);
            g.setColor(c);
            g.setStroke(new BasicStroke(2.5f));
            g.draw(new Line2D.Double(px - 8, py - 8, px + 8, py + 8));
            g.draw(new Line2D.Double(px - 8, py + 8, px + 8, py - 8));
            g.drawString(m.id() + " target", (float) px + 10, (float) py - 8);
        }
    }

    private void drawTasks(Graphics2D g, int w) {
        Map<String, ProblemTask> tasks = new LinkedHashMap<>();
        for (RunRecord.Replanning rp : record.replannings()) {
            rp.problem().tasks().forEach(t -> tasks.putIfAbsent(t.id(), t));
        }
        g.setStroke(new BasicStroke(1f));
        for (ProblemTask t : tasks.values()) {
            g.setColor(new Color(90, 90, 90));
            if (t.kind() == TaskKind.FLIGHT) {
                double ax = sx(t.a().x(), w);
                double ay = sy(t.a().y(), w);
                double bx = sx(t.b().x(), w);
                double by = sy(t.b().y(), w);
                g.draw(new Line2D.Double(ax, ay, bx, by));
                g.fill(new Rectangle2D.Double(ax - 2, ay - 2, 4, 4));
                g.fill(new Rectangle2D.Double(bx - 2, by - 2, 4, 4));
            } else if (t.kind() == TaskKind.VISIT) {
                double px = sx(t.a().x(), w);
                double py = sy(t.a().y(), w);
                g.draw(new Rectangle2D.Double(px - 4, py - 4, 8, 8));
            }
        }
    }

    private void legend(Graphics2D g, int w, int h, List<FleetEntry> fleet) {
        float y = h - 14;
        float x = 10;
        g.setStroke(new BasicStroke(2f));
        for (int i = 0; i < fleet.size(); i++) {
            Color c = Palette.color(i);
            g.setColor(c);
            g.draw(new Line2D.Double(x, y - 4, x + 22, y - 4));
            g.setColor(Color.BLACK);
            String label = fleet.get(i).id() + " (" + fleet.get(i).type() + ")";
            g.drawString(label, x + 26, y);
            x += 36 + g.getFontMetrics().stringWidth(label);
        }
        g.setColor(Color.DARK_GRAY);
        g.drawString("solid: flown, dashed: planned; grey lines and squares: tasks", x + 10, y);
    }

}
