package org.uavta.planning.pddl;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;

import org.uavta.model.Point;
import org.uavta.planning.PlanValidator;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.Unassigned;

/**
 * Writes a {@link PlanningProblem} as a PDDL problem of {@code pddl/domain.pddl} (thesis 7.2,
 * Figures 7.2 and 7.4). The same problem gives the same bytes.
 *
 * <ul>
 * <li>Locations are the distinct places of the problem: points closer than
 * {@link #SAME_PLACE} metres are one location, so a vehicle standing on a task's point starts
 * at that location and no {@code distance} is ever 0 (OPTIC aborts on a zero-length move).</li>
 * <li>A vehicle busy until T gets {@code (at T (available v))}; its endurance ends with
 * {@code (at E (not (has-endurance v)))}, which every action needs over all.</li>
 * <li>A task's delay D is {@code (at D (t-flight ...))}, its deadline E
 * {@code (at E+s (not (t-flight ...)))}; a reversible flight is written in both directions.</li>
 * <li>Every deadline, of a task or of a vehicle's endurance, is written
 * {@link PlanValidator#WINDOW_SLACK} s later than it is (s above): a PDDL planner separates a
 * timed literal from the action that needs it by an epsilon, so a window exactly as long as
 * its task (the strips of a search, which must start together) could never be met. The
 * validator accepts plans that use no more than that slack.</li>
 * <li>{@code (can-do v t)} for every vehicle that carries what task t requires.</li>
 * <li>The goal is every task completed; the metric {@code minimize (+ (total-time) (move-time))}.</li>
 * </ul>
 * Tasks whose deadline has passed before the plan starts cannot be written (a timed literal at
 * a time &le; 0); they are returned as left out with {@link Unassigned.Reason#WINDOW_UNREACHABLE}.
 */
public final class ProblemBuilder {

    /** Points closer than this, in metres, are the same location. */
    public static final double SAME_PLACE = 1e-3;

    private ProblemBuilder() {
    }

