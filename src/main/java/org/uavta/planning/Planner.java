package org.uavta.planning;

import java.time.Duration;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.function.Consumer;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The planning module (thesis 6.2, 7.3): solves the interrupting and the non-interrupting
 * problem of a replanning at the same time with one backend, keeps the better plan and
 * records both metrics and which variant won. When nothing executes at the offset the two
 * problems are the same and it is solved once. Planning runs on the planner's own threads
 * and the result goes to a callback; nothing here blocks the caller.
 */
public final class Planner implements AutoCloseable {

    private static final Logger LOG = LoggerFactory.getLogger(Planner.class);

    /**
     * One replanning's result.
     *
     * @param generation      the replanning's number; a controller applies only the newest
     * @param problems        the two problems
     * @param interrupting    outcome of the interrupting problem
     * @param nonInterrupting outcome of the non-interrupting problem (the same object when the problems are identical)
     * @param chosen          the variant whose plan was kept, if any was solved
     * @param plan            the kept plan
     * @param planningTime    wall-clock time of the whole replanning
     */
    public record Result(long generation, ProblemPair problems, PlanningOutcome interrupting, PlanningOutcome nonInterrupting,
                         Optional<Variant> chosen, Optional<Plan> plan, Duration planningTime) {

        /** The cost of a variant's plan under its problem's objective, or NaN if it was not solved. */
        public double cost(Variant v) {
            PlanningOutcome o = v == Variant.INTERRUPTING ? interrupting : nonInterrupting;
            return o instanceof PlanningOutcome.Solved s ? s.plan().cost(problems.get(v)) : Double.NaN;
        }

        /** The problem the kept plan solves. */
        public Optional<PlanningProblem> chosenProblem() {
            return chosen.map(problems::get);
        }
    }

    private final PlanningBackend backend;
    private final ExecutorService pool;

    /** A planner over {@code backend} with two planning threads. */
    public Planner(PlanningBackend backend) {
        this.backend = Objects.requireNonNull(backend, "backend");
        this.pool = Executors.newFixedThreadPool(3, r -> {
            Thread t = new Thread(r, "uavta-planner");
            t.setDaemon(true);
            return t;
        });
    }

    /** The backend. */
    public PlanningBackend backend() {
        return backend;
    }

    /**
     * Starts a replanning; the result is handed to {@code callback} on a planner thread and
     * completes the returned future.
     */
    public CompletableFuture<Result> planAsync(long generation, ProblemPair pair, SolveLimits limits, Consumer<Result> callback) {
        return CompletableFuture.supplyAsync(() -> plan(generation, pair, limits), pool).whenComplete((r, e) -> {
            if (r != null) {
                callback.accept(r);
            } else {
                LOG.error("replanning {} failed", generation, e);
            }
        });
    }

    /** Runs a replanning on the planner's threads and waits for it. */
    public Result plan(long generation, ProblemPair pair, SolveLimits limits) {
        long t0 = System.nanoTime();
        PlanningOutcome intr;
        PlanningOutcome non;
        if (pair.identical()) {
            intr = backend.solve(pair.interrupting(), limits);
            non = intr;
        } else {
            SolveLimits each = limits.withThreads(Math.max(1, limits.threads() / 2));
            CompletableFuture<PlanningOutcome> fi = CompletableFuture.supplyAsync(() -> backend.solve(pair.interrupting(), each), pool);
            CompletableFuture<PlanningOutcome> fn = CompletableFuture.supplyAsync(() -> backend.solve(pair.nonInterrupting(), each), pool);
            intr = fi.join();
            non = fn.join();
        }
        Optional<Variant> chosen = choose(pair, intr, non);
        Optional<Plan> plan = chosen.map(v -> ((PlanningOutcome.Solved) (v == Variant.INTERRUPTING ? intr : non)).plan());
        Result r = new Result(generation, pair, intr, non, chosen, plan, Duration.ofNanos(System.nanoTime() - t0));
        LOG.info("replanning {} with {}: {} kept (interrupting {}, non-interrupting {}) in {} ms", generation, backend.name(),
                chosen.map(Enum::name).orElse("nothing"), r.cost(Variant.INTERRUPTING), r.cost(Variant.NON_INTERRUPTING),
                r.planningTime().toMillis());
        return r;
    }

    /**
     * The better variant. A task a vehicle is executing at the offset counts as done in the
     * non-interrupting plan (its vehicle finishes it), so an interrupting plan that does not
     * plan it again would take a started task from its vehicle only to leave it out: the
     * non-interrupting plan is kept then, whatever else the two plans do. Otherwise fewer tasks
     * left out, then the lower cost with the stability term's charge (what each search
     * minimised, {@link Plan#stabilityCharge}); interrupting on a tie.
     */
    static Optional<Variant> choose(ProblemPair pair, PlanningOutcome intr, PlanningOutcome non) {
        boolean a = intr instanceof PlanningOutcome.Solved;
        boolean b = non instanceof PlanningOutcome.Solved;
        if (!a && !b) {
            return Optional.empty();
        }
        if (a != b) {
            return Optional.of(a ? Variant.INTERRUPTING : Variant.NON_INTERRUPTING);
        }
        Plan pi = ((PlanningOutcome.Solved) intr).plan();
        Plan pn = ((PlanningOutcome.Solved) non).plan();
        if (pair.executingAtOffset().keySet().stream().anyMatch(t -> pi.vehicleOf(t).isEmpty())) {
            return Optional.of(Variant.NON_INTERRUPTING);
        }
        if (pi.unassigned().size() != pn.unassigned().size()) {
            return Optional.of(pi.unassigned().size() < pn.unassigned().size() ? Variant.INTERRUPTING : Variant.NON_INTERRUPTING);
        }
        return Optional.of(pi.cost(pair.interrupting()) + pi.stabilityCharge(pair.interrupting())
                <= pn.cost(pair.nonInterrupting()) + pn.stabilityCharge(pair.nonInterrupting()) + 1e-9
                ? Variant.INTERRUPTING : Variant.NON_INTERRUPTING);
    }

    @Override
    public void close() {
        pool.shutdownNow();
    }
}
