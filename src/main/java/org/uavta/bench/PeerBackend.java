package org.uavta.bench;

import org.uavta.planning.PlanningBackend;
import org.uavta.planning.PlanningProblem;

/**
 * A third-party solver compared in {@code uavta bench} (jsprit, OR-Tools routing). They are
 * not dependencies of the library: they are built with the Maven profile {@code peers} and
 * found through {@link java.util.ServiceLoader}.
 */
public interface PeerBackend extends PlanningBackend {

    /** Whether the solver can express this problem (e.g. only visits, no flights or tracks). */
    boolean canExpress(PlanningProblem problem);
}
