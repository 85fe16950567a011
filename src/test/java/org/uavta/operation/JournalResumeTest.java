package org.uavta.operation;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.Optional;
import java.util.Set;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.uavta.TestScenarios;
import org.uavta.control.ControllerConfig;
import org.uavta.record.Journal;
import org.uavta.record.RunEvent;
import org.uavta.record.RunRecord;
import org.uavta.model.AbsoluteTime;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.lns.NativeBackend;
import org.uavta.sim.FlightSimulator;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.json.InvalidInputException;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioLoader;

/** The operation journal: what it holds, how a cut one reads, and a run resumed from it at any point. */
class JournalResumeTest {

    @TempDir
    Path dir;

    private static ScenarioPlayer.Options options(Optional<AbsoluteTime> until) {
        return new ScenarioPlayer.Options(new NativeBackend(), ControllerConfig.thesis(SolveLimits.iterations(300, 7)),
                FlightSimulator.Config.DEFAULT, until, false, 1000, ScenarioPlayer.Progress.NONE);
    }

    @Test
    void aLastLineCutByACrashIsSkippedAndABrokenLineBeforeItIsAnError() throws Exception {
        Path j = dir.resolve("j.jsonl");
        Files.writeString(j, "{\"type\":\"VehicleRegistered\",\"at\":0,\"vehicleId\":\"U1\"}\n{\"type\":\"TaskStarted\",\"at\":1200,\"ta");
        Journal.Read r = Journal.read(j);
        assertThat(r.entries()).hasSize(1);
        assertThat(r.cutLine()).isEqualTo(2);
        assertThat(r.lastMillis()).isZero();
        // appending after a cut line starts a line of its own
        try (Journal w = Journal.open(j, 0, System::nanoTime)) {
            w.resumed(AbsoluteTime.ofMillis(5000), "j.jsonl");
        }
        assertThat(Journal.read(j).ofType("Resumed")).hasSize(1);
        Files.writeString(j, "{\"type\":\"VehicleRegistered\",\"at\":0}\nnot json\n{\"type\":\"VehicleRegistered\",\"at\":0}\n");
        assertThatThrownBy(() -> Journal.read(j)).isInstanceOf(IllegalArgumentException.class).hasMessageStartingWith(j + ":2: not a journal entry");
        // read strictly: a key twice, or a second object on the line, is no entry
        Files.writeString(j, "{\"type\":\"VehicleRegistered\",\"at\":0,\"at\":900}\n{\"type\":\"VehicleRegistered\",\"at\":0}\n");
        assertThatThrownBy(() -> Journal.read(j)).hasMessageStartingWith(j + ":1: not a journal entry").hasMessageContaining("Duplicate field 'at'");
        Files.writeString(j, "{\"type\":\"VehicleRegistered\",\"at\":0} {\"type\":\"Ended\",\"at\":5}\n{\"type\":\"VehicleRegistered\",\"at\":0}\n");
        assertThatThrownBy(() -> Journal.read(j)).hasMessageStartingWith(j + ":1: not a journal entry").hasMessageContaining("Trailing token");
    }

    @Test
    void theJournalHoldsRegistrationsCommandsFaultsTasksPlansAndPositions() throws Exception {
        Path j = dir.resolve("attrition.jsonl");
        try (Journal w = Journal.open(j, 0, System::nanoTime)) {
            ScenarioPlayer.play(TestScenarios.load("attrition"), options(Optional.of(AbsoluteTime.ofMillis(170_000))), w);
        }
        Journal.Read r = Journal.read(j);
        for (String type : new String[]{"VehicleRegistered", "MissionAdded", "ReplanningStarted", "PlanApplied", "Plan", "TaskStarted",
                "TaskCompleted", "TaskEnded", "VehicleLost", "VehicleSentHome", "VehicleRejoined", "Position"}) {
            assertThat(r.ofType(type)).as(type).isNotEmpty();
        }
        long last = -1;
        for (JsonNode e : r.entries()) {
            assertThat(e.path("at").asLong()).as("in time order: %s", e).isGreaterThanOrEqualTo(last - 15_000);
            last = Math.max(last, e.path("at").asLong());
        }
    }

    /** attrition.json played to {@code stopMs} with its journal in {@code j}, and the journal read back. */
    private static Journal.Read stoppedAt(Path j, long stopMs) throws java.io.IOException {
        try (Journal w = Journal.open(j, 0, System::nanoTime)) {
            ScenarioPlayer.play(TestScenarios.load("attrition"), options(Optional.of(AbsoluteTime.ofMillis(stopMs))), w);
        }
        return Journal.read(j);
    }

