package org.uavta.model;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.uavta.decompose.StandardDecomposer;

/** When the operation model decomposes its missions: when they grow, when the world changes, once a vehicle is there. */
class OperationModelDecompositionTest {

    private static final Sensor CAMERA = new Sensor(70, 70, 480, 640, 30);

    /** The standard decomposers, counting each call per mission. */
    private static final class Counting implements MissionDecomposer {
        final List<String> calls = new ArrayList<>();
        final MissionDecomposer inner = StandardDecomposer.standard();

        @Override
        public List<Task> decompose(Mission mission, DecompositionContext context) {
            calls.add(mission.id());
            return inner.decompose(mission, context);
        }

        long of(String id) {
            return calls.stream().filter(id::equals).count();
        }
    }

    @Test
    void aMissionIsDecomposedAgainOnlyWhenItGrowsOrTheWorldChanges() {
        Counting d = new Counting();
        OperationModel m = new OperationModel(Constants.DEFAULT, d);
        m.putVehicle(new Vehicle("A", Point.of(0, 0), 3600, 5, 15, 20, CAMERA));
        m.addMission(new MappingMission("M", Area.rectangle(100, 0, 500, 300), 0.2));
        m.addMission(new PatrolMission("P", List.of(Point.of(0, 0), Point.of(100, 0)), 100, 50));
        for (int s = 1; s <= 100; s++) {
            m.advanceTo(AbsoluteTime.ofMillis(s * 1000L));
            // the vehicle moves and spends endurance: no change of what decompositions use
            m.putVehicle(new Vehicle("A", Point.of(s, 0), 3600 - s, 5, 15, 20, CAMERA));
        }
        assertThat(d.of("M")).isEqualTo(1);
        assertThat(d.of("P")).isEqualTo(101);
        m.putVehicle(new Vehicle("B", Point.of(0, 100), 3600, 10, 30, 35, CAMERA));
        m.advanceTo(AbsoluteTime.ofMillis(101_000));
        m.addZone(new NoFlyZone("Z", Area.rectangle(-900, -600, -800, -500).vertices(), AbsoluteTime.ofMillis(0), java.util.Optional.empty()));
        m.advanceTo(AbsoluteTime.ofMillis(102_000));
        m.advanceTo(AbsoluteTime.ofMillis(103_000));
        assertThat(d.of("M")).isEqualTo(3);
        // a zone whose end passes frees its airspace: once, when it passes
        m.addZone(new NoFlyZone("Y", Area.rectangle(-700, -600, -600, -500).vertices(), AbsoluteTime.ofMillis(0),
                java.util.Optional.of(AbsoluteTime.ofMillis(110_000))));
        m.advanceTo(AbsoluteTime.ofMillis(104_000));
        assertThat(d.of("M")).isEqualTo(4);
        m.advanceTo(AbsoluteTime.ofMillis(109_000));
        m.advanceTo(AbsoluteTime.ofMillis(111_000));
        m.advanceTo(AbsoluteTime.ofMillis(112_000));
        assertThat(d.of("M")).isEqualTo(5);
    }

    @Test
    void aMappingWithNoVehicleWaitsAndIsDecomposedWhenOneIsThere() {
        OperationModel m = new OperationModel(Constants.DEFAULT, StandardDecomposer.standard());
        List<Task> none = m.addMission(new MappingMission("M", Area.rectangle(100, 0, 500, 300), 0.2));
        assertThat(none).isEmpty();
        assertThat(m.waiting()).containsOnlyKeys("M");
        assertThat(m.decompositionNotes("M")).singleElement().asString()
                .isEqualTo("mission M waits for a vehicle: mission M needs at least one vehicle in the operation: its sensor fixes the swath width");
        m.putVehicle(new Vehicle("A", Point.of(0, 0), 3600, 5, 15, 20, CAMERA));
        List<Task> made = m.advanceTo(AbsoluteTime.ofMillis(1000));
        assertThat(made).isNotEmpty().allSatisfy(t -> assertThat(t.missionId()).isEqualTo("M"));
        assertThat(m.waiting()).isEmpty();
        // the fleet gone, its tasks stay (left out by the planner) and nothing is thrown
        m.removeVehicle("A");
        assertThat(m.advanceTo(AbsoluteTime.ofMillis(2000))).isEmpty();
        assertThat(m.openTasks()).hasSameSizeAs(made);
    }
}
