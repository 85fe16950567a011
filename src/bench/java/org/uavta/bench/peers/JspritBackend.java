package org.uavta.bench.peers;

import java.time.Duration;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;

import com.graphhopper.jsprit.core.algorithm.VehicleRoutingAlgorithm;
import com.graphhopper.jsprit.core.algorithm.box.Jsprit;
import com.graphhopper.jsprit.core.algorithm.recreate.listener.InsertionStartsListener;
import com.graphhopper.jsprit.core.algorithm.recreate.listener.JobInsertedListener;
import com.graphhopper.jsprit.core.algorithm.state.StateManager;
import com.graphhopper.jsprit.core.algorithm.state.StateUpdater;
import com.graphhopper.jsprit.core.problem.constraint.ConstraintManager;
import com.graphhopper.jsprit.core.problem.constraint.SoftActivityConstraint;
import com.graphhopper.jsprit.core.problem.solution.route.activity.End;
import com.graphhopper.jsprit.core.algorithm.termination.TimeTermination;
import com.graphhopper.jsprit.core.problem.Location;
import com.graphhopper.jsprit.core.problem.VehicleRoutingProblem;
import com.graphhopper.jsprit.core.problem.cost.AbstractForwardVehicleRoutingTransportCosts;
import com.graphhopper.jsprit.core.problem.driver.Driver;
import com.graphhopper.jsprit.core.problem.job.Service;
import com.graphhopper.jsprit.core.problem.solution.VehicleRoutingProblemSolution;
import com.graphhopper.jsprit.core.problem.solution.route.VehicleRoute;
import com.graphhopper.jsprit.core.problem.solution.route.activity.TimeWindow;
import com.graphhopper.jsprit.core.problem.solution.route.activity.TourActivity;
import com.graphhopper.jsprit.core.problem.vehicle.Vehicle;
import com.graphhopper.jsprit.core.problem.vehicle.VehicleImpl;
import com.graphhopper.jsprit.core.problem.vehicle.VehicleTypeImpl;
import com.graphhopper.jsprit.core.util.Coordinate;
import com.graphhopper.jsprit.core.util.Solutions;
import org.uavta.bench.PeerBackend;
import org.uavta.model.Point;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanningOutcome;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.Sequences;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.Unassigned;

/**
 * jsprit 1.8 on visit problems: open routes, per-vehicle speeds through a transport-cost
 * model, the thesis' metric as the objective function, and a soft constraint that charges an
 * insertion for pushing the latest route end, so that insertions see the makespan too.
 */
public final class JspritBackend implements PeerBackend {

    @Override
    public String name() {
        return "jsprit";
    }

    @Override
    public boolean canExpress(PlanningProblem problem) {
        // its transport costs here are straight lines in still air: not the paths around no-fly zones, a fixed-wing's turns, the wind
        return VisitsOnly.expressible(problem) && problem.travel().airspace().isEmpty() && problem.wind().isCalm()
                && !(problem.travel().turnAware() && problem.vehicles().stream().anyMatch(v -> v.turnRadius() > 0));
    }

    @Override
    public PlanningOutcome solve(PlanningProblem p, SolveLimits limits) {
        long t0 = System.nanoTime();
        Map<String, Double> speed = new HashMap<>();
        double fastest = p.vehicles().stream().mapToDouble(ProblemVehicle::vOpt).max().orElse(1);
        VehicleRoutingProblem vrp = routingProblem(p, speed, fastest);
        return search(p, limits, t0, speed, fastest, vrp);
    }

