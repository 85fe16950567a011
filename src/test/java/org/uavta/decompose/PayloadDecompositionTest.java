package org.uavta.decompose;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.OptionalDouble;

import org.junit.jupiter.api.Test;
import org.uavta.model.Area;
import org.uavta.model.Constants;
import org.uavta.model.FlightTask;
import org.uavta.model.MappingMission;
import org.uavta.model.MeasurementMission;
import org.uavta.model.OperationModel;
import org.uavta.model.Payload;
import org.uavta.model.PayloadSensor;
import org.uavta.model.Point;
import org.uavta.model.Requirement;
import org.uavta.model.SearchMission;
import org.uavta.model.Sensor;
import org.uavta.model.Task;
import org.uavta.model.Vehicle;
import org.uavta.model.AbsoluteTime;

/**
 * Decomposition with mixed sensors, each count worked out by hand: the swath is the capable
 * camera with the largest coverage rate (swath width times the summed speed of the vehicles that
 * can fly it), and strips of a wide camera require it.
 */
class PayloadDecompositionTest {

    private static final Sensor NARROW = new Sensor(60, 70, 480, 640, 30);
    private static final Sensor WIDE = new Sensor(60, 80, 1080, 1920, 30);
    private static final Requirement IR = new Requirement(Optional.of("camera"), Optional.of("ir"), OptionalDouble.empty(), Map.of());

    private static Vehicle uav(String id, double vOpt, PayloadSensor... sensors) {
        return new Vehicle(id, Point.of(0, 0), 3600, 0, vOpt, vOpt + 5, new Payload(List.of(sensors), Map.of()));
    }

    private static List<Task> decompose(List<Vehicle> fleet, org.uavta.model.Mission m) {
        OperationModel model = new OperationModel(Constants.DEFAULT, StandardDecomposer.standard());
        fleet.forEach(model::putVehicle);
        return model.addMission(m);
    }

    @Test
    void aWideCameraOnAFastUavTakesTheStripsWhenItCoversTheAreaFaster() {
        // 600 m x 300 m at 0.1 m/px: narrow 64 m swaths for both (10 + 30 m/s: 64 x 40 = 2560),
        // wide 192 m swaths for the fast one alone (192 x 30 = 5760): 2 strips across 300 m, 3 flights of 200 m each
        List<Vehicle> fleet = List.of(uav("A", 10, PayloadSensor.camera("visible", NARROW)),
                uav("B", 30, PayloadSensor.camera("visible", WIDE)));
        List<Task> tasks = decompose(fleet, new MappingMission("M", Area.rectangle(0, 0, 600, 300), 0.1));
        assertThat(tasks).hasSize(6).allSatisfy(t -> assertThat(t.requires().describe()).isEqualTo("camera >= 1920 px"));
        assertThat(((FlightTask) tasks.get(0)).height()).isCloseTo(192 / (2 * Math.tan(Math.toRadians(40))), within(1e-9));
        assertThat(tasks.get(0).requires().metBy(fleet.get(0).payload())).isFalse();
        assertThat(tasks.get(0).requires().metBy(fleet.get(1).payload())).isTrue();
    }

    @Test
    void manyNarrowCamerasBeatOneWideWhenTheyCoverFaster() {
        // three narrow at 10 m/s and the wide at 10 m/s: narrow 64 x 40 = 2560 > wide 192 x 10 = 1920:
        // ceil(300 / 64) = 5 strips of 3 flights, flown by any camera
        List<Vehicle> fleet = List.of(uav("A", 10, PayloadSensor.camera("visible", NARROW)),
                uav("B", 10, PayloadSensor.camera("visible", NARROW)), uav("C", 10, PayloadSensor.camera("visible", NARROW)),
                uav("D", 10, PayloadSensor.camera("visible", WIDE)));
        List<Task> tasks = decompose(fleet, new MappingMission("M", Area.rectangle(0, 0, 600, 300), 0.1));
        assertThat(tasks).hasSize(15).allSatisfy(t -> assertThat(t.requires().isNone()).isTrue());
        assertThat(((FlightTask) tasks.get(0)).height()).isCloseTo(64 / (2 * Math.tan(Math.toRadians(35))), within(1e-9));
    }

    @Test
    void aNightSearchIsSizedByTheInfraredCamerasAndNeedsAsManyAsItHasStrips() {
        // IR: two narrow at 10 m/s, one wide at 30 m/s; 200 m across at 0.25 m/px: wide 480 m swaths -> 1 strip for 1 UAV
        // (fits, 480 x 30 = 14400) against narrow 160 m -> 2 strips for 3 UAVs (160 x 50 = 8000): the wide one
        List<Vehicle> fleet = List.of(uav("A", 10, PayloadSensor.camera("ir", NARROW)), uav("B", 10, PayloadSensor.camera("ir", NARROW)),
                uav("C", 30, PayloadSensor.camera("ir", WIDE)), uav("V", 30, PayloadSensor.camera("visible", WIDE)));
        SearchMission wideArea = new SearchMission("S", Area.rectangle(0, 0, 400, 200), 0.25, AbsoluteTime.ofSeconds(60), IR);
        List<Task> one = decompose(fleet, wideArea);
        assertThat(one).hasSize(1);
        // 1000 m across: wide 480 m -> 3 strips but one wide IR camera: does not fit; narrow 160 m -> 7 strips for 3: neither
        // fits, so the rate decides (480 x 30 = 14400 > 160 x 50 = 8000)
        List<Task> many = decompose(fleet, new SearchMission("S", Area.rectangle(0, 0, 1200, 1000), 0.25, AbsoluteTime.ofSeconds(60), IR));
        assertThat(many).hasSize(3).allSatisfy(t -> assertThat(t.requires().describe()).isEqualTo("camera ir >= 1920 px"));
        // 400 m across: wide -> 1 strip (fits, 14400); with the wide IR camera gone, narrow 160 m -> 3 strips for 2: no fit, still narrow
        List<Task> narrow = decompose(fleet.subList(0, 2), new SearchMission("S", Area.rectangle(0, 0, 800, 400), 0.25,
                AbsoluteTime.ofSeconds(60), IR));
        assertThat(narrow).hasSize(3).allSatisfy(t -> assertThat(t.requires().describe()).isEqualTo("camera ir"));
        // the windows are as long as the slowest vehicle that may fly a strip needs: 800 m at 10 m/s
        assertThat(narrow.get(0).window().deadline().seconds() - narrow.get(0).window().delay().seconds()).isCloseTo(80, within(1e-6));
    }

    @Test
    void aRequirementNoVehicleMeetsStillDecomposesAndTheTasksCarryIt() {
        List<Vehicle> fleet = List.of(uav("A", 10, PayloadSensor.camera("visible", NARROW)));
        Requirement gas = new Requirement(Optional.of("gas"), Optional.empty(), OptionalDouble.empty(), Map.of());
        List<Task> visits = decompose(fleet, new MeasurementMission("ME", Area.rectangle(0, 0, 100, 100), 50, 20, 5, gas));
        assertThat(visits).hasSize(9).allSatisfy(t -> assertThat(t.requires()).isEqualTo(gas));
        List<Task> ir = decompose(fleet, new MappingMission("M", Area.rectangle(0, 0, 600, 300), 0.1, IR));
        // sized by the fleet's only camera, 64 m: 5 strips of 3 flights, each requiring what nobody carries
        assertThat(ir).hasSize(15).allSatisfy(t -> assertThat(t.requires().metBy(fleet.get(0).payload())).isFalse());
    }
}
