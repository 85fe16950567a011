package org.uavta.decompose;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Set;
import java.util.stream.Collectors;

import org.junit.jupiter.api.Test;
import org.uavta.TestScenarios;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.FlightTask;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Task;
import org.uavta.model.TrackTask;
import org.uavta.model.VisitTask;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioModels;

/** The decomposition reproduces the counts of the thesis' chapter 8. */
class ThesisDecompositionTest {

    private static OperationModel modelAfterAllEvents(String name) {
        Scenario s = TestScenarios.load(name);
        return ScenarioModels.at(s, AbsoluteTime.ofMillis(Long.MAX_VALUE / 2));
    }

    @Test
    void mappingM1GivesFourStripsOfThreeFlightsAt91Metres() {
        List<Task> tasks = modelAfterAllEvents("mapping").tasksOf("M1");
        assertThat(tasks).hasSize(12).allMatch(t -> t instanceof FlightTask f && f.reversible() && !f.window().hasDeadline());
        Set<Double> strips = tasks.stream().map(t -> ((FlightTask) t).a().y()).collect(Collectors.toSet());
        assertThat(strips).containsExactlyInAnyOrder(-387.5, -262.5, -137.5, -12.5);
        for (Task t : tasks) {
            FlightTask f = (FlightTask) t;
            assertThat(f.height()).isCloseTo(91.4, within(0.1));
            assertThat(f.length()).isCloseTo(700.0 / 3, within(1e-6));
            assertThat(f.a().y()).isEqualTo(f.b().y());
        }
    }

    @Test
    void searchS1GivesOneStripPerUavAllStartingAtTheSameTime() {
        Scenario s = TestScenarios.load("search");
        List<Task> tasks = modelAfterAllEvents("search").tasksOf("S1");
        assertThat(tasks).hasSize(4).hasSize(s.fleet().size());
        for (Task t : tasks) {
            FlightTask f = (FlightTask) t;
            assertThat(f.reversible()).isFalse();
            assertThat(f.a().x()).isEqualTo(150.0);
            assertThat(f.b().x()).isEqualTo(550.0);
            // t_start 70000 ms on the simulation timeline; deadline: 400 m at the slowest v_opt, 15 m/s
            assertThat(f.window().delay().seconds()).isEqualTo(70.0);
            assertThat(f.window().deadline().seconds()).isCloseTo(70.0 + 400.0 / 15.0, within(1e-9));
        }
    }

    @Test
    void measurementME1GivesTwentyFiveVisitsIncludingTheOneUnderUav1() {
        List<Task> tasks = modelAfterAllEvents("measurement").tasksOf("ME1");
        assertThat(tasks).hasSize(25).allMatch(t -> t instanceof VisitTask v && v.duration() == 8.0 && v.height() == 100.0);
        assertThat(tasks).anyMatch(t -> ((VisitTask) t).at().equals(Point.of(0, -50)));
    }

    @Test
    void stressVariantsAreSquareGrids() {
        for (int n = 6; n <= 9; n++) {
            List<Task> tasks = modelAfterAllEvents("measurement-" + n * n).tasksOf("ME1");
            assertThat(tasks).as("measurement-%d", n * n).hasSize(n * n);
        }
    }

    @Test
    void patrolP1GivesFourSegmentsPerPeriodWithThePeriodAsWindow() {
        Scenario s = TestScenarios.load("patrol");
        List<Task> tasks = modelAfterAllEvents("patrol").tasksOf("P1");
        // added at 6 s; periods starting before 6 + PLAN_AHEAD_LIMIT (150 s): at 6, 56 and 106 s
        assertThat(s.constants().planAheadLimit()).isEqualTo(150.0);
        assertThat(tasks).hasSize(12);
        for (int k = 0; k < 3; k++) {
            int period = k;
            List<Task> inPeriod = tasks.stream().filter(t -> t.id().startsWith("P1.k" + period + ".")).toList();
            assertThat(inPeriod).hasSize(4);
            for (Task t : inPeriod) {
                assertThat(t.window().delay().seconds()).isEqualTo(6.0 + 50 * k);
                assertThat(t.window().deadline().seconds()).isEqualTo(56.0 + 50 * k);
                assertThat(((FlightTask) t).reversible()).isTrue();
            }
        }
    }

    @Test
    void patrolGrowsAsTimeMovesOn() {
        Scenario s = TestScenarios.load("patrol");
        OperationModel m = ScenarioModels.at(s, AbsoluteTime.ofMillis(6000));
        assertThat(m.tasksOf("P1")).hasSize(12);
        List<Task> added = m.advanceTo(AbsoluteTime.ofMillis(60_000));
        // 60 + 150 = 210 s: the periods at 156 and 206 s join
        assertThat(added).hasSize(8).allMatch(t -> t.id().startsWith("P1.k3.") || t.id().startsWith("P1.k4."));
        assertThat(m.advanceTo(AbsoluteTime.ofMillis(60_000))).isEmpty();
    }

    @Test
    void eachTrackingMissionIsOneTrackTask() {
        OperationModel m = modelAfterAllEvents("tracking");
        for (String id : List.of("T1", "T2")) {
            List<Task> tasks = m.tasksOf(id);
            assertThat(tasks).hasSize(1);
            TrackTask t = (TrackTask) tasks.get(0);
            assertThat(t.window().deadline().seconds()).isEqualTo(40.0);
        }
        assertThat(((TrackTask) m.tasksOf("T1").get(0)).targetMinSpeed()).isEqualTo(12.0);
    }

    @Test
    void endingAMissionDropsItsOpenTasks() {
        OperationModel m = modelAfterAllEvents("replan");
        int patrol = m.tasksOf("P1").size();
        assertThat(m.removeMission("T1")).hasSize(1);
        // the ended mission's task stays in the model, for the record, as dropped
        assertThat(m.openTasks()).hasSize(patrol);
        assertThat(m.tasksOf("T1")).singleElement().extracting(Task::state).isEqualTo(org.uavta.model.TaskState.DROPPED);
        assertThat(m.mission("T1")).isEmpty();
    }
}
