package org.uavta.report;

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
import org.uavta.control.RunRecord;
import org.uavta.planning.PlanElement;
import org.uavta.scenario.FleetEntry;
import org.uavta.scenario.Scenario;

/**
 * The Gantt chart of a run (JFreeChart), like the thesis' Figures 8.4 and 8.6: one row per
 * UAV, tasks coloured by mission, moves and waits apart, each applied plan's start marked.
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
        XYBarRenderer renderer = new XYBarRenderer();
        renderer.setUseYInterval(true);
        renderer.setBarPainter(new StandardXYBarPainter());
        renderer.setShadowVisible(false);
        renderer.setDrawBarOutline(true);
        renderer.setDefaultOutlinePaint(Color.WHITE);
        renderer.setDefaultOutlineStroke(new BasicStroke(1f));
        int i = 0;
        for (String key : series.keySet()) {
            Color c = key.equals("move") ? new Color(170, 170, 170) : key.equals("wait") ? new Color(215, 215, 215) : Palette.color(i++);
            renderer.setSeriesPaint(data.indexOf(key), c);
        }
        plot.setRenderer(renderer);
        for (RunRecord.Replanning rp : r.replannings()) {
            if (!rp.applied()) {
                continue;
            }
            ValueMarker m = new ValueMarker(rp.offset().millis() / 1000.0);
            m.setPaint(new Color(0xE15759));
            m.setStroke(new BasicStroke(1.2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 1f, new float[]{4f, 4f}, 0f));
            m.setLabel("plan " + rp.generation());
            m.setLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 10));
            m.setLabelAnchor(RectangleAnchor.TOP_RIGHT);
            m.setLabelTextAnchor(TextAnchor.TOP_LEFT);
            m.setLabelOffset(new org.jfree.chart.ui.RectangleInsets(2, 2, 2, 2));
            plot.addDomainMarker(m);
        }
        chart.setBackgroundPaint(Color.WHITE);
        return chart;
    }
}
