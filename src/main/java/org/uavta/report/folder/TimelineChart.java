package org.uavta.report.folder;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.jfree.chart.ChartFactory;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.SymbolAxis;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.ValueMarker;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.StandardXYBarPainter;
import org.jfree.chart.renderer.xy.XYBarRenderer;
import org.jfree.chart.ui.RectangleAnchor;
import org.jfree.chart.ui.TextAnchor;
import org.jfree.data.xy.XYIntervalSeries;
import org.jfree.data.xy.XYIntervalSeriesCollection;
import org.uavta.record.RunRecord;
import org.uavta.planning.PlanElement;
import org.uavta.report.ExecutedPlan;
import org.uavta.report.Palette;
import org.uavta.scenario.FleetEntry;
import org.uavta.scenario.Scenario;

/**
 * The Gantt chart of a run (JFreeChart), like the thesis' Figures 8.4 and 8.6: one row per
 * UAV, tasks coloured by mission, moves and waits apart, each applied plan's start marked, and
 * on each UAV's row what happened to it: lost, link lost and back, sent home, landed, rejoined,
 * its tracking handed over.
 */
public final class TimelineChart {

    private TimelineChart() {
    }

    /** The chart. */
    public static JFreeChart of(Scenario s, RunRecord r) {
        List<FleetEntry> fleet = s.fleet();
        Map<String, Integer> row = new LinkedHashMap<>();
        String[] names = new String[fleet.size()];
        for (int i = 0; i < fleet.size(); i++) {
            row.put(fleet.get(i).id(), i);
            names[i] = fleet.get(i).id();
        }
        Map<String, XYIntervalSeries> series = new LinkedHashMap<>();
        series.put("move", new XYIntervalSeries("move"));
        series.put("wait", new XYIntervalSeries("wait"));
        for (ExecutedPlan.Piece p : ExecutedPlan.of(r)) {
            Integer y = row.get(p.vehicleId());
            if (y == null || p.endS() <= p.startS()) {
                continue;
            }
            String key;
            if (p.element() instanceof PlanElement.TaskStep t) {
                key = r.tasks().containsKey(t.taskId()) ? r.tasks().get(t.taskId()).missionId() : "task";
            } else {
                key = p.element() instanceof PlanElement.Move ? "move" : "wait";
            }
            double half = key.equals("wait") ? 0.12 : key.equals("move") ? 0.22 : 0.38;
            series.computeIfAbsent(key, XYIntervalSeries::new).add((p.startS() + p.endS()) / 2, p.startS(), p.endS(), y, y - half, y + half);
        }
        XYIntervalSeriesCollection data = new XYIntervalSeriesCollection();
        series.values().forEach(data::addSeries);
        JFreeChart chart = ChartFactory.createXYBarChart(s.name() + ": timeline (absolute time)", "time [s]", false, "UAV", data,
                PlotOrientation.VERTICAL, true, false, false);
        XYPlot plot = chart.getXYPlot();
        plot.setBackgroundPaint(Color.WHITE);
        plot.setDomainGridlinePaint(new Color(220, 220, 220));
        plot.setRangeGridlinePaint(new Color(220, 220, 220));
        SymbolAxis uavs = new SymbolAxis("UAV", names);
        uavs.setGridBandsVisible(false);
        plot.setRangeAxis(uavs);
        NumberAxis time = new NumberAxis("time [s]");
        time.setAutoRangeIncludesZero(false);
        plot.setDomainAxis(time);
        plot.setRenderer(bars(series.keySet(), data));
        r.replannings().stream().filter(RunRecord.Replanning::applied).forEach(rp -> plot.addDomainMarker(planMarker(rp)));
        // the time axis shows the marks too (a fault after the last task)
        List<Mark> marks = marks(r, row);
        org.jfree.data.Range bars = org.jfree.data.general.DatasetUtils.findDomainBounds(data);
        double lo = bars == null ? Double.NaN : bars.getLowerBound();
        double hi = bars == null ? Double.NaN : bars.getUpperBound();
        for (Mark m : marks) {
            lo = Double.isNaN(lo) ? m.atS() : Math.min(lo, m.atS());
            hi = Double.isNaN(hi) ? m.atS() : Math.max(hi, m.atS());
        }
        if (!Double.isNaN(lo) && hi > lo) {
            double pad = (hi - lo) * 0.04;
            time.setRange(lo - pad, hi + pad * 3);
        }
        fleetMarks(marks, Double.isNaN(lo) ? 1 : Math.max(1, hi - lo)).forEach(plot::addAnnotation);
        chart.setBackgroundPaint(Color.WHITE);
        return chart;
    }

    /** The bars: moves grey, waits light grey, each mission's tasks in a colour of its own. */
    private static XYBarRenderer bars(java.util.Set<String> keys, XYIntervalSeriesCollection data) {
        XYBarRenderer renderer = new XYBarRenderer();
        renderer.setUseYInterval(true);
        renderer.setBarPainter(new StandardXYBarPainter());
        renderer.setShadowVisible(false);
        renderer.setDrawBarOutline(true);
        renderer.setDefaultOutlinePaint(Color.WHITE);
        renderer.setDefaultOutlineStroke(new BasicStroke(1f));
        int i = 0;
        for (String key : keys) {
            Color c = key.equals("move") ? new Color(170, 170, 170) : key.equals("wait") ? new Color(215, 215, 215) : Palette.color(i++);
            renderer.setSeriesPaint(data.indexOf(key), c);
        }
        return renderer;
    }

