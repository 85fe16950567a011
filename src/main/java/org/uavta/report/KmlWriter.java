package org.uavta.report;

import java.awt.Color;
import java.io.IOException;
import java.io.StringWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import javax.xml.stream.XMLOutputFactory;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamWriter;

import org.uavta.record.RunRecord;
import org.uavta.model.Area;
import org.uavta.model.Mission;
import org.uavta.model.PatrolMission;
import org.uavta.model.Point;
import org.uavta.model.TrackingMission;
import org.uavta.scenario.GeoFrame;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioEvent;

/**
 * {@code plan.kml} for Google Earth and other KML 2.2 readers: the missions (areas, routes,
 * targets) and, per vehicle in its map colour, the planned path and the flown track, in WGS84
 * from the scenario's {@link GeoFrame}, clamped to the ground. Written with the JDK's StAX:
 * KML is plain XML, and the Java API for KML (JAK) on Maven Central has had no release in years,
 * so a dependency would buy nothing.
 */
public final class KmlWriter {

    static final String NS = "http://www.opengis.net/kml/2.2";

    private KmlWriter() {
    }

    public static String kml(Scenario s, RunRecord r, Map<String, List<Point>> planned) throws IOException {
        StringWriter out = new StringWriter();
        try {
            XMLStreamWriter w = XMLOutputFactory.newFactory().createXMLStreamWriter(out);
            w.writeStartDocument("UTF-8", "1.0");
            w.writeCharacters("\n");
            w.writeStartElement("kml");
            w.writeDefaultNamespace(NS);
            w.writeStartElement("Document");
            text(w, "name", s.name());
            List<String> vehicles = new ArrayList<>(r.trajectories().keySet());
            planned.keySet().stream().filter(v -> !vehicles.contains(v)).forEach(vehicles::add);
            for (int i = 0; i < vehicles.size(); i++) {
                style(w, "v" + i, Palette.color(i));
            }
            style(w, "mission", new Color(0x555555));
            style(w, "zone", new Color(200, 30, 30));
            List<org.uavta.model.NoFlyZone> zones = s.zones();
            if (!zones.isEmpty()) {
                w.writeStartElement("Folder");
                text(w, "name", "no-fly zones");
                for (org.uavta.model.NoFlyZone z : zones) {
                    polygon(w, s.frame(), "no-fly " + z.id(), "zone", z.ring());
                }
                w.writeEndElement();
            }
            w.writeStartElement("Folder");
            text(w, "name", "missions");
            for (ScenarioEvent e : s.events()) {
                if (e instanceof ScenarioEvent.AddMission a) {
                    mission(w, s.frame(), a.mission());
                }
            }
            w.writeEndElement();
            for (int i = 0; i < vehicles.size(); i++) {
                String v = vehicles.get(i);
                w.writeStartElement("Folder");
                text(w, "name", v);
                List<Point> plan = planned.getOrDefault(v, List.of());
                if (plan.size() >= 2) {
                    line(w, s.frame(), v + " planned path", "v" + i, plan);
                }
                List<RunRecord.Sample> track = r.trajectories().getOrDefault(v, List.of());
                if (track.size() >= 2) {
                    line(w, s.frame(), v + " flown track", "v" + i, track.stream().map(RunRecord.Sample::point).toList());
                }
                w.writeEndElement();
            }
            w.writeEndElement();
            w.writeEndElement();
            w.writeEndDocument();
            w.close();
        } catch (XMLStreamException e) {
            throw new IOException("writing KML: " + e.getMessage(), e);
        }
        return out.toString();
    }

    private static void polygon(XMLStreamWriter w, GeoFrame f, String name, String style, List<Point> vertices) throws XMLStreamException {
        placemark(w, name, style);
        w.writeStartElement("Polygon");
        w.writeStartElement("outerBoundaryIs");
        w.writeStartElement("LinearRing");
        List<Point> ring = new ArrayList<>(vertices);
        ring.add(ring.get(0));
        coordinates(w, f, ring);
        w.writeEndElement();
        w.writeEndElement();
        w.writeEndElement();
        w.writeEndElement();
    }

    private static void mission(XMLStreamWriter w, GeoFrame f, Mission m) throws XMLStreamException {
        Area area = m.coveredArea().orElse(null);
        String name = m.id() + " (" + m.kind() + ")";
        if (area != null) {
            polygon(w, f, name, "mission", area.vertices());
        } else if (m instanceof PatrolMission p) {
            line(w, f, name, "mission", p.route());
        } else if (m instanceof TrackingMission t) {
            placemark(w, name, "mission");
            w.writeStartElement("Point");
            coordinates(w, f, List.of(t.target()));
            w.writeEndElement();
            w.writeEndElement();
        }
    }

    private static void line(XMLStreamWriter w, GeoFrame f, String name, String style, List<Point> pts) throws XMLStreamException {
        placemark(w, name, style);
        w.writeStartElement("LineString");
        text(w, "tessellate", "1");
        coordinates(w, f, pts);
        w.writeEndElement();
        w.writeEndElement();
    }

    /** Opens a Placemark with its name and style; the caller writes the geometry and closes it. */
    private static void placemark(XMLStreamWriter w, String name, String style) throws XMLStreamException {
        w.writeStartElement("Placemark");
        text(w, "name", name);
        text(w, "styleUrl", "#" + style);
    }

    /** KML's {@code lon,lat} tuples, to 1e-8 degree (about 1 mm); no altitude (clamped to the ground). */
    private static void coordinates(XMLStreamWriter w, GeoFrame f, List<Point> pts) throws XMLStreamException {
        StringBuilder b = new StringBuilder();
        for (Point p : pts) {
            double[] ll = f.toLonLat(p);
            if (b.length() > 0) {
                b.append(' ');
            }
            b.append(String.format(Locale.ROOT, "%.8f,%.8f", ll[0], ll[1]));
        }
        text(w, "coordinates", b.toString());
    }

    private static void style(XMLStreamWriter w, String id, Color c) throws XMLStreamException {
        w.writeStartElement("Style");
        w.writeAttribute("id", id);
        w.writeStartElement("LineStyle");
        // KML colours are aabbggrr
        text(w, "color", String.format(Locale.ROOT, "ff%02x%02x%02x", c.getBlue(), c.getGreen(), c.getRed()));
        text(w, "width", "2");
        w.writeEndElement();
        w.writeStartElement("PolyStyle");
        text(w, "color", String.format(Locale.ROOT, "40%02x%02x%02x", c.getBlue(), c.getGreen(), c.getRed()));
        w.writeEndElement();
        w.writeEndElement();
    }

    private static void text(XMLStreamWriter w, String element, String value) throws XMLStreamException {
        w.writeStartElement(element);
        w.writeCharacters(value);
        w.writeEndElement();
    }
}
