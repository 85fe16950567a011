package org.uavta.operation;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.function.Consumer;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.uavta.control.Controller;
import org.uavta.control.ControllerConfig;
import org.uavta.record.Journal;
import org.uavta.record.RunEvent;
import org.uavta.record.RunEventJson;
import org.uavta.record.RunRecord;
import org.uavta.record.RunRecorder;
import org.uavta.control.Simulator;
import org.uavta.record.TaskOutcome;
import org.uavta.decompose.StandardDecomposer;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Task;
import org.uavta.model.TaskState;
import org.uavta.model.TrackTask;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanJson;
import org.uavta.planning.Planner;
import org.uavta.scenario.FleetEntry;
import org.uavta.json.InputProblem;
import org.uavta.json.InvalidInputException;
import org.uavta.json.LoadResult;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioEvent;
import org.uavta.scenario.ScenarioLoader;
import org.uavta.scenario.ScenarioModels;

/**
 * An operation as its journal says it was when it stopped (a crash, a kill): the restart of the
 * controller. The journal alone is enough: its {@code Operation} entry holds the scenario flown
 * and its {@code Command} entries what the operator did beside it.
 *
 * <p>{@link #of} rebuilds the operation model at the journal's last entry: the missions, ends
 * and zones up to then; the tasks done, missed or dropped by then stay so, with their times and
 * vehicles (a task done before its mission was ended stays done); hand-overs made again with the
 * same task ids; the vehicles' last positions and endurance left; who tracks what; who is out.
 * {@link #controller} then builds a controller on it for any {@link Simulator} and replans from
 * where the vehicles are; {@link #later} are the scenario's events still to play.
 *
 * @param scenario    the scenario as played: its events and the operator's commands from the journal
 * @param at          when the run stopped (the journal's last entry), where the restored run goes on
 * @param model       the operation model at {@code at}
 * @param positions   each vehicle's last journaled position
 * @param endurance   each vehicle's last journaled endurance left, s (none for a journal that has none)
 * @param outcomes    how each task that ended had ended (the journal's {@code TaskEnded} entries)
 * @param trackers    vehicle id to the tracking mission it holds and the target's last known place
 * @param out         the vehicles out of the operation at {@code at} (lost, landed), with why
 * @param homeward    the vehicles on their way home at {@code at} (sent home, not landed yet), with why: sent home again
 * @param missionEnds the journal's {@code MissionEnded} entries
 * @param unheard     the vehicles whose link was down at {@code at} (taken out for their silence, not heard since),
 *                    with when they were taken out: out again until they are heard
 * @param events      every event journaled before the restart, in the journal's order: the resumed run reports them
 * @param replannings every replanning journaled before the restart (the last entry of each generation), with its
 *                    plan if it was applied
 * @param headings    each vehicle's last journaled heading, radians counter-clockwise from east (none for a journal without)
 */
