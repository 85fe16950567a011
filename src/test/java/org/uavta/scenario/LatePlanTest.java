package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.uavta.TestScenarios;
import org.uavta.control.Controller;
import org.uavta.control.ControllerConfig;
import org.uavta.record.RunEvent;
import org.uavta.record.RunRecord;
import org.uavta.record.RunRecorder;
import org.uavta.decompose.StandardDecomposer;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.OperationModel;
import org.uavta.planning.Objective;
import org.uavta.planning.Planner;
import org.uavta.planning.PlanningBackend;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.lns.NativeBackend;
import org.uavta.sim.FlightSimulator;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;
import org.uavta.operation.ScenarioPlayer;

/**
 * A plan that comes after its offset (real time, a planner slower than t_rep): made while one
 * set of tasks was being flown, applied when the vehicles have started others. The run is in
 * virtual time with a controller that does not wait for plans, and a backend held back until
 * the simulation is {@link #LATE_S} past the plan's offset, so that it is late by the same
 * amount in every run.
 */
class LatePlanTest {

    private static final double LATE_S = 15;

    /** A backend whose answers, once armed, wait for the test to let them go (or for their cancellation). */
    private static final class HeldBackend implements PlanningBackend {
        final PlanningBackend inner = new NativeBackend();
        volatile boolean armed;
        volatile CountDownLatch gate = new CountDownLatch(0);

        @Override
        public String name() {
            return inner.name();
        }

        @Override
        public PlanningOutcome solve(PlanningProblem problem, SolveLimits limits) {
            PlanningOutcome o = inner.solve(problem, limits);
            CountDownLatch g = gate;
            while (armed && !limits.cancellation().isCancelled()) {
                try {
                    if (g.await(10, TimeUnit.MILLISECONDS)) {
                        break;
                    }
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    break;
                }
            }
            return o;
        }
    }

    /** The tasks being flown after these events, with their vehicles. */
    private static Map<String, String> flying(List<RunEvent> events) {
        Map<String, String> flying = new HashMap<>();
        for (RunEvent e : events) {
            if (e instanceof RunEvent.TaskStarted t) {
                flying.put(t.taskId(), t.vehicleId());
            } else if (e instanceof RunEvent.TaskCompleted t) {
                flying.remove(t.taskId());
            } else if (e instanceof RunEvent.TaskAbandoned t) {
                flying.remove(t.taskId());
            }
        }
        return flying;
    }

    private static void awaitPlan(Controller c) throws InterruptedException {
        long until = System.nanoTime() + 30_000_000_000L;
        while (!c.planInHand() && System.nanoTime() < until) {
            Thread.sleep(1);
        }
        assertThat(c.planInHand()).as("the plan came within 30 s").isTrue();
    }

    @Test
    void aLatePlanNeverRestartsNorDuplicatesATaskBeingFlown() throws Exception {
        Scenario s = TestScenarios.load("patrol");
        HeldBackend backend = new HeldBackend();
        ControllerConfig config = new ControllerConfig(15, SolveLimits.iterations(200, 7), Objective.THESIS, ScenarioRuns.DEFAULT_TRAVEL,
                false, 40, 30, 7);
        FlightSimulator sim = new FlightSimulator(ScenarioPlayer.simulatorConfig(s, FlightSimulator.Config.DEFAULT));
        RunRecorder recorder = new RunRecorder();
        OperationModel model = new OperationModel(s.constants(), StandardDecomposer.standard());
        RunRecord record;
        double releasedAtOf;
        try (Planner planner = new Planner(backend)) {
            Controller c = new Controller(model, planner, config, recorder);
            c.attach(sim);
            sim.setListener(c);
            s.fleet().forEach(f -> c.setHome(f.id(), f.home()));
            Deque<ScenarioEvent> events = new ArrayDeque<>(s.events());
            boolean spawned = false;
            double heldUntil = Double.NaN;
            double releasedAt = Double.NaN;
            while (sim.now().isBefore(s.endAt().orElseThrow())) {
                AbsoluteTime now = sim.now();
                if (!spawned && !now.isBefore(s.spawnAt())) {
                    ScenarioPlayer.appear(s, sim);
                    spawned = true;
                }
                while (!events.isEmpty() && !events.peekFirst().at().isAfter(now)) {
                    ScenarioPlayer.play(events.pollFirst(), c, sim);
                }
                // from 100 s on, the next replanning's plan is held until 15 s past its offset
                if (now.millis() == 100_000) {
                    backend.gate = new CountDownLatch(1);
                    backend.armed = true;
                }
                List<RunEvent.ReplanningStarted> started = recorder.snapshot(now).events().stream()
                        .filter(e -> e instanceof RunEvent.ReplanningStarted r && r.at().millis() >= 100_000)
                        .map(e -> (RunEvent.ReplanningStarted) e).toList();
                if (backend.armed && !started.isEmpty() && Double.isNaN(heldUntil)) {
                    heldUntil = started.get(0).offset().millis() / 1000.0 + LATE_S;
                }
                // let it go at least 15 s late, once a vehicle is flying a task
                if (backend.armed && now.millis() / 1000.0 >= heldUntil && !flying(recorder.snapshot(now).events()).isEmpty()) {
                    releasedAt = now.millis() / 1000.0;
                    backend.armed = false;
                    backend.gate.countDown();
                    awaitPlan(c);
                }
                // every other plan comes in time: the run waits for it at its offset, as in virtual time
                if (!backend.armed && c.planDue().filter(o -> !o.isAfter(now)).isPresent()) {
                    awaitPlan(c);
                }
                c.tick(now);
                sim.step();
            }
            c.finish();
            record = recorder.snapshot(sim.now(), model);
            releasedAtOf = releasedAt;
        }
        double late = releasedAtOf;
        RunResult r = new RunResult(s, record);
        RunAssert.assertThat(r).everyPlanIsValid().booksAreStraight().noTaskFlownByTwoVehicles();
        // the held plan came late, and nothing that was being flown when it came was started again
        RunEvent.ReplanningStarted held = record.events().stream().filter(e -> e instanceof RunEvent.ReplanningStarted x
                && x.at().millis() >= 100_000).map(e -> (RunEvent.ReplanningStarted) e).findFirst().orElseThrow();
        assertThat(late).as("released %s s after its offset", LATE_S).isGreaterThanOrEqualTo(held.offset().millis() / 1000.0 + LATE_S);
        Map<String, String> flownAtLate = flying(record.events().stream().filter(e -> e.at().millis() / 1000.0 <= late).toList());
        assertThat(flownAtLate).as("tasks being flown when the late plan came").isNotEmpty();
        List<String> restarted = new ArrayList<>();
        for (RunEvent e : record.events()) {
            if (e.at().millis() / 1000.0 > late && (e instanceof RunEvent.TaskAbandoned a && flownAtLate.containsKey(a.taskId())
                    || e instanceof RunEvent.TaskStarted t && flownAtLate.containsKey(t.taskId()))) {
                restarted.add(e.toString());
            }
        }
        assertThat(restarted).as("tasks being flown when the late plan came, started again or abandoned").isEmpty();
        assertThat(flownAtLate.keySet()).allSatisfy(t -> assertThat(record.tasks().get(t).outcome()).as(t)
                .hasValueSatisfying(o -> assertThat(o.name()).startsWith("DONE")));
        assertThat(record.events()).as("the late plan is said").anyMatch(e -> e instanceof RunEvent.PlanDiscarded d
                && d.generation() == held.generation() && d.why().contains("late"));
    }
}
