package org.uavta.planning.pddl;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.OptionalDouble;
import java.util.Set;
import java.util.regex.Matcher;

/**
 * A plan validator at the level of the PDDL texts, with VAL's rules (KCL's {@code Validate -t
 * EPSILON domain problem plan}): it reads the domain's durative actions, the problem's initial
 * state, timed initial literals and goal, and executes the plan's happenings in time order. It
 * knows nothing of the planning problem the texts came from, so it checks what a PDDL planner
 * and VAL see, where {@link org.uavta.planning.PlanValidator} checks the plan against the
 * project's own problem.
 *
 * <p>The PDDL 2.1 fragment of {@code pddl/domain.pddl}: typed parameters, conditions {@code at
 * start}, {@code over all}, {@code at end} of atoms and numeric comparisons, effects {@code at
 * start} and {@code at end} that add, delete, {@code increase}, {@code decrease} or {@code
 * assign}, a duration {@code (= ?duration EXPR)}, and a metric over {@code (total-time)} and
 * fluents. Happenings closer than {@code epsilon} are one happening: every condition of it is
 * checked in the state before it, so an action that needs what another one ends must start at
 * least epsilon later (the rule OPTIC's own plans keep); simultaneous events may not delete
 * what another of them needs or adds (mutex). A timed initial literal happens before actions at
 * the same time. Invariants are checked in every state strictly inside an action.
 */
public final class PddlValidator {

    /** VAL's default tolerance and OPTIC's separation of dependent happenings, seconds. */
    public static final double EPSILON = 0.001;

    private PddlValidator() {
    }

    /**
     * VAL's verdict: whether the plan is valid, its final metric value if it is, and the first
     * reason it is not ({@code "Plan failed to execute: ..."} or {@code "Goal not satisfied: ..."}).
     */
    public record Verdict(boolean valid, OptionalDouble finalValue, String reason) {

        static Verdict failed(String why) {
            return new Verdict(false, OptionalDouble.empty(), "Plan failed to execute: " + why);
        }
    }

    /** Thrown for a domain, problem or plan this validator cannot read. */
    public static final class UnreadableException extends IllegalArgumentException {
        UnreadableException(String message) {
            super(message);
        }
    }

    /**
     * Checks {@code planLines} (action lines {@code START: (ACTION ARGS)  [DURATION]}; other
     * lines are ignored) against the domain and problem texts.
     *
     * @throws UnreadableException if a text is not of the fragment this validator reads
     */
    public static Verdict validate(String domainText, String problemText, List<String> planLines, double epsilon) {
        Map<String, ActionSchema> actions = readDomain(SExpr.parse(domainText));
        Problem problem = readProblem(SExpr.parse(problemText));
        List<Step> steps = new ArrayList<>();
        for (String line : planLines) {
            Matcher m = PddlPlanReader.ACTION.matcher(line);
            if (!m.matches()) {
                continue;
            }
            String[] parts = m.group(2).trim().toLowerCase(Locale.ROOT).split("\\s+");
            ActionSchema a = actions.get(parts[0]);
            if (a == null) {
                throw new UnreadableException("the domain has no action " + parts[0] + " (line '" + line.trim() + "')");
            }
            if (parts.length - 1 != a.params.size()) {
                throw new UnreadableException("action " + parts[0] + " takes " + a.params.size() + " arguments (line '" + line.trim() + "')");
            }
            Map<String, String> bind = new HashMap<>();
            for (int i = 0; i < a.params.size(); i++) {
                bind.put(a.params.get(i), parts[i + 1]);
            }
            steps.add(new Step(a, bind, Double.parseDouble(m.group(1)), Double.parseDouble(m.group(3)), line.trim()));
        }
        return new Execution(problem, epsilon).run(steps);
    }

    /** Reads domain and problem files and validates the plan lines of a file (see {@link #validate}). */
    public static Verdict validate(java.nio.file.Path domain, java.nio.file.Path problem, java.nio.file.Path plan, double epsilon)
            throws java.io.IOException {
        return validate(java.nio.file.Files.readString(domain), java.nio.file.Files.readString(problem),
                java.nio.file.Files.readAllLines(plan), epsilon);
    }

    // ---- reading ---------------------------------------------------------------------------

