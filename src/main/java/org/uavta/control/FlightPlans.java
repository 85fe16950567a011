package org.uavta.control;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

import org.uavta.model.FlightTask;
import org.uavta.model.OperationModel;
import org.uavta.model.Point;
import org.uavta.model.Task;
import org.uavta.model.VisitTask;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.travel.Airspace;
import org.uavta.planning.travel.Approach;
import org.uavta.planning.travel.Dubins;
import org.uavta.model.WayPoint;

/**
 * The way-points the controller sends: a vehicle's part of a plan (around the no-fly zones at
 * their corners; along the planned turns of a fixed-wing under turn-aware travel, every
 * {@link #CURVE_STEP_M} metres; fly-by arcs where flights meet) and the flight home. Each vehicle
 * flies in its own airspace: the zones grown by what its turn needs.
 */
final class FlightPlans {

    /** Way-points along a planned turn are this far apart, metres. */
    static final double CURVE_STEP_M = 10;

    /** The height of a way-point that belongs to no task, metres. */
    static final double DEFAULT_HEIGHT = 100;

    private final OperationModel model;

    FlightPlans(OperationModel model) {
        this.model = model;
    }

    /**
     * Vehicle {@code v}'s way-points of {@code plan}, made for {@code problem}, from {@code from}.
     *
     * @param turnAware whether the controller's travel model is turn-aware (a fixed-wing flies the planned turns)
     */
    List<WayPoint> of(Plan plan, PlanningProblem problem, String v, Point from, boolean turnAware) {
        Optional<ProblemVehicle> pv = problem.vehicle(v);
        double rho = pv.map(ProblemVehicle::turnRadius).orElse(0.0);
        // the vehicle's own airspace: the zones grown by what its turn needs, as its plan was made in
        Airspace air = problem.travel().airspace().forTurnRadius(rho);
        boolean turns = turnAware && rho > 0;
        if (!turns && air.isEmpty()) {
            return WayPoints.of(plan.route(v), plan.timeline(), from, this::heightOf, this::isVisit);
        }
        double heading = pv.map(ProblemVehicle::startHeading).orElse(Double.NaN);
        return WayPoints.of(plan.route(v), plan.timeline(), from, turns ? heading : Double.NaN, this::heightOf, this::isVisit,
                curve(air, turns, rho, pv.map(ProblemVehicle::vMax).orElse(0.0), problem, pv));
    }

    /**
     * The planned paths: around the zones, along a fixed-wing's turns; in wind, a fixed-wing's turns as the wind carries them
     * over the ground ({@link org.uavta.planning.InWind#groundTrack}).
     */
    private static WayPoints.Curve curve(Airspace air, boolean turns, double rho, double vMax, PlanningProblem problem,
                                         Optional<ProblemVehicle> pv) {
        return new WayPoints.Curve() {
            @Override
            public List<Point> between(Point a, double ha, Point b, double hb) {
                if (air.blocked(a, b)) {
                    // around the no-fly zones: a way-point at every corner of the planned path
                    List<Point> path = air.path(a, b).orElse(List.of(a, b));
                    return path.subList(1, path.size() - 1);
                }
                if (!turns || Double.isNaN(ha) || a.distanceTo(b) < 1e-6 && Double.isNaN(hb)) {
                    return List.of();   // the heading it leaves with is not known: it turns as it must
                }
                List<Point> pts = problem.wind().isCalm() || pv.isEmpty() ? Dubins.between(a, ha, b, hb, rho).sample(CURVE_STEP_M)
                        : org.uavta.planning.InWind.groundTrack(problem.travel(), problem.wind(), pv.get(), a, ha, b, hb, CURVE_STEP_M);
                return pts.size() <= 2 ? List.of() : pts.subList(1, pts.size() - 1);
            }

            @Override
            public boolean turns() {
                return turns;
            }

            @Override
            public double flyByRadius() {
                if (!turns) {
                    return 0;
                }
                // in wind the turn is flown at up to v_opt plus the wind over the ground: at the turn rate that takes a wider circle
                double vMaxOr = Math.max(vMax, 1e-9);
                return problem.wind().isCalm() || pv.isEmpty() ? rho
                        : Math.max(rho, rho * (pv.get().vOpt() + problem.wind().speed()) / vMaxOr);
            }

            @Override
            public boolean free(Point a, Point b) {
                return Approach.clearOf(air).test(a, b);
            }

            @Override
            public Approach approach() {
                return turns ? Approach.of(rho, vMax) : Approach.NONE;
            }
        };
    }

    /** The flight home from {@code at}: around the zones of {@code air}, its last way-point ending {@code marker}. */
    static List<WayPoint> home(Airspace air, Point at, Point home, String marker) {
        List<Point> path = air.path(at, home).orElse(List.of(at, home));
        List<WayPoint> wps = new ArrayList<>();
        for (Point q : path.subList(1, path.size() - 1)) {
            wps.add(WayPoint.through(q, DEFAULT_HEIGHT, Optional.empty()));
        }
        wps.add(WayPoint.through(home, DEFAULT_HEIGHT, Optional.empty()).withEnd(Optional.of(marker)));
        return wps;
    }

    private double heightOf(String taskId) {
        Optional<Task> t = model.task(taskId);
        if (t.isPresent() && t.get() instanceof FlightTask f) {
            return f.height();
        }
        if (t.isPresent() && t.get() instanceof VisitTask v) {
            return v.height();
        }
        return DEFAULT_HEIGHT;
    }

    private boolean isVisit(String taskId) {
        return model.task(taskId).filter(t -> t instanceof VisitTask).isPresent();
    }
}
