package org.uavta.operation;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

import org.uavta.control.Controller;
import org.uavta.control.ControllerConfig;
import org.uavta.record.Journal;
import org.uavta.record.RunRecorder;
import org.uavta.decompose.StandardDecomposer;
import org.uavta.model.OperationModel;
import org.uavta.planning.Planner;
import org.uavta.planning.PlanningBackend;
import org.uavta.sim.FlightSimulator;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioEvent;

/**
 * The one place an operation is put together: the bundled simulator, the run recorder (and the
 * journal), the planner on its backend and the controller, wired to each other, for a fresh run
 * of a scenario or one restored from its journal. The command line, the console, the resume and
 * the test kit all build theirs here:
 *
 * <pre>{@code
 * try (Operation op = Operation.of(scenario).backend(new NativeBackend()).controller(config).journal(j).build()) {
 *     ... op.sim().step(); op.controller().tick(op.sim().now()); ...
 * }
 * }</pre>
 *
 * Closing it ends the planner's threads.
 */
public final class Operation implements AutoCloseable {

    private final Scenario scenario;
    private final FlightSimulator sim;
    private final RunRecorder recorder;
    private final Planner planner;
    private final Controller controller;
    private final OperationModel model;
    private final Journal journal;
    private final List<ScenarioEvent> toPlay;
    private final boolean spawned;

    private Operation(Builder b) {
        Restoration r = b.restoration;
        this.scenario = r == null ? b.scenario : r.scenario();
        this.journal = b.journal;
        FlightSimulator.Config simConfig = ScenarioPlayer.simulatorConfig(scenario, b.simulator);
        this.sim = new FlightSimulator(simConfig, r == null ? org.uavta.model.AbsoluteTime.ZERO : r.at(), b.dynamics);
        this.recorder = new RunRecorder();
        this.planner = new Planner(b.backend);
        if (r == null) {
            ScenarioPlayer.startJournal(scenario, recorder, journal);
            this.model = new OperationModel(scenario.constants(), StandardDecomposer.standard());
            this.controller = new Controller(model, planner, b.config, recorder);
            controller.attach(sim);
            sim.setListener(controller);
            scenario.fleet().forEach(f -> controller.setHome(f.id(), f.home()));
            this.toPlay = new ArrayList<>(scenario.events());
            this.spawned = false;
        } else {
            this.model = r.model();
            this.controller = r.controller(sim, planner, b.config, recorder, journal, b.read, c -> ScenarioPlayer.connect(r, sim, c));
            this.toPlay = new ArrayList<>(r.later());
            this.spawned = true;
        }
    }

    /** An operation that flies {@code scenario} from its start. */
    public static Builder of(Scenario scenario) {
        Builder b = new Builder();
        b.scenario = Objects.requireNonNull(scenario, "scenario");
        return b;
    }

    /** An operation that goes on with the run {@code read} records, as {@code r} restored it. */
    public static Builder restored(Restoration r, Journal.Read read) {
        Builder b = new Builder();
        b.restoration = Objects.requireNonNull(r, "restoration");
        b.read = Objects.requireNonNull(read, "read");
        return b;
    }

    /** How an operation is put together; the backend and the controller's configuration must be given. */
    public static final class Builder {
        private Scenario scenario;
        private Restoration restoration;
        private Journal.Read read;
        private PlanningBackend backend;
        private ControllerConfig config;
        private FlightSimulator.Config simulator = FlightSimulator.Config.DEFAULT;
        private Journal journal;
        private org.uavta.sim.FixedWingDynamics dynamics;

        private Builder() {
        }

        /** What flies the fixed-wings it flies (default null: the simulator's kinematics); the caller closes it. */
        public Builder dynamics(org.uavta.sim.FixedWingDynamics d) {
            this.dynamics = d;
            return this;
        }

        /** The planning backend. */
        public Builder backend(PlanningBackend b) {
            this.backend = Objects.requireNonNull(b, "backend");
            return this;
        }

        /** How the controller replans. */
        public Builder controller(ControllerConfig c) {
            this.config = Objects.requireNonNull(c, "config");
            return this;
        }

        /** The bundled simulator's settings (default {@link FlightSimulator.Config#DEFAULT}; the world is the scenario's). */
        public Builder simulator(FlightSimulator.Config c) {
            this.simulator = Objects.requireNonNull(c, "simulator");
            return this;
        }

        /** The journal to write (default none); a fresh run needs an empty one. */
        public Builder journal(Journal j) {
            this.journal = j;
            return this;
        }

        /**
         * The operation, wired.
         *
         * @throws IllegalStateException    without a backend or a controller configuration
         * @throws IllegalArgumentException if a fresh run's journal holds an earlier run
         */
        public Operation build() {
            if (backend == null || config == null) {
                throw new IllegalStateException("an operation needs a backend and a controller configuration");
            }
            return new Operation(this);
        }
    }

    public Scenario scenario() {
        return scenario;
    }

    public FlightSimulator sim() {
        return sim;
    }

    public RunRecorder recorder() {
        return recorder;
    }

    public Controller controller() {
        return controller;
    }

    public OperationModel model() {
        return model;
    }

    /** The journal written, or null for none. */
    public Journal journal() {
        return journal;
    }

    /** The scenario's events still to play, in order. */
    public List<ScenarioEvent> toPlay() {
        return List.copyOf(toPlay);
    }

    /** Whether the fleet is in the air already (a restored run). */
    public boolean spawned() {
        return spawned;
    }

    /** Ends the planner's threads. */
    @Override
    public void close() {
        planner.close();
    }
}
