package org.uavta.bench.peers;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.uavta.planning.Plan;
import org.uavta.planning.PlanValidator;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.Sequences;

/** The exact models' referee: every assignment, order and direction of a small problem, each timed by {@link Sequences} and validated. */
final class Enumeration {

    private Enumeration() {
    }

    /** The best valid plan's metric over every assignment, order and direction (infinity: none is valid). */
    static double best(PlanningProblem p) {
        List<ProblemTask> tasks = p.tasks();
        List<ProblemVehicle> vs = p.vehicles();
        double best = Double.POSITIVE_INFINITY;
        int n = tasks.size();
        int[] owner = new int[n];
        int assignments = (int) Math.pow(vs.size(), n);
        for (int a = 0; a < assignments; a++) {
            int x = a;
            for (int i = 0; i < n; i++) {
                owner[i] = x % vs.size();
                x /= vs.size();
            }
            List<List<Integer>> mine = new ArrayList<>();
            for (int v = 0; v < vs.size(); v++) {
                List<Integer> l = new ArrayList<>();
                for (int i = 0; i < n; i++) {
                    if (owner[i] == v) {
                        l.add(i);
                    }
                }
                mine.add(l);
            }
            best = Math.min(best, bestOrders(p, mine, 0, new LinkedHashMap<>()));
        }
        return best;
    }

    private static double bestOrders(PlanningProblem p, List<List<Integer>> mine, int v, Map<String, List<Sequences.Step>> chosen) {
        if (v == mine.size()) {
            Plan plan = Sequences.toPlan(p, chosen, List.of());
            return PlanValidator.validate(p, plan).isEmpty() ? plan.thesisMetric() : Double.POSITIVE_INFINITY;
        }
        double best = Double.POSITIVE_INFINITY;
        for (List<Sequences.Step> order : orders(p, mine.get(v))) {
            Map<String, List<Sequences.Step>> next = new LinkedHashMap<>(chosen);
            if (!order.isEmpty()) {
                next.put(p.vehicles().get(v).id(), order);
            }
            best = Math.min(best, bestOrders(p, mine, v + 1, next));
        }
        return best;
    }

    /** Every order of the tasks, each reversible flight both ways. */
    private static List<List<Sequences.Step>> orders(PlanningProblem p, List<Integer> tasks) {
        List<List<Sequences.Step>> out = new ArrayList<>();
        permute(p, new ArrayList<>(tasks), 0, new ArrayList<>(), out);
        return out;
    }

    private static void permute(PlanningProblem p, List<Integer> left, int depth, List<Sequences.Step> prefix, List<List<Sequences.Step>> out) {
        if (left.isEmpty()) {
            out.add(List.copyOf(prefix));
            return;
        }
        for (int i = 0; i < left.size(); i++) {
            int t = left.remove(i);
            ProblemTask k = p.tasks().get(t);
            for (boolean rev : k.reversible() ? new boolean[]{false, true} : new boolean[]{false}) {
                prefix.add(new Sequences.Step(k.id(), rev));
                permute(p, left, depth + 1, prefix, out);
                prefix.remove(prefix.size() - 1);
            }
            left.add(i, t);
        }
    }
}
