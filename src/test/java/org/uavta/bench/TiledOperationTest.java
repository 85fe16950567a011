package org.uavta.bench;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.HashSet;
import java.util.List;
import java.util.Set;

import org.junit.jupiter.api.Test;
import org.uavta.TestScenarios;
import org.uavta.model.Point;
import org.uavta.scenario.FleetEntry;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioEvent;

/** operation-50: three copies of operation-16 side by side, each a shifted copy, in a world that holds them. */
class TiledOperationTest {

    @Test
    void threeShiftedCopiesAndTwoMoreUavs() {
        Scenario op16 = TestScenarios.load("operation-16");
        Scenario op50 = ReplanBench.operation50(op16);
        assertThat(op50.fleet()).hasSize(50);
        assertThat(op50.fleet().stream().map(FleetEntry::id).distinct().count()).isEqualTo(50);
        List<ScenarioEvent.AddMission> base = op16.events().stream().filter(e -> e instanceof ScenarioEvent.AddMission)
                .map(e -> (ScenarioEvent.AddMission) e).toList();
        List<ScenarioEvent.AddMission> added = op50.events().stream().filter(e -> e instanceof ScenarioEvent.AddMission)
                .map(e -> (ScenarioEvent.AddMission) e).toList();
        assertThat(added).hasSize(3 * base.size());
        Set<String> ids = new HashSet<>();
        for (ScenarioEvent.AddMission a : added) {
            assertThat(ids.add(a.mission().id())).isTrue();
            for (Point p : a.mission().geometry()) {
                assertThat(op50.world().xMin()).isLessThanOrEqualTo(p.x());
                assertThat(p.x()).isLessThanOrEqualTo(op50.world().xMax());
            }
        }
        // the first copy's M1 is operation-16's M1 moved 2100 m west, at the same time
        ScenarioEvent.AddMission m1 = base.stream().filter(a -> a.mission().id().equals("M1")).findFirst().orElseThrow();
        ScenarioEvent.AddMission m1a = added.stream().filter(a -> a.mission().id().equals("M1a")).findFirst().orElseThrow();
        assertThat(m1a.at()).isEqualTo(m1.at());
        assertThat(m1a.mission().geometry().get(0).x()).isEqualTo(m1.mission().geometry().get(0).x() - 2100);
        assertThat(op50.events().stream().filter(e -> e instanceof ScenarioEvent.EndMission em && em.missionId().equals("T1c"))).hasSize(1);
        assertThatThrownBy(() -> TiledOperation.of(op16, "too-small", 3, 2100, 40)).hasMessageContaining("more than 40");
    }
}
