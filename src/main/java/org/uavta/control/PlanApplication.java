package org.uavta.control;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Task;
import org.uavta.model.TaskState;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.Planner;
import org.uavta.planning.ProblemPair;
import org.uavta.planning.Unassigned;
import org.uavta.planning.Variant;
import org.uavta.model.WayPoint;
import org.uavta.record.RunEvent;
import org.uavta.record.RunRecord;
import org.uavta.record.RunRecorder;

/**
 * Applying a plan: what it keeps of the plan being flown (the tasks their vehicles finish, the
 * part of a visit's hold done), what it interrupts or abandons, the way-points each vehicle is
 * sent from the plan's offset; in real time, a plan that came late is checked against what the
 * fleet did since it was made.
 */
final class PlanApplication {

    private static final Logger LOG = LoggerFactory.getLogger(PlanApplication.class);

    private final OperationModel model;
    private final FleetState fleet;
    private final TaskProgress progress;
    private final ReplanPipeline pipeline;
    private final AirspaceGuard guard;
    private final FlightPlans flightPlans;
    private final RunRecorder recorder;
    private final ControlHooks hooks;

    PlanApplication(OperationModel model, FleetState fleet, TaskProgress progress, ReplanPipeline pipeline, AirspaceGuard guard,
                    RunRecorder recorder, ControlHooks hooks) {
        this.model = model;
        this.fleet = fleet;
        this.progress = progress;
        this.pipeline = pipeline;
        this.guard = guard;
        this.flightPlans = new FlightPlans(model);
        this.recorder = recorder;
        this.hooks = hooks;
    }

    /**
     * What a plan that came late would undo: a task it plans that ended since it was made, or
     * that a vehicle has started since (or, in the interrupting plan, is flying): applied, it
     * would start again a task that is being flown, or give it to a second vehicle.
     */
    private List<String> overtaken(ReplanPipeline.Pending p, Plan plan, Variant variant) {
        List<String> why = new ArrayList<>();
        for (String v : plan.routes().keySet()) {
            for (PlanElement.TaskStep s : plan.taskSteps(v)) {
                Optional<Task> t = model.task(s.taskId());
                String by = progress.executor(s.taskId()).orElse(null);
                if (t.isEmpty() || !t.get().isOpen()) {
                    why.add(s.taskId() + " ended");
                } else if (by != null && (variant == Variant.INTERRUPTING || !by.equals(p.pair().executingAtOffset().get(s.taskId())))) {
                    why.add(by + " is flying " + s.taskId());
                }
            }
        }
        return why;
    }

    /** Applies the plan of replanning {@code p} at {@code now}; the plan, if it was applied (there was one, and it was not discarded). */
    Optional<Plan> apply(ReplanPipeline.Pending p, Planner.Result r, AbsoluteTime now) {
        if (r.plan().isEmpty()) {
            pipeline.record(p, r, "no plan was found", p.offset());
            LOG.warn("replanning {} found no plan; the vehicles go on with the current one", p.generation());
            return Optional.empty();
        }
        Plan plan = r.plan().get();
        Variant variant = r.chosen().orElseThrow();
        if (discardedAsLate(p, r, plan, variant, now)) {
            return Optional.empty();
        }
        pipeline.record(p, r, null, now);
        if (!p.brokenPromises().isEmpty()) {
            recorder.event(new RunEvent.PromisesBroken(now, p.generation(), p.brokenPromises().stream().sorted().toList()));
        }
        pipeline.promise(plan, p.brokenPromises(), hooks.config());
        fleet.states().forEach(x -> x.holding = null);
        model.rebaseTo(plan.timeline());
        Set<String> planned = interruptPlanned(plan);
        Map<String, String> keepExecuting = new HashMap<>(variant == Variant.NON_INTERRUPTING ? p.pair().executingAtOffset() : Map.of());
        // a task its vehicle is flying that the plan does not give anyone (the plan took it as done
        // by its start, or left it out): the vehicle finishes it; a plan never takes a started
        // task from its vehicle only to leave it out
        progress.executing().forEach((task, v) -> {
            if (!planned.contains(task) && progress.stillFlown(task)) {
                keepExecuting.putIfAbsent(task, v);
            }
        });
        progress.abandon(now, plan, planned, keepExecuting);
        // a visit being measured that the new plan does not let its vehicle finish starts afresh when it is done again
        progress.keepHoldsOf(keepExecuting.keySet());
        for (String v : fleet.ids()) {
            if (!fleet.tracks(v) && !fleet.isOut(v)) {
                send(p, plan, variant, v, keepExecuting);
            }
        }
        recorder.event(new RunEvent.PlanApplied(now, p.generation(), variant.name().toLowerCase(java.util.Locale.ROOT)));
        Set<String> leftOut = new HashSet<>();
        plan.unassigned().stream().map(Unassigned::taskId).forEach(leftOut::add);
        boolean missing = model.openTasks().stream().anyMatch(t -> t.state() == TaskState.PENDING
                && !planned.contains(t.id()) && !leftOut.contains(t.id()) && !keepExecuting.containsKey(t.id()));
        if (missing) {
            hooks.replanBecause("tasks the plan assumed done are not done yet");
        }
        return Optional.of(plan);
    }

