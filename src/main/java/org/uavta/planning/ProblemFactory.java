package org.uavta.planning;

import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;

import org.uavta.model.AbsoluteTime;
import org.uavta.model.FlightTask;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Task;
import org.uavta.model.Timeline;
import org.uavta.model.TimeWindow;
import org.uavta.model.TrackTask;
import org.uavta.model.Vehicle;
import org.uavta.model.VisitTask;

/**
 * Builds the planning problems of one replanning from the operation model and the plan being
 * flown (thesis 7.3.3): it estimates where each vehicle will be at {@code t_offset} and what
 * it will be doing, which tasks will be done by then, and moves every task window onto the
 * new timeline that starts at {@code t_offset}.
 *
 * <p>Only open tasks enter the problems, and of those only the ones whose window is still open
 * at {@code t_offset}: completed, missed and dropped tasks never do.
 *
 * <p>A vehicle whose plan reaches a track task by {@code t_offset} is tracking and takes no
 * other task (thesis 2.1.3); it and its track task stay out of both problems, until the
 * operator ends the tracking mission.
 */
public final class ProblemFactory {

    private ProblemFactory() {
    }

    /**
     * The interrupting and non-interrupting problems of a replanning starting at {@code offset}.
     *
     * @param model     the operation
     * @param current   the plan being flown, if any
     * @param offset    when the new plan starts (now + t_rep)
     * @param objective the objective
     * @param travel    the travel model
     * @param name      a name for the problems
     */
    public static ProblemPair build(OperationModel model, Optional<Plan> current, AbsoluteTime offset,
                                    Objective objective, TravelModel travel, String name) {
        return build(model, current, offset, objective, travel, name, Set.of());
    }

    /**
     * The same, leaving out vehicles that take no task whatever the plan says (those tracking
     * a target).
     *
     * @param unavailable ids of vehicles to leave out of both problems
     */
    public static ProblemPair build(OperationModel model, Optional<Plan> current, AbsoluteTime offset,
                                    Objective objective, TravelModel travel, String name, Set<String> unavailable) {
        return build(model, current, offset, objective, travel, name, unavailable, Map.of());
    }

    /**
     * The same, for vehicles some of which the controller has stopped the current plan of and
     * holds somewhere (out of a no-fly zone added across their way): they start the new plan
     * there, idle.
     *
     * @param holding where each held vehicle holds, by id
     */
    public static ProblemPair build(OperationModel model, Optional<Plan> current, AbsoluteTime offset,
                                    Objective objective, TravelModel travel, String name, Set<String> unavailable,
                                    Map<String, Point> holding) {
        Objects.requireNonNull(current, "current");
        Timeline tl = Timeline.startingAt(offset);
        AbsoluteTime now = model.now();
        double ahead = Math.max(0.0, offset.secondsSince(now));
        PlanningProblem.Builder intr = PlanningProblem.builder(name + "-interrupting", tl)
                .variant(Variant.INTERRUPTING).objective(objective).travel(travel).wind(model.wind());
        PlanningProblem.Builder non = PlanningProblem.builder(name + "-non-interrupting", tl)
                .variant(Variant.NON_INTERRUPTING).objective(objective).travel(travel).wind(model.wind());
        Set<String> done = new HashSet<>();
        Map<String, String> executing = new HashMap<>();
        Set<String> trackingTasks = new HashSet<>();
        for (Vehicle v : model.vehicles()) {
            if (unavailable.contains(v.id())) {
                continue;
            }
            double endurance = v.tRem() - ahead;
            Estimate e = holding.containsKey(v.id()) ? Estimate.idle(holding.get(v.id()))
                    : current.map(p -> estimate(model, p, v, offset, travel)).orElse(Estimate.idle(v.position()));
            done.addAll(e.done);
            if (e.trackingTask != null) {
                trackingTasks.add(e.trackingTask);
                continue;
            }
            java.util.Optional<Point> home = model.home(v.id());
            ProblemVehicle where = ProblemVehicle.builder(v.id(), e.position).enduranceEnd(endurance).speeds(v.vMin(), v.vOpt(), v.vMax())
                    .payload(v.payload()).turns(v.turnRadius(), e.heading).home(home).build();
            intr.vehicle(where);
            if (e.executing != null) {
                // the non-interrupting problem: where and when the task it executes ends
                executing.put(e.executing, v.id());
                non.vehicle(ProblemVehicle.builder(v.id(), e.executingEnd).availableFrom(e.executingRemaining).enduranceEnd(endurance)
                        .speeds(v.vMin(), v.vOpt(), v.vMax()).payload(v.payload()).turns(v.turnRadius(), e.executingHeading).home(home)
                        .build());
            } else {
                non.vehicle(where);
            }
        }
        for (Task t : model.openTasks()) {
            if (done.contains(t.id()) || trackingTasks.contains(t.id())) {
                continue;
            }
            if (t.window().hasDeadline() && t.timeline().toAbsolute(t.window().deadline()).isBefore(offset)) {
                // no plan that starts at the offset can do it: it is missed, or done by the current plan before then
                continue;
            }
            double priority = model.mission(t.missionId()).map(OperationModel.MissionEntry::priority).orElse(1.0);
            ProblemTask pt = toProblemTask(t, tl, priority);
            intr.task(pt);
            if (!executing.containsKey(t.id())) {
                non.task(pt);
            }
        }
        // warm start: each vehicle's tasks in the order the plan being flown gives them
        current.ifPresent(plan -> {
            Map<String, List<String>> routes = new java.util.LinkedHashMap<>();
            for (String v : plan.routes().keySet()) {
                routes.put(v, plan.taskSteps(v).stream().map(PlanElement.TaskStep::taskId).toList());
            }
            intr.initialRoutes(routes);
            non.initialRoutes(routes);
        });
        return new ProblemPair(intr.build(), non.build(), done, executing);
    }

