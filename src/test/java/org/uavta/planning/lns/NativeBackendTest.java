package org.uavta.planning.lns;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.uavta.testkit.InstanceGenerator;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.Objective;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.PlanJson;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TestProblems;
import org.uavta.planning.Unassigned;

class NativeBackendTest {

    private final NativeBackend backend = new NativeBackend();

    private Plan solve(PlanningProblem p, long iterations) {
        return TestProblems.solvedAndValid(p, backend.solve(p, SolveLimits.iterations(iterations, 7)));
    }

    /**
     * A target ends the search at the first plan that good: the same search as without one up
     * to there (the same seed), so it stops at an earlier best; none met, the whole budget.
     */
    @Test
    void aTargetEndsTheSearchAtThePlanThatMeetsIt() {
        PlanningProblem p = InstanceGenerator.generate("g", 60, 4, 60);
        PlanningOutcome.Solved full = (PlanningOutcome.Solved) backend.solve(p, SolveLimits.iterations(1500, 7));
        Plan best = TestProblems.solvedAndValid(p, full);
        double target = best.thesisMetric() * 1.05;
        PlanningOutcome.Solved early = (PlanningOutcome.Solved) backend.solve(p, SolveLimits.iterations(1500, 7).withTarget(target));
        Plan near = TestProblems.solvedAndValid(p, early);
        assertThat(near.thesisMetric()).isLessThanOrEqualTo(target + 1e-6).isGreaterThanOrEqualTo(best.thesisMetric());
        assertThat(early.plansFound()).isLessThan(full.plansFound());
        assertThat(early.bestIteration()).isGreaterThanOrEqualTo(0).isLessThan(full.bestIteration());
        assertThat(full.bestIteration()).isLessThanOrEqualTo(1500);
        assertThat(near.unassigned()).isEmpty();
        PlanningOutcome.Solved never = (PlanningOutcome.Solved) backend.solve(p, SolveLimits.iterations(1500, 7).withTarget(1.0));
        assertThat(TestProblems.solvedAndValid(p, never).thesisMetric()).isEqualTo(best.thesisMetric());
        assertThat(never.plansFound()).isEqualTo(full.plansFound());
        assertThat(never.bestIteration()).isEqualTo(full.bestIteration());
        assertThatThrownBy(() -> SolveLimits.iterations(1, 1).withTarget(Double.NaN)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void trackingGivesT1ToUav2AndT2ToUav3() {
        PlanningProblem p = TestProblems.firstPlanning("tracking").interrupting();
        Plan plan = solve(p, 300);
        assertThat(plan.vehicleOf("T1.track")).contains("UAV_2");
        assertThat(plan.vehicleOf("T2.track")).contains("UAV_3");
        // the optimum LPG-td finds too (fixture tracking-n3): 33.68
        assertThat(plan.thesisMetric()).isCloseTo(33.68, within(0.01));
    }

    @Test
    void measurementGridReachesTheBestKnown() {
        Plan plan = solve(TestProblems.firstPlanning("measurement").interrupting(), 2000);
        assertThat(plan.thesisMetric()).isCloseTo(400.36, within(0.01));
    }

    @Test
    void mappingIsNoWorseThanTheThesisHandMadePlan() {
        PlanningProblem p = TestProblems.firstPlanning("mapping").interrupting();
        Plan hand = handMadeMappingPlan(p);
        TestProblems.assertValid(p, hand);
        Plan plan = solve(p, 3000);
        assertThat(plan.thesisMetric()).isLessThanOrEqualTo(hand.thesisMetric() + 1e-6);
    }

    /**
     * Section 8.1's hand-made plan on our decomposition: lines 1-2 (from the top) to UAV_1,
     * line 3 to UAV_2, line 4 to UAV_3, each line flown from its end nearest the vehicle.
     */
    static Plan handMadeMappingPlan(PlanningProblem p) {
        Map<String, List<PlanElement>> routes = new LinkedHashMap<>();
        routes.put("UAV_1", lines(p, "UAV_1", "M1.s3", "M1.s4"));
        routes.put("UAV_2", lines(p, "UAV_2", "M1.s2"));
        routes.put("UAV_3", lines(p, "UAV_3", "M1.s1"));
        return new Plan(p.timeline(), routes, List.of());
    }

    private static List<PlanElement> lines(PlanningProblem p, String vehicle, String... strips) {
        ProblemVehicle v = p.vehicle(vehicle).orElseThrow();
        List<PlanElement> out = new ArrayList<>();
        Point at = v.start();
        double t = 0;
        for (String strip : strips) {
            List<ProblemTask> parts = p.tasks().stream().filter(k -> k.id().startsWith(strip + ".")).toList();
            Point first = parts.get(0).a();
            Point last = parts.get(parts.size() - 1).b();
            boolean forward = at.distanceTo(first) <= at.distanceTo(last);
            List<ProblemTask> order = new ArrayList<>(parts);
            if (!forward) {
                java.util.Collections.reverse(order);
            }
            for (ProblemTask k : order) {
                Point from = forward ? k.a() : k.b();
                Point to = forward ? k.b() : k.a();
                if (!from.equals(at)) {
                    double d = at.distanceTo(from) / v.vOpt();
                    out.add(new PlanElement.Move(at, from, t, d));
                    t += d;
                }
                double d = k.duration(v);
                out.add(new PlanElement.TaskStep(k.id(), from, to, t, d));
                t += d;
                at = to;
            }
        }
        return out;
    }

    @Test
    void sameSeedAndBudgetGiveTheSamePlan() {
        PlanningProblem p = TestProblems.firstPlanning("measurement-36").interrupting();
        SolveLimits l = SolveLimits.iterations(500, 42);
        String a = PlanJson.write(TestProblems.solvedAndValid(p, backend.solve(p, l)));
        String b = PlanJson.write(TestProblems.solvedAndValid(p, backend.solve(p, l)));
        assertThat(a).isEqualTo(b);
        String two1 = PlanJson.write(TestProblems.solvedAndValid(p, backend.solve(p, l.withThreads(2))));
        String two2 = PlanJson.write(TestProblems.solvedAndValid(p, backend.solve(p, l.withThreads(2))));
        assertThat(two1).isEqualTo(two2);
    }

    @Test
    void largeInstancesIntensifyWithSmallGreedyRepairsAndStillRepeat() {
        // above polishUpTo tasks; under an iteration budget the phase starts at its fraction of the iterations
        PlanningProblem p = InstanceGenerator.generate("gen-300-12", 300, 12, 300);
        Instance in = new Instance(p);
        boolean[] none = new boolean[in.nT];
        for (double from : new double[]{0.0, 0.35, 2.0}) {
            NativeOptions o = NativeOptions.DEFAULT.withIntensify(from, 6);
            long[] intensified = {0};
            new LnsSearch(in, o, 3, System::nanoTime, none, new SearchListener() {
                @Override
                public void iteration(long i, int removed, RecreateStrategy recreation, boolean intensifying) {
                    assertThat(intensifying).as("iteration %d of 400 from %.2f", i, from).isEqualTo(i >= from * 400);
                    if (intensifying) {
                        intensified[0]++;
                        assertThat(removed).isBetween(o.minRemoved(), 6);
                        assertThat(recreation).isEqualTo(RecreateStrategy.GREEDY);
                    }
                }
            }).run(400, Long.MAX_VALUE, Long.MAX_VALUE);
            assertThat(intensified[0]).as("from %.2f", from).isEqualTo(from > 1 ? 0 : 400 - Math.round(Math.ceil(from * 400)));
        }
        SolveLimits l = SolveLimits.iterations(400, 3);
        NativeBackend always = new NativeBackend(NativeOptions.DEFAULT.withIntensify(0.0, 6), System::nanoTime);
        String a = PlanJson.write(TestProblems.solvedAndValid(p, always.solve(p, l)));
        assertThat(PlanJson.write(TestProblems.solvedAndValid(p, always.solve(p, l)))).isEqualTo(a);
    }

    @Test
    void largeInstancesWeighCandidatesByASmoothedMakespanButReportTheObjectiveItself() {
        // above polishUpTo tasks the search accepts by the log-sum-exp of the route ends; the plan
        // it returns and the metric it reports are the thesis metric of that plan
        PlanningProblem p = InstanceGenerator.generate("gen-300-12", 300, 12, 300);
        SolveLimits l = SolveLimits.iterations(400, 3);
        NativeBackend hard = new NativeBackend(NativeOptions.DEFAULT.withSmoothMakespan(0.0), System::nanoTime);
        PlanningOutcome smoothed = backend.solve(p, l);
        Plan a = TestProblems.solvedAndValid(p, smoothed);
        assertThat(((PlanningOutcome.Solved) smoothed).metric()).isCloseTo(a.thesisMetric(), within(1e-6));
        assertThat(PlanJson.write(TestProblems.solvedAndValid(p, backend.solve(p, l)))).isEqualTo(PlanJson.write(a));
        PlanningOutcome plain = hard.solve(p, l);
        Plan b = TestProblems.solvedAndValid(p, plain);
        assertThat(((PlanningOutcome.Solved) plain).metric()).isCloseTo(b.thesisMetric(), within(1e-6));
        assertThat(PlanJson.write(b)).isNotEqualTo(PlanJson.write(a));
    }

    @Test
    void largeInstancesMakeEachNewBestALocalOptimumOfTheTailExchange() {
        // above polishUpTo tasks a candidate better than the best so far gets the 2-opt* descent first:
        // after it, no cut from the routes it changed improves (a second descent finds nothing)
        PlanningProblem p = InstanceGenerator.generate("gen-300-12", 300, 12, 300);
        Instance in = new Instance(p);
        int[] checked = {0};
        new LnsSearch(in, NativeOptions.DEFAULT, 3, System::nanoTime, new boolean[in.nT], new SearchListener() {
            @Override
            public void descended(Solution candidate) {
                Solution again = candidate.copy();
                System.arraycopy(candidate.touched, 0, again.touched, 0, again.touched.length);
                double cost = again.cost(in);
                assertThat(new TailExchange(in, System::nanoTime, NativeOptions.DEFAULT.tailNeighbours()).descend(again, Long.MAX_VALUE))
                        .as("a second descent from new best %d", checked[0]).isFalse();
                assertThat(again.cost(in)).isEqualTo(cost);
                checked[0]++;
            }
        }).run(400, Long.MAX_VALUE, Long.MAX_VALUE);
        assertThat(checked[0]).as("new bests checked").isGreaterThan(5);
        SolveLimits l = SolveLimits.iterations(400, 3);
        PlanningOutcome with = backend.solve(p, l);
        Plan a = TestProblems.solvedAndValid(p, with);
        assertThat(((PlanningOutcome.Solved) with).metric()).isCloseTo(a.thesisMetric(), within(1e-6));
        assertThat(PlanJson.write(TestProblems.solvedAndValid(p, backend.solve(p, l)))).isEqualTo(PlanJson.write(a));
    }

    @Test
    void optionsRefuseATailExchangeBeyondTheNeighboursKept() {
        assertThatThrownBy(() -> NativeOptions.DEFAULT.withTailExchange(-1)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("tailNeighbours (-1) must lie in 0..64");
        assertThatThrownBy(() -> NativeOptions.DEFAULT.withTailExchange(65)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("tailNeighbours (65)");
    }

    @Test
    void optionsRefuseASmoothingThatIsNotAFraction() {
        assertThatThrownBy(() -> NativeOptions.DEFAULT.withSmoothMakespan(-0.1)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("smoothMakespan (-0.1)");
        assertThatThrownBy(() -> NativeOptions.DEFAULT.withSmoothMakespan(Double.NaN)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("smoothMakespan (NaN)");
    }

    @Test
    void optionsRefuseAWarmTemperatureAboveTheStartOne() {
        assertThatThrownBy(() -> NativeOptions.builder().warmTemperature(0.02).build()).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("warmTemperature (0.02) must lie in (0, startTemperature 0.01]");
        assertThatThrownBy(() -> NativeOptions.builder().warmTemperature(0).build()).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("warmTemperature (0.0)");
    }

    @Test
    void optionsRefuseAnIntensificationThatCannotRun() {
        assertThatThrownBy(() -> NativeOptions.DEFAULT.withIntensify(0.5, 1)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("intensifyMaxRemoved (1) >= minRemoved (2)");
        assertThatThrownBy(() -> NativeOptions.DEFAULT.withIntensify(Double.NaN, 15)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("intensifyFrom (NaN)");
    }

    @Test
    void impossibleTasksAreReportedWithTheirReasonAndTheRestIsPlanned() {
        PlanningProblem p = PlanningProblem.builder("impossible", Timeline.SIMULATION)
                .vehicle(new ProblemVehicle("V1", Point.of(0, 0), 0, 500, 10, 30, 35))
                .vehicle(new ProblemVehicle("V2", Point.of(100, 0), 0, 500, 5, 15, 20))
                .task(ProblemTask.track("fast-target", "T", Point.of(50, 50), 8, 40).withPriority(10))
                .task(ProblemTask.visit("too-soon", "P", Point.of(3000, 0), 5).withWindow(0, 20))
                .task(ProblemTask.visit("too-far", "P", Point.of(30000, 0), 5))
                .task(ProblemTask.visit("fine", "P", Point.of(200, 0), 5))
                .build();
        Plan plan = solve(p, 100);
        assertThat(plan.unassigned()).extracting(Unassigned::taskId, Unassigned::reason).containsExactlyInAnyOrder(
                org.assertj.core.groups.Tuple.tuple("fast-target", Unassigned.Reason.NO_CAPABLE_VEHICLE),
                org.assertj.core.groups.Tuple.tuple("too-soon", Unassigned.Reason.WINDOW_UNREACHABLE),
                org.assertj.core.groups.Tuple.tuple("too-far", Unassigned.Reason.ENDURANCE));
        assertThat(plan.vehicleOf("fine")).isPresent();
    }

    @Test
    void weightedCompletionStartsTheTrackingFirst() {
        // the track task (priority 10) must end as early as possible: B flies straight to it
        PlanningProblem p = PlanningProblem.builder("wc", Timeline.SIMULATION)
                .vehicle(new ProblemVehicle("A", Point.of(0, 0), 0, Double.POSITIVE_INFINITY, 5, 15, 20))
                .vehicle(new ProblemVehicle("B", Point.of(600, 0), 0, Double.POSITIVE_INFINITY, 5, 15, 20))
                .task(ProblemTask.track("track", "T", Point.of(300, 0), 10, 15).withPriority(10))
                .task(ProblemTask.visit("v1", "M", Point.of(10, 0), 30))
                .task(ProblemTask.visit("v2", "M", Point.of(20, 0), 30))
                .build();
        Plan wc = solve(p.withObjective(Objective.WEIGHTED_COMPLETION), 300);
        double trackEnd = wc.taskSteps(wc.vehicleOf("track").orElseThrow()).stream()
                .filter(s -> s.taskId().equals("track")).findFirst().orElseThrow().end();
        // straight from B: 300 m at 15 m/s, then the 1 s track step
        assertThat(trackEnd).isCloseTo(21.0, within(1e-6));
        assertThat(wc.vehicleOf("v1")).contains("A");
    }
}