    private record ActionSchema(String name, List<String> params, SExpr duration, List<SExpr> atStart, List<SExpr> overAll,
                                List<SExpr> atEnd, List<SExpr> startEffects, List<SExpr> endEffects) {
    }

    private record Til(double time, String fact, boolean add) {
    }

    private record Problem(Set<String> facts, Map<String, Double> fluents, List<Til> tils, List<SExpr> goal, SExpr metric) {
    }

    private record Step(ActionSchema action, Map<String, String> bind, double start, double duration, String line) {
        double end() {
            return start + duration;
        }
    }

    private static Map<String, ActionSchema> readDomain(SExpr domain) {
        Map<String, ActionSchema> out = new HashMap<>();
        for (SExpr e : domain.list()) {
            if (e.isList() && e.head().equals(":durative-action")) {
                String name = e.list().get(1).atom();
                List<String> params = new ArrayList<>();
                SExpr duration = null;
                List<SExpr> cond = List.of();
                List<SExpr> eff = List.of();
                for (int i = 2; i + 1 < e.list().size(); i += 2) {
                    String key = e.list().get(i).atom();
                    SExpr val = e.list().get(i + 1);
                    switch (key) {
                        case ":parameters" -> val.list().stream().map(SExpr::atom).filter(s -> s.startsWith("?")).forEach(params::add);
                        case ":duration" -> duration = val;
                        case ":condition" -> cond = conjuncts(val);
                        case ":effect" -> eff = conjuncts(val);
                        default -> throw new UnreadableException("action " + name + ": unknown key " + key);
                    }
                }
                List<SExpr> atStart = new ArrayList<>();
                List<SExpr> overAll = new ArrayList<>();
                List<SExpr> atEnd = new ArrayList<>();
                for (SExpr c : cond) {
                    timed(name, c, atStart, overAll, atEnd);
                }
                List<SExpr> startEff = new ArrayList<>();
                List<SExpr> endEff = new ArrayList<>();
                for (SExpr c : eff) {
                    timed(name, c, startEff, null, endEff);
                }
                if (duration == null || !duration.isList() || !duration.head().equals("=") || !duration.list().get(1).atom().equals("?duration")) {
                    throw new UnreadableException("action " + name + ": only (= ?duration EXPR) durations are read");
                }
                out.put(name, new ActionSchema(name, params, duration.list().get(2), atStart, overAll, atEnd, startEff, endEff));
            }
        }
        return out;
    }

    private static void timed(String action, SExpr c, List<SExpr> start, List<SExpr> all, List<SExpr> end) {
        String h = c.head();
        if (h.equals("at") && c.list().get(1).atom().equals("start")) {
            start.add(c.list().get(2));
        } else if (h.equals("at") && c.list().get(1).atom().equals("end")) {
            end.add(c.list().get(2));
        } else if (h.equals("over") && all != null) {
            all.add(c.list().get(2));
        } else {
            throw new UnreadableException("action " + action + ": " + c + " is neither at start, over all nor at end");
        }
    }

    private static List<SExpr> conjuncts(SExpr e) {
        return e.isList() && e.head().equals("and") ? e.list().subList(1, e.list().size()) : List.of(e);
    }

    private static Problem readProblem(SExpr problem) {
        Set<String> facts = new HashSet<>();
        Map<String, Double> fluents = new HashMap<>();
        List<Til> tils = new ArrayList<>();
        List<SExpr> goal = List.of();
        SExpr metric = null;
        for (SExpr e : problem.list()) {
            if (!e.isList()) {
                continue;
            }
            switch (e.head()) {
                case ":init" -> {
                    for (SExpr f : e.list().subList(1, e.list().size())) {
                        if (f.head().equals("=")) {
                            fluents.put(f.list().get(1).ground(Map.of()), number(f.list().get(2)));
                        } else if (f.head().equals("at") && f.list().size() == 3 && !f.list().get(1).isList()) {
                            SExpr lit = f.list().get(2);
                            boolean add = !lit.head().equals("not");
                            tils.add(new Til(number(f.list().get(1)), (add ? lit : lit.list().get(1)).ground(Map.of()), add));
                        } else {
                            facts.add(f.ground(Map.of()));
                        }
                    }
                }
                case ":goal" -> goal = conjuncts(e.list().get(1));
                case ":metric" -> metric = e.list().get(2);
                default -> {
                }
            }
        }
        tils.sort(Comparator.comparingDouble(Til::time));
        return new Problem(facts, fluents, tils, goal, metric);
    }

