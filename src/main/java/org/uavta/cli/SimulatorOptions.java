package org.uavta.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.Map;

import org.uavta.scenario.FleetEntry;
import org.uavta.scenario.Scenario;
import org.uavta.sim.FixedWingDynamics;
import org.uavta.sim.JsbsimDynamics;
import picocli.CommandLine.Option;

/** {@code --sim} and {@code --python}: what flies the fixed-wings of the bundled simulator. */
final class SimulatorOptions {

    /** Where .ci/run installs a Python with jsbsim, from the repository's root. */
    static final Path TOOLS_PYTHON = Path.of(".tools", "venv", "bin", "python");

    @Option(names = "--sim", paramLabel = "NAME", defaultValue = "kinematic",
            description = {"what flies the fixed-wings: kinematic (the bundled simulator's turn rate; default) or jsbsim (a",
                    "6-DOF JSBSim model each, the aircraft its UAV type names in \"jsbsim\"; hovering vehicles stay kinematic)"})
    String sim;

    @Option(names = "--python", paramLabel = "PATH",
            description = "with --sim jsbsim: the Python that has the jsbsim package (default: UAVTA_PYTHON, else .tools/venv/bin/python"
                    + " if there, else python3)")
    String python;

    /** Why the simulator asked for cannot be had; the message says what to do. */
    static final class Refused extends Exception {
        Refused(String message) {
            super(message);
        }
    }

    /** Whether the option names a simulator this build has; says why not. */
    boolean valid(java.io.PrintWriter err) {
        if (!sim.equals("kinematic") && !sim.equals("jsbsim")) {
            err.println("--sim: '" + sim + "' is not one of kinematic, jsbsim");
            return false;
        }
        if (python != null && sim.equals("kinematic")) {
            err.println("--python: needs --sim jsbsim");
            return false;
        }
        return true;
    }

    /** Ends {@code d} (null: nothing to end). */
    static void close(FixedWingDynamics d) {
        if (d != null) {
            d.close();
        }
    }

    /**
     * The dynamics of {@code s}'s fixed-wings, or null for the kinematics (said on {@code out}
     * when JSBSim flies some); the caller closes them.
     *
     * @throws Refused when JSBSim cannot run here, or no fixed-wing of the fleet names an aircraft
     */
    FixedWingDynamics dynamics(Scenario s, java.io.PrintWriter out) throws Refused {
        if (!sim.equals("jsbsim")) {
            return null;
        }
        Map<String, String> aircraft = new LinkedHashMap<>();
        for (FleetEntry f : s.fleet()) {
            if (!f.vehicle().canHover()) {
                f.jsbsim().ifPresent(a -> aircraft.put(f.id(), a));
            }
        }
        if (aircraft.isEmpty()) {
            throw new Refused("--sim jsbsim: no fixed-wing of the fleet of " + s.name() + " names a JSBSim aircraft (\"jsbsim\": \"c172x\""
                    + " in its UAV type; scenarios/jsbsim/ has examples)");
        }
        String py = python != null ? python : System.getenv("UAVTA_PYTHON") != null ? System.getenv("UAVTA_PYTHON")
                : Files.isExecutable(TOOLS_PYTHON) ? TOOLS_PYTHON.toString() : "python3";
        try {
            JsbsimDynamics d = new JsbsimDynamics(py, aircraft, s.frame().latitude(), s.frame().longitude(), Duration.ofSeconds(30));
            out.println("simulator: the bundled one; " + d + ", the other vehicles its kinematics");
            return d;
        } catch (JsbsimDynamics.Unavailable e) {
            throw new Refused(e.getMessage());
        }
    }
}
