package org.uavta.control;

import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.function.BiFunction;
import java.util.function.Consumer;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.OperationModel;
import org.uavta.model.PlanTime;
import org.uavta.planning.Cancellation;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.Planner;
import org.uavta.planning.ProblemFactory;
import org.uavta.planning.ProblemPair;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.Unassigned;
import org.uavta.planning.Variant;
import org.uavta.record.RunEvent;
import org.uavta.record.RunRecord;
import org.uavta.record.RunRecorder;

/**
 * The controller's replanning pipeline: it starts a replanning (the problem pair with the plan
 * being flown kept as the stability term says and the promises made), supersedes the one under
 * way, says when a plan is due (at its offset; in real time a late one as soon as it is there),
 * keeps the promises of applied plans and records every replanning. In real time it plans from
 * as far ahead as the last late plan took to come.
 */
final class ReplanPipeline {

    private static final Logger LOG = LoggerFactory.getLogger(ReplanPipeline.class);

    /** Real time: how much longer than its planning took a replanning plans ahead (the plan comes when it is due). */
    private static final double LEAD_MARGIN = 1.25;

    /** A plan that comes this much after its offset, s, is checked against what the fleet did since it was made. */
    static final double LATE_S = 0.5;

    /** A replanning under way. */
    record Pending(long generation, AbsoluteTime requestedAt, AbsoluteTime offset, String reason, ProblemPair pair,
                   Cancellation cancellation, CompletableFuture<Planner.Result> result, int worldVersion,
                   Set<String> brokenPromises) {
    }

    private final OperationModel model;
    private final Planner planner;
    private final RunRecorder recorder;
    /** Per task without a deadline, the end the first plan that held it promised (see {@link ControllerConfig#commitSeconds()}). */
    private final Map<String, AbsoluteTime> promised = new HashMap<>();
    private long generation;
    private Pending pending;
    /** Real time: how long the last late plan took to come, simulated s (halved by each plan in time). */
    private double planLeadSeconds;
    private long leadMeasured;

    ReplanPipeline(OperationModel model, Planner planner, RunRecorder recorder) {
        this.model = model;
        this.planner = planner;
        this.recorder = recorder;
    }

    /** The replanning under way, if any. */
    Optional<Pending> pending() {
        return Optional.ofNullable(pending);
    }

    /** Whether the plan of the replanning under way is there. */
    boolean inHand() {
        Pending p = pending;
        return p != null && p.result().isDone();
    }

    /** A resumed run numbers its replannings on from {@code last}. */
    void continueFrom(long last) {
        if (last < generation) {
            throw new IllegalArgumentException("generation " + last + " is before this controller's " + generation);
        }
        generation = last;
    }

    /** What a vehicle taken out was to do is promised anew by the plan that gives it to another. */
    void forgetPromises(List<String> taskIds) {
        promised.keySet().removeAll(taskIds);
    }

    /**
     * Starts a replanning at {@code now}: its plan starts at t_rep from now (in real time at
     * least {@link #LEAD_MARGIN} times as far ahead as the last late plan took); the one under
     * way is superseded (in virtual time this waits for its search to stop, so that runs repeat).
     *
     * @param build the problem pair of a generation from its offset
     */
    void start(AbsoluteTime now, String reason, ControllerConfig config, Optional<Plan> current,
               BiFunction<Long, AbsoluteTime, ProblemPair> build, Map<String, Double> ownMoveWeights, int worldVersion) {
        long gen = ++generation;
        AbsoluteTime offset = now.plusSeconds(Math.max(config.tRepSeconds(), LEAD_MARGIN * planLeadSeconds));
        ProblemPair built = build.apply(gen, offset);
        ProblemPair free = current.map(c -> ProblemFactory.withStability(built, c, config.stability(), ownMoveWeights)).orElse(built);
        // promises: a promise past its slack is renewed by the next plan
        promised.values().removeIf(at -> at.plusSeconds(config.commitSeconds()).isBefore(offset));
        Set<String> committed = new HashSet<>();
        ProblemPair pair = ProblemFactory.withPromises(free, Map.copyOf(promised), config.commitSeconds(), committed);
        recorder.event(new RunEvent.ReplanningStarted(now, gen, offset, reason));
        LOG.info("replanning {} at {} (plan from {}): {}", gen, now, offset, reason);
        if (pending != null) {
            // superseded: its search stops and its planner processes end now, before the new one runs
            Pending old = pending;
            old.cancellation().cancel();
            if (config.waitForPlans()) {
                old.result().join();
                superseded(old, now);
            } else {
                old.result().whenComplete((r, e) -> superseded(old, now));
            }
            pending = null;
        }
        Cancellation cancel = Cancellation.create();
        SolveLimits limits = config.limits().withSeed(config.limits().seed() + gen).withCancellation(cancel);
        Consumer<Planner.Result> ready = r -> LOG.debug("plan {} is ready after {} ms", r.generation(), r.planningTime().toMillis());
        Set<String> broken = java.util.concurrent.ConcurrentHashMap.newKeySet();
        CompletableFuture<Planner.Result> f = planner.planAsync(gen, pair, limits, ready).thenCompose(r -> {
            // a promise no plan kept: planned again without the promises, each task it leaves promised anew
            Set<String> left = new HashSet<>(committed);
            left.retainAll(r.plan().map(pl -> pl.unassigned().stream().map(Unassigned::taskId).toList()).orElse(List.copyOf(committed)));
            if (left.isEmpty() || cancel.isCancelled()) {
                return CompletableFuture.completedFuture(r);
            }
            broken.addAll(left);
            LOG.warn("replanning {}: no plan keeps the promises of {}; planned without promises", gen, left);
            return planner.planAsync(gen, free, limits, ready);
        });
        pending = new Pending(gen, now, offset, reason, pair, cancel, f, worldVersion, broken);
    }

