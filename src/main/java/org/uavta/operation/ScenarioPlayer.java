package org.uavta.operation;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.control.Controller;
import org.uavta.control.ControllerConfig;
import org.uavta.record.Journal;
import org.uavta.record.RunRecord;
import org.uavta.record.RunRecorder;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Vehicle;
import org.uavta.planning.PlanningBackend;
import org.uavta.sim.FlightSimulator;
import org.uavta.scenario.FleetEntry;
import org.uavta.json.InvalidInputException;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioEvent;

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
                          Optional<AbsoluteTime> until, boolean realtime, long sampleMillis, Progress progress, double speed,
                          org.uavta.sim.FixedWingDynamics dynamics) {

        /** Options whose fixed-wings the bundled simulator's kinematics fly. */
        public Options(PlanningBackend backend, ControllerConfig controller, FlightSimulator.Config simulator,
                       Optional<AbsoluteTime> until, boolean realtime, long sampleMillis, Progress progress, double speed) {
            this(backend, controller, simulator, until, realtime, sampleMillis, progress, speed, null);
        }

        /** The same options, with the fixed-wings {@code d} flies (null: the kinematics); the caller closes it. */
        public Options withDynamics(org.uavta.sim.FixedWingDynamics d) {
            return new Options(backend, controller, simulator, until, realtime, sampleMillis, progress, speed, d);
        }

        /** Options at the wall clock's own pace when real time. */
        public Options(PlanningBackend backend, ControllerConfig controller, FlightSimulator.Config simulator,
                       Optional<AbsoluteTime> until, boolean realtime, long sampleMillis, Progress progress) {
            this(backend, controller, simulator, until, realtime, sampleMillis, progress, 1.0);
        }

        public Options {
            if (!(speed > 0) || !Double.isFinite(speed)) {
                throw new IllegalArgumentException("speed (" + speed + ") must be > 0");
            }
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
        return play(s, o, null);
    }

    /** Plays the scenario, writing the operation journal to {@code journal} (null for none). */
    public static RunRecord play(Scenario s, Options o, Journal journal) {
        return play(Operation.of(s).journal(journal), o);
    }

    /** Plays the operation {@code b} puts together (fresh or restored) with the player's options, up to their end. */
    private static RunRecord play(Operation.Builder b, Options o) {
        try (Operation op = b.backend(o.backend()).controller(o.controller()).simulator(o.simulator()).dynamics(o.dynamics()).build()) {
            Scenario s = op.scenario();
            AbsoluteTime end = o.until().or(s::endAt).orElse(AbsoluteTime.ofMillis(DEFAULT_LIMIT_MS));
            try {
                loop(s, op.toPlay(), op.spawned(), o, op.sim(), op.recorder(), op.model(), op.controller(), end, op.journal());
            } finally {
                op.controller().finish();
            }
            return op.recorder().snapshot(op.sim().now(), op.model());
        }
    }

    /**
     * Starts the journal of a fresh run of {@code s} (null: none): the run's events go to it,
     * after an {@code Operation} entry with the scenario when it was read from JSON.
     *
     * @throws IllegalArgumentException if the journal holds entries already (an earlier run's)
     */
    public static void startJournal(Scenario s, RunRecorder recorder, Journal journal) {
        if (journal == null) {
            return;
        }
        if (!journal.wasEmpty()) {
            throw new IllegalArgumentException(journal.file() + " holds the journal of an earlier run: resume it, or journal to a new file");
        }
        recorder.journal(journal);
        s.source().ifPresent(tree -> journal.operation(AbsoluteTime.ZERO, tree));
    }

    /**
     * Connects the bundled simulator to the controller of a restored run and puts the fleet in
     * the air again: each vehicle where the journal last saw it, with the endurance it had left
     * (for a journal without it: the fleet's endurance less the time flown).
     */
    public static void connect(Restoration r, FlightSimulator sim, Controller c) {
        sim.setListener(c);
        for (FleetEntry f : r.scenario().fleet()) {
            Vehicle v = f.vehicle();
            // a journal without endurance: it counts from the vehicle's appearance
            double left = r.endurance().getOrDefault(f.id(), Math.max(0, v.tRem() - Math.max(0, r.at().secondsSince(r.scenario().spawnAt()))));
            sim.register(v.at(r.positions().getOrDefault(f.id(), v.position())).withRemaining(left));
            Double h = r.headings().get(f.id());
            if (h != null) {
                sim.setHeading(f.id(), h);
            }
            sim.spawn(f.id());
        }
        r.linksDownAfterRestart().forEach(sim::cutLink);
    }

    /**
     * The fleet appears at the scenario's {@code spawnAt}: each vehicle registers then (its
     * endurance counts from its appearance, not from time 0) and starts to fly.
     */
    public static void appear(Scenario s, FlightSimulator sim) {
        for (FleetEntry f : s.fleet()) {
            if (!sim.vehicles().contains(f.id())) {
                sim.register(f.vehicle());
            }
            sim.spawn(f.id());
        }
    }

    /** Once a second: the flown tracks into {@code recorder}, and the positions and endurance left into {@code journal} (null: none). */
    public static void sample(FlightSimulator sim, Controller controller, RunRecorder recorder, Journal journal, AbsoluteTime now) {
        Map<String, Point> where = new LinkedHashMap<>();
        Map<String, Double> left = new LinkedHashMap<>();
        Map<String, Double> headings = new LinkedHashMap<>();
        for (String v : sim.vehicles()) {
            if (!sim.gone(v)) {
                recorder.sample(v, now, sim.position(v));
                where.put(v, sim.position(v));
                left.put(v, controller.enduranceLeft(v, now));
                headings.put(v, sim.heading(v));
            }
        }
        if (journal != null) {
            journal.positions(now, where, left, headings);
        }
    }

    private static FlightSimulator.Config simulatorConfig(Scenario s, Options o) {
        return simulatorConfig(s, o.simulator());
    }

    /** The simulator's settings {@code c} with the scenario's world as its world. */
    public static FlightSimulator.Config simulatorConfig(Scenario s, FlightSimulator.Config c) {
        return new FlightSimulator.Config(c.stepMillis(), c.turnRateDegPerS(), c.acceptRadius(), c.loiterRadius(), s.world().xMin(),
                s.world().xMax(), s.world().yMin(), s.world().yMax());
    }

    /**
     * Goes on with a run that stopped (a crash, a kill) from what its journal says, with the
     * journal alone: see {@link Restoration}. The scenario's later events are played; what the
     * resumed run records goes to {@code journal} (null for none), after a {@code Resumed} entry.
     *
     * @throws InvalidInputException if the journal holds no scenario, or its entries do not fit it
     */
    public static RunRecord resume(Options o, Journal.Read read, Journal journal) throws InvalidInputException {
        return resume(Restoration.of(read), o, read, journal);
    }

    /**
     * Goes on with a run of {@code s} that stopped, from what its journal says (see
     * {@link Restoration}); the journal must be of a run of {@code s}.
     *
     * @throws InvalidInputException if the journal is of no run of this scenario (another scenario, a task or vehicle it does not have)
     */
    public static RunRecord resume(Scenario s, Options o, Journal.Read read, Journal journal) throws InvalidInputException {
        return resume(Restoration.of(read, Optional.of(s)), o, read, journal);
    }

    /** Goes on with the restored run {@code r} of the journal {@code read} in the bundled simulator. */
    public static RunRecord resume(Restoration r, Options o, Journal.Read read, Journal journal) {
        return play(Operation.restored(r, read).journal(journal), o);
    }

    /**
     * Plays one timed event of a scenario on the controller and the simulator, on the simulation
     * thread. A fault that does not apply now (the vehicle is already gone, or still flying for a
     * rejoin) is said and skipped.
     */
    public static void play(ScenarioEvent e, Controller controller, FlightSimulator sim) {
        try {
            if (e instanceof ScenarioEvent.AddMission a) {
                controller.addMission(a.mission(), a.priority(), a.stability());
            } else if (e instanceof ScenarioEvent.EndMission m) {
                controller.endMission(m.missionId());
            } else if (e instanceof ScenarioEvent.AddZone z) {
                controller.addZone(z.zone());
            } else if (e instanceof ScenarioEvent.EndZone z) {
                controller.endZone(z.zoneId());
            } else if (e instanceof ScenarioEvent.SetWind w) {
                sim.setWind(w.wind());
                controller.setWind(w.wind());
            } else if (e instanceof ScenarioEvent.Lose l) {
                sim.lose(l.vehicleId());
            } else if (e instanceof ScenarioEvent.Land l) {
                controller.sendHome(l.vehicleId(), "it must land");
            } else if (e instanceof ScenarioEvent.LinkLoss l) {
                sim.cutLink(l.vehicleId(), l.seconds());
            } else if (e instanceof ScenarioEvent.Rejoin r) {
                sim.rejoin(r.vehicle());
            } else if (e instanceof ScenarioEvent.SetHome h) {
                controller.setHome(h.vehicleId(), h.home());
            }
        } catch (IllegalArgumentException ex) {
            if (e instanceof ScenarioEvent.AddMission || e instanceof ScenarioEvent.EndMission || e instanceof ScenarioEvent.AddZone
                    || e instanceof ScenarioEvent.EndZone) {
                throw ex;
            }
            LOG.warn("{} at {} skipped: {}", e.getClass().getSimpleName(), e.at(), ex.getMessage());
        }
    }

    private static void loop(Scenario s, List<ScenarioEvent> toPlay, boolean alreadySpawned, Options o, FlightSimulator sim,
                             RunRecorder recorder, OperationModel model, Controller controller, AbsoluteTime end, Journal journal) {
        Deque<ScenarioEvent> events = new ArrayDeque<>(toPlay);
        boolean spawned = alreadySpawned;
        long wall0 = System.nanoTime();
        long sim0 = sim.now().millis();
        long lastSample = -o.sampleMillis();
        while (sim.now().isBefore(end)) {
            AbsoluteTime now = sim.now();
            if (!spawned && !now.isBefore(s.spawnAt())) {
                ScenarioPlayer.appear(s, sim);
                spawned = true;
            }
            while (!events.isEmpty() && !events.peekFirst().at().isAfter(now)) {
                play(events.pollFirst(), controller, sim);
            }
            controller.tick(now);
            if (now.millis() - lastSample >= o.sampleMillis()) {
                lastSample = now.millis();
                if (spawned) {
                    sample(sim, controller, recorder, journal, now);
                }
                int total = model.tasks().size();
                int done = total - model.openTasks().size();
                o.progress().update(now, done, total, recorder.replanningCount());
            }
            // a mission that grows with time (a patrol) goes on until it is ended: its next period may lie beyond the plan-ahead limit
            if (events.isEmpty() && !controller.busy() && !controller.homeward() && model.openTasks().isEmpty() && controller.tracking().isEmpty()
                    && !model.missions().isEmpty() && model.missions().stream().noneMatch(m -> m.mission().growsWithTime())) {
                LOG.info("everything done at {}", now);
                break;
            }
            sim.step();
            if (o.realtime()) {
                long due = wall0 + (long) ((sim.now().millis() - sim0) * 1_000_000L / o.speed());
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
