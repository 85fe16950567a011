package org.uavta.testkit;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;

import org.uavta.record.RunEvent;
import org.uavta.record.RunRecord;
import org.uavta.record.TaskOutcome;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.TaskState;
import org.uavta.planning.PlanValidator;
import org.uavta.planning.Violation;
import org.uavta.report.RunSummary;

/** Fluent assertions on a {@link RunResult}. */
public final class RunAssert {

    /** Slack between simulated and planned times: a step and the acceptance radius. */
    public static final double TIME_TOLERANCE_S = RunRecord.LATE_TOLERANCE_S;

    private final RunResult run;

    private RunAssert(RunResult run) {
        this.run = run;
    }

    /** Assertions on a run. */
    public static RunAssert assertThat(RunResult run) {
        return new RunAssert(run);
    }

    private static AssertionError fail(String fmt, Object... args) {
        return new AssertionError(String.format(Locale.ROOT, fmt, args));
    }

    /**
     * Every replanning that was not superseded found a plan, and every plan passes the
     * independent validator against its problem.
     */
    public RunAssert everyPlanIsValid() {
        if (run.record().replannings().isEmpty()) {
            throw fail("no replanning happened in %s", run.scenario().name());
        }
        for (RunRecord.Replanning rp : run.record().replannings()) {
            if (rp.superseded()) {
                continue;
            }
            if (rp.plan().isEmpty()) {
                throw fail("replanning %d at %s found no plan", rp.generation(), rp.requestedAt());
            }
            List<Violation> v = PlanValidator.validate(rp.problem(), rp.plan().get());
            if (!v.isEmpty()) {
                throw fail("the plan of replanning %d breaks its problem:%n  %s", rp.generation(),
                        String.join("\n  ", v.stream().map(Violation::toString).toList()));
            }
        }
        return this;
    }

    /**
     * No vehicle ever entered an active no-fly zone: the simulator reported no incursion, and no
     * sample of any flown trajectory lies inside a zone while it was active (the scenario's zones,
     * ended where its events end them).
     */
    public RunAssert neverInNoFlyZone() {
        for (RunEvent e : run.record().events()) {
            if (e instanceof RunEvent.Incursion i) {
                throw fail("%s entered no-fly zone %s at %s (%s)", i.vehicleId(), i.zoneId(), i.where(), i.at());
            }
        }
        java.util.Map<String, org.uavta.model.NoFlyZone> zones = new java.util.LinkedHashMap<>();
        for (org.uavta.scenario.ScenarioEvent e : run.scenario().events()) {
            if (e instanceof org.uavta.scenario.ScenarioEvent.AddZone a) {
                zones.put(a.zone().id(), a.zone());
            } else if (e instanceof org.uavta.scenario.ScenarioEvent.EndZone end) {
                zones.computeIfPresent(end.zoneId(), (k, z) -> z.endingAt(end.at()));
            }
        }
        for (org.uavta.model.NoFlyZone z : zones.values()) {
            org.locationtech.jts.geom.Polygon poly = z.polygon();
            run.record().trajectories().forEach((v, tr) -> {
                for (RunRecord.Sample p : tr) {
                    if (z.activeAt(p.at()) && poly.contains(poly.getFactory().createPoint(
                            new org.locationtech.jts.geom.Coordinate(p.point().x(), p.point().y())))) {
                        throw fail("%s flew inside no-fly zone %s at %s (%s)", v, z.id(), p.point(), p.at());
                    }
                }
            });
        }
        return this;
    }

