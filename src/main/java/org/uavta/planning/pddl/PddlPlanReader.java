package org.uavta.planning.pddl;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.uavta.model.Point;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanElement;
import org.uavta.planning.ProblemVehicle;

/**
 * Reads the action lines of a temporal PDDL plan back into a {@link Plan}: OPTIC's
 * {@code 0.000: (move uav1 s1 a)  [3.333]} and LPG-td's {@code 0.0003:   (MOVE UAV1 S1 A) [3.3333])}.
 * Gaps between a vehicle's actions become waits.
 */
public final class PddlPlanReader {

    /** An action line: start, the action with its arguments, duration. */
    static final Pattern ACTION = Pattern.compile("^\\s*(\\d+(?:\\.\\d+)?)\\s*:\\s*\\(([^()]*)\\)\\s*\\[\\s*(\\d+(?:\\.\\d+)?)\\s*\\]\\)?\\s*$");

    private PddlPlanReader() {
    }

    /** Whether the line is an action line. */
    public static boolean isAction(String line) {
        return ACTION.matcher(line).matches();
    }

    /** What reading the action lines gave. */
    public sealed interface Reading permits Read, Unreadable {
    }

    /** The plan. */
    public record Read(Plan plan) implements Reading {
    }

    /** A line that cannot be read, and why. */
    public record Unreadable(String line, String why) implements Reading {
    }

    /** The plan of the action lines, or the first line that cannot be read. */
    public static Reading read(PddlProblem problem, List<String> actionLines) {
        record Action(String vehicle, double start, double duration, PlanElement element) {
        }
        List<Action> actions = new ArrayList<>();
        for (String line : actionLines) {
            Matcher m = ACTION.matcher(line);
            if (!m.matches()) {
                return new Unreadable(line, "not an action line");
            }
            double start = Double.parseDouble(m.group(1));
            double duration = Double.parseDouble(m.group(3));
            String[] parts = m.group(2).trim().toLowerCase(Locale.ROOT).split("\\s+");
            String name = parts[0];
            int arity = switch (name) {
                case "move", "task-visit", "task-track" -> 4;
                case "task-flight" -> 5;
                default -> -1;
            };
            if (arity < 0) {
                return new Unreadable(line, "unknown action \"" + name + "\" (known: move, task-flight, task-visit, task-track)");
            }
            if (parts.length != arity) {
                return new Unreadable(line, "action " + name + " takes " + (arity - 1) + " arguments, got " + (parts.length - 1));
            }
            Optional<String> vehicle = problem.names().vehicle(parts[1]);
            if (vehicle.isEmpty()) {
                return new Unreadable(line, "unknown vehicle \"" + parts[1] + "\"");
            }
            PlanElement el;
            if (name.equals("move")) {
                Optional<Point> from = problem.location(parts[2]);
                Optional<Point> to = problem.location(parts[3]);
                if (from.isEmpty() || to.isEmpty()) {
                    return new Unreadable(line, "unknown location \"" + (from.isEmpty() ? parts[2] : parts[3]) + "\"");
                }
                el = new PlanElement.Move(from.get(), to.get(), start, duration);
            } else {
                Optional<String> task = problem.names().task(parts[2]);
                if (task.isEmpty()) {
                    return new Unreadable(line, "unknown task \"" + parts[2] + "\"");
                }
                Optional<Point> from = problem.location(parts[3]);
                Optional<Point> to = name.equals("task-flight") ? problem.location(parts[4]) : from;
                if (from.isEmpty() || to.isEmpty()) {
                    return new Unreadable(line, "unknown location in \"" + m.group(2).trim() + "\"");
                }
                el = new PlanElement.TaskStep(task.get(), from.get(), to.get(), start, duration);
            }
            actions.add(new Action(vehicle.get(), start, duration, el));
        }
        Map<String, List<PlanElement>> routes = new LinkedHashMap<>();
        for (ProblemVehicle v : problem.source().vehicles()) {
            List<Action> mine = actions.stream().filter(a -> a.vehicle().equals(v.id()))
                    .sorted(Comparator.comparingDouble(Action::start)).toList();
            if (mine.isEmpty()) {
                continue;
            }
            List<PlanElement> els = new ArrayList<>();
            double t = v.availableFrom();
            for (Action a : mine) {
                if (a.start() > t + 1e-3 && !els.isEmpty()) {
                    els.add(new PlanElement.Wait(a.element().from(), t, a.start() - t));
                }
                els.add(a.element());
                t = Math.max(t, a.start() + a.duration());
            }
            routes.put(v.id(), els);
        }
        return new Read(new Plan(problem.source().timeline(), routes, problem.left()));
    }
}
