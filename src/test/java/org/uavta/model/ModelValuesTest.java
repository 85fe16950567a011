package org.uavta.model;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

class ModelValuesTest {

    private static final Sensor CAMERA = new Sensor(70, 70, 480, 640, 30);

    @Test
    void vehicleRejectsSpeedsOutOfOrderAndNamesTheValue() {
        assertThatThrownBy(() -> new Vehicle("UAV_2", Point.of(0, 0), 100, 15, 12, 20, CAMERA))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("vOpt (12.0) of vehicle UAV_2");
        assertThatThrownBy(() -> new Vehicle("UAV_2", Point.of(0, 0), 100, 5, 25, 20, CAMERA))
                .hasMessageContaining("vMax 20.0");
        assertThatThrownBy(() -> new Vehicle("UAV_2", Point.of(0, 0), 100, -1, 5, 20, CAMERA))
                .hasMessageContaining("vMin (-1.0)");
        assertThatThrownBy(() -> new Vehicle("UAV_2", Point.of(0, 0), -5, 0, 5, 20, CAMERA))
                .hasMessageContaining("tRem (-5.0)");
    }

    @Test
    void sensorRejectsFieldOfViewAndResolutionOutOfRange() {
        assertThatThrownBy(() -> new Sensor(0, 70, 480, 640, 30)).hasMessageContaining("fovV (0.0)");
        assertThatThrownBy(() -> new Sensor(70, 180, 480, 640, 30)).hasMessageContaining("fovH (180.0)");
        assertThatThrownBy(() -> new Sensor(70, 70, 0, 640, 30)).hasMessageContaining("rV (0.0)");
        assertThatThrownBy(() -> new Sensor(70, 70, 480, -1, 30)).hasMessageContaining("rH (-1.0)");
    }

    @Test
    void swathOfTheThesisCameraIs128MetresAt91Metres() {
        double w = CAMERA.swathWidth(0.2);
        assertThat(w).isEqualTo(128.0);
        assertThat(CAMERA.heightForSwath(w)).isCloseTo(128 / (2 * Math.tan(Math.toRadians(35))), org.assertj.core.data.Offset.offset(1e-9))
                .isBetween(91.0, 92.0);
    }

    @Test
    void timelineConvertsBothWaysWithTheThesisFormula() {
        Timeline t = Timeline.startingAt(AbsoluteTime.ofMillis(21_000));
        assertThat(t.toAbsolute(PlanTime.ofSeconds(49))).isEqualTo(AbsoluteTime.ofMillis(70_000));
        assertThat(t.toPlan(AbsoluteTime.ofMillis(70_000))).isEqualTo(PlanTime.ofSeconds(49));
        Timeline later = Timeline.startingAt(AbsoluteTime.ofMillis(31_000));
        assertThat(later.rebase(PlanTime.ofSeconds(49), t)).isEqualTo(PlanTime.ofSeconds(39));
        assertThat(later.rebase(PlanTime.NEVER, t)).isEqualTo(PlanTime.NEVER);
    }

    @Test
    void thesisWindowTreatsDeadlineZeroAsNone() {
        assertThat(TimeWindow.thesis(7, 0).hasDeadline()).isFalse();
        assertThat(TimeWindow.thesis(7, 20).deadline()).isEqualTo(PlanTime.ofSeconds(20));
    }

    @Test
    void taskRebaseKeepsTheInstantsOfItsWindow() {
        Timeline t0 = Timeline.SIMULATION;
        VisitTask v = new VisitTask("ME1.v1", "ME1", Point.of(0, 0), 100, 8, t0,
                new TimeWindow(PlanTime.ofSeconds(30), PlanTime.ofSeconds(90)), TaskState.PENDING);
        VisitTask r = v.rebase(Timeline.startingAt(AbsoluteTime.ofMillis(21_000)));
        assertThat(r.window().delay().seconds()).isEqualTo(9.0);
        assertThat(r.window().deadline().seconds()).isEqualTo(69.0);
        assertThat(r.timeline().toAbsolute(r.window().deadline())).isEqualTo(AbsoluteTime.ofMillis(90_000));
    }

    @Test
    void patrolNeedsTwoDistinctWayPoints() {
        assertThatThrownBy(() -> new PatrolMission("P1", java.util.List.of(Point.of(0, 0)), 100, 50))
                .hasMessageContaining("at least 2 way-points");
        assertThatThrownBy(() -> new PatrolMission("P1", java.util.List.of(Point.of(0, 0), Point.of(0, 0)), 100, 50))
                .hasMessageContaining("coincide");
    }
}