    /** The vehicles (speeds, availability, endurance, payload as skills) and the tasks as services, at straight-line travel. */
    private static VehicleRoutingProblem routingProblem(PlanningProblem p, Map<String, Double> speed, double fastest) {
        VehicleRoutingProblem.Builder b = VehicleRoutingProblem.Builder.newInstance().setFleetSize(VehicleRoutingProblem.FleetSize.FINITE);
        // payload requirements as jsprit skills: one skill per distinct requirement, held by the vehicles that meet it
        Map<String, org.uavta.model.Requirement> skills = new java.util.LinkedHashMap<>();
        for (ProblemTask t : p.tasks()) {
            if (!t.requires().isNone()) {
                skills.putIfAbsent(skill(t.requires()), t.requires());
            }
        }
        for (ProblemVehicle v : p.vehicles()) {
            speed.put(v.id(), v.vOpt());
            VehicleTypeImpl type = VehicleTypeImpl.Builder.newInstance("type-" + v.id()).setCostPerDistance(0).setCostPerTransportTime(1)
                    .setCostPerServiceTime(0).setCostPerWaitingTime(0).build();
            VehicleImpl.Builder vb = VehicleImpl.Builder.newInstance(v.id()).setStartLocation(loc("start-" + v.id(), v.start()))
                    .setReturnToDepot(false).setType(type).setEarliestStart(v.availableFrom())
                    .setLatestArrival(Double.isFinite(v.enduranceEnd()) ? v.enduranceEnd() : Double.MAX_VALUE);
            skills.forEach((name, r) -> {
                if (r.metBy(v.payload())) {
                    vb.addSkill(name);
                }
            });
            b.addVehicle(vb.build());
        }
        for (ProblemTask t : p.tasks()) {
            Service.Builder s = Service.Builder.newInstance(t.id()).setLocation(loc(t.id(), t.a())).setServiceTime(t.visitDuration());
            double lo = Math.max(0, t.earliest());
            double hi = t.hasDeadline() ? t.latest() - t.visitDuration() : Double.MAX_VALUE;
            s.setTimeWindow(TimeWindow.newInstance(lo, hi));
            if (!t.requires().isNone()) {
                s.addRequiredSkill(skill(t.requires()));
            }
            b.addJob(s.build());
        }
        b.setRoutingCost(new AbstractForwardVehicleRoutingTransportCosts() {
            @Override
            public double getDistance(Location from, Location to, double t, Vehicle v) {
                return dist(from, to);
            }

            @Override
            public double getTransportTime(Location from, Location to, double t, Driver d, Vehicle v) {
                return dist(from, to) / (v == null ? fastest : speed.getOrDefault(v.getId(), fastest));
            }

            @Override
            public double getTransportCost(Location from, Location to, double t, Driver d, Vehicle v) {
                return getTransportTime(from, to, t, d, v);
            }
        });
        return b.build();
    }

    private PlanningOutcome search(PlanningProblem p, SolveLimits limits, long t0, Map<String, Double> speed, double fastest,
                                   VehicleRoutingProblem vrp) {
        // jsprit's insertion costs see transport costs only; an insertion that pushes the latest route end
        // (the makespan) further is charged that much more, as the thesis' metric would charge it
        StateManager states = new StateManager(vrp);
        Makespan makespan = new Makespan(speed, fastest);
        states.addStateUpdater(makespan);
        ConstraintManager constraints = new ConstraintManager(vrp, states);
        constraints.addConstraint((SoftActivityConstraint) (ctx, prev, act, next, prevDeparture) -> {
            double v = ctx.getNewVehicle() == null ? fastest : speed.getOrDefault(ctx.getNewVehicle().getId(), fastest);
            double end = Math.max(prevDeparture + dist(prev.getLocation(), act.getLocation()) / v,
                    act.getTheoreticalEarliestOperationStartTime()) + act.getOperationTime();
            double routeEnd = end;
            if (!(next instanceof End) && ctx.getRoute() != null) {
                double shift = Math.max(0, end + dist(act.getLocation(), next.getLocation()) / v - next.getArrTime());
                routeEnd = Makespan.end(ctx.getRoute(), v) + shift;
            }
            return Math.max(0, routeEnd - makespan.current);
        });
        Jsprit.Builder jb = Jsprit.Builder.newInstance(vrp).setRandom(new Random(limits.seed()))
                .setStateAndConstraintManager(states, constraints)
                .setProperty(Jsprit.Parameter.THREADS, Integer.toString(Math.max(1, limits.threads())))
                .setObjectiveFunction(sol -> metric(sol, speed, fastest));
        VehicleRoutingAlgorithm algo = jb.buildAlgorithm();
        if (limits.maxIterations() != Long.MAX_VALUE) {
            algo.setMaxIterations((int) Math.min(Integer.MAX_VALUE, limits.maxIterations()));
        } else {
            algo.setMaxIterations(Integer.MAX_VALUE);
        }
        TimeTermination time = new TimeTermination(limits.wallClock().toMillis());
        algo.setPrematureAlgorithmTermination(time);
        algo.addListener(time);
        VehicleRoutingProblemSolution best = Solutions.bestOf(algo.searchSolutions());
        Plan plan = plan(p, best);
        Duration el = Duration.ofNanos(System.nanoTime() - t0);
        return new PlanningOutcome.Solved(name(), el, plan, plan.thesisMetric(), false, el, el, 1);
    }