    /**
     * No applied plan gives a task to a vehicle that was out of the operation when it was
     * applied (lost, its link lost, sent home, landed, and not back since).
     */
    public RunAssert nothingPlannedForVehiclesOut() {
        Map<String, Boolean> out = new java.util.HashMap<>();
        for (RunEvent e : run.record().events()) {
            if (e instanceof RunEvent.VehicleLost l) {
                out.put(l.vehicleId(), true);
            } else if (e instanceof RunEvent.VehicleSentHome h) {
                out.put(h.vehicleId(), true);
            } else if (e instanceof RunEvent.VehicleRejoined j) {
                out.put(j.vehicleId(), false);
            } else if (e instanceof RunEvent.LinkRestored k) {
                out.put(k.vehicleId(), false);
            } else if (e instanceof RunEvent.PlanApplied a) {
                // also a plan applied before a restart, as the journal kept it
                RunRecord.ReplanningDigest rp = run.record().allReplannings().stream().filter(x -> x.generation() == a.generation())
                        .findFirst().orElseThrow(() -> fail("plan %d applied at %s is not among the replannings", a.generation(), a.at()));
                for (String v : rp.plan().orElseThrow().routes().keySet()) {
                    if (out.getOrDefault(v, false) && !rp.plan().get().taskSteps(v).isEmpty()) {
                        throw fail("plan %d applied at %s gives tasks to %s, which was out of the operation", a.generation(), a.at(), v);
                    }
                }
            }
        }
        return this;
    }

    /**
     * No task is flown by two vehicles at once: a task one vehicle has started is started by
     * another only after the first completed it, abandoned it, left the operation (lost, sent
     * home, landed) or was given other work by a plan that plans the task again.
     */
    public RunAssert noTaskFlownByTwoVehicles() {
        Map<String, String> flying = new java.util.HashMap<>();
        for (RunEvent e : run.record().events()) {
            if (e instanceof RunEvent.TaskStarted t) {
                String other = flying.put(t.taskId(), t.vehicleId());
                if (other != null && !other.equals(t.vehicleId())) {
                    throw fail("task %s started by %s at %s while %s was flying it", t.taskId(), t.vehicleId(), t.at(), other);
                }
            } else if (e instanceof RunEvent.TaskCompleted t) {
                flying.remove(t.taskId());
            } else if (e instanceof RunEvent.TaskAbandoned t) {
                flying.remove(t.taskId());
            } else if (e instanceof RunEvent.TasksMissed t) {
                t.taskIds().forEach(flying::remove);
            } else if (e instanceof RunEvent.VehicleLost || e instanceof RunEvent.VehicleSentHome || e instanceof RunEvent.VehicleLanded) {
                String v = e instanceof RunEvent.VehicleLost l ? l.vehicleId()
                        : e instanceof RunEvent.VehicleSentHome h ? h.vehicleId() : ((RunEvent.VehicleLanded) e).vehicleId();
                flying.values().removeIf(v::equals);
            } else if (e instanceof RunEvent.PlanApplied a) {
                run.record().allReplannings().stream().filter(x -> x.generation() == a.generation()).flatMap(x -> x.plan().stream())
                        .forEach(p -> p.routes().keySet().forEach(v -> p.taskSteps(v).forEach(s -> flying.remove(s.taskId()))));
            }
        }
        return this;
    }

    /**
     * No vehicle flies below its endurance reserve ({@code constants.enduranceReserve} of the
     * endurance it registered with, counted from its appearance at {@code spawnAt} or its rejoin)
     * unless it has been sent home: at every trajectory sample,
     * the endurance it has left is at least the reserve, within a second.
     */
    public RunAssert neverBelowReserve() {
        double share = run.scenario().constants().enduranceReserve();
        Map<String, double[]> since = new java.util.HashMap<>();
        // the fleet's endurance counts from its appearance
        double appears = run.scenario().spawnAt().millis() / 1000.0;
        run.scenario().fleet().forEach(f -> since.put(f.id(), new double[]{appears, f.vehicle().tRem()}));
        Map<String, List<double[]>> rejoins = new java.util.HashMap<>();
        for (org.uavta.scenario.ScenarioEvent e : run.scenario().events()) {
            if (e instanceof org.uavta.scenario.ScenarioEvent.Rejoin r) {
                rejoins.computeIfAbsent(r.vehicle().id(), k -> new java.util.ArrayList<>())
                        .add(new double[]{r.at().millis() / 1000.0, r.vehicle().tRem()});
            }
        }
        // every time each was sent home or lost: after a rejoin, the first of them since
        Map<String, List<Double>> home = new java.util.HashMap<>();
        for (RunEvent e : run.record().events()) {
            if (e instanceof RunEvent.VehicleSentHome h) {
                home.computeIfAbsent(h.vehicleId(), k -> new java.util.ArrayList<>()).add(h.at().millis() / 1000.0);
            } else if (e instanceof RunEvent.VehicleLost l) {
                home.computeIfAbsent(l.vehicleId(), k -> new java.util.ArrayList<>()).add(l.at().millis() / 1000.0);
            }
        }
        run.record().trajectories().forEach((v, tr) -> {
            for (RunRecord.Sample p : tr) {
                double t = p.at().millis() / 1000.0;
                double[] reg = since.get(v);
                for (double[] r : rejoins.getOrDefault(v, List.of())) {
                    if (r[0] <= t) {
                        reg = r;
                    }
                }
                double from = reg == null ? 0 : reg[0];
                if (reg == null || !Double.isFinite(reg[1]) || home.getOrDefault(v, List.of()).stream().anyMatch(h -> from <= h && h <= t)) {
                    continue;
                }
                double left = reg[1] - (t - reg[0]);
                if (left < share * reg[1] - 1.0) {
                    throw fail("%s has %.1f s of endurance left at %.1f s, below its reserve of %.1f s, and was not sent home", v, left, t,
                            share * reg[1]);
                }
            }
        });
        return this;
    }