    /** No entry is stamped after the moment it was written: a replanning cut short by the run's end says so at the end, not at its offset. */
    @Test
    void noEntryIsStampedLaterThanTheRunWent() throws Exception {
        Journal.Read read = stoppedAt(dir.resolve("j.jsonl"), 70_000);
        assertThat(read.entries()).allSatisfy(e -> assertThat(e.path("at").asLong()).as("%s", e).isLessThanOrEqualTo(70_000));
        assertThat(read.ofType("PlanDiscarded")).isNotEmpty();
    }

    /**
     * A replanning's entry is written when its plan comes, stamped with the time it was asked
     * for: a journal whose last line is one resumes from the latest time the journal records,
     * and the endurance journaled before that time is spent up to it.
     */
    @Test
    void aJournalEndingInAReplanningResumesFromItsLatestTime() throws Exception {
        Path j = dir.resolve("j.jsonl");
        Journal.Read read = stoppedAt(j, 70_000);
        JsonNode early = read.ofType("Replanning").get(0);
        long latest = read.entries().stream().mapToLong(e -> e.path("at").asLong()).max().orElseThrow();
        assertThat(early.path("at").asLong()).isLessThan(latest - 10_000);
        Files.writeString(j, early + "\n", java.nio.file.StandardOpenOption.APPEND);
        Journal.Read cut = Journal.read(j);
        assertThat(cut.lastMillis()).isEqualTo(latest);
        Restoration r = Restoration.of(cut);
        assertThat(r.at().millis()).isEqualTo(latest);
        long lastSeen = cut.ofType("Position").get(cut.ofType("Position").size() - 1).path("at").asLong();
        double journaled = cut.ofType("Position").get(cut.ofType("Position").size() - 1).path("vehicles").path("UAV_3").get(2).asDouble();
        assertThat(r.endurance().get("UAV_3")).isCloseTo(journaled - (latest - lastSeen) / 1000.0, org.assertj.core.data.Offset.offset(1e-9));
    }

    /** A run stopped at any point goes on from its journal: its books are straight, nothing is done twice, every goal is met. */
    @ParameterizedTest
    @ValueSource(longs = {30_000, 70_000, 125_000, 160_000})
    void aRunStoppedAnywhereGoesOnFromItsJournal(long stopMs) throws Exception {
        Scenario s = TestScenarios.load("attrition");
        Path j = dir.resolve("j.jsonl");
        Journal.Read before = stoppedAt(j, stopMs);
        Set<String> done = new HashSet<>();
        before.ofType("TaskEnded").stream().filter(e -> e.path("outcome").asText().startsWith("DONE"))
                .forEach(e -> done.add(e.path("taskId").asText()));
        RunRecord resumed;
        try (Journal w = Journal.open(j, 0, System::nanoTime)) {
            resumed = ScenarioPlayer.resume(s, options(Optional.empty()), before, w);
        }
        RunResult run = new RunResult(s, resumed);
        RunAssert.assertThat(run).everyPlanIsValid().booksAreStraight().everyMissionMetItsGoal().neverInNoFlyZone()
                .nothingPlannedForVehiclesOut();
        long again = resumed.events().stream().filter(e -> e instanceof RunEvent.TaskCompleted c && done.contains(c.taskId())
                && c.at().millis() > before.lastMillis()).count();
        assertThat(again).as("tasks done before the stop and again after").isZero();
        assertThat(resumed.replannings().get(0).reason()).startsWith("resumed from the journal");
    }

