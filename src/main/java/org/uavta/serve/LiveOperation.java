package org.uavta.serve;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.function.Function;

import com.fasterxml.jackson.databind.node.ObjectNode;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.control.Controller;
import org.uavta.control.ControllerConfig;
import org.uavta.record.Journal;
import org.uavta.record.RunEvent;
import org.uavta.record.RunRecorder;
import org.uavta.model.OperationModel;
import org.uavta.planning.PlanningBackend;
import org.uavta.operation.Operation;
import org.uavta.operation.Restoration;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioEvent;
import org.uavta.operation.ScenarioPlayer;
import org.uavta.sim.FlightSimulator;

/**
 * An operation flown live in the bundled simulator, in real time or {@code speed} times faster:
 * the scenario's fleet, its timed events, and whatever the operator asks on the way. Everything
 * that touches the controller, the simulator or the model runs on the operation's own thread:
 * {@link #call} queues a function there and completes with its result after the current step.
 */
public final class LiveOperation implements AutoCloseable {

    private static final Logger LOG = LoggerFactory.getLogger(LiveOperation.class);

    /**
     * What the operation's thread holds; only functions given to {@link #call} see it.
     *
     * @param journal the operation journal, or null for none
     */
    public record World(Scenario scenario, FlightSimulator sim, Controller controller, OperationModel model, RunRecorder recorder,
                        Journal journal) {

        /**
         * Journals an operator's command just carried out (a scenario event with its {@code at}),
         * so that a restart does it again at its time.
         */
        public void journalCommand(ObjectNode event) {
            if (journal != null) {
                journal.command(event);
            }
        }
    }

    private final World world;
    private final Operation operation;
    private final double speed;
    private final BlockingQueue<Runnable> commands = new LinkedBlockingQueue<>();
    private final Thread thread;
    private final List<ScenarioEvent> toPlay;
    private boolean spawned;
    private final Object wake = new Object();
    private volatile boolean running = true;
    private volatile long maxLagNanos;
    private volatile long maxLagAtMillis;

    /**
     * Starts the operation.
     *
     * @param speed simulated seconds per wall-clock second, &gt; 0
     */
    public LiveOperation(Scenario s, PlanningBackend backend, ControllerConfig config, double speed) {
        this(s, backend, config, speed, null);
    }

    /**
     * Starts the operation, journaling it to {@code journal} (null for none; else a journal of no run yet).
     *
     * @param speed simulated seconds per wall-clock second, &gt; 0
     */
    public LiveOperation(Scenario s, PlanningBackend backend, ControllerConfig config, double speed, Journal journal) {
        this(Operation.of(s).backend(backend).controller(config).journal(journal), speed);
    }

    /**
     * Goes on with the operation a journal records (a restart of the console): see
     * {@link Restoration}; it journals on to {@code journal} (null for none).
     *
     * @param speed simulated seconds per wall-clock second, &gt; 0
     */
    public LiveOperation(Restoration r, Journal.Read read, PlanningBackend backend, ControllerConfig config, double speed, Journal journal) {
        this(Operation.restored(r, read).backend(backend).controller(config).journal(journal), speed);
    }

    /**
     * Starts the operation {@code b} puts together (its backend, controller settings, journal and,
     * if any, the dynamics that fly its fixed-wings, which the caller closes).
     *
     * @param speed simulated seconds per wall-clock second, &gt; 0
     */
    public LiveOperation(Operation.Builder b, double speed) {
        this.speed = checked(speed);
        this.operation = b.build();
        Operation op = operation;
        this.world = new World(op.scenario(), op.sim(), op.controller(), op.model(), op.recorder(), op.journal());
        this.toPlay = new ArrayList<>(op.toPlay());
        this.spawned = op.spawned();
        this.thread = start();
    }

    private static double checked(double speed) {
        if (!(speed > 0) || !Double.isFinite(speed)) {
            throw new IllegalArgumentException("speed (" + speed + ") must be > 0");
        }
        return speed;
    }