    /**
     * The same problems keeping the plan being flown: each open task that {@code current} plans
     * to start within the horizon of {@code stability} after the new plan's start is kept with
     * the vehicle and the start {@code current} gives it, as {@code stability} says.
     */
    public static ProblemPair withStability(ProblemPair pair, Plan current, Stability stability) {
        return withStability(pair, current, stability, Map.of());
    }

    /**
     * The same, where the tasks of {@code ownWeights} (those of missions with their own
     * stability weight) are charged that weight for a move instead of the stability's.
     */
    public static ProblemPair withStability(ProblemPair pair, Plan current, Stability stability, Map<String, Double> ownWeights) {
        if (!stability.any() && ownWeights.values().stream().noneMatch(w -> w > 0)) {
            return pair;
        }
        Timeline tl = pair.interrupting().timeline();
        Map<String, String> keep = new java.util.LinkedHashMap<>();
        Map<String, Double> at = new java.util.LinkedHashMap<>();
        for (String v : current.routes().keySet()) {
            for (PlanElement.TaskStep s : current.taskSteps(v)) {
                double start = tl.toPlan(current.timeline().toAbsolute(org.uavta.model.PlanTime.ofSeconds(s.start()))).seconds();
                if (start <= stability.horizonSeconds()) {
                    keep.put(s.taskId(), v);
                    at.put(s.taskId(), start);
                }
            }
        }
        Map<String, Double> own = new java.util.LinkedHashMap<>();
        ownWeights.forEach((t, w) -> {
            if (keep.containsKey(t)) {
                own.put(t, w);
            }
        });
        PlanningProblem i = pair.interrupting().toBuilder().stability(stability, keep, at).moveWeights(own).build();
        PlanningProblem n = pair.identical() ? i
                : pair.nonInterrupting().toBuilder().stability(stability, keep, at).moveWeights(own).build();
        return new ProblemPair(i, n, pair.doneByOffset(), pair.executingAtOffset());
    }

    /**
     * The same problems with promises kept: each task without a deadline that {@code promised}
     * holds must end by its promised end plus {@code slackSeconds} (a deadline of the problem,
     * not of the task: a plan that cannot keep it leaves the task out, and the controller then
     * plans without the promise). A promise already past is no deadline.
     *
     * @param committed gets the ids of the tasks given a deadline
     */
    public static ProblemPair withPromises(ProblemPair pair, Map<String, org.uavta.model.AbsoluteTime> promised, double slackSeconds,
                                           Set<String> committed) {
        if (promised.isEmpty() || !Double.isFinite(slackSeconds)) {
            return pair;
        }
        Timeline tl = pair.interrupting().timeline();
        java.util.function.UnaryOperator<ProblemTask> keep = t -> {
            org.uavta.model.AbsoluteTime at = promised.get(t.id());
            if (at == null || Double.isFinite(t.latest())) {
                return t;
            }
            double latest = tl.toPlan(at).seconds() + slackSeconds;
            if (latest <= Math.max(0, t.earliest())) {
                return t;
            }
            committed.add(t.id());
            return t.withWindow(t.earliest(), latest);
        };
        PlanningProblem i = pair.interrupting().withTasks(keep);
        PlanningProblem n = pair.identical() ? i : pair.nonInterrupting().withTasks(keep);
        return new ProblemPair(i, n, pair.doneByOffset(), pair.executingAtOffset());
    }