    private static double number(SExpr e) {
        try {
            return Double.parseDouble(e.atom());
        } catch (NumberFormatException ex) {
            throw new UnreadableException("not a number: " + e);
        }
    }

    // ---- execution -------------------------------------------------------------------------

    /** One event of a happening: an action's start or end, or a timed initial literal. */
    private record Event(double time, Step step, boolean start, Til til) {
    }

    private static final class Execution {
        private final Problem problem;
        private final double epsilon;
        private final Set<String> facts;
        private final Map<String, Double> fluents;

        Execution(Problem problem, double epsilon) {
            this.problem = problem;
            this.epsilon = epsilon;
            this.facts = new HashSet<>(problem.facts());
            this.fluents = new HashMap<>(problem.fluents());
        }

        Verdict run(List<Step> steps) {
            List<Event> events = new ArrayList<>();
            for (Step s : steps) {
                double want = eval(s.action().duration(), s.bind(), s.duration());
                if (Math.abs(want - s.duration()) > epsilon) {
                    return Verdict.failed(String.format(Locale.ROOT, "%s lasts %.3f; its duration is %.3f", s.line(), s.duration(), want));
                }
                events.add(new Event(s.start(), s, true, null));
                events.add(new Event(s.end(), s, false, null));
            }
            problem.tils().forEach(t -> events.add(new Event(t.time(), null, false, t)));
            // timed initial literals first among events at the same time
            events.sort(Comparator.comparingDouble(Event::time).thenComparing(e -> e.til() == null));
            double end = steps.stream().mapToDouble(Step::end).max().orElse(0);
            Set<Step> open = new HashSet<>();
            int i = 0;
            while (i < events.size()) {
                int j = i + 1;
                // a happening: the events closer than epsilon to the one before them
                while (j < events.size() && events.get(j).time() - events.get(j - 1).time() < epsilon * (1 - 1e-6)
                        && (events.get(j).til() == null) == (events.get(i).til() == null)) {
                    j++;
                }
                List<Event> happening = events.subList(i, j);
                String failed = happen(happening, open);
                if (failed != null) {
                    return Verdict.failed(failed);
                }
                i = j;
            }
            for (SExpr g : problem.goal()) {
                if (!holds(g, Map.of())) {
                    return new Verdict(false, OptionalDouble.empty(), "Goal not satisfied: " + g + " does not hold at the end");
                }
            }
            fluents.put("(total-time)", end);
            double value = problem.metric() == null ? end : eval(problem.metric(), Map.of(), end);
            return new Verdict(true, OptionalDouble.of(value), "");
        }