    /** A dashed line where an applied plan starts, labelled with its generation. */
    private static ValueMarker planMarker(RunRecord.Replanning rp) {
        ValueMarker m = new ValueMarker(rp.offset().millis() / 1000.0);
        m.setPaint(new Color(0xE15759));
        m.setStroke(new BasicStroke(1.2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 1f, new float[]{4f, 4f}, 0f));
        m.setLabel("plan " + rp.generation());
        m.setLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 10));
        m.setLabelAnchor(RectangleAnchor.TOP_RIGHT);
        m.setLabelTextAnchor(TextAnchor.TOP_LEFT);
        m.setLabelOffset(new org.jfree.chart.ui.RectangleInsets(2, 2, 2, 2));
        return m;
    }

    /** A mark on a UAV's row: when, and what. */
    record Mark(double atS, int row, String label, Color colour) {
    }

    /** What happened to the vehicles, as marks on their rows, in time order. */
    static List<Mark> marks(RunRecord r, Map<String, Integer> row) {
        List<Mark> out = new java.util.ArrayList<>();
        for (org.uavta.record.RunEvent e : r.events()) {
            double t = e.at().millis() / 1000.0;
            if (e instanceof org.uavta.record.RunEvent.VehicleLost l && row.containsKey(l.vehicleId())) {
                boolean link = l.why().startsWith("link");
                out.add(new Mark(t, row.get(l.vehicleId()), link ? "link lost" : "lost", link ? new Color(0xF28E2B) : new Color(0xE15759)));
            } else if (e instanceof org.uavta.record.RunEvent.LinkRestored l && row.containsKey(l.vehicleId())) {
                out.add(new Mark(t, row.get(l.vehicleId()), "link back", new Color(0x59A14F)));
            } else if (e instanceof org.uavta.record.RunEvent.VehicleSentHome h && row.containsKey(h.vehicleId())) {
                out.add(new Mark(t, row.get(h.vehicleId()), "sent home", new Color(0x4E79A7)));
            } else if (e instanceof org.uavta.record.RunEvent.VehicleLanded l && row.containsKey(l.vehicleId())) {
                out.add(new Mark(t, row.get(l.vehicleId()), "landed", new Color(0x4E79A7)));
            } else if (e instanceof org.uavta.record.RunEvent.VehicleRejoined j && row.containsKey(j.vehicleId())) {
                out.add(new Mark(t, row.get(j.vehicleId()), "rejoined", new Color(0x59A14F)));
            } else if (e instanceof org.uavta.record.RunEvent.TrackingHandedOver h && row.containsKey(h.fromVehicle())) {
                out.add(new Mark(t, row.get(h.fromVehicle()), h.missionId() + " handed over (" + h.newTaskId() + ")", new Color(0xB07AA1)));
            }
        }
        return out;
    }

    /**
     * The marks as pointers from above their row to their moment: marks of a row at the same time
     * share one label; a mark close to the one before on its row points from below the row, the
     * next from higher up, so that labels do not cover each other.
     */
    private static List<org.jfree.chart.annotations.XYAnnotation> fleetMarks(List<Mark> marks, double spanS) {
        List<Mark> merged = new java.util.ArrayList<>();
        for (Mark m : marks) {
            Mark last = merged.isEmpty() ? null : merged.get(merged.size() - 1);
            if (last != null && last.row() == m.row() && Math.abs(last.atS() - m.atS()) < 0.05) {
                // a loss comes first, in its colour
                boolean lossFirst = m.label().endsWith("lost") && !last.label().endsWith("lost");
                merged.set(merged.size() - 1, lossFirst ? new Mark(m.atS(), m.row(), m.label() + ", " + last.label(), m.colour())
                        : new Mark(last.atS(), last.row(), last.label() + ", " + m.label(), last.colour()));
            } else {
                merged.add(m);
            }
        }
        Map<Integer, double[]> lastOnRow = new java.util.HashMap<>();
        List<org.jfree.chart.annotations.XYAnnotation> out = new java.util.ArrayList<>();
        for (Mark m : merged) {
            double[] last = lastOnRow.get(m.row());
            int level = last != null && m.atS() - last[0] < spanS / 8 ? (int) last[1] + 1 : 0;
            lastOnRow.put(m.row(), new double[]{m.atS(), level % 3});
            // level 0 from above the row, 1 from below it, 2 from further above
            boolean below = level % 3 == 1;
            var a = new org.jfree.chart.annotations.XYPointerAnnotation(m.label(), m.atS(), m.row(), below ? Math.PI / 3 : -Math.PI / 3);
            a.setPaint(m.colour());
            a.setArrowPaint(m.colour());
            a.setArrowStroke(new BasicStroke(1.5f));
            a.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 10));
            a.setTipRadius(2);
            a.setBaseRadius(level % 3 == 2 ? 40 : 26);
            a.setLabelOffset(3);
            a.setTextAnchor(below ? TextAnchor.TOP_LEFT : TextAnchor.BOTTOM_LEFT);
            out.add(a);
        }
        return out;
    }
}
