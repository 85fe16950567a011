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
 * <li>{@code (distance v a b)} is per vehicle: the straight length for every vehicle under
 * straight-line travel; under turn-aware travel a location is a pose, a place with a heading
 * (each end of a flight with the direction it is flown in, so a reversible flight has four; a
 * visit's or a track's place with any heading; a fixed-wing's start with its own heading), and
 * the distance between two poses is the vehicle's own path (Dubins with its turn radius, for a
 * fixed-wing), whatever the direction; a flight's own pair of poses is its straight length.
 * Vehicles of one turn radius share the computation. The domain's header says why per vehicle.</li>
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

    /**
     * The shortest {@code distance} written for vehicle {@code v}, metres: what it flies in one
     * epsilon ({@link PddlValidator#EPSILON}). Two poses at one point (a fly-by turn between two
     * flights, which takes no time in the travel model) are one epsilon apart, since a durative
     * action of no duration has its start and end in one happening, which VAL rejects, and
     * OPTIC crashes on a zero distance.
     */
    public static double shortest(ProblemVehicle v) {
        return Math.max(SAME_PLACE, v.vOpt() * PddlValidator.EPSILON);
    }

    /**
     * The most {@code (distance v a b)} facts a problem is written with (one per vehicle and
     * ordered pair of locations, about 50 bytes each: 100 MB of text). Beyond it the text would
     * outgrow the memory (gen-1000-50: 50 vehicles and 1 443 locations make 104 million) and
     * no PDDL planner could ground it; {@link #build} refuses it.
     */
    public static final long MAX_DISTANCE_FACTS = 2_000_000;

    private ProblemBuilder() {
    }

    /**
     * The PDDL problem of {@code p}.
     *
     * @throws PddlTooLargeException if it would hold more than {@link #MAX_DISTANCE_FACTS} distances
     */
    public static PddlProblem build(PlanningProblem p) {
        return new Writer(p).problem();
    }

    /** One problem's text, written a section at a time. */
    private static final class Writer {
        private final PlanningProblem p;
        private final PddlNames names = new PddlNames();
        private final Map<String, Point> locations = new LinkedHashMap<>();
        private final Map<String, Double> locHeadings = new LinkedHashMap<>();
        private final List<Point> distinct = new ArrayList<>();
        private final List<Double> headings = new ArrayList<>();
        private final List<String> locNames = new ArrayList<>();
        private final boolean turns;
        private final Locations locs;
        private final Map<String, String> vehicleLoc = new LinkedHashMap<>();
        private final Map<String, String[]> taskLoc = new LinkedHashMap<>();
        private final List<ProblemTask> tasks = new ArrayList<>();
        private final List<Unassigned> left = new ArrayList<>();
        /** The flights (from, to) of every direction: their distance is their straight length. */
        private final Set<List<String>> flights = new HashSet<>();
        private final StringBuilder sb = new StringBuilder();

        Writer(PlanningProblem p) {
            this.p = p;
            this.turns = p.travel().turnAware();
            this.locs = new Locations(names, distinct, headings, locNames, locations, locHeadings);
        }

        PddlProblem problem() {
            tasksAndPlaces();
            objects();
            sb.append(")\n  (:init\n    (= (move-time) 0)\n");
            vehicles();
            taskFacts();
            canDo();
            distances();
            goal();
            return new PddlProblem(p, sb.toString(), left, locations, locHeadings, view());
        }

        /** The tasks to write (not those airspace forbids, nor those already late), their places and the vehicles' starts. */
        private void tasksAndPlaces() {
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
            for (ProblemTask t : tasks) {
                boolean directed = turns && t.kind() == org.uavta.planning.TaskKind.FLIGHT && t.a().distanceTo(t.b()) > 0;
                double h = directed ? t.a().headingTo(t.b()) : Double.NaN;
                String a = locs.of(t.a(), h);
                String b = locs.of(t.b(), h);
                if (directed && t.reversible()) {
                    // flown B to A, its ends face the other way
                    double back = Math.IEEEremainder(h + Math.PI, 2 * Math.PI);
                    taskLoc.put(t.id(), new String[]{a, b, locs.of(t.b(), back), locs.of(t.a(), back)});
                } else {
                    taskLoc.put(t.id(), new String[]{a, b, b, a});
                }
                if (t.kind() == org.uavta.planning.TaskKind.FLIGHT) {
                    String[] l = taskLoc.get(t.id());
                    flights.add(List.of(l[0], l[1]));
                    flights.add(List.of(l[2], l[3]));
                }
            }
            for (ProblemVehicle v : p.vehicles()) {
                double h = turns && v.turnRadius() > 0 ? v.startHeading() : Double.NaN;
                vehicleLoc.put(v.id(), locs.find(v.start(), h).orElseGet(() -> locs.add(v.start(), h, "s-" + v.id())));
            }
            long distances = (long) p.vehicles().size() * distinct.size() * Math.max(0, distinct.size() - 1);
            if (distances > MAX_DISTANCE_FACTS) {
                throw new PddlTooLargeException(String.format(Locale.ROOT, "the PDDL problem of %s would hold %,d distances (%d vehicles x %d"
                        + " locations x %d), more than the %,d a PDDL planner is given (ProblemBuilder.MAX_DISTANCE_FACTS)", p.name(), distances,
                        p.vehicles().size(), distinct.size(), distinct.size() - 1, MAX_DISTANCE_FACTS));
            }
        }

        private void objects() {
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
        }

        private void vehicles() {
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
                        for (int i = 0; i < distinct.size(); i++) {
                            double hq = turns && v.turnRadius() > 0 ? headings.get(i) : Double.NaN;
                            back = Math.max(back, p.moveTime(v, distinct.get(i), hq, v.home().get(), Double.NaN));
                        }
                    }
                    double end = Math.max(0.001, v.enduranceEnd() - (Double.isFinite(back) ? back : 0));
                    sb.append(" (at ").append(num(end + PlanValidator.WINDOW_SLACK)).append(" (not (has-endurance ").append(n).append(")))");
                }
                sb.append(" (= (speed ").append(n).append(") ").append(num(v.vOpt())).append(')');
                // in wind, the speeds over the ground it can hold whichever way a target goes (ProblemTask.speedCapable)
                double w = p.wind().speed();
                sb.append(" (= (min-speed ").append(n).append(") ").append(num(v.vMin() <= 0 || w == 0 ? v.vMin() : v.vMin() + w)).append(')');
                sb.append(" (= (max-speed ").append(n).append(") ").append(num(v.vMax() - w)).append(")\n");
            }
        }

        private void taskFacts() {
            for (ProblemTask t : tasks) {
                String n = names.name("task", t.id());
                String[] l = taskLoc.get(t.id());
                sb.append("    (can-start ").append(n).append(')');
                List<String> facts = new ArrayList<>();
                switch (t.kind()) {
                    case FLIGHT -> {
                        facts.add("(t-flight " + n + " " + l[0] + " " + l[1] + ")");
                        if (t.reversible()) {
                            facts.add("(t-flight " + n + " " + l[2] + " " + l[3] + ")");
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
        }

        /** Which vehicle carries what each task requires (and whose airspace allows it). */
        private void canDo() {
            for (ProblemVehicle v : p.vehicles()) {
                StringBuilder line = new StringBuilder();
                for (ProblemTask t : tasks) {
                    if (t.requires().metBy(v.payload()) && p.airspaceAllows(v, t)) {
                        line.append(line.length() == 0 ? "   " : "").append(" (can-do ").append(names.name("vehicle", v.id())).append(' ')
                                .append(names.name("task", t.id())).append(')');
                    }
                }
                if (line.length() > 0) {
                    sb.append(' ').append(line).append('\n');
                }
            }
        }

        private void distances() {
            double[][] between = p.travel().distances(distinct);
            if (!p.wind().isCalm()) {
                windDistances(between);
                return;
            }
            // per vehicle: the straight matrix, or under turn-aware travel (or an airspace of its own: a fixed-wing's wider
            // clearance) each turn radius's own, computed once per radius
            Map<Double, double[][]> byRadius = new java.util.HashMap<>();
            for (ProblemVehicle v : p.vehicles()) {
                boolean own = (turns || p.travel().airspace(v) != p.travel().airspace()) && v.turnRadius() > 0;
                double[][] d = !own ? between : byRadius.computeIfAbsent(v.turnRadius(), r -> {
                    double[][] m = new double[distinct.size()][distinct.size()];
                    for (int i = 0; i < distinct.size(); i++) {
                        for (int j = 0; j < distinct.size(); j++) {
                            boolean flight = flights.contains(List.of(locNames.get(i), locNames.get(j)));
                            m[i][j] = i == j || !Double.isFinite(between[i][j]) || flight ? between[i][j]
                                    : p.travel().distance(v, distinct.get(i), headings.get(i), distinct.get(j), headings.get(j));
                        }
                    }
                    return m;
                });
                appendDistances(v, d);
            }
        }

        private void appendDistances(ProblemVehicle v, double[][] d) {
            String vn = names.name("vehicle", v.id());
            for (int i = 0; i < distinct.size(); i++) {
                for (int j = 0; j < distinct.size(); j++) {
                    // the length of the shortest path around the no-fly zones; none where no path joins them, so no move does
                    if (i != j && Double.isFinite(d[i][j])) {
                        sb.append("    (= (distance ").append(vn).append(' ').append(locNames.get(i)).append(' ').append(locNames.get(j))
                                .append(") ").append(num(Math.max(d[i][j], shortest(v)))).append(")\n");
                    }
                }
            }
        }

        /**
         * In wind: per vehicle, each way's time in the wind at its v_opt as a length
         * ({@code time * v_opt}, so that the domain's {@code distance / speed} is that time), a
         * flight's own pair of places included; one matrix per turn radius and speed.
         */
        private void windDistances(double[][] between) {
            Map<List<Double>, double[][]> byKind = new java.util.HashMap<>();
            for (ProblemVehicle v : p.vehicles()) {
                boolean poses = turns && v.turnRadius() > 0;
                double[][] d = byKind.computeIfAbsent(List.of(v.turnRadius(), v.vOpt()), k -> {
                    double[][] m = new double[distinct.size()][distinct.size()];
                    for (int i = 0; i < distinct.size(); i++) {
                        for (int j = 0; j < distinct.size(); j++) {
                            m[i][j] = i == j || !Double.isFinite(between[i][j]) ? between[i][j]
                                    : p.moveTime(v, distinct.get(i), poses ? headings.get(i) : Double.NaN, distinct.get(j),
                                    poses ? headings.get(j) : Double.NaN) * v.vOpt();
                        }
                    }
                    return m;
                });
                appendDistances(v, d);
            }
        }

        private void goal() {
            sb.append("  )\n  (:goal (and");
            for (ProblemTask t : tasks) {
                sb.append(" (completed ").append(names.name("task", t.id())).append(')');
            }
            sb.append("))\n  (:metric minimize (+ (total-time) (move-time))))\n");
        }

        private PddlProblem.PddlNamesView view() {
            return new PddlProblem.PddlNamesView() {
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
        }
    }

    /** Whether two headings are one (radians, NaN: any; NaN is only the same as NaN). */
    static boolean sameHeading(double a, double b) {
        if (Double.isNaN(a) || Double.isNaN(b)) {
            return Double.isNaN(a) && Double.isNaN(b);
        }
        return Math.abs(Math.IEEEremainder(a - b, 2 * Math.PI)) < 1e-6;
    }

    /** The locations written so far: places (with their heading under turn-aware travel) and their names. */
    private record Locations(PddlNames names, List<Point> distinct, List<Double> headings, List<String> locNames,
                             Map<String, Point> locations, Map<String, Double> locHeadings) {

        /** The location of a pose, a new one {@code l<n>} if there is none yet. */
        String of(Point pt, double heading) {
            return find(pt, heading).orElseGet(() -> add(pt, heading, "l" + (distinct.size() + 1)));
        }

        String add(Point pt, double heading, String base) {
            String n = names.name("location", base);
            distinct.add(pt);
            headings.add(heading);
            locNames.add(n);
            locations.put(n, pt);
            locHeadings.put(n, heading);
            return n;
        }

        Optional<String> find(Point pt, double heading) {
            for (int i = 0; i < distinct.size(); i++) {
                if (distinct.get(i).distanceTo(pt) < SAME_PLACE && sameHeading(headings.get(i), heading)) {
                    return Optional.of(locNames.get(i));
                }
            }
            return Optional.empty();
        }
    }

    static String num(double v) {
        String s = String.format(Locale.ROOT, "%.3f", v);
        return s.equals("-0.000") ? "0.000" : s;
    }
}
