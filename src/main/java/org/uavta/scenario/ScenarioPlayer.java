package org.uavta.scenario;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.Objects;
import java.util.Optional;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.control.Controller;
import org.uavta.control.ControllerConfig;
import org.uavta.control.RunRecord;
import org.uavta.control.RunRecorder;
import org.uavta.decompose.StandardDecomposer;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.OperationModel;
import org.uavta.planning.Planner;
import org.uavta.planning.PlanningBackend;
import org.uavta.sim.FlightSimulator;

/**
 * Plays a scenario in the bundled simulator (the thesis' ScenarioPlayer): registers the
 * fleet, spawns it at its time, plays the operator's timed actions, and runs the controller
 * until the scenario's end, or earlier when every task is done and nothing is left to
 * happen (no operator action to come, no replanning under way, no target being tracked).
 */
public final class ScenarioPlayer {

    private static final Logger LOG = LoggerFactory.getLogger(ScenarioPlayer.class);

    /** Runs longer than this stop, if neither the scenario nor the options give an end. */
    public static final long DEFAULT_LIMIT_MS = 3_600_000;

    /**
     * How to play.
     *
     * @param backend      the planning backend
     * @param controller   the controller's settings
     * @param simulator    the simulator's settings (the scenario's world bounds replace its world)
     * @param until        stop at this time at the latest (else the scenario's endAt)
     * @param realtime     pace the simulation to the wall clock
     * @param sampleMillis trajectory sampling period
     * @param progress     told of the simulated time and counts as the run goes (may be a no-op)
     */
    public record Options(PlanningBackend backend, ControllerConfig controller, FlightSimulator.Config simulator,
                          Optional<AbsoluteTime> until, boolean realtime, long sampleMillis, Progress progress) {
        public Options {
            Objects.requireNonNull(backend, "backend");
            Objects.requireNonNull(controller, "controller");
            Objects.requireNonNull(simulator, "simulator");
            Objects.requireNonNull(until, "until");
            Objects.requireNonNull(progress, "progress");
            if (sampleMillis < 1) {
                throw new IllegalArgumentException("sampleMillis (" + sampleMillis + ") must be >= 1");
            }
        }

        /** Virtual time with a reproducible controller and the default simulator. */
        public static Options virtual(PlanningBackend backend, ControllerConfig controller) {
            return new Options(backend, controller, FlightSimulator.Config.DEFAULT, Optional.empty(), false, 1000, Progress.NONE);
        }
    }

    /** Told how a run goes. */
    @FunctionalInterface
    public interface Progress {
        /** Nothing. */
        Progress NONE = (t, done, total, replannings) -> {
        };

        /** Called about once per simulated second. */
        void update(AbsoluteTime now, int tasksDone, int tasksTotal, int replannings);
    }

    private ScenarioPlayer() {
    }

    /** Plays the scenario and returns what happened. */
    public static RunRecord play(Scenario s, Options o) {
        FlightSimulator.Config sc = new FlightSimulator.Config(o.simulator().stepMillis(), o.simulator().turnRateDegPerS(),
                o.simulator().acceptRadius(), o.simulator().loiterRadius(), s.world().xMin(), s.world().xMax(),
                s.world().yMin(), s.world().yMax());
        FlightSimulator sim = new FlightSimulator(sc);
        RunRecorder recorder = new RunRecorder();
        OperationModel model = new OperationModel(s.constants(), StandardDecomposer.standard());
        AbsoluteTime end = o.until().or(s::endAt).orElse(AbsoluteTime.ofMillis(DEFAULT_LIMIT_MS));
        try (Planner planner = new Planner(o.backend())) {
            Controller controller = new Controller(model, planner, o.controller(), recorder);
            controller.attach(sim);
            sim.setListener(controller);
            s.fleet().forEach(f -> sim.register(f.vehicle()));
            s.fleet().forEach(f -> controller.setHome(f.id(), f.home()));
            try {
                loop(s, o, sim, recorder, model, controller, end);
            } finally {
                controller.finish();
            }
            return recorder.snapshot(sim.now(), model);
        }
    }

    /** A fault that does not apply now (the vehicle is already gone, or still flying for a rejoin) is said and skipped. */
    private static void play(ScenarioEvent e, Runnable r) {
        try {
            r.run();
        } catch (IllegalArgumentException ex) {
            LOG.warn("{} at {} skipped: {}", e.getClass().getSimpleName(), e.at(), ex.getMessage());
        }
    }

    private static void loop(Scenario s, Options o, FlightSimulator sim, RunRecorder recorder, OperationModel model,
                             Controller controller, AbsoluteTime end) {
        Deque<ScenarioEvent> events = new ArrayDeque<>(s.events());
        boolean spawned = false;
        long wall0 = System.nanoTime();
        long lastSample = -o.sampleMillis();
        while (sim.now().isBefore(end)) {
            AbsoluteTime now = sim.now();
            if (!spawned && !now.isBefore(s.spawnAt())) {
                s.fleet().forEach(f -> sim.spawn(f.id()));
                spawned = true;
            }
            while (!events.isEmpty() && !events.peekFirst().at().isAfter(now)) {
                ScenarioEvent e = events.pollFirst();
                if (e instanceof ScenarioEvent.AddMission a) {
                    controller.addMission(a.mission(), a.priority());
                } else if (e instanceof ScenarioEvent.EndMission m) {
                    controller.endMission(m.missionId());
                } else if (e instanceof ScenarioEvent.AddZone z) {
                    controller.addZone(z.zone());
                } else if (e instanceof ScenarioEvent.EndZone z) {
                    controller.endZone(z.zoneId());
                } else if (e instanceof ScenarioEvent.Lose l) {
                    sim.lose(l.vehicleId());
                } else if (e instanceof ScenarioEvent.Land l) {
                    play(l, () -> controller.sendHome(l.vehicleId(), "it must land"));
                } else if (e instanceof ScenarioEvent.LinkLoss l) {
                    sim.cutLink(l.vehicleId(), l.seconds());
                } else if (e instanceof ScenarioEvent.Rejoin r) {
                    play(r, () -> sim.rejoin(r.vehicle()));
                }
            }
            controller.tick(now);
            if (now.millis() - lastSample >= o.sampleMillis()) {
                lastSample = now.millis();
                if (spawned) {
                    for (String v : sim.vehicles()) {
                        if (!sim.gone(v)) {
                            recorder.sample(v, now, sim.position(v));
                        }
                    }
                }
                int total = model.tasks().size();
                int done = total - model.openTasks().size();
                o.progress().update(now, done, total, recorder.replanningCount());
            }
            if (events.isEmpty() && !controller.busy() && !controller.homeward() && model.openTasks().isEmpty() && controller.tracking().isEmpty()
                    && !model.missions().isEmpty()) {
                LOG.info("everything done at {}", now);
                break;
            }
            sim.step();
            if (o.realtime()) {
                long due = wall0 + sim.now().millis() * 1_000_000L;
                long wait = due - System.nanoTime();
                if (wait > 0) {
                    try {
                        Thread.sleep(wait / 1_000_000L, (int) (wait % 1_000_000L));
                    } catch (InterruptedException ex) {
                        Thread.currentThread().interrupt();
                        break;
                    }
                }
            }
        }
    }
}
