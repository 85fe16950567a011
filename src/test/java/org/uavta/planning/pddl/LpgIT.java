package org.uavta.planning.pddl;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Optional;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.uavta.TestScenarios;
import org.uavta.model.Point;
import org.uavta.model.Timeline;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TestProblems;

/**
 * End to end with the real LPG-td 1.4 ({@code pddl/install-lpg.sh}; CI installs it): our
 * domain and problems, its process, its plan files, our validator.
 */
public class LpgIT {

    /** Where LPG-td is ({@code UAVTA_LPG} or {@code .tools/lpg/lpg}); a failure in CI, a skip elsewhere, when it is not there. */
    public static Optional<PlannerLocator.Location> lpg() {
        String env = System.getenv("UAVTA_LPG");
        Path p = env != null ? Path.of(env) : TestScenarios.root().resolve(".tools/lpg/lpg");
        if (!Files.isExecutable(p)) {
            if (System.getenv("CI") != null) {
                throw new AssertionError("LPG-td is not installed at " + p + ": .ci/run must run pddl/install-lpg.sh");
            }
            Assumptions.abort("LPG-td not installed at " + p + " (run pddl/install-lpg.sh)");
        }
        return Optional.of(new PlannerLocator.Location(p, true, "test"));
    }

    private static final SolveLimits FIVE_SECONDS = new SolveLimits(Duration.ofSeconds(5), Long.MAX_VALUE, Long.MAX_VALUE, 1, 1);

    @Test
    void trackingGivesT1ToUav2AndT2ToUav3() {
        PlanningProblem p = TestProblems.firstPlanning("tracking").interrupting();
        Plan plan = TestProblems.solvedAndValid(p, new LpgBackend(lpg()).solve(p, FIVE_SECONDS));
        assertThat(plan.vehicleOf("T1.track")).contains("UAV_2");
        assertThat(plan.vehicleOf("T2.track")).contains("UAV_3");
    }

    @Test
    void patrolWithTimedLiteralsIsSolvedAndValid() {
        PlanningProblem p = TestProblems.firstPlanning("patrol").interrupting();
        Plan plan = TestProblems.solvedAndValid(p, new LpgBackend(lpg()).solve(p, FIVE_SECONDS));
        assertThat(plan.unassigned()).isEmpty();
    }

    /**
     * Turn-aware travel: LPG plans on poses with each vehicle's own turns. The tracking: T2 is in
     * reach of the slow UAVs' tight turns only (a fleet-wide widest radius would make it
     * unplannable); the search: flights with windows, flown in their direction.
     */
    @Test
    void turnAwareProblemsArePlannedOnPosesAndTheirPlansValidate() {
        for (String scenario : java.util.List.of("tracking", "search")) {
            PlanningProblem p = TestProblems.firstPlanning(scenario).interrupting().toBuilder()
                    .travel(org.uavta.planning.TravelModel.TURN_AWARE).build();
            Plan plan = TestProblems.solvedAndValid(p, new LpgBackend(lpg()).solve(p, FIVE_SECONDS));
            assertThat(plan.unassigned()).as(scenario).isEmpty();
        }
    }

    @Test
    void aProblemWithWindowsAndATrackThatCrashesLpgSaysCrashedAndNothingHangs() {
        // the shape of the fixture time-windows.problem.pddl, on which LPG-td segfaults
        PlanningProblem p = PlanningProblem.builder("time-windows", Timeline.SIMULATION)
                .vehicle(new ProblemVehicle("uav1", Point.of(0, 0), 0, Double.POSITIVE_INFINITY, 10, 30, 35))
                .vehicle(new ProblemVehicle("uav2", Point.of(200, 0), 5, Double.POSITIVE_INFINITY, 5, 15, 20))
                .task(ProblemTask.flight("t1", "M", Point.of(100, 0), Point.of(100, 200)).asReversible())
                .task(ProblemTask.flight("t2", "M", Point.of(250, 60), Point.of(250, 160)).withWindow(7, 60))
                .task(ProblemTask.track("t3", "T", Point.of(250, 160), 8, 18).withWindow(0, 90).withPriority(10))
                .build();
        PlanningOutcome o = new LpgBackend(lpg()).solve(p, FIVE_SECONDS);
        assertThat(o.elapsed()).isLessThan(Duration.ofSeconds(6));
        if (o instanceof PlanningOutcome.Solved s) {
            TestProblems.assertValidStrict(p, s.plan());
        } else {
            assertThat(o).isInstanceOfSatisfying(PlanningOutcome.Crashed.class, c -> assertThat(c.exitStatus()).isEqualTo(139));
        }
        assertThat(ProcessHandle.current().descendants().filter(PlannerProcess::running).toList()).isEmpty();
    }

    @Test
    void payloadRequirementsReachLpgAsCanDoFactsAndItsPlanHonoursThem() {
        // the payload scenario's first planning: a mapping only the wide camera may fly, a gas measurement only GAS_1 may do
        PlanningProblem p = TestProblems.firstPlanning("payload").interrupting();
        assertThat(ProblemBuilder.build(p).text()).contains("(can-do gas_1 me1-v1)").doesNotContain("(can-do rgb_1 me1-v1)");
        PlanningOutcome o = new LpgBackend(lpg()).solve(p, new SolveLimits(Duration.ofSeconds(40), Long.MAX_VALUE, Long.MAX_VALUE, 1, 1));
        Plan plan = TestProblems.solvedAndValid(p, o);
        assertThat(plan.unassigned()).isEmpty();
        for (org.uavta.planning.ProblemTask t : p.tasks()) {
            assertThat(plan.vehicleOf(t.id())).as(t.id()).contains(t.missionId().equals("ME1") ? "GAS_1" : "WING_1");
        }
    }
}