    /** Every mission met its goal (as the summary judges it). */
    public RunAssert everyMissionMetItsGoal() {
        for (RunSummary.MissionLine m : run.summary().missions()) {
            if (!m.ok()) {
                throw fail("mission %s (%s) failed: %s", m.id(), m.kind(), m.note());
            }
        }
        return this;
    }

    /** Each completed task was done by the UAV the last plan gave it, inside its window (in simulated time). */
    public RunAssert everyTaskFlownAsPlanned() {
        Map<String, RunRecord.Window> windows = run.record().windows();
        List<String> bad = new ArrayList<>();
        for (RunRecord.TaskRecord t : run.record().tasks().values()) {
            if (t.completedAt().isEmpty()) {
                continue;
            }
            if (!t.doneBy().equals(t.plannedFor())) {
                bad.add(t.taskId() + " was done by " + t.doneBy().orElse("?") + ", planned for " + t.plannedFor().orElse("nobody"));
            }
            RunRecord.Window w = windows.get(t.taskId());
            double start = t.startedAt().orElseThrow().millis() / 1000.0;
            double end = t.completedAt().get().millis() / 1000.0;
            if (w != null && start < w.delayS() - TIME_TOLERANCE_S) {
                bad.add(String.format(Locale.ROOT, "%s started at %.1f s before its delay %.1f s", t.taskId(), start, w.delayS()));
            }
            if (w != null && end > w.deadlineS() + TIME_TOLERANCE_S) {
                bad.add(String.format(Locale.ROOT, "%s ended at %.1f s after its deadline %.1f s", t.taskId(), end, w.deadlineS()));
            }
        }
        if (!bad.isEmpty()) {
            throw fail("tasks not flown as planned:%n  %s", String.join("\n  ", bad));
        }
        return this;
    }

