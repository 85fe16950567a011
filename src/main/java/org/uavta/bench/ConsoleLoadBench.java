package org.uavta.bench;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.io.PrintWriter;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.SplittableRandom;
import java.util.concurrent.atomic.AtomicLong;

import org.uavta.control.ControllerConfig;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Area;
import org.uavta.model.Constants;
import org.uavta.model.MappingMission;
import org.uavta.model.MeasurementMission;
import org.uavta.model.Point;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.lns.NativeBackend;
import org.uavta.scenario.FleetEntry;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioEvent;
import org.uavta.scenario.UavType;
import org.uavta.scenario.UavTypeCatalog;
import org.uavta.scenario.WorldBounds;
import org.uavta.serve.ConsoleServer;
import org.uavta.serve.LiveOperation;

/**
 * The console under load: 20 UAVs flying a mapping and a measurement at 10x, 5 pages (event
 * stream clients) open on 127.0.0.1 for 60 simulated seconds. Measured: how far the operation's
 * loop fell behind the wall clock at worst, and the longest gap between two position messages
 * at any page (they are due every 200 ms). A first, unmeasured operation of 3 s warms the JVM up.
 */
public final class ConsoleLoadBench {

    /** The target: never more than this far behind, ms. */
    public static final double TARGET_LAG_MS = 200;

    private ConsoleLoadBench() {
    }

    static Scenario scenario() {
        UavTypeCatalog types = UavTypeCatalog.bundled();
        SplittableRandom r = new SplittableRandom(20);
        List<FleetEntry> fleet = new ArrayList<>();
        String[] kinds = {"slow", "normal", "fast"};
        for (int i = 0; i < 20; i++) {
            UavType t = types.type(kinds[i % 3]).orElseThrow();
            fleet.add(new FleetEntry(t.name(), t.vehicle("U" + (i + 1), Point.of(-900 + r.nextDouble() * 200, -500 + r.nextDouble() * 1000),
                    t.endurance())));
        }
        MappingMission m = new MappingMission("M1", Area.rectangle(-400, -500, 600, 100), 0.2);
        MeasurementMission g = new MeasurementMission("ME1", Area.rectangle(-300, 200, 700, 600), 100, 50, 5);
        return new Scenario("console-load", "20 UAVs for the console's load test", WorldBounds.THESIS, Constants.DEFAULT,
                AbsoluteTime.ofMillis(1000), fleet, List.of(new ScenarioEvent.AddMission(AbsoluteTime.ofMillis(2000), m, 1),
                new ScenarioEvent.AddMission(AbsoluteTime.ofMillis(2000), g, 1)), Optional.empty());
    }

    /** Runs it and prints the table; true when the target holds. */
    public static boolean table(PrintWriter out) throws Exception {
        int pages = 5;
        double speed = 10;
        double simSeconds = 60;
        // real time: a plan is applied when it is there; half a second of planning each
        ControllerConfig cc = ControllerConfig.builder().limits(SolveLimits.wallClock(Duration.ofMillis(500)).withStall(2000).withThreads(1))
                .waitForPlans(false).build();
        // a first operation warms the JVM up (class loading, the JIT): what is measured is serving, not start-up
        try (LiveOperation warm = new LiveOperation(scenario(), new NativeBackend(), cc, speed)) {
            Thread.sleep(3000);
        }
        HttpClient http = HttpClient.newHttpClient();
        List<Thread> readers = new ArrayList<>();
        AtomicLong maxGap = new AtomicLong();
        AtomicLong messages = new AtomicLong();
        try (LiveOperation op = new LiveOperation(scenario(), new NativeBackend(), cc, speed);
             ConsoleServer server = new ConsoleServer(op, "127.0.0.1", 0, null)) {
            long end = System.nanoTime() + (long) (simSeconds / speed * 1e9);
            for (int p = 0; p < pages; p++) {
                Thread t = new Thread(() -> {
                    try {
                        HttpRequest req = HttpRequest.newBuilder(URI.create("http://127.0.0.1:" + server.port() + "/api/events"))
                                .header("Accept", "text/event-stream").build();
                        HttpResponse<java.io.InputStream> res = http.send(req, HttpResponse.BodyHandlers.ofInputStream());
                        try (BufferedReader r = new BufferedReader(new InputStreamReader(res.body()))) {
                            long last = 0;
                            String line;
                            while (System.nanoTime() < end && (line = r.readLine()) != null) {
                                if (line.equals("event: positions")) {
                                    long now = System.nanoTime();
                                    if (last > 0) {
                                        maxGap.accumulateAndGet((now - last) / 1_000_000, Math::max);
                                    }
                                    last = now;
                                    messages.incrementAndGet();
                                }
                            }
                        }
                    } catch (Exception e) {
                        Thread.currentThread().interrupt();
                    }
                }, "page-" + p);
                t.setDaemon(true);
                t.start();
                readers.add(t);
            }
            for (Thread t : readers) {
                t.join((long) (simSeconds / speed * 1000) + 5000);
            }
            double lag = op.maxLagMillis();
            double gapLate = Math.max(0, maxGap.get() - 1000.0 / ConsoleServer.STREAM_HZ);
            boolean ok = lag <= TARGET_LAG_MS && gapLate <= TARGET_LAG_MS;
            out.printf(Locale.ROOT, "console load: 20 UAVs, %d pages, %.0f s simulated at %.0fx, positions at %d Hz, on 127.0.0.1%n",
                    pages, simSeconds, speed, ConsoleServer.STREAM_HZ);
            out.printf(Locale.ROOT, "| %-34s | %9s | %-6s |%n", "measure", "value", "target");
            out.printf(Locale.ROOT, "|%s|%s|%s|%n", "-".repeat(36), "-".repeat(11), "-".repeat(8));
            out.printf(Locale.ROOT, "| %-34s | %9d | %-6s |%n", "position messages received", messages.get(), "");
            out.printf(Locale.ROOT, "| %-34s | %6.1f ms | %-6s |%n", "operation loop behind, worst", lag, lag <= TARGET_LAG_MS ? "met" : "missed");
            out.printf(Locale.ROOT, "| %-34s | %7.1f s | %-6s |%n", "  at simulated time", op.maxLagAtMillis() / 1000.0, "");
            out.printf(Locale.ROOT, "| %-34s | %6d ms | %-6s |%n", "longest gap between positions", maxGap.get(),
                    gapLate <= TARGET_LAG_MS ? "met" : "missed");
            out.printf(Locale.ROOT, "target: the loops never more than %.0f ms behind%n", TARGET_LAG_MS);
            out.flush();
            return ok;
        }
    }
}