    /**
     * The replanning whose plan is to be applied at {@code now}, taken off the pipeline: at its
     * offset (virtual time waits for it there), in real time a late one as soon as it is there;
     * never one made before the world changed ({@code worldVersion}).
     */
    Optional<Pending> due(AbsoluteTime now, ControllerConfig config, int worldVersion) {
        if (pending != null && !config.waitForPlans() && pending.result().isDone() && leadMeasured != pending.generation()) {
            leadMeasured = pending.generation();
            // a plan that came late: the next ones plan from as far ahead as it took; one in time halves that
            planLeadSeconds = now.secondsSince(pending.offset()) > LATE_S ? now.secondsSince(pending.requestedAt()) : planLeadSeconds / 2;
        }
        if (pending != null && pending.worldVersion() == worldVersion && !pending.offset().isAfter(now)
                && (config.waitForPlans() || pending.result().isDone())) {
            Pending p = pending;
            pending = null;
            return Optional.of(p);
        }
        return Optional.empty();
    }

    /**
     * Real time: whether a replanning is still searching for a plan that can still apply; the
     * next one does not cut it short (plans slower than t_rep would never come).
     */
    boolean searching(ControllerConfig config, int worldVersion) {
        return pending != null && !config.waitForPlans() && !pending.result().isDone() && pending.worldVersion() == worldVersion;
    }

    /**
     * Ends the planning: a replanning under way is cancelled and recorded as superseded, once
     * its search has stopped and its planner processes are gone.
     */
    void stop(AbsoluteTime now) {
        if (pending != null) {
            Pending p = pending;
            pending = null;
            p.cancellation().cancel();
            try {
                p.result().join();
            } catch (java.util.concurrent.CompletionException e) {
                LOG.warn("replanning {} failed while it was cancelled", p.generation(), e.getCause());
            }
            superseded(p, now);
        }
    }

    /**
     * The promises of an applied plan: each task without a deadline that it plans, and that has
     * no promise yet (or one no plan could keep), is promised to end when this plan says.
     */
    void promise(Plan plan, Set<String> broken, ControllerConfig config) {
        promised.keySet().removeAll(broken);
        if (!Double.isFinite(config.commitSeconds())) {
            return;
        }
        for (String v : plan.routes().keySet()) {
            for (PlanElement.TaskStep s : plan.taskSteps(v)) {
                model.task(s.taskId()).filter(t -> !t.window().hasDeadline()).ifPresent(t -> promised.putIfAbsent(t.id(),
                        plan.timeline().toAbsolute(PlanTime.ofSeconds(s.end()))));
            }
        }
        promised.keySet().removeIf(id -> model.task(id).map(t -> !t.isOpen()).orElse(true));
    }

    /** Records a replanning that a newer one (or the run's end) cancelled at {@code at}: nothing of its (cut short) search is kept. */
    private void superseded(Pending p, AbsoluteTime at) {
        recorder.replanning(RunRecord.Replanning.superseded(start(p), p.pair().interrupting()));
        recorder.event(new RunEvent.PlanDiscarded(at, p.generation(), RunEvent.PlanDiscarded.SUPERSEDED));
    }

    /** Records a replanning; {@code discarded} says why its plan was not applied (null: it was). */
    void record(Pending p, Planner.Result r, String discarded, AbsoluteTime at) {
        recorder.replanning(RunRecord.Replanning.finished(start(p), r, p.pair().interrupting(), discarded == null));
        if (discarded != null) {
            recorder.event(new RunEvent.PlanDiscarded(at, p.generation(), discarded));
        }
    }

    private RunRecord.Replanning.Start start(Pending p) {
        return new RunRecord.Replanning.Start(p.generation(), p.requestedAt(), p.offset(), p.reason(), planner.backend().name());
    }
}