    /**
     * The run's books agree on every task: it ended exactly once (done, done late, missed,
     * dropped or left out with a reason); the events say the same once; the operation model's
     * final state matches ({@link RunRecord#modelStates()}, when taken); the summary's task and
     * mission lines count the same; and no replanning that started after a task ended held it
     * in its problem.
     */
    public RunAssert booksAreStraight() {
        RunRecord r = run.record();
        List<String> bad = new ArrayList<>();
        Map<String, List<String>> endings = new java.util.HashMap<>();
        java.util.function.BiConsumer<String, String> ending = (id, what) -> endings.computeIfAbsent(id, k -> new ArrayList<>()).add(what);
        for (RunEvent e : r.events()) {
            if (e instanceof RunEvent.TaskCompleted c) {
                ending.accept(c.taskId(), c.late() ? "DONE_LATE" : "DONE");
            } else if (e instanceof RunEvent.TasksMissed m) {
                m.taskIds().forEach(id -> ending.accept(id, "MISSED"));
            } else if (e instanceof RunEvent.MissionEnded m) {
                m.droppedTaskIds().forEach(id -> ending.accept(id, "DROPPED"));
            } else if (e instanceof RunEvent.TasksLeftOut l) {
                l.reasons().keySet().forEach(id -> ending.accept(id, "LEFT_OUT"));
            }
        }
        Map<String, RunSummary.TaskLine> lines = new java.util.HashMap<>();
        run.summary().tasks().forEach(l -> lines.put(l.id(), l));
        for (RunRecord.TaskRecord t : r.tasks().values()) {
            if (t.outcome().isEmpty()) {
                bad.add(t.taskId() + " never ended");
                continue;
            }
            TaskOutcome o = t.outcome().get();
            List<String> ev = endings.getOrDefault(t.taskId(), List.of());
            if (!ev.equals(List.of(o.name()))) {
                bad.add(t.taskId() + " ended " + o + " in the record but the events end it " + ev);
            }
            if (o != TaskOutcome.DONE && t.reason().isBlank()) {
                bad.add(t.taskId() + " ended " + o + " without a reason");
            }
            if (!r.modelStates().isEmpty()) {
                TaskState st = r.modelStates().get(t.taskId());
                boolean agrees = switch (o) {
                    case DONE, DONE_LATE -> st == TaskState.COMPLETED;
                    case MISSED -> st == TaskState.MISSED;
                    case DROPPED -> st == TaskState.DROPPED;
                    case LEFT_OUT -> st != null && st.isOpen();
                };
                if (!agrees) {
                    bad.add(t.taskId() + " ended " + o + " but the model says " + st);
                }
            }
            RunSummary.TaskLine l = lines.get(t.taskId());
            if (l == null || l.outcome() != o) {
                bad.add(t.taskId() + " ended " + o + " but the summary says " + (l == null ? "nothing" : l.outcome()));
            }
            if ((o == TaskOutcome.DONE || o == TaskOutcome.DONE_LATE) && t.deadline().isPresent()) {
                boolean late = t.completedAt().orElseThrow().secondsSince(t.deadline().get()) > RunRecord.LATE_TOLERANCE_S;
                if (late != (o == TaskOutcome.DONE_LATE)) {
                    bad.add(t.taskId() + " ended " + o + " at " + t.completedAt().get() + " with its deadline at " + t.deadline().get());
                }
            }
            AbsoluteTime endedAt = t.endedAt().orElseThrow();
            for (RunRecord.Replanning rp : r.replannings()) {
                if (!rp.requestedAt().isBefore(endedAt) && rp.problem().task(t.taskId()).isPresent()) {
                    bad.add(t.taskId() + " ended " + o + " at " + endedAt + " but replanning " + rp.generation() + " at " + rp.requestedAt()
                            + " held it");
                }
            }
        }
        for (RunSummary.MissionLine m : run.summary().missions()) {
            long done = run.summary().tasks().stream().filter(l -> l.missionId().equals(m.id()) && l.outcome() == TaskOutcome.DONE).count();
            long dropped = run.summary().tasks().stream().filter(l -> l.missionId().equals(m.id()) && l.outcome() == TaskOutcome.DROPPED)
                    .count();
            if (done != m.done() || dropped != m.dropped() || m.done() + m.late() + m.missed() + m.leftOut() != m.tasks()) {
                bad.add("mission " + m.id() + " counts " + m + " against " + done + " done and " + dropped + " dropped tasks");
            }
        }
        if (!bad.isEmpty()) {
            throw fail("the books of %s disagree:%n  %s", run.scenario().name(), String.join("\n  ", bad.subList(0, Math.min(30, bad.size()))));
        }
        return this;
    }

    /**
     * The flights drift from their plans by at most {@code p90S} seconds at the 90th percentile
     * and {@code maxS} at most, over all completions ({@link org.uavta.report.Drift}).
     */
    public RunAssert driftAtMost(double p90S, double maxS) {
        org.uavta.report.Drift d = run.summary().drift().get(0);
        if (d.completions() > 0 && (d.p90S() > p90S || d.maxS() > maxS)) {
            throw fail("drift of %s over %d completions: p90 %.2f s, max %.2f s; expected at most %.2f s and %.2f s (per type: %s)",
                    run.scenario().name(), d.completions(), d.p90S(), d.maxS(), p90S, maxS, run.summary().drift());
        }
        return this;
    }

