package org.uavta.bench;

import java.time.Duration;
import java.util.Optional;

import org.uavta.planning.Plan;
import org.uavta.planning.PlanningProblem;

/**
 * An exact solver of the thesis' problem, to prove optima and bounds in {@code uavta bench
 * --bounds}: in the Maven profile {@code peers}, branch-and-price over routes
 * ({@code bench.peers.RouteExact}) and CP-SAT's circuit model ({@code bench.peers.CpSatExact}),
 * found through {@link java.util.ServiceLoader}; the bench runs without them.
 */
public interface ExactSolver {

    /**
     * What it proved.
     *
     * @param status  the solver's status: OPTIMAL (the plan is optimal), FEASIBLE (a plan and a bound), INFEASIBLE, UNKNOWN
     * @param plan    the best plan found, if any (to be validated)
     * @param bound   the proven lower bound of the optimum, seconds
     * @param seconds wall clock
     */
    record Result(String status, Optional<Plan> plan, double bound, double seconds) {
        /** Whether the plan is proven optimal. */
        public boolean optimal() {
            return status.equals("OPTIMAL");
        }
    }

    /** Its name in the table. */
    String name();

    /** Why it does not take {@code p}, if it does not (the bench then leaves it out for that instance). */
    default Optional<String> unsupported(PlanningProblem p) {
        return Optional.empty();
    }

    /** Solves {@code p} within {@code budget} on {@code threads} threads, from {@code hint} if given. */
    Result solve(PlanningProblem p, Optional<Plan> hint, Duration budget, int threads);

    /** The exact solvers built in, in the order of their services file. */
    static java.util.List<ExactSolver> all() {
        try {
            java.util.List<ExactSolver> out = new java.util.ArrayList<>();
            java.util.ServiceLoader.load(ExactSolver.class).forEach(out::add);
            return out;
        } catch (java.util.ServiceConfigurationError e) {
            return java.util.List.of();
        }
    }
}
