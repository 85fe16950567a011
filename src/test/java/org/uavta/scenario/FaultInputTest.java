package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.TestScenarios;
import org.uavta.model.Point;
import org.uavta.operation.ScenarioPlayer;
import org.uavta.json.LoadResult;

/** Vehicle faults and homes in scenario files. */
class FaultInputTest {

    @TempDir
    Path dir;

    private LoadResult<Scenario> load(String events, String fleetExtra) throws IOException {
        Path p = dir.resolve("f.json");
        Files.writeString(p, """
                {"name": "f", "spawnAt": 0,
                 "fleet": [{"id": "U1", "type": "fast", "position": [0, 0]%s}, {"id": "U2", "type": "normal", "position": [10, 0]}],
                 "events": %s}
                """.formatted(fleetExtra, events));
        return ScenarioLoader.load(p);
    }

    private List<String> problems(String events) throws IOException {
        LoadResult<Scenario> r = load(events, "");
        assertThat(r).isInstanceOf(LoadResult.Rejected.class);
        return ((LoadResult.Rejected<Scenario>) r).problems().stream().map(x -> x.path() + ": " + x.message()).toList();
    }

    @Test
    void faultsReadInTimeOrder() throws IOException {
        LoadResult<Scenario> r = load("""
                [{"at": 9000, "rejoin": {"vehicle": "U1", "position": [5, 5], "endurance": 600}},
                 {"at": 3000, "lose": "U1"}, {"at": 4000, "land": "U2"},
                 {"at": 5000, "linkLoss": {"vehicle": "U1", "seconds": 7.5}}]
                """, ", \"home\": [-100, 50]");
        Scenario s = ((LoadResult.Loaded<Scenario>) r).value();
        assertThat(s.fleet().get(0).home()).isEqualTo(Point.of(-100, 50));
        assertThat(s.fleet().get(1).home()).isEqualTo(Point.of(10, 0));
        assertThat(s.events()).extracting(e -> e.getClass().getSimpleName()).containsExactly("Lose", "Land", "LinkLoss", "Rejoin");
        ScenarioEvent.Rejoin j = (ScenarioEvent.Rejoin) s.events().get(3);
        assertThat(j.vehicle().position()).isEqualTo(Point.of(5, 5));
        assertThat(j.vehicle().tRem()).isEqualTo(600);
        assertThat(((ScenarioEvent.LinkLoss) s.events().get(2)).seconds()).isEqualTo(7.5);
    }

    @Test
    void unknownVehiclesRejoinsOfFlyingOnesAndBadLinkLossesAreRefusedWithTheirPath() throws IOException {
        assertThat(problems("""
                [{"at": 1000, "lose": "U9"},
                 {"at": 2000, "rejoin": {"vehicle": "U2", "position": [0, 0]}},
                 {"at": 3000, "linkLoss": {"vehicle": "U1", "seconds": -1}},
                 {"at": 4000, "lose": "U1"}, {"at": 5000, "land": "U1"}]
                """)).containsExactlyInAnyOrder(
                "$.events[0].lose: no vehicle \"U9\" in the fleet (known: U1, U2)",
                "$.events[1].rejoin.vehicle: vehicle U2 is not lost or landed before 2000 ms; only such a vehicle rejoins",
                "$.events[2].linkLoss.seconds: value -1 out of range: must be in (0, 86400] s",
                "$.events[4].land: vehicle U1 is gone already (at 4000 ms)");
    }

    @Test
    void theAttritionScenarioLoads() {
        Scenario s = TestScenarios.load("attrition");
        assertThat(s.events()).filteredOn(e -> e instanceof ScenarioEvent.Lose).hasSize(1);
        assertThat(s.events()).filteredOn(e -> e instanceof ScenarioEvent.Rejoin).hasSize(1);
        assertThat(s.fleet().get(1).home()).isEqualTo(Point.of(600, -500));
    }

    /** The operator's "set home" as a scenario event: read, played, and refused with its path when wrong. */
    @Test
    void aHomeMovesAtItsTime() throws IOException {
        Scenario s = ((LoadResult.Loaded<Scenario>) load("[{\"at\": 2000, \"setHome\": {\"vehicle\": \"U2\", \"position\": [-40, 30]}}]", ""))
                .value();
        assertThat(s.events()).containsExactly(new ScenarioEvent.SetHome(org.uavta.model.AbsoluteTime.ofMillis(2000), "U2", Point.of(-40, 30)));
        org.uavta.model.OperationModel model = ScenarioModels.at(s, org.uavta.model.AbsoluteTime.ofMillis(2000));
        org.uavta.control.Controller c = new org.uavta.control.Controller(model, new org.uavta.planning.Planner(
                new org.uavta.planning.lns.NativeBackend()), org.uavta.control.ControllerConfig.builder()
                .limits(org.uavta.planning.SolveLimits.iterations(10, 1)).build(), new org.uavta.record.RunRecorder());
        ScenarioPlayer.play(s.events().get(0), c, null);
        assertThat(model.home("U2")).hasValue(Point.of(-40, 30));
        assertThat(problems("[{\"at\": 1000, \"setHome\": {\"vehicle\": \"U9\", \"position\": [0, 0]}},"
                + " {\"at\": 1000, \"setHome\": {\"vehicle\": \"U1\"}}]"))
                .anySatisfy(x -> assertThat(x).startsWith("$.events[0].setHome.vehicle: no vehicle \"U9\" in the fleet"))
                .anySatisfy(x -> assertThat(x).startsWith("$.events[1].setHome.position: "));
    }
}