    /**
     * Real time: a plan that came after its start and would undo what the fleet did since
     * ({@link #overtaken}) is recorded as discarded, and a replanning starts; true then.
     */
    private boolean discardedAsLate(ReplanPipeline.Pending p, Planner.Result r, Plan plan, Variant variant, AbsoluteTime now) {
        double late = now.secondsSince(p.offset());
        if (hooks.config().waitForPlans() || late <= ReplanPipeline.LATE_S) {
            return false;
        }
        List<String> overtaken = overtaken(p, plan, variant);
        if (overtaken.isEmpty()) {
            return false;
        }
        String why = String.format(java.util.Locale.ROOT, "it came %.1f s late (after its start) and the fleet has moved on: %s", late,
                String.join(", ", overtaken.subList(0, Math.min(5, overtaken.size())))
                        + (overtaken.size() > 5 ? " and " + (overtaken.size() - 5) + " more" : ""));
        pipeline.record(p, r, why, now);
        LOG.warn("plan {} discarded: {}", p.generation(), why);
        hooks.replanBecause("plan " + p.generation() + " came late");
        return true;
    }

    /** The tasks a plan gives to vehicles, recorded so; one being executed is interrupted: it starts again as the plan says. */
    private Set<String> interruptPlanned(Plan plan) {
        Set<String> planned = new HashSet<>();
        for (var route : plan.routes().entrySet()) {
            for (PlanElement.TaskStep s : plan.taskSteps(route.getKey())) {
                planned.add(s.taskId());
                recorder.planned(s.taskId(), route.getKey());
                if (model.task(s.taskId()).filter(t -> t.state() == TaskState.EXECUTING).isPresent()) {
                    model.setState(s.taskId(), TaskState.PENDING);
                    progress.stop(s.taskId());
                }
            }
        }
        return planned;
    }

    /**
     * Sends vehicle {@code v} its way-points of an applied plan, from the plan's offset: the
     * way-points it still has up to the end of a task it finishes (the unchangeable part), then
     * its part of the plan, kept out of restricted airspace.
     */
    private void send(ReplanPipeline.Pending p, Plan plan, Variant variant, String v, Map<String, String> keepExecuting) {
        List<WayPoint> wps = new ArrayList<>();
        Point from = hooks.sim().position(v);
        for (var e : keepExecuting.entrySet()) {
            if (!e.getValue().equals(v)) {
                continue;
            }
            List<WayPoint> rest = fleet.remaining(v);
            for (int k = 0; k < rest.size(); k++) {
                WayPoint end = rest.get(k);
                if (end.endsTask().filter(e.getKey()::equals).isPresent()) {
                    wps.addAll(rest.subList(0, k));
                    // the old plan's next task and hold, merged into this way-point, are not kept
                    boolean visit = end.startsTask().equals(end.endsTask());
                    wps.add(visit ? progress.rest(end, p.offset()) : WayPoint.through(end.point(), end.height(), end.expectedAt())
                            .withEnd(end.endsTask()));
                    from = end.point();
                    break;
                }
            }
        }
        wps.addAll(wayPoints(plan, p.pair(), variant, v, from));
        wps = guard.keptOut(v, wps, hooks.sim().now());
        fleet.of(v).remaining = new ArrayList<>(wps);
        AbsoluteTime now = hooks.sim().now();
        recorder.flightPlan(new RunRecord.FlightPlan(p.generation(), v, p.offset().isAfter(now) ? p.offset() : now,
                hooks.sim().position(v), wps));
        hooks.sim().replaceFlightPlan(v, p.offset(), wps);
    }


    /** A vehicle's way-points of a plan: along the planned turns of a fixed-wing under turn-aware travel. */
    private List<WayPoint> wayPoints(Plan plan, ProblemPair pair, Variant variant, String v, Point from) {
        return flightPlans.of(plan, pair.get(variant), v, from, hooks.config().travel().turnAware());
    }
}