    /** Assertions on one task. */
    public TaskAssert task(String taskId) {
        RunRecord.TaskRecord t = run.record().tasks().get(taskId);
        if (t == null) {
            throw fail("no task %s in the run (tasks: %s)", taskId, run.record().tasks().keySet());
        }
        return new TaskAssert(this, t);
    }

    /** Assertions on one mission. */
    public MissionAssert mission(String missionId) {
        Optional<RunSummary.MissionLine> m = run.summary().missions().stream().filter(x -> x.id().equals(missionId)).findFirst();
        if (m.isEmpty()) {
            throw fail("no mission %s in the run", missionId);
        }
        return new MissionAssert(this, m.get());
    }

    /** Assertions on one replanning. */
    public ReplanningAssert replanning(long generation) {
        return run.record().replannings().stream().filter(r -> r.generation() == generation).findFirst()
                .map(r -> new ReplanningAssert(this, r))
                .orElseThrow(() -> fail("no replanning %d (there were %d)", generation, run.record().replannings().size()));
    }

    /** Assertions on a task. */
    public static final class TaskAssert {
        private final RunAssert back;
        private final RunRecord.TaskRecord t;

        private TaskAssert(RunAssert back, RunRecord.TaskRecord t) {
            this.back = back;
            this.t = t;
        }

        /** It was completed by that UAV. */
        public TaskAssert wasDoneBy(String vehicleId) {
            if (!t.doneBy().filter(vehicleId::equals).isPresent()) {
                throw fail("task %s: expected to be done by %s, but %s", t.taskId(), vehicleId,
                        t.doneBy().map(v -> "it was done by " + v).orElse("it was not done"));
            }
            return this;
        }

        /** It was completed at or before this absolute time (ms). */
        public TaskAssert completedBefore(long millis) {
            if (t.completedAt().isEmpty() || t.completedAt().get().millis() > millis) {
                throw fail("task %s: expected to be completed by %d ms, but %s", t.taskId(), millis,
                        t.completedAt().map(c -> "it was completed at " + c.millis() + " ms").orElse("it was not completed"));
            }
            return this;
        }

        /** Back to the run. */
        public RunAssert and() {
            return back;
        }
    }

    /** Assertions on a mission. */
    public static final class MissionAssert {
        private final RunAssert back;
        private final RunSummary.MissionLine m;

        private MissionAssert(RunAssert back, RunSummary.MissionLine m) {
            this.back = back;
            this.m = m;
        }

        /** It met its goal. */
        public MissionAssert metItsGoal() {
            if (!m.ok()) {
                throw fail("mission %s: expected to meet its goal, but %s", m.id(), m.note());
            }
            return this;
        }

        /** All its tasks were done by this absolute time (ms). */
        public MissionAssert completedBefore(long millis) {
            if (m.completedMs().isEmpty() || m.completedMs().get() > millis) {
                throw fail("mission %s: expected to be completed by %d ms, but %s", m.id(), millis,
                        m.completedMs().map(c -> "it was completed at " + c + " ms").orElse("it was not completed: " + m.note()));
            }
            return this;
        }

        /** Back to the run. */
        public RunAssert and() {
            return back;
        }
    }

    /** Assertions on a replanning. */
    public static final class ReplanningAssert {
        private final RunAssert back;
        private final RunRecord.Replanning r;

        private ReplanningAssert(RunAssert back, RunRecord.Replanning r) {
            this.back = back;
            this.r = r;
        }

        /** Its kept plan costs at most this (under the problem's objective). */
        public ReplanningAssert costAtMost(double bound) {
            double c = r.plan().map(p -> p.cost(r.problem())).orElse(Double.NaN);
            if (!(c <= bound)) {
                throw fail("replanning %d: expected a cost of at most %.3f, got %.3f", r.generation(), bound, c);
            }
            return this;
        }

        /** It was applied (no newer replanning overtook it). */
        public ReplanningAssert wasApplied() {
            if (!r.applied()) {
                throw fail("replanning %d: expected to be applied, but a newer one overtook it", r.generation());
            }
            return this;
        }

        /** Back to the run. */
        public RunAssert and() {
            return back;
        }
    }
}
