package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.locationtech.jts.geom.Coordinate;
import org.uavta.TestScenarios;
import org.uavta.decompose.StandardDecomposer;
import org.uavta.model.Area;
import org.uavta.model.Constants;
import org.uavta.model.MappingMission;
import org.uavta.model.MeasurementMission;
import org.uavta.model.NoFlyZone;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Task;
import org.uavta.model.Vehicle;
import org.uavta.model.FlightTask;
import org.uavta.model.VisitTask;
import org.uavta.json.LoadResult;

/** No-fly zones in scenario files (the one-line errors) and in decomposition (clipping). */
class NoFlyZoneInputTest {

    @TempDir
    Path dir;

    private List<String> problems(String json) throws IOException {
        Path p = dir.resolve("z.json");
        Files.writeString(p, json);
        LoadResult<Scenario> r = ScenarioLoader.load(p);
        assertThat(r).isInstanceOf(LoadResult.Rejected.class);
        return ((LoadResult.Rejected<Scenario>) r).problems().stream().map(x -> x.toString().substring(p.toString().length() + 2)).toList();
    }

    private static String scenario(String zones, String fleetPos, String events) {
        return """
                {"name": "z", "spawnAt": 0, "noFlyZones": %s,
                 "fleet": [{"id": "U1", "type": "fast", "position": %s}],
                 "events": %s}
                """.formatted(zones, fleetPos, events);
    }

    private static final String MAPPING = "[{\"at\": 1000, \"add\": {\"id\": \"M1\", \"type\": \"mapping\", \"area\": [0, 0, 200, 200], \"rez\": 0.2}}]";

    @Test
    void aSelfIntersectingZoneIsRefusedWithItsPath() throws IOException {
        List<String> msgs = problems(scenario("[{\"id\": \"Z\", \"area\": [[0, 0], [100, 100], [100, 0], [0, 100]]}]", "[-500, 0]", MAPPING));
        assertThat(msgs).hasSize(1);
        assertThat(msgs.get(0)).startsWith("$.noFlyZones[0].area: ").contains("edges cross each other");
    }

    @Test
    void aVehicleStartingInsideAZoneIsRefused() throws IOException {
        assertThat(problems(scenario("[{\"id\": \"Z\", \"area\": [-600, -100, -400, 100]}]", "[-500, 0]", MAPPING)))
                .containsExactly("$.fleet[0].position: vehicle U1 starts at (-500.0, 0.0), inside no-fly zone Z ($.noFlyZones[0])");
    }

    @Test
    void aZoneCoveringAWholeMissionIsRefused() throws IOException {
        assertThat(problems(scenario("[{\"id\": \"Z\", \"area\": [-10, -10, 210, 210]}]", "[-500, 0]", MAPPING)))
                .containsExactly("$.events[0].add: mission M1 lies wholly inside no-fly zone Z ($.noFlyZones[0]): nothing of it may be flown");
    }

    @Test
    void removingAnUnknownZoneAndDuplicateIdsAreRefused() throws IOException {
        String events = "[{\"at\": 1000, \"removeZone\": \"Q\"}, {\"at\": 2000, \"addZone\": {\"id\": \"Z\", \"area\": [0, 0, 10, 10]}}]";
        assertThat(problems(scenario("[{\"id\": \"Z\", \"area\": [500, 0, 600, 10], \"until\": 0}]", "[-500, 0]", events)))
                .containsExactlyInAnyOrder("$.noFlyZones[0].until: value 0 ms must lie after \"from\" (0 ms)",
                        "$.events[0].removeZone: no no-fly zone \"Q\" is added before 1000 ms");
        assertThat(problems(scenario("[{\"id\": \"Z\", \"area\": [500, 0, 600, 10]}]", "[-500, 0]",
                "[{\"at\": 2000, \"addZone\": {\"id\": \"Z\", \"area\": [0, 0, 10, 10]}}]")))
                .containsExactly("$.events[0].addZone.id: duplicate no-fly zone id \"Z\" (first at $.noFlyZones[0])");
    }

    @Test
    void theAirspaceScenarioLoadsItsZonesAndEvents() {
        Scenario s = TestScenarios.load("airspace");
        assertThat(s.events().stream().filter(e -> e instanceof ScenarioEvent.AddZone).map(e -> ((ScenarioEvent.AddZone) e).zone().id()))
                .containsExactly("Z1", "Z2", "Z3");
        assertThat(s.events().stream().filter(e -> e instanceof ScenarioEvent.EndZone)).hasSize(1);
    }

    static OperationModel model(NoFlyZone... zones) {
        OperationModel m = new OperationModel(Constants.DEFAULT, StandardDecomposer.standard());
        m.putVehicle(TestScenarios.load("mapping").fleet().get(1).vehicle());
        for (NoFlyZone z : zones) {
            m.addZone(z);
        }
        return m;
    }

    @Test
    void mappingStripsAreCutWhereTheyCrossAZoneAndItsClearance() {
        NoFlyZone z = NoFlyZone.always("Z", Area.rectangle(-100, -100, 100, 100).vertices());
        OperationModel m = model(z);
        List<Task> tasks = m.addMission(new MappingMission("M1", Area.rectangle(-300, -300, 300, 300), 0.2));
        org.locationtech.jts.geom.Geometry no = m.restricted();
        assertThat(no.getArea()).isGreaterThan(200 * 200);
        for (Task t : tasks) {
            FlightTask f = (FlightTask) t;
            var line = no.getFactory().createLineString(new Coordinate[]{new Coordinate(f.a().x(), f.a().y()), new Coordinate(f.b().x(), f.b().y())});
            assertThat(no.relate(line).get(0, 0)).as("%s meets the zone's interior", f.id()).isEqualTo(org.locationtech.jts.geom.Dimension.FALSE);
        }
        OperationModel free = model();
        double all = free.addMission(new MappingMission("M1", Area.rectangle(-300, -300, 300, 300), 0.2)).stream()
                .mapToDouble(t -> ((FlightTask) t).a().distanceTo(((FlightTask) t).b())).sum();
        double left = tasks.stream().mapToDouble(t -> ((FlightTask) t).a().distanceTo(((FlightTask) t).b())).sum();
        assertThat(left).isLessThan(all - 200);
        assertThat(m.decompositionNotes("M1")).singleElement().asString().contains("cut by no-fly zones");
    }

    @Test
    void measurementPointsInsideAZoneAreDroppedAndSaid() {
        NoFlyZone z = NoFlyZone.always("Z", Area.rectangle(-50, -50, 50, 50).vertices());
        OperationModel m = model(z);
        List<Task> tasks = m.addMission(new MeasurementMission("ME1", Area.rectangle(-200, -200, 200, 200), 100, 50, 5));
        assertThat(tasks).hasSize(25 - 1);
        assertThat(tasks).noneMatch(t -> ((VisitTask) t).at().equals(Point.of(0, 0)));
        assertThat(m.decompositionNotes("ME1")).containsExactly("1 of 25 grid points of mission ME1 dropped: inside a no-fly zone or its clearance");
    }

    @Test
    void fixedWingsKeepAtLeastTwiceTheirTurnRadius() {
        Vehicle fast = TestScenarios.load("mapping").fleet().get(0).vehicle();
        assertThat(Constants.DEFAULT.clearanceFor(List.of(fast))).isEqualTo(Math.max(Constants.NO_FLY_CLEARANCE, 2 * fast.turnRadius()));
        assertThat(Constants.DEFAULT.clearanceFor(List.of())).isEqualTo(Constants.NO_FLY_CLEARANCE);
    }
}
