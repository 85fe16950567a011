package org.uavta.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Optional;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.junit.jupiter.api.Test;
import org.uavta.model.WayPoint;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.NoFlyZone;
import org.uavta.model.Point;
import org.uavta.model.Sensor;
import org.uavta.model.Vehicle;
import org.uavta.scenario.GeoFrame;

/** A plan's times become MAVLink speeds and holds; the two file formats say the same. */
class AutopilotMissionTest {

    private static final Sensor CAMERA = new Sensor(70, 70, 480, 640, 30);
    private static final AbsoluteTime T0 = AbsoluteTime.ofSeconds(100);

    @Test
    void aFixedWingLoitersWhereThePlanWaitsAndFliesEachLegAtItsPlannedSpeed() throws Exception {
        Vehicle plane = new Vehicle("P", Point.of(0, 0), 600, 10, 15, 25, CAMERA);
        List<WayPoint> wps = List.of(
                WayPoint.through(Point.of(200, 0), 80, Optional.of(T0.plusSeconds(10))),           // 20 m/s
                WayPoint.waitAt(Point.of(200, 0), 80, T0.plusSeconds(40)),                          // 30 s loiter
                WayPoint.through(Point.of(200, 300), 80, Optional.of(T0.plusSeconds(60))),          // 15 m/s
                WayPoint.through(Point.of(200, 600), 90, Optional.empty()));                        // v_opt 15: no change
        NoFlyZone z = new NoFlyZone("Z", List.of(Point.of(50, 50), Point.of(80, 50), Point.of(80, 80)), AbsoluteTime.ZERO, Optional.empty());
        AutopilotMission m = AutopilotMission.of(plane, wps, T0, Point.of(0, 0), Point.of(0, 0), GeoFrame.DEFAULT, List.of(z));
        List<Integer> commands = m.items().stream().map(AutopilotMission.Item::command).toList();
        assertThat(commands).containsExactly(178, 16, 19, 178, 16, 16, 17);
        assertThat(m.items().get(0).params()[1]).isEqualTo(20.0);
        assertThat(m.items().get(2).params()[0]).as("loiter seconds").isCloseTo(30, within(0.05));
        assertThat(m.items().get(2).params()[2]).as("at the turn radius").isCloseTo(plane.turnRadius(), within(0.05));
        assertThat(m.items().get(3).params()[1]).isEqualTo(15.0);
        assertThat(m.items().get(5).altitude()).isEqualTo(90.0);

        String[] lines = m.wpl().split("\n");
        assertThat(lines[0]).isEqualTo("QGC WPL 110");
        assertThat(lines).hasSize(m.items().size() + 2);
        for (int i = 1; i < lines.length; i++) {
            String[] f = lines[i].split("\t");
            assertThat(f).as(lines[i]).hasSize(12);
            assertThat(Integer.parseInt(f[0])).isEqualTo(i - 1);
        }
        assertThat(lines[2].split("\t")[1]).as("item 1 is current").isEqualTo("1");

        JsonNode plan = new ObjectMapper().readTree(m.qgcPlan());
        assertThat(plan.get("fileType").asText()).isEqualTo("Plan");
        assertThat(plan.get("mission").get("vehicleType").asInt()).isEqualTo(1);
        assertThat(plan.get("mission").get("items")).hasSize(m.items().size());
        JsonNode fence = plan.get("geoFence").get("polygons").get(0);
        assertThat(fence.get("inclusion").asBoolean()).isFalse();
        assertThat(fence.get("polygon")).hasSize(3);
        double[] ll = GeoFrame.DEFAULT.toLonLat(Point.of(50, 50));
        assertThat(fence.get("polygon").get(0).get(0).asDouble()).as("latitude first").isCloseTo(ll[1], within(1e-9));
    }

    @Test
    void aVehicleThatHoversHoldsAtTheWayPointForAVisitAndTheWait() {
        Vehicle quad = new Vehicle("Q", Point.of(0, 0), 600, 0, 5, 10, CAMERA);
        WayPoint visit = new WayPoint(Point.of(50, 0), 30, Optional.empty(), Optional.of(T0.plusSeconds(20)), 4, Optional.of("V1"),
                Optional.of("V1"), false);
        AutopilotMission m = AutopilotMission.of(quad, List.of(visit), T0, Point.of(0, 0), Point.of(0, 0), GeoFrame.DEFAULT, List.of());
        // 50 m at v_opt 5 m/s: there at 10 s, waits to 20 s, measures 4 s: 14 s
        assertThat(m.items().stream().map(AutopilotMission.Item::command).toList()).containsExactly(178, 16, 17);
        assertThat(m.items().get(1).params()[0]).isCloseTo(14, within(0.05));
        assertThat(m.positions()).hasSize(1);
    }
}