    private Thread start() {
        Thread t = new Thread(this::loop, "uavta-operation");
        t.setDaemon(true);
        t.start();
        return t;
    }

    /** Tells {@code l} of every run event, on the operation's thread (it must not block). */
    public void listen(java.util.function.Consumer<RunEvent> l) {
        world.recorder().listen(l);
    }

    /** Runs {@code f} on the operation's thread after the current step; its result or its exception completes the future. */
    public <T> CompletableFuture<T> call(Function<World, T> f) {
        CompletableFuture<T> out = new CompletableFuture<>();
        if (!running) {
            out.completeExceptionally(new IllegalStateException("the operation has stopped"));
            return out;
        }
        commands.add(() -> {
            try {
                out.complete(f.apply(world));
            } catch (RuntimeException e) {
                out.completeExceptionally(e);
            }
        });
        return out;
    }

    private void loop() {
        Scenario s = world.scenario();
        FlightSimulator sim = world.sim();
        Controller controller = world.controller();
        List<ScenarioEvent> events = toPlay;
        long wall0 = System.nanoTime();
        long sim0 = sim.now().millis();
        long lastSample = -1000;
        try {
            while (running) {
                var now = sim.now();
                if (!spawned && !now.isBefore(s.spawnAt())) {
                    ScenarioPlayer.appear(s, sim);
                    spawned = true;
                }
                while (!events.isEmpty() && !events.get(0).at().isAfter(now)) {
                    play(events.remove(0));
                }
                for (Runnable r; (r = commands.poll()) != null; ) {
                    r.run();
                }
                controller.tick(now);
                if (spawned && now.millis() - lastSample >= 1000) {
                    lastSample = now.millis();
                    ScenarioPlayer.sample(sim, controller, world.recorder(), world.journal(), now);
                }
                sim.step();
                long due = wall0 + (long) ((sim.now().millis() - sim0) * 1_000_000L / speed);
                long wait = due - System.nanoTime();
                if (wait > 0) {
                    // woken by close(), not interrupted: an interrupt would close the journal's channel mid-write
                    synchronized (wake) {
                        if (running) {
                            wake.wait(wait / 1_000_000L, (int) (wait % 1_000_000L));
                        }
                    }
                } else if (-wait > maxLagNanos) {
                    maxLagNanos = -wait;
                    maxLagAtMillis = sim.now().millis();
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (RuntimeException e) {
            LOG.error("the operation stopped", e);
        } finally {
            running = false;
            controller.stop();
            for (Runnable r; (r = commands.poll()) != null; ) {
                r.run();
            }
        }
    }

    /** A scenario event; one the operator's actions made impossible (a mission id taken, say) is said and skipped. */
    private void play(ScenarioEvent e) {
        try {
            ScenarioPlayer.play(e, world.controller(), world.sim());
        } catch (IllegalArgumentException ex) {
            LOG.warn("{} at {} skipped: {}", e.getClass().getSimpleName(), e.at(), ex.getMessage());
        }
    }

    /** How far behind the wall clock the operation's loop has been at worst, ms (0: never late). */
    public double maxLagMillis() {
        return maxLagNanos / 1e6;
    }

    /** The simulated time at which the loop was furthest behind, ms. */
    public long maxLagAtMillis() {
        return maxLagAtMillis;
    }

    /** Whether the operation still runs. */
    public boolean running() {
        return running;
    }

    /** Stops the operation (its planning too) and waits for its thread. */
    @Override
    public void close() {
        running = false;
        synchronized (wake) {
            wake.notifyAll();
        }
        try {
            thread.join(10_000);
            if (thread.isAlive()) {
                thread.interrupt();
                thread.join(10_000);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        operation.close();
    }

    /** For messages. */
    @Override
    public String toString() {
        return "LiveOperation[" + world.scenario().name() + ", x" + speed + "]";
    }
}
