package org.uavta.report.folder;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import javax.imageio.ImageIO;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.databind.JsonSerializer;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.SerializerProvider;
import com.fasterxml.jackson.databind.module.SimpleModule;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.svg.SVGGraphics2D;
import org.uavta.record.RunEvent;
import org.uavta.record.RunRecord;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Area;
import org.uavta.model.Mission;
import org.uavta.model.PatrolMission;
import org.uavta.model.Point;
import org.uavta.model.TrackingMission;
import org.uavta.planning.PlanElement;
import org.uavta.planning.PlanJson;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.TaskKind;
import org.uavta.report.AutopilotMission;
import org.uavta.report.Drift;
import org.uavta.report.ExecutedPlan;
import org.uavta.report.GeoJson;
import org.uavta.report.KmlWriter;
import org.uavta.report.MapRenderer;
import org.uavta.report.Palette;
import org.uavta.report.RunSummary;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioEvent;

/**
 * Writes the reports of a run into a folder: {@code map.svg}, {@code map.png},
 * {@code timeline.svg}, {@code timeline.png}, {@code plan-K.json} for each replanning,
 * {@code events.jsonl}, {@code summary.json}, {@code plan.geojson}, {@code plan.kml} and {@code report.html}.
 * plan.geojson is RFC 7946: WGS84 longitude/latitude ({@link GeoJson}).
 */
public final class ReportWriter {

    /** SVG files start with an XML declaration and no DOCTYPE, so that no parser goes to the network for a DTD. */
    private static final String XML_HEADER = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

    /** Width of the PNG and SVG pictures, pixels. */
    public static final int WIDTH = 1400;

