package org.uavta.examples;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.util.ArrayDeque;
import java.util.Deque;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.uavta.TestScenarios;
import org.uavta.control.Controller;
import org.uavta.control.ControllerConfig;
import org.uavta.record.RunRecord;
import org.uavta.record.RunRecorder;
import org.uavta.control.Simulator;
import org.uavta.model.WayPoint;
import org.uavta.control.WayPointEvent;
import org.uavta.decompose.StandardDecomposer;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Area;
import org.uavta.model.Constants;
import org.uavta.model.MappingMission;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Sensor;
import org.uavta.model.Vehicle;
import org.uavta.planning.Planner;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.lns.NativeBackend;

/** The README's example of embedding the library in one's own simulator, compiled and run. */
class EmbeddingExampleTest {

    // README-BEGIN
    /** A toy simulator: each vehicle flies its way-points in straight lines at v_opt, 1 s per step. */
    static final class MySimulator implements Simulator {
        final Map<String, Point> position = new HashMap<>();
        final Map<String, Vehicle> vehicles = new HashMap<>();
        final Map<String, Deque<WayPoint>> plans = new HashMap<>();
        long nowMs;
        Controller controller;

        @Override public AbsoluteTime now() { return AbsoluteTime.ofMillis(nowMs); }
        @Override public Point position(String id) { return position.get(id); }
        @Override public void replaceFlightPlan(String id, AbsoluteTime from, List<WayPoint> wps) {
            plans.put(id, new ArrayDeque<>(wps));   // this toy applies a new plan at once
        }
        @Override public void appendWayPoints(String id, List<WayPoint> wps) { plans.get(id).addAll(wps); }

        void add(Vehicle v) {
            vehicles.put(v.id(), v);
            position.put(v.id(), v.position());
            plans.put(v.id(), new ArrayDeque<>());
            controller.vehicleRegistered(v);             // (a) a vehicle registered
        }

        void step() {
            nowMs += 1000;
            for (String id : vehicles.keySet()) {
                WayPoint wp = plans.get(id).peekFirst();
                if (wp == null || wp.holds() && wp.notBefore().map(t -> t.millis() > nowMs).orElse(false)) {
                    continue;                                // nothing to do, or holding
                }
                Point p = position.get(id);
                double d = p.distanceTo(wp.point());
                double step = vehicles.get(id).vOpt();
                position.put(id, d <= step ? wp.point() : Point.of(p.x() + (wp.point().x() - p.x()) * step / d,
                        p.y() + (wp.point().y() - p.y()) * step / d));
                if (d <= step) {
                    plans.get(id).pollFirst();
                    AbsoluteTime t = now();                    // (b) a vehicle reached a way-point
                    controller.wayPointReached(new WayPointEvent(WayPointEvent.Phase.DONE, id, wp, t, t, t));
                }
            }
            controller.tick(now());                      // lets the controller replan and apply plans
        }
    }

    static RunRecord mapOneField() {
        OperationModel model = new OperationModel(Constants.DEFAULT, StandardDecomposer.standard());
        RunRecorder recorder = new RunRecorder();
        try (Planner planner = new Planner(new NativeBackend())) {
            Controller controller = new Controller(model, planner, ControllerConfig.thesis(SolveLimits.iterations(500, 1)), recorder);
            MySimulator sim = new MySimulator();
            sim.controller = controller;
            controller.attach(sim);
            Sensor camera = new Sensor(70, 70, 480, 640, 30);
            sim.add(new Vehicle("A", Point.of(0, 0), 3600, 5, 15, 20, camera));
            sim.add(new Vehicle("B", Point.of(0, 100), 3600, 10, 30, 35, camera));
            controller.addMission(new MappingMission("field", Area.rectangle(100, 0, 500, 300), 0.2));
            while (sim.nowMs < 300_000 && (controller.busy() || !model.openTasks().isEmpty())) {
                sim.step();
            }
            return recorder.snapshot(sim.now());
        }
    }
    // README-END

    @Test
    void theExampleMapsTheField() {
        RunRecord r = mapOneField();
        assertThat(r.tasks()).isNotEmpty();
        for (RunRecord.Replanning rp : r.replannings()) {
            assertThat(org.uavta.planning.PlanValidator.validate(rp.problem(), rp.plan().orElseThrow())).isEmpty();
        }
        assertThat(r.tasks().values()).allSatisfy(t -> assertThat(t.completedAt()).as(t.taskId()).isPresent());
        assertThat(r.tasks().values().stream().map(t -> t.doneBy().orElseThrow()).distinct()).containsExactlyInAnyOrder("A", "B");
    }

    @Test
    void theReadmeShowsThisVeryCode() throws Exception {
        String src = Files.readString(TestScenarios.root().resolve("src/test/java/org/uavta/examples/EmbeddingExampleTest.java"));
        String code = src.substring(src.indexOf("// README-BEGIN") + "// README-BEGIN".length(), src.indexOf("    // README-END"));
        String readme = Files.readString(TestScenarios.root().resolve("README.md"));
        assertThat(normalise(readme)).contains(normalise(code));
    }

    private static String normalise(String s) {
        return s.lines().map(String::strip).filter(l -> !l.isEmpty()).reduce("", (a, b) -> a + "\n" + b);
    }
}
