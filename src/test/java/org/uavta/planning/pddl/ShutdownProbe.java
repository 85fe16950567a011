package org.uavta.planning.pddl;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;

/**
 * A JVM that runs a planner under {@link PlannerProcess} with a long deadline until it is
 * ended from outside: {@code ShutdownProbe SCRIPT WORKDIR}. {@link PlannerWrapperTest} ends
 * it with SIGTERM and checks that the planner's processes went with it.
 */
final class ShutdownProbe {

    private ShutdownProbe() {
    }

    public static void main(String[] args) {
        PlannerProcess.run(List.of("bash", args[0]), Path.of(args[1]), Duration.ofMinutes(2), Duration.ofMillis(500), System::nanoTime);
    }
}