    private static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT)
            .registerModule(new SimpleModule().addSerializer(AbsoluteTime.class, new JsonSerializer<>() {
                @Override
                public void serialize(AbsoluteTime t, JsonGenerator g, SerializerProvider p) throws IOException {
                    g.writeNumber(t.millis());
                }
            }));

    private ReportWriter() {
    }

    /** Writes every report; returns the files written. */
    public static List<Path> write(Path dir, Scenario s, RunRecord r, RunSummary summary) throws IOException {
        Files.createDirectories(dir);
        List<Path> out = new ArrayList<>();
        MapRenderer map = new MapRenderer(s, r);
        int h = map.height(WIDTH);
        SVGGraphics2D svg = new SVGGraphics2D(WIDTH, h);
        map.draw(svg, WIDTH);
        out.add(writeString(dir.resolve("map.svg"), XML_HEADER + svg.getSVGElement()));
        BufferedImage img = new BufferedImage(WIDTH, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        map.draw(g, WIDTH);
        g.dispose();
        Path png = dir.resolve("map.png");
        ImageIO.write(img, "png", png.toFile());
        out.add(png);
        JFreeChart chart = TimelineChart.of(s, r);
        int th = 160 + 60 * s.fleet().size();
        SVGGraphics2D tsvg = new SVGGraphics2D(WIDTH, th);
        chart.draw(tsvg, new java.awt.Rectangle(0, 0, WIDTH, th));
        out.add(writeString(dir.resolve("timeline.svg"), XML_HEADER + tsvg.getSVGElement()));
        Path tpng = dir.resolve("timeline.png");
        ChartUtils.saveChartAsPNG(tpng.toFile(), chart, WIDTH, th);
        out.add(tpng);
        for (RunRecord.Replanning rp : r.replannings()) {
            if (rp.plan().isPresent()) {
                out.add(writeString(dir.resolve("plan-" + rp.generation() + ".json"), PlanJson.write(rp.plan().get())));
            }
        }
        Path events = dir.resolve("events.jsonl");
        try (Writer w = Files.newBufferedWriter(events, StandardCharsets.UTF_8)) {
            ObjectMapper compact = JSON.copy().disable(SerializationFeature.INDENT_OUTPUT);
            for (RunEvent e : r.events()) {
                w.write(compact.writeValueAsString(org.uavta.record.RunEventJson.toTree(e)));
                w.write('\n');
            }
        }
        out.add(events);
        out.add(writeString(dir.resolve("summary.json"), JSON.writeValueAsString(summaryTree(summary))));
        out.add(writeString(dir.resolve("plan.geojson"), JSON.writeValueAsString(geoJson(s, r))));
        out.add(writeString(dir.resolve("plan.kml"), KmlWriter.kml(s, r, ExecutedPlan.paths(r))));
        out.add(writeString(dir.resolve("report.html"), html(s, summary)));
        out.addAll(writeMissions(dir.resolve(MISSIONS), s, r));
        return out;
    }

    /** The folder of the autopilot missions, in the run's folder. */
    static final String MISSIONS = "missions";

    /** Names of the files in {@link #MISSIONS}. */
    private static final java.util.regex.Pattern MISSION_FILE = java.util.regex.Pattern.compile("plan-\\d+-[A-Za-z0-9_.-]+\\.(plan|waypoints)");

    /**
     * Each applied plan's way-points of each vehicle as an autopilot mission ({@link AutopilotMission}):
     * {@code plan-K-VEHICLE.plan} (QGroundControl) and {@code plan-K-VEHICLE.waypoints} (QGC WPL 110).
     */
    public static List<Path> writeMissions(Path dir, Scenario s, RunRecord r) throws IOException {
        return AutopilotMission.writeAll(dir, s, r.flightPlans());
    }

    /** Names of the files {@link #write} writes. */
    private static final java.util.regex.Pattern REPORT_FILE = java.util.regex.Pattern.compile(
            "map\\.(svg|png)|timeline\\.(svg|png)|plan-\\d+\\.json|events\\.jsonl|summary\\.json|plan\\.geojson|plan\\.kml|report\\.html");

    /**
     * Makes {@code dir} ready for a run's reports: it is created if missing, and the reports of
     * an earlier run in it are removed, so that a folder never mixes two runs.
     *
     * @return how many files of an earlier run were removed
     * @throws IOException if the folder holds anything that is not a run's report (nothing is removed then)
     */
    public static int prepare(Path dir) throws IOException {
        if (!Files.exists(dir)) {
            Files.createDirectories(dir);
            return 0;
        }
        if (!Files.isDirectory(dir)) {
            throw new IOException("it is not a folder");
        }
        List<Path> ours = new ArrayList<>();
        collect(dir, REPORT_FILE, "", ours);
        int files = (int) ours.stream().filter(p -> !Files.isDirectory(p, java.nio.file.LinkOption.NOFOLLOW_LINKS)).count();
        for (Path p : ours) {
            Files.delete(p);
        }
        return files;
    }

    /** Adds the files of {@code dir} to {@code ours} (the missions' folder's, then the folder); refused if one is not a report's. */
    private static void collect(Path dir, java.util.regex.Pattern names, String prefix, List<Path> ours) throws IOException {
        try (java.util.stream.Stream<Path> entries = Files.list(dir)) {
            for (Path p : (Iterable<Path>) entries.sorted()::iterator) {
                String name = p.getFileName().toString();
                if (prefix.isEmpty() && name.equals(MISSIONS) && Files.isDirectory(p, java.nio.file.LinkOption.NOFOLLOW_LINKS)) {
                    collect(p, MISSION_FILE, MISSIONS + "/", ours);
                } else if (!Files.isRegularFile(p, java.nio.file.LinkOption.NOFOLLOW_LINKS) || !names.matcher(name).matches()) {
                    throw new IOException("it holds " + prefix + name + ", which is not a report of a run: give an empty or a new folder");
                }
                ours.add(p);
            }
        }
    }

    private static Path writeString(Path p, String text) throws IOException {
        Files.writeString(p, text, StandardCharsets.UTF_8);
        return p;
    }

    /** The summary as JSON (NaN costs as null). */
    static ObjectNode summaryTree(RunSummary s) {
        ObjectNode root = JSON.createObjectNode();
        root.put("scenario", s.scenario());
        root.put("endMs", s.endMs());
        root.put("allOk", s.allOk());
        ArrayNode ms = root.putArray("missions");
        for (RunSummary.MissionLine m : s.missions()) {
            ObjectNode n = ms.addObject();
            n.put("id", m.id()).put("kind", m.kind()).put("tasks", m.tasks()).put("done", m.done()).put("late", m.late())
                    .put("missed", m.missed()).put("leftOut", m.leftOut()).put("dropped", m.dropped()).put("ok", m.ok())
                    .put("requires", m.requires());
            if (m.completedMs().isPresent()) {
                n.put("completedMs", m.completedMs().get());
            } else {
                n.putNull("completedMs");
            }
            if (m.endedMs().isPresent()) {
                n.put("endedMs", m.endedMs().get());
            } else {
                n.putNull("endedMs");
            }
            n.put("note", m.note());
        }
        ArrayNode ts = root.putArray("tasks");
        for (RunSummary.TaskLine t : s.tasks()) {
            ts.addObject().put("id", t.id()).put("mission", t.missionId()).put("outcome", t.outcome().name()).put("atMs", t.atMs())
                    .put("vehicle", t.vehicle()).put("reason", t.reason());
        }
        ArrayNode vs = root.putArray("vehicles");
        for (RunSummary.VehicleLine v : s.vehicles()) {
            vs.addObject().put("id", v.id()).put("type", v.type()).put("tasks", v.tasks()).put("distanceM", round(v.distanceM()))
                    .put("busyS", round(v.busyS())).put("payload", v.payload());
        }
        ArrayNode ds = root.putArray("drift");
        for (Drift d : s.drift()) {
            ObjectNode n = ds.addObject().put("type", d.type()).put("completions", d.completions());
            putCost(n, "medianS", d.medianS());
            putCost(n, "p90S", d.p90S());
            putCost(n, "maxS", d.maxS());
        }
        ArrayNode rs = root.putArray("replannings");
        for (RunSummary.ReplanningLine l : s.replannings()) {
            ObjectNode n = rs.addObject();
            n.put("generation", l.generation()).put("atMs", l.atMs()).put("offsetMs", l.offsetMs()).put("reason", l.reason())
                    .put("backend", l.backend()).put("variant", l.variant());
            putCost(n, "costInterrupting", l.costInterrupting());
            putCost(n, "costNonInterrupting", l.costNonInterrupting());
            n.put("planningMs", l.planningMs()).put("applied", l.applied()).put("superseded", l.superseded())
                    .put("unassigned", l.unassigned());
            n.putObject("churn").put("common", l.churn().common()).put("moved", l.churn().moved()).put("shifted", l.churn().shifted());
        }
        ArrayNode ws = root.putArray("winds");
        s.winds().forEach(w -> ws.addObject().put("atMs", w.atMs()).put("speed", w.speed()).put("from", w.fromDeg()).put("gust", w.gust()));
        return root;
    }

    private static void putCost(ObjectNode n, String k, double v) {
        if (Double.isNaN(v)) {
            n.putNull(k);
        } else {
            n.put(k, round(v));
        }
    }

    private static double round(double v) {
        return Math.rint(v * 1000) / 1000;
    }

    /** plan.geojson: the missions' areas, routes and targets, the zones, every task planned, the planned paths and the tracks flown. */
    private static GeoJson.FeatureCollection geoJson(Scenario s, RunRecord r) {
        org.uavta.scenario.GeoFrame frame = s.frame();
        List<GeoJson.Feature> fs = new ArrayList<>();
        for (ScenarioEvent e : s.events()) {
            if (e instanceof ScenarioEvent.AddMission a) {
                Mission m = a.mission();
                Area area = m.coveredArea().orElse(null);
                if (area != null) {
                    fs.add(new GeoJson.Feature(GeoJson.polygon(frame, area.vertices()),
                            props("mission", m.id(), "kind", m.kind(), "role", "area")));
                } else if (m instanceof PatrolMission p) {
                    fs.add(new GeoJson.Feature(GeoJson.line(frame, p.route()),
                            props("mission", m.id(), "kind", m.kind(), "role", "route")));
                } else if (m instanceof TrackingMission t) {
                    fs.add(new GeoJson.Feature(GeoJson.point(frame, t.target()),
                            props("mission", m.id(), "kind", m.kind(), "role", "target")));
                }
            }
        }
        for (org.uavta.model.NoFlyZone z : s.zones()) {
            Map<String, Object> props = new LinkedHashMap<>();
            props.put("zone", z.id());
            props.put("role", "no-fly zone");
            props.put("from", z.from().millis() / 1000.0);
            z.until().ifPresent(u -> props.put("until", u.millis() / 1000.0));
            fs.add(new GeoJson.Feature(GeoJson.polygon(frame, z.ring()), props));
        }
        Map<String, ProblemTask> tasks = new LinkedHashMap<>();
        r.replannings().forEach(rp -> rp.problem().tasks().forEach(t -> tasks.putIfAbsent(t.id(), t)));
        for (ProblemTask t : tasks.values()) {
            Map<String, Object> props = props("task", t.id(), "mission", t.missionId(), "kind", t.kind().name().toLowerCase(Locale.ROOT),
                    "role", "task");
            fs.add(new GeoJson.Feature(t.kind() == TaskKind.FLIGHT ? GeoJson.line(frame, List.of(t.a(), t.b())) : GeoJson.point(frame, t.a()),
                    props));
        }
        ExecutedPlan.paths(r).forEach((v, line) -> {
            if (line.size() >= 2) {
                fs.add(new GeoJson.Feature(GeoJson.line(frame, line), props("vehicle", v, "role", "planned path")));
            }
        });
        r.trajectories().forEach((v, tr) -> {
            if (tr.size() >= 2) {
                fs.add(new GeoJson.Feature(GeoJson.line(frame, tr.stream().map(RunRecord.Sample::point).toList()),
                        props("vehicle", v, "role", "flown trajectory")));
            }
        });
        return new GeoJson.FeatureCollection(fs);
    }

    /** Properties in the order given: name, value, name, value, ... */
    private static Map<String, Object> props(Object... nameValue) {
        Map<String, Object> m = new LinkedHashMap<>();
        for (int i = 0; i < nameValue.length; i += 2) {
            m.put((String) nameValue[i], nameValue[i + 1]);
        }
        return m;
    }

    /** Text made safe for HTML element content and quoted attribute values. */
    static String esc(String s) {
        StringBuilder b = new StringBuilder(s.length() + 16);
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            switch (c) {
                case '&' -> b.append("&amp;");
                case '<' -> b.append("&lt;");
                case '>' -> b.append("&gt;");
                case '"' -> b.append("&quot;");
                case '\'' -> b.append("&#39;");
                default -> b.append(c);
            }
        }
        return b.toString();
    }

    private static String html(Scenario s, RunSummary sum) {
        StringBuilder b = new StringBuilder();
        b.append("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>").append(esc(s.name()))
                .append(" — uavta run</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:1450px}"
                        + "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}"
                        + ".bad{color:#c00}.ok{color:#070}img{max-width:100%;border:1px solid #ddd}</style></head><body>\n");
        b.append("<h1>").append(esc(s.name())).append("</h1>\n<p>").append(esc(s.description())).append("</p>\n");
        b.append(String.format(Locale.ROOT, "<p>Run ended at %.1f s: %s.</p>%n", sum.endMs() / 1000.0,
                sum.allOk() ? "<span class=\"ok\">every mission met its goal</span>" : "<span class=\"bad\">a mission failed</span>"));
        b.append("<h2>Missions</h2>\n<table><tr><th>mission</th><th>kind</th><th>requires</th><th>tasks done</th><th>completed [s]</th><th>outcome</th></tr>\n");
        for (RunSummary.MissionLine m : sum.missions()) {
            b.append(String.format(Locale.ROOT, "<tr><td>%s</td><td>%s</td><td>%s</td><td>%d / %d</td><td>%s</td><td class=\"%s\">%s</td></tr>%n",
                    esc(m.id()), esc(m.kind()), esc(m.requires()), m.done(), m.tasks(), m.completedMs().map(x -> String.format(Locale.ROOT, "%.1f", x / 1000.0)).orElse("-"),
                    m.ok() ? "ok" : "bad", m.endedMs().isPresent() ? "ended: " + esc(m.note()) : m.ok() ? "done" : esc(m.note())));
        }
        b.append("</table>\n<h2>UAVs</h2>\n<table><tr><th>UAV</th><th>type</th><th>payload</th><th>tasks</th><th>distance [m]</th><th>busy [s]</th></tr>\n");
        for (RunSummary.VehicleLine v : sum.vehicles()) {
            b.append(String.format(Locale.ROOT, "<tr><td>%s</td><td>%s</td><td>%s</td><td>%d</td><td>%.0f</td><td>%.1f</td></tr>%n",
                    esc(v.id()), esc(v.type()), esc(v.payload()), v.tasks(), v.distanceM(), v.busyS()));
        }
        b.append("</table>\n<h2>Replannings</h2>\n<table><tr><th>#</th><th>at [s]</th><th>plan from [s]</th><th>why</th><th>backend</th>"
                + "<th>kept</th><th>interrupting</th><th>non-interrupting</th><th>planning [ms]</th><th>applied</th></tr>\n");
        for (RunSummary.ReplanningLine l : sum.replannings()) {
            b.append(String.format(Locale.ROOT, "<tr><td>%d</td><td>%.1f</td><td>%.1f</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td>"
                            + "<td>%d</td><td>%s</td></tr>%n", l.generation(), l.atMs() / 1000.0, l.offsetMs() / 1000.0, esc(l.reason()),
                    esc(l.backend()), esc(l.variant()), cost(l.costInterrupting()), cost(l.costNonInterrupting()), l.planningMs(),
                    l.applied() ? "yes" : l.superseded() ? "no (superseded)" : "no (no plan)"));
        }
        b.append("</table>\n<h2>Map</h2>\n<img src=\"map.svg\" alt=\"map of the run\">\n<h2>Timeline</h2>\n"
                + "<img src=\"timeline.svg\" alt=\"timeline of the run\">\n<p>Files: <a href=\"summary.json\">summary.json</a>, "
                + "<a href=\"events.jsonl\">events.jsonl</a>, <a href=\"plan.geojson\">plan.geojson</a>, <a href=\"plan.kml\">plan.kml</a>, plan-K.json per replanning, <a href=\"missions/\">missions/</a> (each plan per UAV for an autopilot: docs/autopilot.md).</p>\n"
                + "</body></html>\n");
        return b.toString();
    }

    private static String cost(double v) {
        return Double.isNaN(v) ? "-" : String.format(Locale.ROOT, "%.2f", v);
    }
}