    /**
     * A vehicle whose link was down when the run stopped stays out after the restart until it
     * is heard again: the resumed run's first plan gives it nothing, and its link comes back when
     * the scenario's link loss ends (UAV_4: the attrition scenario's link loss made 60 s long,
     * 150-210 s, taken out for its silence at 155 s; the run stopped at 175 s).
     */
    @Test
    void aVehicleWhoseLinkWasDownStaysOutUntilItIsHeard() throws Exception {
        Path file = dir.resolve("attrition-long-link-loss.json");
        java.nio.file.Files.writeString(file, java.nio.file.Files.readString(TestScenarios.path("attrition"))
                .replace("\"seconds\": 12", "\"seconds\": 60"));
        Scenario s = ScenarioLoader.load(file).orElseThrow();
        Path j = dir.resolve("link.jsonl");
        try (Journal w = Journal.open(j, 0, System::nanoTime)) {
            ScenarioPlayer.play(s, options(Optional.of(AbsoluteTime.ofMillis(175_000))), w);
        }
        Journal.Read before = Journal.read(j);
        assertThat(before.lastMillis()).isLessThan(210_000);
        assertThat(before.ofType("VehicleLost")).anyMatch(e -> e.path("vehicleId").asText().equals("UAV_4"));
        RunRecord resumed;
        try (Journal w = Journal.open(j, 0, System::nanoTime)) {
            resumed = ScenarioPlayer.resume(s, options(Optional.empty()), before, w);
        }
        RunRecord.Replanning first = resumed.replannings().stream().filter(r -> r.reason().startsWith("resumed from the journal"))
                .findFirst().orElseThrow();
        assertThat(first.plan().orElseThrow().route("UAV_4")).as("the first plan after the restart").isEmpty();
        assertThat(resumed.events()).anySatisfy(e -> {
            assertThat(e).isInstanceOfSatisfying(RunEvent.LinkRestored.class, l -> {
                assertThat(l.vehicleId()).isEqualTo("UAV_4");
                assertThat(l.at().millis()).isBetween(210_000L, 212_000L);
            });
        });
        RunAssert.assertThat(new RunResult(s, resumed)).everyPlanIsValid().booksAreStraight().nothingPlannedForVehiclesOut();
    }

    /**
     * A patrol makes its periods as time goes on, also after the scenario's last event: a run
     * stopped then goes on, the journal's task endings applied to the periods made by their time.
     */
    @ParameterizedTest
    @org.junit.jupiter.params.provider.CsvSource({"patrol, 280000", "replan, 150000", "replan, 290000"})
    void aPatrolStoppedAfterItsLastEventGoesOn(String name, long stopMs) throws Exception {
        Scenario s = TestScenarios.load(name);
        Path j = dir.resolve(name + ".jsonl");
        try (Journal w = Journal.open(j, 0, System::nanoTime)) {
            ScenarioPlayer.play(s, options(Optional.of(AbsoluteTime.ofMillis(stopMs))), w);
        }
        Journal.Read before = Journal.read(j);
        RunRecord resumed;
        try (Journal w = Journal.open(j, 0, System::nanoTime)) {
            resumed = ScenarioPlayer.resume(s, options(Optional.empty()), before, w);
        }
        RunAssert.assertThat(new RunResult(s, resumed)).everyPlanIsValid().booksAreStraight();
    }

    /**
     * The report of a resumed run is the report of the whole operation: the missions added, the
     * replannings and plans applied, the hand-overs and faults before the restart are in its
     * events and its summary, its replannings go on numbering from the last one before it.
     */
    @Test
    void aResumedRunReportsTheWholeOperation() throws Exception {
        Scenario s = TestScenarios.load("attrition");
        Path j = dir.resolve("j.jsonl");
        Journal.Read before = stoppedAt(j, 70_000);
        RunRecord first = ScenarioPlayer.play(s, options(Optional.of(AbsoluteTime.ofMillis(70_000))), null);
        RunRecord resumed = ScenarioPlayer.resume(s, options(Optional.empty()), before, null);
        java.util.function.Function<RunRecord, java.util.List<String>> beforeStop = r -> r.events().stream()
                .filter(e -> e.at().millis() < before.lastMillis() && !(e instanceof RunEvent.TasksLeftOut))
                .map(org.uavta.record.RunEventJson::toTree).map(Object::toString).sorted().toList();
        assertThat(beforeStop.apply(resumed)).as("the events before the restart").isEqualTo(beforeStop.apply(first));
        assertThat(resumed.events()).anyMatch(e -> e instanceof RunEvent.MissionAdded).anyMatch(e -> e instanceof RunEvent.VehicleLost);
        assertThat(resumed.earlier()).extracting(RunRecord.ReplanningDigest::generation)
                .isEqualTo(first.replannings().stream().map(RunRecord.Replanning::generation).toList());
        assertThat(resumed.earlier()).extracting(RunRecord.ReplanningDigest::applied)
                .isEqualTo(first.replannings().stream().map(RunRecord.Replanning::applied).toList());
        long last = first.replannings().get(first.replannings().size() - 1).generation();
        assertThat(resumed.replannings()).isNotEmpty().allMatch(r -> r.generation() > last);
        org.uavta.report.RunSummary sum = org.uavta.report.RunSummary.of(s, resumed);
        assertThat(sum.replannings()).hasSize(first.replannings().size() + resumed.replannings().size());
        RunAssert.assertThat(new RunResult(s, resumed)).everyPlanIsValid().booksAreStraight();
    }