public record Restoration(Scenario scenario, AbsoluteTime at, OperationModel model, Map<String, Point> positions,
                          Map<String, Double> endurance, List<JsonNode> outcomes, Map<String, Map.Entry<String, Point>> trackers,
                          Map<String, String> out, Map<String, String> homeward, List<JsonNode> missionEnds,
                          Map<String, AbsoluteTime> unheard, List<RunEvent> events, List<RunRecord.ReplanningDigest> replannings,
                          Map<String, Double> headings) {

    /**
     * The restoration of the run a journal records, from the journal alone.
     *
     * @throws InvalidInputException naming the journal: it has no {@code Operation} entry (a journal of
     *                               a scenario made in code), or its entries do not fit the scenario
     */
    public static Restoration of(Journal.Read read) throws InvalidInputException {
        return of(read, Optional.empty());
    }

    /**
     * The restoration of the run of {@code given} (or, if empty, of the scenario the journal
     * holds) that {@code read} records.
     *
     * @throws InvalidInputException naming the journal: it records another scenario than {@code given},
     *                               or names a task or vehicle the scenario does not have
     */
    public static Restoration of(Journal.Read read, Optional<Scenario> given) throws InvalidInputException {
        String name = read.file().toString();
        Scenario s = asPlayed(read, given);
        AbsoluteTime t = AbsoluteTime.ofMillis(Math.max(read.lastMillis(), s.spawnAt().millis()));
        OperationModel model = new OperationModel(s.constants(), StandardDecomposer.standard());
        try {
            return rebuild(s, read, model, t);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(List.of(new InputProblem(name, "$", e.getMessage())));
        }
    }

    /**
     * The scenario as it was played: the journal's own (or {@code given}, which must be the
     * same), with the operator's commands of the journal among its events.
     */
    static Scenario asPlayed(Journal.Read read, Optional<Scenario> given) throws InvalidInputException {
        String name = read.file().toString();
        Optional<JsonNode> recorded = read.operation();
        List<JsonNode> commands = read.ofType("Command");
        if (recorded.isEmpty() && given.isEmpty()) {
            throw new InvalidInputException(List.of(new InputProblem(name, "$", "the journal holds no \"Operation\" entry"
                    + " (the scenario flown): give the scenario it is of")));
        }
        if (recorded.isPresent() && given.isPresent() && given.get().source().isPresent()
                && !recorded.get().equals(given.get().source().get())) {
            throw new InvalidInputException(List.of(new InputProblem(name, "$", "the journal records a run of scenario \""
                    + recorded.get().path("name").asText() + "\" as it was when that run started, not the scenario \"" + given.get().name()
                    + "\" given (or it was changed since): resume with the journal alone")));
        }
        if (recorded.isEmpty() && commands.isEmpty()) {
            return given.get();
        }
        JsonNode base = recorded.or(() -> given.get().source()).orElseThrow(() -> new InvalidInputException(List.of(new InputProblem(name,
                "$", "the journal holds operator commands, but the scenario given was made in code: its events cannot take them"))));
        if (commands.isEmpty() && given.isPresent() && given.get().source().isPresent()) {
            return given.get();
        }
        ObjectNode tree = (ObjectNode) base.deepCopy();
        ArrayNode events = tree.withArray("events");
        commands.forEach(c -> events.add(c.get("event")));
        LoadResult<Scenario> r = ScenarioLoader.read(name + " (its scenario and commands)", tree, null);
        if (r instanceof LoadResult.Rejected<Scenario> rej) {
            throw new InvalidInputException(rej.problems());
        }
        return ((LoadResult.Loaded<Scenario>) r).value();
    }

    /**
     * The links the scenario's {@code linkLoss} events keep down past the restart: per vehicle,
     * for how many seconds more; a simulator that plays the scenario cuts them again.
     */
    public Map<String, Double> linksDownAfterRestart() {
        Map<String, Double> down = new LinkedHashMap<>();
        for (ScenarioEvent e : scenario.events()) {
            if (e instanceof ScenarioEvent.LinkLoss l && !l.at().isAfter(at)) {
                double left = l.at().plusSeconds(l.seconds()).secondsSince(at);
                if (left > 0) {
                    down.merge(l.vehicleId(), left, Math::max);
                }
            }
        }
        return down;
    }

    /** The scenario's events after the restart, still to play. */
    public List<ScenarioEvent> later() {
        return scenario.events().stream().filter(e -> e.at().isAfter(at)).toList();
    }

    /**
     * A controller that goes on with the operation on {@code sim}: it takes over the rebuilt
     * model, the records of what was done go into {@code recorder} (with their events and the
     * tracks flown), the vehicles that tracked track again, those that were out are out again,
     * those on their way home are sent home again, and a replanning starts at the next tick.
     * What happens from then on goes to {@code journal} (null for none) after its
     * {@code Resumed} entry; a journal other than the one read first gets the entries read, so
     * that it can be resumed from alone.
     *
     * @param connect connects the simulator to the controller (its listener) and registers every
     *                vehicle of the fleet where it is now, with the endurance it has left
     */
    public Controller controller(Simulator sim, Planner planner, ControllerConfig config, RunRecorder recorder, Journal journal,
                                 Journal.Read read, Consumer<Controller> connect) {
        Controller controller = new Controller(model, planner, config, recorder);
        controller.attach(sim);
        // the reserve stays a share of the endurance at take-off (the fleet's, or a rejoin's)
        scenario.fleet().forEach(f -> controller.setFullEndurance(f.id(), f.vehicle().tRem()));
        scenario.events().stream().filter(e -> !e.at().isAfter(at) && e instanceof ScenarioEvent.Rejoin)
                .map(e -> ((ScenarioEvent.Rejoin) e).vehicle()).forEach(v -> controller.setFullEndurance(v.id(), v.tRem()));
        // the homes the operator moved before the restart
        scenario.events().stream().filter(e -> !e.at().isAfter(at) && e instanceof ScenarioEvent.SetHome)
                .map(e -> (ScenarioEvent.SetHome) e).forEach(h -> controller.setHome(h.vehicleId(), h.home()));
        connect.accept(controller);
        sim.setNoFlyZones(model.zones());
        sim.setWind(model.wind());
        controller.adopt(trackers, "resumed from the journal at " + at);
        // the task records as they ended (the events that said so are among those replayed below)
        outcomes.forEach(e -> {
            String id = e.path("taskId").asText();
            TaskOutcome how = TaskOutcome.valueOf(e.path("outcome").asText());
            AbsoluteTime when = AbsoluteTime.ofMillis(e.path("at").asLong());
            if (how == TaskOutcome.DONE || how == TaskOutcome.DONE_LATE) {
                recorder.started(id, when);
                recorder.completed(id, e.path("vehicleId").asText(), when, how, e.path("why").asText());
            } else {
                recorder.ended(id, how, when, e.path("why").asText());
            }
        });
        // the report of the whole operation: what happened before the restart, and its replannings
        events.forEach(recorder::event);
        replannings.forEach(recorder::earlier);
        controller.continueGenerations(replannings.stream().mapToLong(RunRecord.ReplanningDigest::generation).max().orElse(0));
        // the tracks flown before the restart, as the journal saw them once a second
        for (JsonNode p : read.ofType("Position")) {
            AbsoluteTime when = AbsoluteTime.ofMillis(p.path("at").asLong());
            p.path("vehicles").properties().forEach(f -> recorder.sample(f.getKey(), when,
                    Point.of(f.getValue().get(0).asDouble(), f.getValue().get(1).asDouble())));
        }
        if (journal != null) {
            if (!journal.writesTo(read.file())) {
                journal.copy(read.entries());
            }
            recorder.journal(journal);
            journal.resumed(at, read.file().toString());
        }
        out.forEach(controller::outBeforeRestart);
        unheard.forEach(controller::unheardBeforeRestart);
        homeward.forEach((v, why) -> controller.sendHome(v, why + ", again after the restart"));
        return controller;
    }

    /**
     * Builds {@code model} as it was at {@code t}: the scenario's missions, ends and zones up to
     * then and, in time order between them, the journal's task endings and hand-overs.
     */
    private static Restoration rebuild(Scenario s, Journal.Read read, OperationModel model, AbsoluteTime t) {
        Map<String, JsonNode> ended = replay(s, read, model, t);
        Map<String, Point> positions = new LinkedHashMap<>();
        Map<String, Double> endurance = new LinkedHashMap<>();
        Map<String, Double> headings = new LinkedHashMap<>();
        lastSeen(read, t, positions, endurance, headings);
        List<RunEvent> events = events(read);
        Faults at = faults(events, model, positions);
        for (String v : concat(at.out().keySet(), at.homeward().keySet())) {
            if (s.fleet().stream().noneMatch(f -> f.id().equals(v))) {
                throw new IllegalArgumentException("the journal names vehicle " + v + ", which is not in the fleet of " + s.name());
            }
        }
        return new Restoration(s, t, model, positions, endurance, List.copyOf(ended.values()), at.trackers(), at.out(), at.homeward(),
                read.ofType("MissionEnded"), at.unheard(), events, replannings(read), headings);
    }

    /**
     * Plays the scenario's events up to {@code t} on {@code model} and, in time order between them,
     * the journal's task endings and hand-overs; the entries of the tasks ended, by task.
     */
    private static Map<String, JsonNode> replay(Scenario s, Journal.Read read, OperationModel model, AbsoluteTime t) {
        model.advanceTo(s.spawnAt().isAfter(t) ? t : s.spawnAt());
        // the fleet joins the model as it did in the run (registrations, losses, rejoins): the missions are
        // decomposed for the vehicles there were, as they were when the run decomposed them
        s.fleet().forEach(f -> model.setHome(f.id(), f.home()));
        List<ScenarioEvent> played = s.events().stream().filter(e -> !e.at().isAfter(t)).toList();
        List<JsonNode> journal = read.entries().stream().filter(e -> MODEL_ENTRIES.contains(e.path("type").asText())).toList();
        Map<String, JsonNode> ended = new LinkedHashMap<>();
        int k = 0;
        long step = org.uavta.sim.FlightSimulator.Config.DEFAULT.stepMillis();
        for (int i = 0; i <= played.size(); i++) {
            // the run plays an event at its first step at or after its time, after what that step reported
            long until = i < played.size() ? Math.floorDiv(played.get(i).at().millis() + step - 1, step) * step : Long.MAX_VALUE;
            for (; k < journal.size() && (journal.get(k).path("at").asLong() < until
                    || journal.get(k).path("at").asLong() == until && reportedByTheStep(journal.get(k))); k++) {
                // the model at the entry's time: a patrol makes its periods as time goes on, also after the last event
                AbsoluteTime when = AbsoluteTime.ofMillis(journal.get(k).path("at").asLong());
                if (!when.isAfter(t)) {
                    advance(model, when, s);
                }
                apply(s, journal.get(k), model, ended);
            }
            if (i < played.size()) {
                ScenarioEvent e = played.get(i);
                advance(model, e.at(), s);
                ScenarioModels.apply(model, e);
            }
        }
        advance(model, t, s);
        return ended;
    }

    /**
     * Where each vehicle was last journaled, with the endurance it had left (spent on up to
     * {@code t}) and its heading, into the maps given.
     */
    private static void lastSeen(Journal.Read read, AbsoluteTime t, Map<String, Point> positions, Map<String, Double> endurance,
                                 Map<String, Double> headings) {
        for (JsonNode p : read.ofType("Position")) {
            p.path("vehicles").properties().forEach(f -> {
                JsonNode v = f.getValue();
                String where = "the journal's Position entry at " + p.path("at").asLong() + " ms, vehicle " + f.getKey();
                if (!v.isArray() || v.size() < 2 || v.size() > 4 || !v.get(0).isNumber() || !v.get(1).isNumber()
                        || v.size() > 2 && !v.get(2).isNumber() || v.size() > 3 && !v.get(3).isNumber()) {
                    throw new IllegalArgumentException(where + ": " + v + " is not [x, y], [x, y, endurance left] or [x, y, endurance left,"
                            + " heading] in numbers");
                }
                double x = v.get(0).asDouble();
                double y = v.get(1).asDouble();
                if (!Double.isFinite(x) || !Double.isFinite(y)) {
                    throw new IllegalArgumentException(where + ": position " + v + " is not finite");
                }
                positions.put(f.getKey(), Point.of(x, y));
                if (v.size() > 2) {
                    double left = v.get(2).asDouble();
                    if (!(left >= 0) || !Double.isFinite(left)) {
                        throw new IllegalArgumentException(where + ": endurance left " + v.get(2) + " s must be finite and >= 0");
                    }
                    // still flying from the entry's time to the restart's: spent meanwhile
                    endurance.put(f.getKey(), Math.max(0, left - t.secondsSince(AbsoluteTime.ofMillis(p.path("at").asLong()))));
                }
                if (v.size() > 3) {
                    double h = v.get(3).asDouble();
                    if (!Double.isFinite(h)) {
                        throw new IllegalArgumentException(where + ": heading " + v.get(3) + " is not finite");
                    }
                    headings.put(f.getKey(), h);
                }
            });
        }
    }

    /**
     * The fault state at the restart, from the events before it: who tracked what, who was out
     * (and why), on the way home (and why), unheard since when.
     */
    private record Faults(Map<String, Map.Entry<String, Point>> trackers, Map<String, String> out, Map<String, String> homeward,
                          Map<String, AbsoluteTime> unheard) {
    }

    private static Faults faults(List<RunEvent> events, OperationModel model, Map<String, Point> positions) {
        Map<String, Map.Entry<String, Point>> trackers = new LinkedHashMap<>();
        Map<String, String> out = new LinkedHashMap<>();
        Map<String, String> homeward = new LinkedHashMap<>();
        Map<String, AbsoluteTime> unheard = new LinkedHashMap<>();
        for (RunEvent e : events) {
            if (e instanceof RunEvent.TrackingStarted ts) {
                Point where = model.tasksOf(ts.missionId()).stream().filter(x -> x instanceof TrackTask).map(Task::start)
                        .reduce((a, b) -> b).orElse(positions.getOrDefault(ts.vehicleId(), Point.of(0, 0)));
                trackers.put(ts.vehicleId(), Map.entry(ts.missionId(), where));
            } else if (e instanceof RunEvent.TrackingHandedOver h) {
                trackers.remove(h.fromVehicle());
            } else if (e instanceof RunEvent.MissionEnded m) {
                trackers.values().removeIf(x -> x.getKey().equals(m.missionId()));
            } else if (e instanceof RunEvent.VehicleLost l) {
                // one whose link was down is heard again after the restart, or taken out again by its silence
                if (!l.why().startsWith("link lost")) {
                    out.put(l.vehicleId(), "out before the restart: " + l.why());
                    homeward.remove(l.vehicleId());
                    unheard.remove(l.vehicleId());
                } else {
                    unheard.put(l.vehicleId(), l.at());
                }
                trackers.remove(l.vehicleId());
            } else if (e instanceof RunEvent.VehicleSentHome h) {
                homeward.put(h.vehicleId(), h.why());
                trackers.remove(h.vehicleId());
            } else if (e instanceof RunEvent.VehicleLanded l) {
                homeward.remove(l.vehicleId());
                unheard.remove(l.vehicleId());
                out.put(l.vehicleId(), "out before the restart: landed at home");
            } else if (e instanceof RunEvent.VehicleRejoined || e instanceof RunEvent.LinkRestored) {
                String v = e instanceof RunEvent.VehicleRejoined r ? r.vehicleId() : ((RunEvent.LinkRestored) e).vehicleId();
                out.remove(v);
                homeward.remove(v);
                unheard.remove(v);
            }
        }
        return new Faults(trackers, out, homeward, unheard);
    }

    /**
     * The events the journal holds, read back; but for the tasks left out where a run stopped
     * (its end, {@code --until}): they are open again in the run that goes on.
     */
    private static List<RunEvent> events(Journal.Read read) {
        List<RunEvent> events = new ArrayList<>();
        read.entries().forEach(e -> RunEventJson.fromTree(e).filter(x -> !(x instanceof RunEvent.TasksLeftOut)).ifPresent(events::add));
        return events;
    }

    /** The replannings the journal holds: the last entry of each generation, with the plan applied. */
    private static List<RunRecord.ReplanningDigest> replannings(Journal.Read read) {
        Map<Long, Plan> plans = new LinkedHashMap<>();
        for (JsonNode p : read.ofType("Plan")) {
            try {
                plans.put(p.path("generation").asLong(), PlanJson.fromTree(p.path("plan")));
            } catch (RuntimeException e) {
                throw new IllegalArgumentException("the Plan entry at " + p.path("at").asText() + " ms holds no plan: " + e.getMessage());
            }
        }
        Map<Long, JsonNode> last = new java.util.TreeMap<>();
        read.ofType("Replanning").forEach(n -> last.put(n.path("generation").asLong(), n));
        List<RunRecord.ReplanningDigest> out = new ArrayList<>();
        last.forEach((g, n) -> out.add(Journal.replanning(n, n.path("applied").asBoolean() ? Optional.ofNullable(plans.get(g))
                : Optional.empty())));
        return out;
    }

    /**
     * Moves the model forward to {@code to} as the run did, in steps no longer than the plan-ahead
     * limit: a patrol makes each period once the time is within that limit of its start, and
     * never one that ended before the time it is asked at, so a jump past a period would lose it.
     */
    private static void advance(OperationModel model, AbsoluteTime to, Scenario s) {
        long step = Math.max(1000, (long) (s.constants().planAheadLimit() * 1000));
        // at least once: at the same time, a vehicle that joined or left decomposes the missions again, as the run's tick did
        do {
            long next = Math.min(to.millis(), model.now().millis() + step);
            model.advanceTo(AbsoluteTime.ofMillis(Math.max(next, model.now().millis())));
        } while (to.isAfter(model.now()));
    }

    private static List<String> concat(java.util.Collection<String> a, java.util.Collection<String> b) {
        List<String> all = new ArrayList<>(a);
        all.addAll(b);
        return all;
    }

    /**
     * Whether an entry is one the simulator's step reports (a task done, a vehicle appearing or
     * heard again), which the run records before it plays the scenario's events of that time;
     * everything else at that time comes of the events or of the controller's tick after them.
     */
    private static boolean reportedByTheStep(JsonNode e) {
        return switch (e.path("type").asText()) {
            case "TaskEnded" -> e.path("outcome").asText().startsWith("DONE");
            case "VehicleRegistered", "LinkRestored" -> true;
            default -> false;
        };
    }

    /** The journal entries that change the model: task ends, hand-overs, and the fleet joining and leaving it. */
    private static final java.util.Set<String> MODEL_ENTRIES = java.util.Set.of("TaskEnded", "TrackingHandedOver", "VehicleRegistered",
            "VehicleRejoined", "LinkRestored", "VehicleLost", "VehicleSentHome");

    /** The vehicle {@code id} as it joined the operation by {@code at}: as it rejoined last, or as the fleet has it. */
    private static org.uavta.model.Vehicle joined(Scenario s, String id, long at) {
        org.uavta.model.Vehicle v = s.fleet().stream().filter(f -> f.id().equals(id)).findFirst().map(FleetEntry::vehicle)
                .orElseThrow(() -> new IllegalArgumentException("the journal names vehicle " + id + ", which is not in the fleet of "
                        + s.name()));
        for (ScenarioEvent e : s.events()) {
            if (e instanceof ScenarioEvent.Rejoin r && r.vehicle().id().equals(id) && r.at().millis() <= at) {
                v = r.vehicle();
            }
        }
        return v;
    }

    /** One journal entry applied to the model: a task's end, the track task a hand-over made, a vehicle joining or leaving. */
    private static void apply(Scenario s, JsonNode e, OperationModel model, Map<String, JsonNode> ended) {
        String type = e.path("type").asText();
        String vehicle = e.path("vehicleId").asText();
        if (List.of("VehicleRegistered", "VehicleRejoined", "LinkRestored").contains(type)) {
            model.putVehicle(joined(s, vehicle, e.path("at").asLong()));
            return;
        }
        if (List.of("VehicleLost", "VehicleSentHome").contains(type)) {
            joined(s, vehicle, e.path("at").asLong());
            model.removeVehicle(vehicle);
            return;
        }
        if (type.equals("TrackingHandedOver")) {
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
}