        /** Executes one happening; the reason it fails, or null. */
        private String happen(List<Event> happening, Set<Step> open) {
            // conditions in the state before the happening
            for (Event e : happening) {
                if (e.til() != null) {
                    continue;
                }
                List<SExpr> conds = e.start() ? e.step().action().atStart() : e.step().action().atEnd();
                for (SExpr c : conds) {
                    if (!holds(c, e.step().bind())) {
                        return String.format(Locale.ROOT, "(%s) - %s has an unsatisfied precondition %s at time %.3f",
                                e.step().line().replaceAll("^[^(]*\\(|\\).*$", ""), e.start() ? "start" : "end",
                                c.ground(e.step().bind()), e.time());
                    }
                }
            }
            // simultaneous events may not delete what another of them needs or adds
            for (Event a : happening) {
                for (Event b : happening) {
                    if (a != b && a.til() == null && b.til() == null) {
                        Set<String> del = literals(a, false);
                        for (String f : del) {
                            if (literals(b, true).contains(f) || needs(b).contains(f)) {
                                return String.format(Locale.ROOT, "%s and %s are mutex at time %.3f: one deletes %s", what(a), what(b), a.time(), f);
                            }
                        }
                    }
                }
            }
            List<String> adds = new ArrayList<>();
            List<String> dels = new ArrayList<>();
            Map<String, Double> delta = new HashMap<>();
            for (Event e : happening) {
                if (e.til() != null) {
                    (e.til().add() ? adds : dels).add(e.til().fact());
                    continue;
                }
                for (SExpr eff : e.start() ? e.step().action().startEffects() : e.step().action().endEffects()) {
                    String h = eff.head();
                    Map<String, String> b = e.step().bind();
                    switch (h) {
                        case "not" -> dels.add(eff.list().get(1).ground(b));
                        case "increase", "decrease", "assign" -> {
                            String f = eff.list().get(1).ground(b);
                            double v = eval(eff.list().get(2), b, e.step().duration());
                            double old = fluents.getOrDefault(f, Double.NaN);
                            delta.merge(f, h.equals("increase") ? v : h.equals("decrease") ? -v : v - old, Double::sum);
                        }
                        default -> adds.add(eff.ground(b));
                    }
                }
                if (e.start()) {
                    open.add(e.step());
                } else {
                    open.remove(e.step());
                }
            }
            facts.removeAll(dels);
            facts.addAll(adds);
            delta.forEach((f, d) -> fluents.merge(f, d, Double::sum));
            // invariants in the state after it, of every action still running
            for (Step s : open) {
                for (SExpr c : s.action().overAll()) {
                    if (!holds(c, s.bind())) {
                        return String.format(Locale.ROOT, "(%s) has an unsatisfied invariant %s at time %.3f",
                                s.line().replaceAll("^[^(]*\\(|\\).*$", ""), c.ground(s.bind()), happening.get(0).time());
                    }
                }
            }
            return null;
        }

        private static String what(Event e) {
            return "(" + e.step().line().replaceAll("^[^(]*\\(|\\).*$", "") + ") " + (e.start() ? "start" : "end");
        }

        private static Set<String> literals(Event e, boolean add) {
            Set<String> out = new HashSet<>();
            for (SExpr eff : e.start() ? e.step().action().startEffects() : e.step().action().endEffects()) {
                boolean del = eff.head().equals("not");
                if (eff.head().equals("increase") || eff.head().equals("decrease") || eff.head().equals("assign")) {
                    continue;
                }
                if (del != add) {
                    out.add((del ? eff.list().get(1) : eff).ground(e.step().bind()));
                }
            }
            return out;
        }

        private static Set<String> needs(Event e) {
            Set<String> out = new HashSet<>();
            for (SExpr c : e.start() ? e.step().action().atStart() : e.step().action().atEnd()) {
                if (!isComparison(c.head())) {
                    out.add(c.ground(e.step().bind()));
                }
            }
            return out;
        }

        private boolean holds(SExpr c, Map<String, String> bind) {
            String h = c.head();
            if (isComparison(h)) {
                double a = eval(c.list().get(1), bind, Double.NaN);
                double b = eval(c.list().get(2), bind, Double.NaN);
                return switch (h) {
                    case "<=" -> a <= b;
                    case ">=" -> a >= b;
                    case "<" -> a < b;
                    case ">" -> a > b;
                    default -> a == b;
                };
            }
            if (h.equals("and")) {
                return c.list().subList(1, c.list().size()).stream().allMatch(x -> holds(x, bind));
            }
            return facts.contains(c.ground(bind));
        }

        private double eval(SExpr e, Map<String, String> bind, double duration) {
            if (!e.isList()) {
                if (e.atom().equals("?duration")) {
                    return duration;
                }
                return number(e);
            }
            String h = e.head();
            if (e.list().size() == 3 && (h.equals("+") || h.equals("-") || h.equals("*") || h.equals("/"))) {
                double a = eval(e.list().get(1), bind, duration);
                double b = eval(e.list().get(2), bind, duration);
                return switch (h) {
                    case "+" -> a + b;
                    case "-" -> a - b;
                    case "*" -> a * b;
                    default -> a / b;
                };
            }
            String f = e.ground(bind);
            Double v = fluents.get(f);
            if (v == null) {
                throw new UnreadableException("the problem gives no value to " + f);
            }
            return v;
        }

        private static boolean isComparison(String h) {
            return h.equals("<=") || h.equals(">=") || h.equals("<") || h.equals(">") || h.equals("=");
        }
    }
}