    /** The plan of jsprit's solution: its routes' job orders, timed again by {@link Sequences}. */
    private static Plan plan(PlanningProblem p, VehicleRoutingProblemSolution best) {
        Map<String, List<Sequences.Step>> seq = new LinkedHashMap<>();
        for (VehicleRoute r : best.getRoutes()) {
            List<Sequences.Step> steps = new ArrayList<>();
            for (TourActivity a : r.getActivities()) {
                if (a instanceof TourActivity.JobActivity j) {
                    steps.add(new Sequences.Step(j.getJob().getId(), false));
                }
            }
            seq.put(r.getVehicle().getId(), steps);
        }
        List<Unassigned> left = best.getUnassignedJobs().stream()
                .map(j -> new Unassigned(j.getId(), Unassigned.Reason.CONFLICT, "jsprit left it out")).toList();
        return Sequences.toPlan(p, seq, left);
    }

    /** The latest route end of the solution being built, kept up to date as jobs are inserted. */
    private static final class Makespan implements StateUpdater, InsertionStartsListener, JobInsertedListener {
        private final Map<String, Double> speed;
        private final double fastest;
        double current;

        Makespan(Map<String, Double> speed, double fastest) {
            this.speed = speed;
            this.fastest = fastest;
        }

        static double end(VehicleRoute r, double v) {
            double t = r.getStart().getEndTime();
            Location at = r.getStart().getLocation();
            for (TourActivity a : r.getActivities()) {
                t = Math.max(t + dist(at, a.getLocation()) / v, a.getTheoreticalEarliestOperationStartTime()) + a.getOperationTime();
                at = a.getLocation();
            }
            return t;
        }

        private double endOf(VehicleRoute r) {
            return r.isEmpty() ? 0 : end(r, speed.getOrDefault(r.getVehicle().getId(), fastest));
        }

        @Override
        public void informInsertionStarts(java.util.Collection<VehicleRoute> routes, java.util.Collection<com.graphhopper.jsprit.core.problem.job.Job> unassigned) {
            current = 0;
            for (VehicleRoute r : routes) {
                current = Math.max(current, endOf(r));
            }
        }

        @Override
        public void informJobInserted(com.graphhopper.jsprit.core.problem.job.Job job, VehicleRoute route, double costs, double time) {
            current = Math.max(current, endOf(route));
        }
    }

    private static Location loc(String id, Point p) {
        return Location.Builder.newInstance().setId(id).setCoordinate(Coordinate.newInstance(p.x(), p.y())).build();
    }

    private static double dist(Location a, Location b) {
        return Math.hypot(a.getCoordinate().getX() - b.getCoordinate().getX(), a.getCoordinate().getY() - b.getCoordinate().getY());
    }

    private static double metric(VehicleRoutingProblemSolution sol, Map<String, Double> speed, double fastest) {
        double makespan = 0;
        double move = 0;
        for (VehicleRoute r : sol.getRoutes()) {
            double v = speed.getOrDefault(r.getVehicle().getId(), fastest);
            Location at = r.getStart().getLocation();
            for (TourActivity a : r.getActivities()) {
                move += dist(at, a.getLocation()) / v;
                at = a.getLocation();
                makespan = Math.max(makespan, a.getEndTime());
            }
        }
        return makespan + move + 1e6 * sol.getUnassignedJobs().size();
    }

    /** A jsprit skill name for a requirement (skills are compared lower case). */
    private static String skill(org.uavta.model.Requirement r) {
        return "requires " + r.describe().toLowerCase(java.util.Locale.ROOT);
    }
}
