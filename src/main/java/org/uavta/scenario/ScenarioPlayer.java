package org.uavta.scenario;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;

import com.fasterxml.jackson.databind.JsonNode;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.control.Controller;
import org.uavta.control.ControllerConfig;
import org.uavta.control.Journal;
import org.uavta.control.RunRecord;
import org.uavta.control.RunEvent;
import org.uavta.control.RunRecorder;
import org.uavta.control.TaskOutcome;
import org.uavta.decompose.StandardDecomposer;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Task;
import org.uavta.model.TaskState;
import org.uavta.model.TrackTask;
import org.uavta.model.Vehicle;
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
                          Optional<AbsoluteTime> until, boolean realtime, long sampleMillis, Progress progress, double speed) {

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
        FlightSimulator sim = new FlightSimulator(simulatorConfig(s, o));
        RunRecorder recorder = new RunRecorder();
        if (journal != null) {
            recorder.journal(journal);
        }
        OperationModel model = new OperationModel(s.constants(), StandardDecomposer.standard());
        AbsoluteTime end = o.until().or(s::endAt).orElse(AbsoluteTime.ofMillis(DEFAULT_LIMIT_MS));
        try (Planner planner = new Planner(o.backend())) {
            Controller controller = new Controller(model, planner, o.controller(), recorder);
            controller.attach(sim);
            sim.setListener(controller);
            s.fleet().forEach(f -> sim.register(f.vehicle()));
            s.fleet().forEach(f -> controller.setHome(f.id(), f.home()));
            try {
                loop(s, s.events(), false, o, sim, recorder, model, controller, end, journal);
            } finally {
                controller.finish();
            }
            return recorder.snapshot(sim.now(), model);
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
     * Goes on with a run of {@code s} that stopped (a crash, a kill) from what its journal says:
     * the operation as it was at the journal's last entry (the missions, ends and zones of the
     * scenario up to then; the tasks done, missed or dropped by then stay so, with their times and
     * vehicles; trackings go on), the vehicles where they last were with the endurance they had
     * left, those out of the operation out again; then the controller replans from there and the
     * scenario's later events are played. What the resumed run records goes to {@code journal}
     * (null for none), after a {@code Resumed} entry.
     *
     * @throws InvalidInputException if the journal is of no run of this scenario (a task or vehicle it names is unknown)
     */
    public static RunRecord resume(Scenario s, Options o, Journal.Read read, Journal journal) throws InvalidInputException {
        AbsoluteTime t = AbsoluteTime.ofMillis(Math.max(read.lastMillis(), s.spawnAt().millis()));
        OperationModel model = new OperationModel(s.constants(), StandardDecomposer.standard());
        Restored r;
        try {
            r = Restored.of(s, read, model, t);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(List.of(new InputProblem("journal", "$", e.getMessage())));
        }
        FlightSimulator sim = new FlightSimulator(simulatorConfig(s, o), t);
        RunRecorder recorder = new RunRecorder();
        AbsoluteTime end = o.until().or(s::endAt).orElse(AbsoluteTime.ofMillis(DEFAULT_LIMIT_MS));
        try (Planner planner = new Planner(o.backend())) {
            Controller controller = new Controller(model, planner, o.controller(), recorder);
            controller.attach(sim);
            sim.setListener(controller);
            sim.setNoFlyZones(model.zones());
            for (FleetEntry f : s.fleet()) {
                Vehicle v = f.vehicle();
                double left = Math.max(0, v.tRem() - t.millis() / 1000.0);
                sim.register(v.at(r.positions().getOrDefault(f.id(), v.position())).withRemaining(left));
                controller.setHome(f.id(), f.home());
                sim.spawn(f.id());
            }
            controller.adopt(r.trackers(), "resumed from the journal at " + t);
            // what was done, missed and dropped before goes into this run's record, with its events
            r.outcomes().forEach(e -> {
                String id = e.path("taskId").asText();
                TaskOutcome how = TaskOutcome.valueOf(e.path("outcome").asText());
                AbsoluteTime at = AbsoluteTime.ofMillis(e.path("at").asLong());
                String v = e.path("vehicleId").asText();
                if (how == TaskOutcome.DONE || how == TaskOutcome.DONE_LATE) {
                    recorder.started(id, at);
                    recorder.completed(id, v, at, how, e.path("why").asText());
                    recorder.event(new RunEvent.TaskStarted(at, id, v));
                    recorder.event(new RunEvent.TaskCompleted(at, id, v, how == TaskOutcome.DONE_LATE));
                } else {
                    recorder.ended(id, how, at, e.path("why").asText());
                    if (how == TaskOutcome.MISSED) {
                        recorder.event(new RunEvent.TasksMissed(at, List.of(id), e.path("why").asText()));
                    }
                }
            });
            for (JsonNode e : read.ofType("MissionEnded")) {
                List<String> dropped = new java.util.ArrayList<>();
                e.path("droppedTaskIds").forEach(x -> dropped.add(x.asText()));
                recorder.event(new RunEvent.MissionEnded(AbsoluteTime.ofMillis(e.path("at").asLong()), e.path("missionId").asText(), dropped));
            }
            if (journal != null) {
                recorder.journal(journal);
                journal.resumed(t, journal.file().toString());
            }
            r.out().forEach(controller::outBeforeRestart);
            List<ScenarioEvent> later = s.events().stream().filter(e -> e.at().isAfter(t)).toList();
            try {
                loop(s, later, true, o, sim, recorder, model, controller, end, journal);
            } finally {
                controller.finish();
            }
            return recorder.snapshot(sim.now(), model);
        }
    }

    /** What a journal says the operation was when it stopped. */
    record Restored(Map<String, Point> positions, List<JsonNode> outcomes, Map<String, Map.Entry<String, Point>> trackers,
                    Map<String, String> out) {

        /**
         * Builds {@code model} as it was at {@code t}: the scenario's missions, ends and zones up to
         * then and, in time order between them, the journal's task endings and hand-overs (a task
         * done before its mission was ended stays done).
         */
        static Restored of(Scenario s, Journal.Read read, OperationModel model, AbsoluteTime t) {
            model.advanceTo(s.spawnAt().isAfter(t) ? t : s.spawnAt());
            s.fleet().forEach(f -> {
                model.putVehicle(f.vehicle());
                model.setHome(f.id(), f.home());
            });
            List<ScenarioEvent> played = s.events().stream().filter(e -> !e.at().isAfter(t)).toList();
            List<JsonNode> journal = read.entries().stream()
                    .filter(e -> List.of("TaskEnded", "TrackingHandedOver").contains(e.path("type").asText())).toList();
            Map<String, JsonNode> ended = new LinkedHashMap<>();
            int k = 0;
            for (int i = 0; i <= played.size(); i++) {
                long until = i < played.size() ? played.get(i).at().millis() : Long.MAX_VALUE;
                for (; k < journal.size() && journal.get(k).path("at").asLong() <= until; k++) {
                    apply(s, journal.get(k), model, ended);
                }
                if (i < played.size()) {
                    ScenarioEvent e = played.get(i);
                    if (e.at().isAfter(model.now())) {
                        model.advanceTo(e.at());
                    }
                    ScenarioModels.apply(model, e);
                }
            }
            if (t.isAfter(model.now())) {
                model.advanceTo(t);
            }
            return of(s, read, model, List.copyOf(ended.values()));
        }

        /** One journal entry applied to the model: a task's end, or the track task a hand-over made. */
        private static void apply(Scenario s, JsonNode e, OperationModel model, Map<String, JsonNode> ended) {
            if (e.path("type").asText().equals("TrackingHandedOver")) {
                String mission = e.path("missionId").asText();
                Task last = model.tasksOf(mission).stream().filter(k -> k instanceof TrackTask).reduce((a, b) -> b)
                        .orElseThrow(() -> new IllegalArgumentException("the journal hands over a tracking of " + mission
                                + ", which the scenario " + s.name() + " has no track task of"));
                Task fresh = model.handOverTracking(last.id(), last.start());
                if (!fresh.id().equals(e.path("newTaskId").asText())) {
                    throw new IllegalArgumentException("the journal's hand-over made task " + e.path("newTaskId").asText()
                            + "; made again it is " + fresh.id());
                }
                return;
            }
            String id = e.path("taskId").asText();
            if (e.path("outcome").asText().equals(TaskOutcome.LEFT_OUT.name())) {
                // left out when a run stopped (its end, --until): open again in the run that goes on
                return;
            }
            Task task = model.task(id).orElseThrow(() -> new IllegalArgumentException("the journal names task " + id
                    + ", which the scenario " + s.name() + " does not make by then: a journal of another run?"));
            ended.putIfAbsent(id, e);
            TaskOutcome how = TaskOutcome.valueOf(e.path("outcome").asText());
            if (task.isOpen() && (how == TaskOutcome.DONE || how == TaskOutcome.DONE_LATE)) {
                model.setState(id, TaskState.COMPLETED);
            } else if (task.isOpen() && how == TaskOutcome.MISSED) {
                model.dropTasks(List.of(id));
            }
        }

        private static Restored of(Scenario s, Journal.Read read, OperationModel model, List<JsonNode> outcomes) {
            Map<String, Point> positions = new LinkedHashMap<>();
            for (JsonNode p : read.ofType("Position")) {
                p.path("vehicles").fields().forEachRemaining(f -> positions.put(f.getKey(),
                        Point.of(f.getValue().get(0).asDouble(), f.getValue().get(1).asDouble())));
            }
            Map<String, Map.Entry<String, Point>> trackers = new LinkedHashMap<>();
            Map<String, String> out = new LinkedHashMap<>();
            for (JsonNode e : read.entries()) {
                String type = e.path("type").asText();
                String v = e.path("vehicleId").asText();
                switch (type) {
                    case "TrackingStarted" -> {
                        String mission = e.path("missionId").asText();
                        Point at = model.tasksOf(mission).stream().filter(k -> k instanceof TrackTask).map(Task::start)
                                .reduce((a, b) -> b).orElse(positions.getOrDefault(v, Point.of(0, 0)));
                        trackers.put(v, Map.entry(mission, at));
                    }
                    case "TrackingHandedOver" -> trackers.remove(e.path("fromVehicle").asText());
                    case "MissionEnded" -> trackers.values().removeIf(m -> m.getKey().equals(e.path("missionId").asText()));
                    case "VehicleLost" -> {
                        // one whose link was down is heard again after the restart, or taken out again by its silence
                        if (!e.path("why").asText().startsWith("link lost")) {
                            out.put(v, "out before the restart: " + e.path("why").asText());
                        }
                        trackers.remove(v);
                    }
                    case "VehicleSentHome" -> {
                        out.put(v, "out before the restart: sent home (" + e.path("why").asText() + ")");
                        trackers.remove(v);
                    }
                    case "VehicleRejoined", "LinkRestored" -> out.remove(v);
                    default -> {
                    }
                }
            }
            for (String v : out.keySet()) {
                if (s.fleet().stream().noneMatch(f -> f.id().equals(v))) {
                    throw new IllegalArgumentException("the journal names vehicle " + v + ", which is not in the fleet of " + s.name());
                }
            }
            return new Restored(positions, outcomes, trackers, out);
        }
    }

    /**
     * Plays one timed event of a scenario on the controller and the simulator, on the simulation
     * thread. A fault that does not apply now (the vehicle is already gone, or still flying for a
     * rejoin) is said and skipped.
     */
    public static void play(ScenarioEvent e, Controller controller, FlightSimulator sim) {
        try {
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
                controller.sendHome(l.vehicleId(), "it must land");
            } else if (e instanceof ScenarioEvent.LinkLoss l) {
                sim.cutLink(l.vehicleId(), l.seconds());
            } else if (e instanceof ScenarioEvent.Rejoin r) {
                sim.rejoin(r.vehicle());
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
                s.fleet().forEach(f -> sim.spawn(f.id()));
                spawned = true;
            }
            while (!events.isEmpty() && !events.peekFirst().at().isAfter(now)) {
                play(events.pollFirst(), controller, sim);
            }
            controller.tick(now);
            if (now.millis() - lastSample >= o.sampleMillis()) {
                lastSample = now.millis();
                if (spawned) {
                    Map<String, Point> where = new LinkedHashMap<>();
                    for (String v : sim.vehicles()) {
                        if (!sim.gone(v)) {
                            recorder.sample(v, now, sim.position(v));
                            where.put(v, sim.position(v));
                        }
                    }
                    if (journal != null) {
                        journal.positions(now, where);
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
