package org.uavta.cli;

import java.io.PrintWriter;
import java.util.Optional;
import java.util.concurrent.CountDownLatch;

import org.uavta.control.ControllerConfig;
import org.uavta.planning.backends.Backends;
import org.uavta.scenario.Scenario;
import org.uavta.serve.ConsoleServer;
import org.uavta.serve.LiveOperation;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code uavta serve SCENARIO}: fly an operation live and serve the operator console. */
@Command(name = "serve", mixinStandardHelpOptions = true,
        description = {"Fly the scenario's operation live in the bundled simulator (its fleet and timed events) and serve the",
                "operator console: a web page and a JSON API (docs/api.md) to add and end missions and zones while it flies.",
                "Binds 127.0.0.1 unless --host says otherwise; then every request needs the token printed at start."})
final class ServeCommand extends ScenarioCommand {

    @Mixin
    PlannerOptionsMixin options;

    @Mixin
    TRepOption tRep;

    @Mixin
    CommitOption commit;

    @Mixin
    StabilityOptions stability;

    @Option(names = "--port", paramLabel = "PORT", description = "port to serve (default: 8080; 0: any free one)")
    int port = 8080;

    @Option(names = "--host", paramLabel = "ADDRESS", description = "address to bind (default: 127.0.0.1, this machine only)")
    String host = "127.0.0.1";

    @Option(names = "--token", paramLabel = "TOKEN", description = "the token requests from off this machine must carry (default: a random one)")
    String token;

    @Option(names = "--speed", paramLabel = "N", description = "simulated seconds per wall-clock second (default: 1)")
    double speed = 1;

    @Option(names = "--tiles", paramLabel = "URL", description = {"the map's background tiles for a scenario with an origin: a URL template with {z}, {x}, {y},",
            "fetched by the browser (default: OpenStreetMap's, " + org.uavta.serve.Tiles.OSM + "); none: no map"})
    String tiles = org.uavta.serve.Tiles.OSM;

    @Option(names = "--fleet", paramLabel = "FILE", description = "serve an empty operation of this fleet instead of a SCENARIO: a scenario without events (its fleet, and its world, origin, uavTypes... if any)")
    java.nio.file.Path fleetFile;

    @Mixin
    JournalArgs journaling;

    @Mixin
    SimulatorOptions simulator;

    @Override
    public Integer call() throws Exception {
        PrintWriter o = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        if (!serverOptionsValid(err) || !simulator.valid(err)) {
            return Main.EXIT_BAD_INPUT;
        }
        String tileUrl = tiles.equals("none") ? null : tiles;
        double commitSeconds = commit.seconds(err);
        if (Double.isNaN(commitSeconds) || !stability.valid(err)) {
            return Main.EXIT_BAD_INPUT;
        }
        if (fleetFile != null && (scenarioFile != null || journaling.resume != null)) {
            err.println("--fleet: an empty operation of a fleet, or a SCENARIO, or --resume: one of them");
            return Main.EXIT_BAD_INPUT;
        }
        Optional<JournalArgs.Start> start = fleetFile != null
                ? journaling.fresh(ScenarioInput.loadFleet(fleetFile, err), err)
                : journaling.start(this, tRep, o, err);
        if (start.isEmpty()) {
            return Main.EXIT_BAD_INPUT;
        }
        Scenario scenario = start.get().scenario();
        PlannerOptions po = options.options;
        Backends.Selection sel = po.backend(spec.commandLine());
        o.println("planner: " + sel.how());
        ControllerConfig cc = ControllerConfig.builder().tRep(tRep.paced(po.limits().wallClock(), speed, o)).limits(po.limits())
                .objective(po.objective()).travel(po.travel).waitForPlans(false).seed(po.seed).commit(commitSeconds)
                .stability(stability.stability()).build();
        // JSBSim before the journal is opened: a refusal writes nothing
        org.uavta.sim.FixedWingDynamics dynamics;
        try {
            dynamics = simulator.dynamics(scenario, o);
        } catch (SimulatorOptions.Refused e) {
            err.println(e.getMessage());
            return Main.EXIT_BAD_INPUT;
        }
        org.uavta.record.Journal journal;
        try {
            journal = journaling.open();
        } catch (java.io.IOException e) {
            err.println(e instanceof org.uavta.record.Journal.InUseException ? e.getMessage()
                    : journaling.path() + ": cannot write the journal: " + e.getMessage());
            SimulatorOptions.close(dynamics);
            return Main.EXIT_BAD_INPUT;
        }
        if (journal != null) {
            o.println("journal: " + journal.file());
        }
        JournalArgs.Start st = start.get();
        org.uavta.operation.Operation.Builder built = st.restoration() == null ? org.uavta.operation.Operation.of(scenario)
                : org.uavta.operation.Operation.restored(st.restoration(), st.read());
        try (org.uavta.sim.FixedWingDynamics flying = dynamics;
             org.uavta.record.Journal closing = journal;
             LiveOperation op = new LiveOperation(built.backend(sel.backend()).controller(cc).journal(journal).dynamics(dynamics), speed)) {
            ConsoleServer server;
            try {
                server = new ConsoleServer(op, host, port, token, tileUrl);
            } catch (RuntimeException e) {
                err.println("--host " + host + " --port " + port + ": cannot serve there: " + e.getMessage());
                return Main.EXIT_BAD_INPUT;
            }
            try (server) {
                // the address carries the token: opened once, it sets it as a same-site cookie
                o.printf("console: http://%s:%d/?token=%s%n", host.contains(":") ? "[" + host + "]" : host, server.port(), server.token());
                o.println("token: " + server.token() + "  (for the API: Authorization: Bearer TOKEN; reads need it "
                        + (server.needsToken() ? "too" : "only off this machine") + ")");
                o.println("Ctrl-C stops it.");
                o.flush();
                CountDownLatch stop = new CountDownLatch(1);
                Runtime.getRuntime().addShutdownHook(new Thread(stop::countDown));
                stop.await();
            }
        }
        return 0;
    }

    /** Whether --speed, --port, --token and --tiles are valid; says why not. */
    private boolean serverOptionsValid(PrintWriter err) {
        if (!(speed > 0) || !Double.isFinite(speed) || speed > 1000) {
            err.println("--speed: value " + speed + " out of range: must be in (0, 1000]");
            return false;
        }
        if (port < 0 || port > 65535) {
            err.println("--port: value " + port + " out of range: must be in [0, 65535]");
            return false;
        }
        if (token != null && token.length() < 16) {
            err.println("--token: a token of at least 16 characters, got " + token.length());
            return false;
        }
        if (!tiles.equals("none")) {
            try {
                org.uavta.serve.Tiles.checkTemplate(tiles);
            } catch (IllegalArgumentException e) {
                err.println("--tiles: " + e.getMessage());
                return false;
            }
        }
        return true;
    }
}
