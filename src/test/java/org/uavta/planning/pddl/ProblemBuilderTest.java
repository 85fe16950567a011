package org.uavta.planning.pddl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.TestProblems;
import org.uavta.planning.TravelModel;
import org.uavta.planning.Unassigned;

class ProblemBuilderTest {

    private static final Pattern DISTANCE = Pattern.compile("\\(= \\(distance (\\S+) (\\S+) (\\S+)\\) ([0-9.]+)\\)");

    @Test
    void theSameProblemGivesTheSameBytes() {
        PlanningProblem p = TestProblems.firstPlanning("patrol").interrupting();
        assertThat(ProblemBuilder.build(p).text()).isEqualTo(ProblemBuilder.build(p).text());
        assertThat(ProblemBuilder.build(TestProblems.firstPlanning("patrol").interrupting()).text())
                .isEqualTo(ProblemBuilder.build(p).text());
    }

    @Test
    void noDistanceIsZeroAndAVehicleOnAGridPointStartsThere() {
        String text = ProblemBuilder.build(TestProblems.firstPlanning("measurement").interrupting()).text();
        Matcher m = DISTANCE.matcher(text);
        int n = 0;
        while (m.find()) {
            n++;
            assertThat(Double.parseDouble(m.group(4))).as(m.group()).isGreaterThan(0);
            assertThat(m.group(2)).isNotEqualTo(m.group(3));
        }
        // 25 grid points, UAV_1 on one of them: 25 + 2 locations, both directions of every pair, for each of the 3 UAVs
        assertThat(n).isEqualTo(3 * 27 * 26);
        assertThat(text).doesNotContain("s-uav_1").contains("(is-at uav_1 l18)");
    }

    @Test
    void coincidentTaskPointsShareOneLocation() {
        PddlProblem p = ProblemBuilder.build(TestProblems.firstPlanning("mapping").interrupting());
        // 4 strips of 3 parts: 4 points per strip, and 3 vehicle starts
        assertThat(p.locations()).hasSize(16 + 3);
        assertThat(p.text()).contains("(t-flight m1-s1-p1 l1 l2) (t-flight m1-s1-p1 l2 l1)")
                .contains("(t-flight m1-s1-p2 l2 l3)");
    }

    @Test
    void underTurnAwareTravelLocationsArePosesAndEachVehicleHasItsOwnPaths() {
        PlanningProblem p = TestProblems.firstPlanning("mapping").interrupting().toBuilder().travel(TravelModel.TURN_AWARE).build();
        PddlProblem pddl = ProblemBuilder.build(p);
        // 4 strips of 4 points, each point once per direction of flight, and 3 vehicle starts
        assertThat(pddl.locations()).hasSize(32 + 3);
        // a fast fixed-wing and two slower ones: two turn radii
        assertThat(p.vehicles().stream().map(ProblemVehicle::turnRadius).distinct()).hasSize(2).allMatch(r -> r > 0);
        Matcher m = DISTANCE.matcher(pddl.text());
        int flights = 0;
        int uTurns = 0;
        int n = 0;
        while (m.find()) {
            n++;
            ProblemVehicle v = p.vehicle(pddl.names().vehicle(m.group(1)).orElseThrow()).orElseThrow();
            Point a = pddl.location(m.group(2)).orElseThrow();
            Point b = pddl.location(m.group(3)).orElseThrow();
            double ha = pddl.headings().get(m.group(2));
            double hb = pddl.headings().get(m.group(3));
            double d = Double.parseDouble(m.group(4));
            boolean flight = Pattern.compile("\\(t-flight \\S+ " + m.group(2) + " " + m.group(3) + "\\)").matcher(pddl.text()).find();
            if (flight) {
                flights++;
                assertThat(d).as(m.group()).isCloseTo(a.distanceTo(b), org.assertj.core.data.Offset.offset(2e-3));
            } else {
                double own = p.travel().distance(v, a, ha, b, hb);
                assertThat(d).as(m.group()).isCloseTo(Math.max(own, ProblemBuilder.SAME_PLACE), org.assertj.core.data.Offset.offset(2e-3));
                if (!Double.isNaN(ha) && !Double.isNaN(hb) && Math.abs(Math.IEEEremainder(ha - hb - Math.PI, 2 * Math.PI)) < 1e-6
                        && a.distanceTo(b) < 2 * v.turnRadius()) {
                    // from a strip's end to the next strip flown the other way: a U-turn, longer than the gap
                    uTurns++;
                    assertThat(d).as(m.group()).isGreaterThan(a.distanceTo(b) + 1);
                }
            }
        }
        assertThat(n).isEqualTo(3 * 35 * 34);
        // 12 parts, each flown either way, for each of the 3 UAVs
        assertThat(flights).isEqualTo(3 * 24);
        assertThat(uTurns).isPositive();
    }