    /** One task on the timeline {@code tl}. */
    public static ProblemTask toProblemTask(Task t, Timeline tl, double priority) {
        TimeWindow w = t.window().rebase(t.timeline(), tl);
        double earliest = w.delay().seconds();
        double latest = w.hasDeadline() ? w.deadline().seconds() : Double.POSITIVE_INFINITY;
        if (t instanceof FlightTask f) {
            return ProblemTask.flight(t.id(), t.missionId(), f.a(), f.b()).withReversible(f.reversible())
                    .withWindow(earliest, latest).withPriority(priority).withRequirement(t.requires());
        }
        if (t instanceof VisitTask v) {
            return ProblemTask.visit(t.id(), t.missionId(), v.at(), v.duration()).withWindow(earliest, latest).withPriority(priority)
                    .withRequirement(t.requires());
        }
        TrackTask k = (TrackTask) t;
        return ProblemTask.track(t.id(), t.missionId(), k.at(), k.targetMinSpeed(), k.targetMaxSpeed())
                .withWindow(earliest, latest).withPriority(priority).withRequirement(t.requires());
    }

    /** Where a vehicle will be at the offset and what it will be doing, from the current plan. */
    private static final class Estimate {
        Point position;
        String executing;
        Point executingEnd;
        double executingRemaining;
        /** Heading at {@link #position}: that of the element being flown, NaN when at rest or unknown. */
        double heading = Double.NaN;
        /** Heading at {@link #executingEnd}: a flight's direction, NaN after a visit. */
        double executingHeading = Double.NaN;
        String trackingTask;
        final Set<String> done = new HashSet<>();

        static Estimate idle(Point p) {
            Estimate e = new Estimate();
            e.position = p;
            return e;
        }
    }

    private static Estimate estimate(OperationModel model, Plan plan, Vehicle v, AbsoluteTime offset, TravelModel travel) {
        org.uavta.planning.travel.Airspace airspace = travel.airspace().forTurnRadius(v.turnRadius());
        double tau = plan.timeline().toPlan(offset).seconds();
        List<PlanElement> route = plan.route(v.id());
        Estimate e = Estimate.idle(v.position());
        if (route.isEmpty()) {
            return e;
        }
        if (tau < route.get(0).start()) {
            e.position = route.get(0).from();
            return e;
        }
        e.position = route.get(route.size() - 1).to();
        for (int k = 0; k < route.size(); k++) {
            PlanElement el = route.get(k);
            boolean isTask = el instanceof PlanElement.TaskStep;
            String taskId = isTask ? ((PlanElement.TaskStep) el).taskId() : null;
            Optional<Task> task = taskId == null ? Optional.empty() : model.task(taskId);
            // a track task of a mission the operator has ended no longer binds its vehicle
            boolean tracks = task.isPresent() && task.get() instanceof TrackTask && model.mission(task.get().missionId()).isPresent();
            if (tracks && el.start() <= tau + 1e-9) {
                e.trackingTask = taskId;
                e.position = el.to();
                return e;
            }
            if (el.end() <= tau + 1e-9) {
                if (taskId != null) {
                    e.done.add(taskId);
                }
                continue;
            }
            if (el.start() > tau) {
                break;
            }
            double f = el.duration() <= 0 ? 1.0 : (tau - el.start()) / el.duration();
            Optional<org.uavta.planning.travel.Dubins.Pose> onCurve = travel.turnAware() && el instanceof PlanElement.Move
                    && !airspace.blocked(el.from(), el.to()) ? alongTurns(route, k, v.turnRadius(), f) : Optional.empty();
            if (el instanceof PlanElement.Wait && travel.turnAware()) {
                Optional<org.uavta.planning.travel.Dubins.Pose> inbound = onApproach(route, k, v, tau, airspace);
                if (inbound.isPresent()) {
                    // a fixed-wing waits for a flight behind its start (Approach): in the loiter there (any heading) or on the way in
                    e.position = inbound.get().point();
                    e.heading = inbound.get().heading();
                    break;
                }
            }
            if (onCurve.isPresent()) {
                // a fixed-wing's move flown along its planned turns: where the curve is, heading as the curve does
                e.position = onCurve.get().point();
                e.heading = onCurve.get().heading();
                break;
            }
            // a move goes around the no-fly zones: the vehicle is that far along the path
            List<Point> way = el instanceof PlanElement.Move ? airspace.path(el.from(), el.to()).orElse(List.of(el.from(), el.to()))
                    : List.of(el.from(), el.to());
            Point[] at = along(way, f);
            e.position = at[0];
            // out of a loiter (after a visit, a track or a wait) a fixed-wing turns as it must: its heading is not known
            boolean afterLoiter = travel.turnAware() && el instanceof PlanElement.Move && k > 0
                    && route.get(k - 1).from().distanceTo(route.get(k - 1).to()) <= 1e-9;
            if (at[0].distanceTo(at[1]) > 1e-9 && !(el instanceof PlanElement.Wait) && !afterLoiter) {
                e.heading = at[0].headingTo(at[1]);
            }
            if (taskId != null && task.isPresent()) {
                e.executing = taskId;
                e.executingEnd = el.to();
                e.executingHeading = e.heading;
                e.executingRemaining = el.end() - tau;
            }
            break;
        }
        return e;
    }

