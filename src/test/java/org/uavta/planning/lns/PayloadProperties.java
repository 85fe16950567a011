package org.uavta.planning.lns;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.SplittableRandom;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.uavta.model.Payload;
import org.uavta.model.PayloadSensor;
import org.uavta.model.Requirement;
import org.uavta.model.Sensor;
import org.uavta.planning.Objective;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.TestProblems;
import org.uavta.planning.Unassigned;

/**
 * Over random fleets with random payloads and tasks with random requirements: no plan gives a
 * task to a vehicle that lacks what it requires, every plan validates, and a task that no vehicle
 * may take is left out as {@code NO_CAPABLE_VEHICLE} with the requirement named.
 */
class PayloadProperties {

    private static final Sensor OPTICS = new Sensor(60, 70, 480, 640, 30);
    private static final Sensor WIDE = new Sensor(60, 80, 1080, 1920, 30);

    @Property(tries = 80, seed = "20261215")
    void noTaskGoesToAVehicleThatLacksWhatItRequires(@ForAll @IntRange(min = 1, max = 20) int tasks,
                                                    @ForAll @IntRange(min = 1, max = 5) int vehicles, @ForAll long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        PlanningProblem base = BruteForceTest.randomInstance(rnd, tasks, vehicles, Objective.THESIS);
        PlanningProblem.Builder b = PlanningProblem.builder(base.name(), base.timeline()).objective(base.objective());
        for (ProblemVehicle v : base.vehicles()) {
            b.vehicle(new ProblemVehicle(v.id(), v.start(), v.availableFrom(), v.enduranceEnd(), v.vMin(), v.vOpt(), v.vMax(),
                    payload(rnd)));
        }
        for (ProblemTask t : base.tasks()) {
            b.task(t.withRequirement(requirement(rnd)));
        }
        PlanningProblem p = b.build();
        Plan plan = TestProblems.solvedAndValid(p, new NativeBackend().solve(p, SolveLimits.iterations(150, seed)));
        for (var route : plan.routes().entrySet()) {
            ProblemVehicle v = p.vehicle(route.getKey()).orElseThrow();
            for (PlanElement.TaskStep s : plan.taskSteps(route.getKey())) {
                ProblemTask t = p.task(s.taskId()).orElseThrow();
                assertThat(t.requires().metBy(v.payload())).as("%s requires %s, %s carries %s", t.id(), t.requires().describe(),
                        v.id(), v.payload().describe()).isTrue();
            }
        }
        for (Unassigned u : plan.unassigned()) {
            ProblemTask t = p.task(u.taskId()).orElseThrow();
            if (p.vehicles().stream().noneMatch(v -> t.requires().metBy(v.payload()))) {
                assertThat(u.reason()).isEqualTo(Unassigned.Reason.NO_CAPABLE_VEHICLE);
                assertThat(u.detail()).contains(t.requires().describe());
            }
        }
    }

    private static Payload payload(SplittableRandom rnd) {
        List<PayloadSensor> sensors = new ArrayList<>();
        if (rnd.nextInt(4) > 0) {
            sensors.add(PayloadSensor.camera(rnd.nextBoolean() ? "visible" : "ir", rnd.nextBoolean() ? OPTICS : WIDE));
        }
        if (rnd.nextInt(3) == 0) {
            sensors.add(PayloadSensor.of("gas"));
        }
        return new Payload(sensors, rnd.nextBoolean() ? Map.of("radioRangeM", (double) (500 + rnd.nextInt(3000))) : Map.of());
    }

    private static Requirement requirement(SplittableRandom rnd) {
        return switch (rnd.nextInt(6)) {
            case 0 -> new Requirement(Optional.of("camera"), Optional.of("ir"), OptionalDouble.empty(), Map.of());
            case 1 -> new Requirement(Optional.of("gas"), Optional.empty(), OptionalDouble.empty(), Map.of());
            case 2 -> new Requirement(Optional.empty(), Optional.empty(), OptionalDouble.of(1920), Map.of());
            case 3 -> new Requirement(Optional.empty(), Optional.empty(), OptionalDouble.empty(), Map.of("radioRangeM", 2000.0));
            default -> Requirement.NONE;
        };
    }
}