    @Test
    void aTurnAwarePlanWrittenAsPddlReadsBackToTheSameValidPlan() {
        PlanningProblem p = TestProblems.firstPlanning("mapping").interrupting().toBuilder().travel(TravelModel.TURN_AWARE).build();
        org.uavta.planning.Plan plan = TestProblems.solvedAndValid(p, new org.uavta.planning.lns.NativeBackend()
                .solve(p, org.uavta.planning.SolveLimits.iterations(500, 1)));
        PddlProblem pddl = ProblemBuilder.build(p);
        java.util.List<String> lines = PddlPlanWriter.write(pddl, plan);
        PddlPlanReader.Reading r = PddlPlanReader.read(pddl, lines);
        assertThat(r).isInstanceOf(PddlPlanReader.Read.class);
        org.uavta.planning.Plan back = ((PddlPlanReader.Read) r).plan();
        TestProblems.assertValid(p, back);
        assertThat(back.thesisMetric()).isCloseTo(plan.thesisMetric(), org.assertj.core.data.Offset.offset(0.05));
        for (ProblemTask t : p.tasks()) {
            assertThat(back.vehicleOf(t.id())).as(t.id()).isEqualTo(plan.vehicleOf(t.id()));
        }
    }

    @Test
    void windowsAvailabilityAndEnduranceAreTimedLiterals() {
        PlanningProblem p = PlanningProblem.builder("w", Timeline.SIMULATION)
                .vehicle(new ProblemVehicle("UAV_1", Point.of(0, 0), 0, 900, 10, 30, 35))
                .vehicle(new ProblemVehicle("UAV_2", Point.of(10, 0), 12.5, Double.POSITIVE_INFINITY, 5, 15, 20))
                .task(ProblemTask.flight("P1.k1.s1", "P1", Point.of(100, 0), Point.of(200, 0)).asReversible().withWindow(35, 85))
                .task(ProblemTask.flight("S1.s1", "S1", Point.of(100, 50), Point.of(200, 50)).withWindow(49, 75.5))
                .task(ProblemTask.track("T1.track", "T1", Point.of(300, 0), 12, 18).withWindow(-15, 19).withPriority(10))
                .task(ProblemTask.visit("old", "P1", Point.of(0, 50), 5).withWindow(-100, -50))
                .build();
        PddlProblem pddl = ProblemBuilder.build(p);
        String t = pddl.text();
        assertThat(t).contains("(available uav_1) (has-endurance uav_1) (at 900.050 (not (has-endurance uav_1)))")
                .contains("(at 12.500 (available uav_2)) (has-endurance uav_2) (= (speed uav_2) 15.000)")
                .contains("(at 35.000 (t-flight p1-k1-s1 l1 l2)) (at 85.050 (not (t-flight p1-k1-s1 l1 l2)))"
                        + " (at 35.000 (t-flight p1-k1-s1 l2 l1)) (at 85.050 (not (t-flight p1-k1-s1 l2 l1)))")
                .contains("(at 49.000 (t-flight s1-s1 l3 l4)) (at 75.550 (not (t-flight s1-s1 l3 l4)))")
                .doesNotContain("(t-flight s1-s1 l4 l3)")
                .contains("(= (target-min-speed t1-track) 12.000) (= (target-max-speed t1-track) 18.000) (t-track t1-track l5)"
                        + " (at 19.050 (not (t-track t1-track l5)))")
                .contains("(:goal (and (completed p1-k1-s1) (completed s1-s1) (completed t1-track)))")
                .contains("(:metric minimize (+ (total-time) (move-time)))");
        assertThat(pddl.left()).extracting(Unassigned::taskId).containsExactly("old");
        assertThat(pddl.names().vehicle("UAV_1")).isEqualTo(Optional.of("UAV_1"));
        assertThat(pddl.names().task("T1-TRACK")).contains("T1.track");
    }

    @Test
    void namesAreSanitisedAndUnique() {
        PddlNames n = new PddlNames();
        assertThat(n.name("task", "M1.s1.p1")).isEqualTo("m1-s1-p1");
        assertThat(n.name("task", "M1-s1-p1")).isEqualTo("m1-s1-p1_2");
        assertThat(n.name("task", "1st mission")).isEqualTo("x1st-mission");
        assertThat(n.id("task", "M1-S1-P1_2")).contains("M1-s1-p1");
    }

    /** A problem whose distances alone would outgrow memory is refused before any text is built, and a backend says why. */
    @Test
    void aProblemTooLargeForPddlIsRefusedNotBuilt() {
        PlanningProblem big = org.uavta.testkit.InstanceGenerator.generate("gen-1000-50", 1000, 50, 1000);
        assertThatThrownBy(() -> ProblemBuilder.build(big)).isInstanceOf(PddlTooLargeException.class)
                .hasMessageStartingWith("the PDDL problem of gen-1000-50 would hold ").hasMessageContaining("50 vehicles x ")
                .hasMessageContaining("ProblemBuilder.MAX_DISTANCE_FACTS");
        // no binary is needed to know: the backend refuses it, it does not crash or run out of memory
        PlanningOutcome o = new LpgBackend(Optional.empty()).solve(big, SolveLimits.wallClock(java.time.Duration.ofSeconds(1)));
        assertThat(o).isInstanceOfSatisfying(PlanningOutcome.Refused.class, r -> assertThat(r.reason()).contains("gen-1000-50"));
        // a small one is written as before
        assertThat(ProblemBuilder.build(org.uavta.testkit.InstanceGenerator.generate("g", 30, 3, 30)).text()).contains("(distance ");
    }
}