    /** The journal alone is enough: it holds the scenario, and a run resumed into a new file can be resumed from that file alone. */
    @Test
    void theJournalAloneIsEnoughAndTheEnduranceLeftGoesOn() throws Exception {
        Scenario s = TestScenarios.load("attrition");
        Path j = dir.resolve("j.jsonl");
        Journal.Read first = stoppedAt(j, 70_000);
        assertThat(first.operation()).contains(s.source().orElseThrow());
        Restoration r = Restoration.of(first);
        assertThat(r.scenario().fleet()).isEqualTo(s.fleet());
        assertThat(r.scenario().events()).isEqualTo(s.events());
        // UAV_3 has 120 s of endurance from its appearance at 5 s, journaled once a second up to 70 s
        assertThat(r.endurance().get("UAV_3")).isBetween(120 - 65.0, 120 - 63.0);
        Path j2 = dir.resolve("j2.jsonl");
        try (Journal w = Journal.open(j2, 0, System::nanoTime)) {
            ScenarioPlayer.resume(ScenarioPlayer.Options.virtual(new NativeBackend(), ControllerConfig.thesis(SolveLimits.iterations(300, 7))),
                    first, w);
        }
        // stopped again? no: the second run went to the scenario's end; resume its journal once more from its own last entry
        Journal.Read second = Journal.read(j2);
        assertThat(second.operation()).isPresent();
        assertThat(second.ofType("Resumed")).hasSize(1);
        assertThat(second.entries().size()).isGreaterThan(first.entries().size());
        Set<String> done = new HashSet<>();
        second.ofType("TaskEnded").stream().filter(e -> e.path("outcome").asText().startsWith("DONE"))
                .forEach(e -> assertThat(done.add(e.path("taskId").asText())).as("done once: %s", e).isTrue());
        RunRecord again = ScenarioPlayer.resume(options(Optional.empty()), second, null);
        RunAssert.assertThat(new RunResult(s, again)).everyPlanIsValid().booksAreStraight().everyMissionMetItsGoal();
    }

    @Test
    void aJournalOfAnotherScenarioOrOfAnEarlierRunIsRefused() throws Exception {
        Path j = dir.resolve("j.jsonl");
        Journal.Read read = stoppedAt(j, 20_000);
        assertThatThrownBy(() -> ScenarioPlayer.resume(TestScenarios.load("tracking"), options(Optional.empty()), read, null))
                .isInstanceOf(InvalidInputException.class).hasMessageContaining(j + ": $: the journal records a run of scenario \"attrition\"");
        try (Journal w = Journal.open(j, 0, System::nanoTime)) {
            assertThatThrownBy(() -> ScenarioPlayer.play(TestScenarios.load("attrition"), options(Optional.of(AbsoluteTime.ofMillis(9_000))), w))
                    .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("holds the journal of an earlier run");
        }
        Path bare = dir.resolve("bare.jsonl");
        Files.writeString(bare, "{\"type\":\"VehicleRegistered\",\"at\":0,\"vehicleId\":\"UAV_1\"}\n");
        assertThatThrownBy(() -> Restoration.of(Journal.read(bare))).isInstanceOf(InvalidInputException.class)
                .hasMessageContaining("holds no \"Operation\" entry");
    }

    /** A vehicle on its way home when the run stopped flies home and lands in the resumed run. */
    @Test
    void aVehicleOnItsWayHomeGoesOnHomeAfterTheRestart() throws Exception {
        Scenario s = TestScenarios.load("attrition");
        Path j = dir.resolve("j.jsonl");
        // UAV_3 is sent home at 104.0 s and lands at 106.9 s
        Journal.Read before = stoppedAt(j, 105_500);
        assertThat(before.ofType("VehicleSentHome")).as("UAV_3 sent home before the stop").isNotEmpty();
        assertThat(before.ofType("VehicleLanded")).as("and not landed yet").isEmpty();
        Restoration r = Restoration.of(before);
        assertThat(r.homeward()).containsOnlyKeys("UAV_3");
        RunRecord resumed = ScenarioPlayer.resume(options(Optional.empty()), before, null);
        assertThat(resumed.events()).filteredOn(e -> e instanceof RunEvent.VehicleSentHome h && h.vehicleId().equals("UAV_3")
                && h.why().endsWith("again after the restart")).hasSize(1);
        assertThat(resumed.events()).filteredOn(e -> e instanceof RunEvent.VehicleLanded l && l.vehicleId().equals("UAV_3")).hasSize(1);
        RunAssert.assertThat(new RunResult(s, resumed)).everyPlanIsValid().booksAreStraight().nothingPlannedForVehiclesOut();
    }
}