    /** The PDDL problem of {@code p}. */
    public static PddlProblem build(PlanningProblem p) {
        PddlNames names = new PddlNames();
        Map<String, Point> locations = new LinkedHashMap<>();
        List<Point> distinct = new ArrayList<>();
        List<String> locNames = new ArrayList<>();
        Map<String, String> vehicleLoc = new LinkedHashMap<>();
        Map<String, String[]> taskLoc = new LinkedHashMap<>();
        List<ProblemTask> tasks = new ArrayList<>();
        List<Unassigned> left = new ArrayList<>();
        Set<String> forbidden = new HashSet<>();
        for (Unassigned u : p.leftOutByAirspace()) {
            left.add(u);
            forbidden.add(u.taskId());
        }
        for (ProblemTask t : p.tasks()) {
            if (forbidden.contains(t.id())) {
                continue;
            }
            if (t.latest() <= 0) {
                left.add(new Unassigned(t.id(), Unassigned.Reason.WINDOW_UNREACHABLE,
                        String.format(Locale.ROOT, "its deadline (%.3f s) lies before the plan starts", t.latest())));
            } else {
                tasks.add(t);
            }
        }
        int[] counter = {0};
        for (ProblemTask t : tasks) {
            String a = location(names, t.a(), distinct, locNames, locations, counter);
            String b = location(names, t.b(), distinct, locNames, locations, counter);
            taskLoc.put(t.id(), new String[]{a, b});
        }
        for (ProblemVehicle v : p.vehicles()) {
            Optional<String> on = find(v.start(), distinct, locNames);
            String loc = on.orElseGet(() -> {
                String n = names.name("location", "s-" + v.id());
                distinct.add(v.start());
                locNames.add(n);
                locations.put(n, v.start());
                return n;
            });
            vehicleLoc.put(v.id(), loc);
        }
        StringBuilder sb = new StringBuilder();
        sb.append("; ").append(p.name()).append(": ").append(p.vehicles().size()).append(" vehicles, ")
                .append(tasks.size()).append(" tasks, plan time 0 = ").append(p.timeline().offset().millis()).append(" ms\n");
        sb.append("(define (problem ").append(PddlNames.sanitise(p.name())).append(") (:domain uav-tasks)\n");
        sb.append("  (:objects\n   ");
        for (ProblemVehicle v : p.vehicles()) {
            sb.append(' ').append(names.name("vehicle", v.id()));
        }
        sb.append(" - vehicle\n   ");
        for (String l : locNames) {
            sb.append(' ').append(l);
        }
        sb.append(" - location");
        if (!tasks.isEmpty()) {
            sb.append("\n   ");
            for (ProblemTask t : tasks) {
                sb.append(' ').append(names.name("task", t.id()));
            }
            sb.append(" - task");
        }
        sb.append(")\n  (:init\n    (= (move-time) 0)\n");
        for (ProblemVehicle v : p.vehicles()) {
            String n = names.name("vehicle", v.id());
            sb.append("    (is-at ").append(n).append(' ').append(vehicleLoc.get(v.id())).append(')');
            if (v.availableFrom() > 0) {
                sb.append(" (at ").append(num(v.availableFrom())).append(" (available ").append(n).append("))");
            } else {
                sb.append(" (available ").append(n).append(')');
            }
            sb.append(" (has-endurance ").append(n).append(')');
            if (Double.isFinite(v.enduranceEnd())) {
                // with a home: early enough to fly home from the farthest place a route may end at (a timed literal cannot follow the route)
                double back = 0;
                if (v.home().isPresent()) {
                    for (Point q : distinct) {
                        back = Math.max(back, p.travel().distance(q, v.home().get()) / v.vOpt());
                    }
                }
                double end = Math.max(0.001, v.enduranceEnd() - (Double.isFinite(back) ? back : 0));
                sb.append(" (at ").append(num(end + PlanValidator.WINDOW_SLACK)).append(" (not (has-endurance ").append(n).append(")))");
            }
            sb.append(" (= (speed ").append(n).append(") ").append(num(v.vOpt())).append(')');
            sb.append(" (= (min-speed ").append(n).append(") ").append(num(v.vMin())).append(')');
            sb.append(" (= (max-speed ").append(n).append(") ").append(num(v.vMax())).append(")\n");
        }
        for (ProblemTask t : tasks) {
            String n = names.name("task", t.id());
            String[] l = taskLoc.get(t.id());
            sb.append("    (can-start ").append(n).append(')');
            List<String> facts = new ArrayList<>();
            switch (t.kind()) {
                case FLIGHT -> {
                    facts.add("(t-flight " + n + " " + l[0] + " " + l[1] + ")");
                    if (t.reversible()) {
                        facts.add("(t-flight " + n + " " + l[1] + " " + l[0] + ")");
                    }
                }
                case VISIT -> {
                    facts.add("(t-visit " + n + " " + l[0] + ")");
                    sb.append(" (= (visit-duration ").append(n).append(") ").append(num(t.visitDuration())).append(')');
                }
                case TRACK -> {
                    facts.add("(t-track " + n + " " + l[0] + ")");
                    sb.append(" (= (target-min-speed ").append(n).append(") ").append(num(t.targetMinSpeed())).append(')');
                    sb.append(" (= (target-max-speed ").append(n).append(") ").append(num(t.targetMaxSpeed())).append(')');
                }
            }
            for (String f : facts) {
                sb.append(' ').append(t.earliest() > 0 ? "(at " + num(t.earliest()) + " " + f + ")" : f);
                if (t.hasDeadline()) {
                    sb.append(" (at ").append(num(t.latest() + PlanValidator.WINDOW_SLACK)).append(" (not ").append(f).append("))");
                }
            }
            sb.append('\n');
        }
        // which vehicle carries what each task requires
        for (ProblemVehicle v : p.vehicles()) {
            StringBuilder line = new StringBuilder();
            for (ProblemTask t : tasks) {
                if (t.requires().metBy(v.payload())) {
                    line.append(line.length() == 0 ? "   " : "").append(" (can-do ").append(names.name("vehicle", v.id())).append(' ')
                            .append(names.name("task", t.id())).append(')');
                }
            }
            if (line.length() > 0) {
                sb.append(' ').append(line).append('\n');
            }
        }
        double[][] between = p.travel().distances(distinct);
        for (int i = 0; i < distinct.size(); i++) {
            for (int j = 0; j < distinct.size(); j++) {
                double d = between[i][j];
                // the length of the shortest path around the no-fly zones; none where no path joins them, so no move does
                if (i != j && Double.isFinite(d)) {
                    sb.append("    (= (distance ").append(locNames.get(i)).append(' ').append(locNames.get(j)).append(") ")
                            .append(num(Math.max(d, SAME_PLACE))).append(")\n");
                }
            }
        }
        sb.append("  )\n  (:goal (and");
        for (ProblemTask t : tasks) {
            sb.append(" (completed ").append(names.name("task", t.id())).append(')');
        }
        sb.append("))\n  (:metric minimize (+ (total-time) (move-time))))\n");
        PddlProblem.PddlNamesView view = new PddlProblem.PddlNamesView() {
            @Override
            public Optional<String> vehicle(String name) {
                return names.id("vehicle", name);
            }

            @Override
            public Optional<String> task(String name) {
                return names.id("task", name);
            }

            @Override
            public String vehicleName(String id) {
                return names.name("vehicle", id);
            }

            @Override
            public String taskName(String id) {
                return names.name("task", id);
            }
        };
        return new PddlProblem(p, sb.toString(), left, locations, view);
    }

    private static String location(PddlNames names, Point pt, List<Point> distinct, List<String> locNames, Map<String, Point> locations,
                                   int[] counter) {
        Optional<String> f = find(pt, distinct, locNames);
        if (f.isPresent()) {
            return f.get();
        }
        String n = names.name("location", "l" + (++counter[0]));
        distinct.add(pt);
        locNames.add(n);
        locations.put(n, pt);
        return n;
    }

    private static Optional<String> find(Point pt, List<Point> distinct, List<String> locNames) {
        for (int i = 0; i < distinct.size(); i++) {
            if (distinct.get(i).distanceTo(pt) < SAME_PLACE) {
                return Optional.of(locNames.get(i));
            }
        }
        return Optional.empty();
    }

    static String num(double v) {
        String s = String.format(Locale.ROOT, "%.3f", v);
        return s.equals("-0.000") ? "0.000" : s;
    }
}
