package org.uavta.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import javax.imageio.ImageIO;
import javax.xml.parsers.DocumentBuilderFactory;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.uavta.TestScenarios;
import org.uavta.planning.PlanJson;
import picocli.CommandLine;

/** The command line through picocli's writers: exit codes 0, 1 and 2 each from a real case, help of every command. */
class CommandLineTest {

    @TempDir
    Path dir;

    record Run(int code, String out, String err) {
    }

    static Run run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.commandLine(new PrintWriter(out), new PrintWriter(err)).execute(args);
        return new Run(code, out.toString(), err.toString());
    }

    /** A tracking scenario whose target no UAV of the fleet can follow (slow UAVs, a 25-40 m/s target). */
    private Path impossibleTracking() throws Exception {
        Path p = dir.resolve("impossible.json");
        Files.writeString(p, """
                {"name": "impossible", "spawnAt": 5000, "endAt": 60000,
                 "fleet": [{"id": "UAV_1", "type": "slow", "position": [0, 0]}],
                 "events": [{"at": 6000, "add": {"id": "T1", "type": "tracking", "target": [100, 100], "vMin": 25, "vMax": 40}}]}
                """);
        return p;
    }

    /**
     * Every vehicle lost: the operation goes on without one, a mission added then waits for one
     * and says so, the run ends with exit 1 and its reports, and its journal resumes.
     */
    /** {@code plan --mavlink DIR} writes each planned vehicle's mission in both formats; a folder it cannot write is named. */
    @Test
    void planWritesEachVehiclesMissionForAnAutopilot() throws Exception {
        Path out = dir.resolve("missions");
        Run r = run("plan", TestScenarios.path("mapping").toString(), "--iterations", "200", "--threads", "1", "--mavlink", out.toString());
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.err()).contains("missions: 6 files in " + out);
        for (String v : new String[]{"UAV_1", "UAV_2", "UAV_3"}) {
            assertThat(Files.readString(out.resolve("plan-1-" + v + ".waypoints"))).startsWith("QGC WPL 110\n");
            assertThat(new com.fasterxml.jackson.databind.ObjectMapper().readTree(out.resolve("plan-1-" + v + ".plan").toFile())
                    .path("mission").path("items").size()).isGreaterThan(2);
        }
        Path file = Files.writeString(dir.resolve("a-file"), "x");
        Run bad = run("plan", TestScenarios.path("mapping").toString(), "--iterations", "50", "--threads", "1", "--mavlink", file.toString());
        assertThat(bad.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(bad.err()).contains("--mavlink: " + file);
    }

    /** The version is the build's, not one written in the code. */
    @Test
    void theVersionIsTheBuildsOwn() throws Exception {
        String pom = java.nio.file.Files.readString(org.uavta.TestScenarios.root().resolve("pom.xml"));
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("<artifactId>uav-task-allocation</artifactId>\\s*<version>([^<]+)</version>")
                .matcher(pom);
        assertThat(m.find()).as("the project's version in pom.xml").isTrue();
        Run r = run("--version");
        assertThat(r.code()).isZero();
        assertThat(r.out().trim()).isEqualTo("uavta " + m.group(1));
    }

    @Test
    void anOperationThatLosesEveryVehicleGoesOnAndEndsWithItsReports() throws Exception {
        Path p = dir.resolve("all-lost.json");
        Files.writeString(p, """
                {"name": "all-lost", "spawnAt": 5000, "endAt": 120000,
                 "fleet": [{"id": "UAV_1", "type": "fast", "position": [-250, -50]}, {"id": "UAV_2", "type": "normal", "position": [0, 0]}],
                 "events": [{"at": 6000, "add": {"id": "M1", "type": "mapping", "area": [-400, -600, 400, -200], "rez": 0.2}},
                            {"at": 30000, "lose": "UAV_1"}, {"at": 30000, "lose": "UAV_2"},
                            {"at": 40000, "add": {"id": "M2", "type": "mapping", "area": [0, 0, 200, 200], "rez": 0.2}}]}
                """);
        Path out = dir.resolve("out");
        Path j = dir.resolve("all-lost.jsonl");
        Run r = run("run", p.toString(), "--iterations", "200", "--threads", "1", "--out", out.toString(), "--journal", j.toString(),
                "--until", "100s");
        assertThat(r.err()).doesNotContain("internal error");
        assertThat(r.code()).as(r.err()).isEqualTo(Main.EXIT_FAILED);
        assertThat(r.out()).contains("M2     mapping       0 / 0   tasks  FAILED: mission M2 waits for a vehicle: mission M2 needs at least one"
                + " vehicle in the operation");
        assertThat(out.resolve("summary.json")).exists();
        assertThat(Files.readString(out.resolve("summary.json"))).contains("no vehicle is left in the operation");
        Run resumed = run("run", "--resume", j.toString(), "--iterations", "200", "--threads", "1", "--no-reports");
        assertThat(resumed.err()).doesNotContain("internal error");
        assertThat(resumed.code()).as(resumed.err()).isEqualTo(Main.EXIT_FAILED);
    }

    /**
     * Journals that cannot be resumed are refused by name and line, with exit 2: one another run
     * writes, a device, a folder, a line that is no UTF-8, an endurance below zero.
     */
    @Test
    void aJournalThatCannotBeResumedIsRefusedByNameAndLine() throws Exception {
        Path j = dir.resolve("j.jsonl");
        assertThat(run("run", TestScenarios.path("mapping").toString(), "--iterations", "100", "--threads", "1", "--until", "30s",
                "--journal", j.toString(), "--no-reports").code()).as("cut at 30 s, the mapping is not done").isEqualTo(Main.EXIT_FAILED);
        try (org.uavta.record.Journal held = org.uavta.record.Journal.open(j, 0, System::nanoTime)) {
            Run second = run("run", "--resume", j.toString(), "--iterations", "100", "--no-reports");
            assertThat(second.code()).isEqualTo(Main.EXIT_BAD_INPUT);
            assertThat(second.err()).contains(j + ": another run is writing this journal (it is locked)");
        }
        Run zero = run("run", "--resume", "/dev/zero", "--no-reports");
        assertThat(zero.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(zero.err()).contains("/dev/zero: not a regular file");
        assertThat(run("run", "--resume", dir.toString(), "--no-reports").err()).contains(dir + ": not a regular file (a folder)");
        List<String> lines = Files.readAllLines(j);
        Path broken = dir.resolve("broken.jsonl");
        java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream();
        bytes.write((lines.get(0) + "\n").getBytes(java.nio.charset.StandardCharsets.UTF_8));
        bytes.write(new byte[]{(byte) 0xff, (byte) 0xfe, '\n'});
        bytes.write((String.join("\n", lines.subList(1, lines.size())) + "\n").getBytes(java.nio.charset.StandardCharsets.UTF_8));
        Files.write(broken, bytes.toByteArray());
        Run utf = run("run", "--resume", broken.toString(), "--no-reports");
        assertThat(utf.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(utf.err()).contains(broken + ":2: not a journal entry: not UTF-8 text");
        Path negative = dir.resolve("negative.jsonl");
        String position = lines.stream().filter(l -> l.contains("\"type\":\"Position\"")).reduce((a, b) -> b).orElseThrow();
        String bad = position.replaceFirst("(\"UAV_1\":\\[[^,\\]]+,[^,\\]]+,)[^\\]]+\\]", "$1-5]");
        assertThat(bad).isNotEqualTo(position);
        Files.write(negative, lines.stream().map(l -> l.equals(position) ? bad : l).toList());
        Run minus = run("run", "--resume", negative.toString(), "--no-reports");
        assertThat(minus.code()).as(minus.err()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(minus.err()).contains("vehicle UAV_1: endurance left -5 s must be finite and >= 0");
    }

    /** Input that is no regular file is refused as such: a device, a folder, a UAV type catalogue that is one. */
    @Test
    void inputThatIsNoRegularFileIsSaidSo() throws Exception {
        assertThat(run("run", "/dev/zero", "--no-reports").err()).contains("/dev/zero: $: not a regular file");
        Path types = dir.resolve("types.json");
        Files.writeString(types, Files.readString(TestScenarios.path("mapping")).replaceFirst("\\{", "{\"uavTypes\": \"/dev/urandom\", "));
        assertThat(run("run", types.toString(), "--no-reports").err())
                .contains("$.uavTypes: \"/dev/urandom\" is not a regular file (/dev/urandom): a UAV type catalogue is a JSON file");
    }

    /** In real time, a budget longer than t_rep at the run's speed is said at the start, with what to pass instead. */
    @Test
    void aBudgetLongerThanTRepAtTheSpeedIsSaidAtTheStart() {
        Run r = run("run", TestScenarios.path("patrol").toString(), "--realtime", "--speed", "50", "--until", "20s", "--budget", "1s",
                "--iterations", "50", "--threads", "1", "--no-reports");
        assertThat(r.err()).doesNotContain("internal error");
        assertThat(r.out()).contains("t_rep: a planning may take its --budget of 1.0 s, 50.0 simulated s at --speed 50, more than"
                + " --t-rep 15 s: a plan may come after its start (pass --t-rep 63 or a --budget of at most 0.30 s)");
        Run slow = run("run", TestScenarios.path("patrol").toString(), "--realtime", "--speed", "2", "--until", "7s", "--budget", "1s",
                "--iterations", "50", "--threads", "1", "--no-reports");
        assertThat(slow.out()).doesNotContain("t_rep:");
    }

    /** A journal resumes alone; a journal of no scenario, an earlier run's journal named for a fresh run, or no SCENARIO at all: exit 2. */
    @Test
    void runResumesFromTheJournalAloneAndRefusesWhatItCannotResume() throws Exception {
        Path j = dir.resolve("j.jsonl");
        Run first = run("run", TestScenarios.path("mapping").toString(), "--iterations", "300", "--until", "40s", "--journal", j.toString(),
                "--no-reports");
        assertThat(first.err()).doesNotContain("Exception");
        Run again = run("run", TestScenarios.path("mapping").toString(), "--iterations", "300", "--journal", j.toString(), "--no-reports");
        assertThat(again.code()).isEqualTo(2);
        assertThat(again.err()).contains("--journal: " + j + " holds the journal of an earlier run: go on with it by --resume " + j);
        Run resumed = run("run", "--resume", j.toString(), "--iterations", "300", "--no-reports");
        assertThat(resumed.code()).as(resumed.err()).isZero();
        assertThat(resumed.out()).contains("resume: ").contains("M1     mapping      12 / 12  tasks  done at");
        Path bare = dir.resolve("bare.jsonl");
        Files.writeString(bare, "{\"type\":\"VehicleRegistered\",\"at\":0,\"vehicleId\":\"UAV_1\"}\n");
        Run none = run("run", "--resume", bare.toString(), "--no-reports");
        assertThat(none.code()).isEqualTo(2);
        assertThat(none.err()).contains(bare + ": $: the journal holds no \"Operation\" entry");
        Run missing = run("run", "--no-reports");
        assertThat(missing.code()).isEqualTo(2);
        assertThat(missing.err()).contains("Missing required parameter: 'SCENARIO'");
        assertThat(run("pddl", "--out", dir.resolve("p").toString()).err()).contains("Missing required parameter: 'SCENARIO'");
    }

    @Test
    void runMappingExitsZeroAndWritesReportsWhoseNumbersMatchTheRecord() throws Exception {
        Path out = dir.resolve("reports");
        Run r = run("run", TestScenarios.path("mapping").toString(), "--iterations", "1500", "--out", out.toString());
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.out()).contains("M1     mapping      12 / 12  tasks  done at").contains("reports: " + out.resolve("report.html"));
        for (String svg : List.of("map.svg", "timeline.svg")) {
            DocumentBuilderFactory.newInstance().newDocumentBuilder().parse(out.resolve(svg).toFile());
        }
        for (String png : List.of("map.png", "timeline.png")) {
            assertThat(ImageIO.read(out.resolve(png).toFile())).as(png).isNotNull()
                    .satisfies(img -> assertThat(img.getWidth()).isEqualTo(1400));
        }
        JsonNode summary = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
        assertThat(summary.get("allOk").asBoolean()).isTrue();
        assertThat(summary.get("missions").get(0).get("done").asInt()).isEqualTo(12);
        assertThat(summary.get("winds")).as("still air throughout").isEmpty();
        int tasksByUavs = 0;
        for (JsonNode v : summary.get("vehicles")) {
            tasksByUavs += v.get("tasks").asInt();
        }
        assertThat(tasksByUavs).isEqualTo(12);
        long completed = Files.readAllLines(out.resolve("events.jsonl")).stream().filter(l -> l.contains("\"TaskCompleted\"")).count();
        assertThat(completed).isEqualTo(12);
        assertThat(PlanJson.read(Files.readString(out.resolve("plan-1.json"))).routes()).hasSize(3);
        JsonNode geo = new ObjectMapper().readTree(out.resolve("plan.geojson").toFile());
        assertThat(geo.get("type").asText()).isEqualTo("FeatureCollection");
        assertThat(geo.get("features").size()).isGreaterThan(12);
        assertThat(Files.readString(out.resolve("report.html"))).contains("<img src=\"map.svg\"").contains("M1");
    }

    @Test
    void aMissionThatFailsExitsOne() throws Exception {
        Run r = run("run", impossibleTracking().toString(), "--iterations", "100", "--no-reports");
        assertThat(r.code()).as(r.out() + r.err()).isEqualTo(1);
        assertThat(r.out()).contains("T1     tracking      0 / 1   tasks  FAILED");
        Run plan = run("plan", impossibleTracking().toString(), "--iterations", "100");
        assertThat(plan.code()).isEqualTo(1);
        assertThat(plan.out()).contains("unassigned: T1.track (NO_CAPABLE_VEHICLE)");
    }

    @Test
    void badInputExitsTwoWithoutAStackTrace() throws Exception {
        Path bad = dir.resolve("bad.json");
        Files.writeString(bad, "{\"name\": \"x\", \"spawnAt\": 5000, \"fleet\": [{\"id\": \"A\", \"type\": \"fastest\", \"position\": [0, 0]}],"
                + " \"events\": []}");
        for (String cmd : List.of("run", "plan", "pddl", "decompose")) {
            Run r = cmd.equals("pddl") ? run(cmd, bad.toString(), "--out", dir.toString()) : run(cmd, bad.toString());
            assertThat(r.code()).as(cmd).isEqualTo(2);
            assertThat(r.err()).as(cmd).contains(bad + ": $.fleet[0].type: unknown UAV type \"fastest\" (known: slow, normal, fast)")
                    .doesNotContain("\tat ");
        }
        assertThat(run("run", TestScenarios.path("mapping").toString(), "--budget", "soon").code()).isEqualTo(2);
        assertThat(run("run", TestScenarios.path("mapping").toString(), "--planner", "magic").err())
                .startsWith("Invalid value for option '--planner': unknown planner \"magic\" (known: auto, native, optic, lpg)")
                .endsWith("(uavta run --help lists the options)" + System.lineSeparator());
        assertThat(run("plan", TestScenarios.path("mapping").toString(), "--objective", "fastest").err())
                .contains("Invalid value for option '--objective': unknown objective \"fastest\"");
        assertThat(run("run", dir.resolve("missing.json").toString()).err()).contains("missing.json: $: no such file");
    }

    @Test
    void opticNamedButMissingSaysNotInstalledInsteadOfFallingBack() {
        Run r = run("plan", TestScenarios.path("tracking").toString(), "--optic", dir.resolve("optic-clp").toString());
        assertThat(r.code()).isEqualTo(1);
        assertThat(r.out()).contains("planner: auto: OPTIC " + dir.resolve("optic-clp") + " (from flag, not there)");
        assertThat(r.err()).contains("no plan: not installed: " + dir.resolve("optic-clp"));
    }

    /** A scenario too large for PDDL (3 UAVs, 1 886 points: 10.7 million distances): exit 2 naming it, nothing written. */
    @Test
    void aScenarioTooLargeForPddlExitsTwoWithoutWritingOrRunningOutOfMemory() throws Exception {
        Path big = Files.writeString(dir.resolve("big.json"), """
                {"name": "big", "spawnAt": 5000, "endAt": 600000,
                 "fleet": [{"id": "U1", "type": "fast", "position": [0, 0]}, {"id": "U2", "type": "normal", "position": [0, 50]},
                           {"id": "U3", "type": "normal", "position": [0, 100]}],
                 "events": [{"at": 6000, "add": {"id": "ME", "type": "measurement", "area": [-400, -650, 400, 250],
                             "spacing": 20, "height": 100, "duration": 8}}]}
                """);
        Path out = dir.resolve("pddl-out");
        Run pddl = run("pddl", big.toString(), "--out", out.toString());
        assertThat(pddl.code()).isEqualTo(2);
        assertThat(pddl.err()).contains(big + ": the PDDL problem of ").contains("would hold 10,").contains("3 vehicles x ");
        assertThat(out).doesNotExist();
        Path plan = Files.writeString(dir.resolve("plan.txt"), "0.000: (move uav_1 s-uav_1 l3)  [31.904]\n");
        Run validate = run("validate", big.toString(), plan.toString());
        assertThat(validate.code()).isEqualTo(2);
        assertThat(validate.err()).contains(big + ": the PDDL problem of ");
        Run planPddl = run("plan", big.toString(), "--pddl", "--iterations", "10");
        assertThat(planPddl.code()).isEqualTo(2);
        assertThat(planPddl.err()).contains("--pddl: " + big + ": the PDDL problem of ");
    }

    /** The embedded planner starts from the plan being flown unless told not to; no other backend can. */
    @Test
    void warmStartIsTheEmbeddedPlannersDefault() {
        String tracking = TestScenarios.path("tracking").toString();
        assertThat(run("plan", tracking, "--planner", "native", "--iterations", "50").out())
                .contains("planner: native: the embedded planner, warm start");
        Run cold = run("plan", tracking, "--planner", "native", "--iterations", "50", "--no-warm-start");
        assertThat(cold.out()).contains("planner: native: the embedded planner").doesNotContain("warm start");
        Run other = run("plan", tracking, "--planner", "optic", "--optic", dir.resolve("optic-clp").toString(), "--warm-start");
        assertThat(other.code()).isEqualTo(2);
        assertThat(other.err()).contains("--warm-start: only the embedded planner starts from the plan being flown");
    }

    /** The planner configuration names OPTIC; a file that breaks it, gives a key twice or misses: exit 2 naming the file and $. */
    @Test
    void thePlannerConfigurationIsReadStrictly() throws Exception {
        String tracking = TestScenarios.path("tracking").toString();
        Path good = Files.writeString(dir.resolve("planners.json"), "{\"optic\": \"" + dir.resolve("optic-cfg") + "\", \"lpg\": null}");
        Run named = run("plan", tracking, "--config", good.toString());
        assertThat(named.out()).contains("OPTIC " + dir.resolve("optic-cfg") + " (from config");

        Path twice = Files.writeString(dir.resolve("twice.json"), "{\"optic\": \"/a\", \"optic\": \"/b\"}");
        Path after = Files.writeString(dir.resolve("after.json"), "{\"optic\": \"/a\"} {\"lpg\": \"/b\"}");
        Path field = Files.writeString(dir.resolve("field.json"), "{\"opitc\": \"/a\"}");
        for (Path p : List.of(twice, after, field, dir.resolve("none.json"))) {
            Run r = run("plan", tracking, "--config", p.toString());
            assertThat(r.code()).as(p.toString()).isEqualTo(2);
            assertThat(r.err()).as(p.toString()).contains(p + ": $").doesNotContain("Exception").doesNotContain("Source");
        }
        assertThat(run("plan", tracking, "--config", twice.toString()).err()).contains("Duplicate field 'optic'");
        assertThat(run("plan", tracking, "--config", field.toString()).err()).contains("$.opitc: unknown field");
    }

    @Test
    void planAndPddlCommands() throws Exception {
        Run plan = run("plan", TestScenarios.path("tracking").toString(), "--planner", "native", "--iterations", "300");
        assertThat(plan.code()).isZero();
        assertThat(plan.out()).contains("task T1.track").contains("metric (makespan + move time):");
        Run pddl = run("pddl", TestScenarios.path("measurement").toString(), "--out", dir.toString());
        assertThat(pddl.code()).isZero();
        assertThat(dir.resolve("domain.pddl")).exists();
        assertThat(Files.readString(dir.resolve("problem-interrupting.pddl"))).contains("(:metric minimize (+ (total-time) (move-time)))");
        assertThat(dir.resolve("problem-non-interrupting.pddl")).exists();
    }

    @Test
    void benchPrintsTheTable() {
        Run r = run("bench", "--instances", "grid-25,mapping", "--budget", "200ms", "--backends", "native",
                "--scenarios", TestScenarios.root().resolve("scenarios").toString());
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.out()).contains("| instance ").contains("| grid-25           |    25 |    3 | native  |").contains("| mapping ");
    }

    @Test
    void benchPrintsTheSpreadOverSeeds() {
        Run r = run("bench", "--instances", "grid-25", "--budget", "200ms", "--backends", "native", "--seeds", "3",
                "--threads", "1", "--scenarios", TestScenarios.root().resolve("scenarios").toString());
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.out()).contains("1 native threads").contains("spread over seeds 1-3")
                .containsPattern("\\| grid-25 +\\| native +\\|  3/3 +\\| +\\d+\\.\\d\\d \\| +\\d+\\.\\d\\d \\| +\\d+\\.\\d\\d \\|");
    }

    @Test
    void benchRefusesAConvergenceWithoutSeedsBeforeItRunsAnything() {
        Run r = run("bench", "--instances", "grid-25", "--backends", "native", "--convergence", "--convergence-seeds", "0");
        assertThat(r.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(r.err()).contains("--convergence-seeds").contains("0");
        assertThat(r.out()).doesNotContain("| instance ");
        Run t = run("bench", "--instances", "grid-25", "--backends", "native", "--threads", "0");
        assertThat(t.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(t.err()).contains("--threads: must be at least 1, got 0");
        Run c = run("bench", "--instances", "grid-25", "--backends", "native", "--convergence", "--convergence-on", "gen-9");
        assertThat(c.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(c.err()).contains("--convergence-on: 'gen-9' is not one of gen-1000-50, gen-3000-100");
        assertThat(c.out()).doesNotContain("| instance ");
        Run rs = run("bench", "replan", "--seeds", "0");
        assertThat(rs.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(rs.err()).contains("--seeds: must be at least 1, got 0");
        Run ro = run("bench", "replan", "--operations", "operation-17");
        assertThat(ro.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(ro.err()).contains("--operations: 'operation-17' is not one of operation-16, operation-50");
        Run rd = run("bench", "drift", "--iterations", "0");
        assertThat(rd.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(rd.err()).contains("--iterations: value 0 must be >= 1");
        Run old = run("bench", "--drift");
        assertThat(old.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(old.err()).contains("Unknown option: '--drift'");
        assertThat(rs.out()).doesNotContain("| variant ");
        Run rw = run("bench", "wind", "--share", "2");
        assertThat(rw.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(rw.err()).contains("--share: value 2.0 must be in [0, 0.9]");
        assertThat(rw.out()).doesNotContain("| scenario ");
    }

    @Test
    void benchWindFliesEachScenarioInStillAirAndFromTheFourQuarters() throws Exception {
        Path folder = Files.createDirectories(dir.resolve("one"));
        Files.copy(org.uavta.TestScenarios.path("mapping"), folder.resolve("mapping.json"));
        Run r = run("bench", "wind", "--scenarios", folder.toString(), "--iterations", "100");
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.out().lines().filter(l -> l.startsWith("| mapping ")).toList()).hasSize(5)
                .anySatisfy(l -> assertThat(l).contains("| calm "))
                .anySatisfy(l -> assertThat(l).contains("4.5 m/s from 270 deg"));
        assertThat(r.out()).contains("in wind: met on 4 of 4 runs with a completion");
    }

    @Test
    void everyCommandHasHelp() {
        CommandLine cl = Main.commandLine(new PrintWriter(new StringWriter()), new PrintWriter(new StringWriter()));
        assertThat(cl.getSubcommands().keySet()).contains("run", "plan", "pddl", "decompose", "bench");
        for (String cmd : cl.getSubcommands().keySet()) {
            if (cmd.equals("help")) {
                continue;
            }
            Run r = run(cmd, "--help");
            assertThat(r.code()).as(cmd).isZero();
            assertThat(r.out()).as(cmd).contains("Usage: uavta " + cmd);
            for (String sub : cl.getSubcommands().get(cmd).getSubcommands().keySet()) {
                Run h = run(cmd, sub, "--help");
                assertThat(h.code()).as(cmd + " " + sub).isZero();
                assertThat(h.out()).as(cmd + " " + sub).contains("Usage: uavta " + cmd + " " + sub);
            }
        }
        assertThat(cl.getSubcommands().get("bench").getSubcommands().keySet()).containsExactlyInAnyOrder("drift", "replan", "bounds",
                "turns", "airspace", "console", "wind");
        assertThat(run("--help").out()).contains("Usage: uavta");
    }

    @Test
    void aMissionTooLargeToDecomposeExitsTwoWithOneLine() throws Exception {
        Path p = dir.resolve("fine.json");
        Files.writeString(p, """
                {"name": "fine", "spawnAt": 5000,
                 "fleet": [{"id": "UAV_1", "type": "fast", "position": [0, 0]}],
                 "events": [{"at": 6000, "add": {"type": "measurement", "area": [0, 0, 100, 100], "spacing": 0.001,
                             "height": 50, "duration": 5}}]}
                """);
        for (String command : List.of("plan", "run", "decompose", "pddl")) {
            Run r = command.equals("pddl") ? run(command, p.toString(), "--out", dir.resolve("pddl").toString()) : run(command, p.toString());
            assertThat(r.code()).as(command).isEqualTo(Main.EXIT_BAD_INPUT);
            assertThat(r.err().lines()).as(command).hasSize(2).last().isEqualTo("1 problem in " + p);
            assertThat(r.err().lines()).as(command).first().asString()
                    .startsWith(p + ": $.events[0].add.spacing: mission ME1 would make 10000000000 tasks");
        }
    }

    @Test
    void runAndServeRefuseABadStabilityBeforeTheyStart() throws Exception {
        String patrol = TestScenarios.path("patrol").toString();
        for (String command : List.of("run", "serve")) {
            Run price = run(command, patrol, "--stability-price", "120");
            assertThat(price.code()).as(command).isEqualTo(Main.EXIT_BAD_INPUT);
            assertThat(price.err()).as(command).isEqualTo("--stability-price: value 120.0 out of range: must be in [0, 100] %"
                    + System.lineSeparator());
            assertThat(price.out()).as(command).doesNotContain("planner:");
            Run weight = run(command, patrol, "--stability", "-1");
            assertThat(weight.code()).as(command).isEqualTo(Main.EXIT_BAD_INPUT);
            assertThat(weight.err()).as(command).startsWith("--stability: value -1.0 out of range");
        }
        // a refused run leaves no report folder behind, whichever option it refuses
        Path reports = dir.resolve("refused");
        Path badConfig = Files.writeString(dir.resolve("bad-planners.json"), "{\"optic\": 3}");
        for (List<String> bad : List.of(List.of("--stability", "-1"), List.of("--speed", "3"), List.of("--config", badConfig.toString()))) {
            List<String> args = new java.util.ArrayList<>(List.of("run", patrol, "--out", reports.toString()));
            args.addAll(bad);
            assertThat(run(args.toArray(String[]::new)).code()).as(bad.toString()).isEqualTo(Main.EXIT_BAD_INPUT);
            assertThat(reports).as(bad.toString()).doesNotExist();
        }
    }

    @Test
    void aReportFolderNeverMixesTwoRuns() throws Exception {
        Path out = dir.resolve("same");
        Run patrol = run("run", TestScenarios.path("patrol").toString(), "--iterations", "200", "--out", out.toString(), "--until", "120s");
        assertThat(patrol.code()).as(patrol.err()).isIn(0, 1);
        long plans = Files.list(out).filter(p -> p.getFileName().toString().startsWith("plan-")).count();
        assertThat(plans).isGreaterThan(1);
        Run mapping = run("run", TestScenarios.path("tracking").toString(), "--iterations", "200", "--out", out.toString());
        assertThat(mapping.code()).as(mapping.err()).isZero();
        assertThat(mapping.out()).contains("reports: removed the ").contains(" files of an earlier run from " + out);
        List<String> left = Files.list(out).map(p -> p.getFileName().toString()).filter(n -> n.startsWith("plan-")).sorted().toList();
        assertThat(left).containsExactly("plan-1.json");
        assertThat(Files.readString(out.resolve("summary.json"))).contains("\"scenario\" : \"tracking\"");
        // a folder with something else in it is refused before anything runs
        Files.writeString(out.resolve("notes.txt"), "mine");
        Run refused = run("run", TestScenarios.path("tracking").toString(), "--iterations", "200", "--out", out.toString());
        assertThat(refused.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(refused.err()).isEqualTo(out + ": cannot write the reports there: it holds notes.txt, which is not a report of a run:"
                + " give an empty or a new folder" + System.lineSeparator());
        assertThat(out.resolve("summary.json")).exists();
    }

    @Test
    void theDefaultTravelIsTurnAwareAndStraightIsTheThesisModel() {
        String[] plan = {"plan", TestScenarios.path("mapping").toString(), "--planner", "native", "--iterations", "300", "--threads", "1"};
        Run byDefault = run(plan);
        Run turns = run(java.util.stream.Stream.concat(java.util.Arrays.stream(plan), java.util.stream.Stream.of("--travel", "turn-aware"))
                .toArray(String[]::new));
        Run straight = run(java.util.stream.Stream.concat(java.util.Arrays.stream(plan), java.util.stream.Stream.of("--travel", "straight"))
                .toArray(String[]::new));
        assertThat(byDefault.code()).as(byDefault.err()).isZero();
        java.util.function.Function<Run, String> metric = r -> r.out().lines().filter(l -> l.startsWith("metric ")).findFirst().orElse("none");
        assertThat(metric.apply(byDefault)).isEqualTo(metric.apply(turns));
        // the fast fixed-wing's U-turn between its strips costs time the thesis' straight lines do not count
        assertThat(metric.apply(straight)).startsWith("metric (makespan + move time): 109.66").isNotEqualTo(metric.apply(byDefault));
        // the test kit's suites run what the command line runs by default
        assertThat(new PlannerOptions.TravelConverter().convert(PlannerOptions.DEFAULT_TRAVEL))
                .isSameAs(org.uavta.testkit.ScenarioRuns.DEFAULT_TRAVEL);
    }

    @Test
    void benchPlansBothTravelModelsSideBySide() {
        Run r = run("bench", "--instances", "mapping", "--budget", "200ms", "--backends", "native,lpg", "--travel", "straight,turn-aware");
        assertThat(r.code()).as(r.out() + r.err()).isZero();
        assertThat(r.out()).containsPattern("\\| mapping +\\| +12 \\| +3 \\| native +\\| solved")
                .containsPattern("\\| mapping\\+turns +\\| +12 \\| +3 \\| native +\\| solved");
        if (r.out().contains("backend lpg")) {
            // a PDDL planner plans on poses: it gets the problem (any plan it finds within the budget is validated: exit 1 otherwise)
            assertThat(r.out()).containsPattern("\\| mapping\\+turns +\\| +12 \\| +3 \\| lpg +\\|")
                    .doesNotContainPattern("\\| lpg +\\| cannot express");
        }
        assertThat(run("bench", "--travel", "curvy").err()).contains("unknown travel model \"curvy\" (known: straight, turn-aware)");
    }

    /** --sim jsbsim refuses, with exit 2 and what to do, before the report folder is touched: no aircraft, no Python, no jsbsim. */
    @Test
    void jsbsimIsRefusedClearlyWhereItCannotRun() throws Exception {
        Path out = dir.resolve("reports");
        java.nio.file.Files.createDirectories(out);
        java.nio.file.Files.writeString(out.resolve("summary.json"), "{}");
        String mapping = TestScenarios.root().resolve("scenarios/mapping.json").toString();
        String patrol = TestScenarios.root().resolve("scenarios/jsbsim/patrol.json").toString();
        Run none = run("run", mapping, "--sim", "jsbsim", "--out", out.toString());
        assertThat(none.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(none.err()).contains("--sim jsbsim: no fixed-wing of the fleet of mapping names a JSBSim aircraft");
        Run noPython = run("run", patrol, "--sim", "jsbsim", "--python", dir.resolve("no-python").toString(), "--out", out.toString());
        assertThat(noPython.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(noPython.err()).contains("cannot run the Python interpreter");
        // a Python without site-packages has no jsbsim
        Path bare = dir.resolve("bare-python");
        java.nio.file.Files.writeString(bare, "#!/bin/sh\nexec python3 -S \"$@\"\n");
        assertThat(bare.toFile().setExecutable(true)).isTrue();
        Run noJsbsim = run("run", patrol, "--sim", "jsbsim", "--python", bare.toString(), "--out", out.toString());
        assertThat(noJsbsim.code()).as(noJsbsim.err()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(noJsbsim.err()).contains("the Python package jsbsim is not installed").contains("pip install jsbsim==1.3.3");
        assertThat(out.resolve("summary.json")).as("an earlier run's reports stay").exists();
        assertThat(run("run", patrol, "--sim", "flying").err()).contains("--sim: 'flying' is not one of kinematic, jsbsim");
        assertThat(run("run", patrol, "--python", "python3").err()).contains("--python: needs --sim jsbsim");
        Run serve = run("serve", mapping, "--sim", "jsbsim", "--port", "0");
        assertThat(serve.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(serve.err()).contains("--sim jsbsim: no fixed-wing of the fleet of mapping names a JSBSim aircraft");
    }
}
