package org.uavta.report;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import javax.xml.parsers.DocumentBuilderFactory;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.report.folder.ReportWriter;
import org.uavta.TestScenarios;
import org.uavta.model.Point;
import org.uavta.scenario.GeoFrame;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;

/** plan.kml: KML 2.2 that an XML parser reads, with the missions and each vehicle's planned path and flown track. */
class KmlTest {

    @TempDir
    Path dir;

    @Test
    void theKmlHoldsTheMissionAndEveryVehiclesPlannedAndFlownPathsInLongitudeAndLatitude() throws Exception {
        RunResult r = ScenarioRuns.of(TestScenarios.path("prague")).iterations(1500).run();
        Path out = dir.resolve("out");
        ReportWriter.write(out, r.scenario(), r.record(), r.summary());
        DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
        f.setNamespaceAware(true);
        Document doc = f.newDocumentBuilder().parse(out.resolve("plan.kml").toFile());
        Element root = doc.getDocumentElement();
        assertThat(root.getLocalName()).isEqualTo("kml");
        assertThat(root.getNamespaceURI()).isEqualTo(KmlWriter.NS);
        List<String> names = new ArrayList<>();
        NodeList marks = doc.getElementsByTagNameNS(KmlWriter.NS, "Placemark");
        for (int i = 0; i < marks.getLength(); i++) {
            names.add(((Element) marks.item(i)).getElementsByTagNameNS(KmlWriter.NS, "name").item(0).getTextContent());
        }
        List<String> expected = new ArrayList<>(List.of("M1 (mapping)"));
        var planned = ExecutedPlan.paths(r.record());
        for (var v : r.scenario().fleet()) {
            if (planned.getOrDefault(v.id(), List.of()).size() >= 2) {
                expected.add(v.id() + " planned path");
            }
            expected.add(v.id() + " flown track");
        }
        assertThat(names).containsExactlyElementsOf(expected).contains("UAV_1 planned path", "UAV_2 planned path");
        // the area's ring: the scenario's vertices, within 1 cm, closed
        String ring = ((Element) marks.item(0)).getElementsByTagNameNS(KmlWriter.NS, "coordinates").item(0).getTextContent();
        String[] tuples = ring.trim().split(" ");
        GeoFrame frame = r.scenario().frame();
        List<Point> area = ((org.uavta.scenario.ScenarioEvent.AddMission) r.scenario().events().get(0)).mission().geometry();
        assertThat(tuples).hasSize(area.size() + 1);
        for (int i = 0; i < tuples.length; i++) {
            String[] ll = tuples[i].split(",");
            Point back = frame.toLocal(Double.parseDouble(ll[0]), Double.parseDouble(ll[1]));
            assertThat(back.distanceTo(area.get(i % area.size()))).as("vertex %d", i).isLessThan(0.01);
        }
        // a flown track starts where its vehicle was placed
        String track = ((Element) marks.item(2)).getElementsByTagNameNS(KmlWriter.NS, "coordinates").item(0).getTextContent();
        String[] first = track.trim().split(" ")[0].split(",");
        Point start = frame.toLocal(Double.parseDouble(first[0]), Double.parseDouble(first[1]));
        assertThat(start.distanceTo(r.scenario().fleet().get(0).vehicle().position())).isLessThan(1.0);
    }
}