    /**
     * Where a fixed-wing is at fraction {@code f} of move {@code k} of its route when it flies the
     * move along the curve its way-points follow (the Dubins path from the heading the element
     * before leaves with to the next task's); empty where that curve is not flown: a vehicle
     * that hovers, the route's first move (its start heading is the problem's, not the plan's),
     * or after an element that leaves with any heading (a loiter), where it turns as it must.
     */
    private static Optional<org.uavta.planning.travel.Dubins.Pose> alongTurns(List<PlanElement> route, int k, double rho, double f) {
        if (rho <= 0 || k == 0 || !(route.get(k - 1) instanceof PlanElement.TaskStep before)
                || before.from().distanceTo(before.to()) <= 0) {
            return Optional.empty();
        }
        PlanElement.Move m = (PlanElement.Move) route.get(k);
        double ha = before.from().headingTo(before.to());
        double hb = PlanElement.nextTaskHeading(route, k + 1);
        if (m.from().distanceTo(m.to()) < 1e-6 && Double.isNaN(hb)) {
            return Optional.empty();
        }
        org.uavta.planning.travel.Dubins.Path path = org.uavta.planning.travel.Dubins.between(m.from(), ha, m.to(), hb, rho);
        return Optional.of(path.at(Math.max(0, Math.min(1, f)) * path.length()));
    }

    /**
     * Where a fixed-wing is at plan time {@code tau} during wait {@code k} of its route when the
     * wait is flown behind the next flight's start ({@link org.uavta.planning.travel.Approach}):
     * in the loiter there, heading unknown (NaN), until it leaves; then on the leg in, heading
     * along the flight. Empty when the wait is flown at the start.
     */
    private static Optional<org.uavta.planning.travel.Dubins.Pose> onApproach(List<PlanElement> route, int k, Vehicle v, double tau,
                                                                               org.uavta.planning.travel.Airspace airspace) {
        PlanElement.Wait w = (PlanElement.Wait) route.get(k);
        Optional<PlanElement.TaskStep> flight = PlanElement.flightAfterWait(route, k);
        if (flight.isEmpty()) {
            return Optional.empty();
        }
        PlanElement.TaskStep f = flight.get();
        org.uavta.planning.travel.Approach ap = org.uavta.planning.travel.Approach.of(v.turnRadius(), v.vMax());
        double h = f.from().headingTo(f.to());
        Optional<Point> behind = ap.behind(f.from(), h, w.duration(), org.uavta.planning.travel.Approach.clearOf(airspace));
        if (behind.isEmpty()) {
            return Optional.empty();
        }
        double leave = w.end() - ap.seconds();
        if (tau < leave) {
            return Optional.of(org.uavta.planning.travel.Dubins.Pose.of(behind.get(), Double.NaN));
        }
        double g = Math.min(1, (tau - leave) / ap.seconds());
        Point b = behind.get();
        return Optional.of(org.uavta.planning.travel.Dubins.Pose.of(
                Point.of(b.x() + g * (f.from().x() - b.x()), b.y() + g * (f.from().y() - b.y())), h));
    }

    /** The point at fraction {@code f} of a polyline's length, and the end of the piece it lies on. */
    static Point[] along(List<Point> way, double f) {
        double total = 0;
        for (int k = 0; k + 1 < way.size(); k++) {
            total += way.get(k).distanceTo(way.get(k + 1));
        }
        double left = Math.max(0, Math.min(1, f)) * total;
        for (int k = 0; k + 1 < way.size(); k++) {
            Point a = way.get(k);
            Point b = way.get(k + 1);
            double d = a.distanceTo(b);
            if (left <= d || k + 2 == way.size()) {
                double g = d <= 0 ? 1.0 : Math.min(1, left / d);
                return new Point[]{Point.of(a.x() + g * (b.x() - a.x()), a.y() + g * (b.y() - a.y())), b};
            }
            left -= d;
        }
        return new Point[]{way.get(way.size() - 1), way.get(way.size() - 1)};
    }
}
