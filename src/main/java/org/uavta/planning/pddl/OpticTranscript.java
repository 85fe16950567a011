package org.uavta.planning.pddl;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * What an OPTIC run printed (thesis 5.3.4), read line by line: every plan it found, each
 * after {@code ; Plan found with metric M}, the closing {@code ;;;; Solution Found} block, and
 * the ways it says it failed. OPTIC exits 0 on failure too, so the text decides; it prints
 * {@code Problem Unsolvable} after its last plan when it only failed to find a better one,
 * which is not a failure.
 *
 * @param plans          every complete plan, in the order found
 * @param finalSolution  whether the closing block came (the search ended by itself)
 * @param unsolvable     the line saying no plan exists, when there is no plan
 * @param criticalError  the line of a critical error in the input (a syntax error), if any
 */
public record OpticTranscript(List<Candidate> plans, boolean finalSolution, Optional<String> unsolvable,
                              Optional<String> criticalError) {

    /** One plan: its metric and its action lines. */
    public record Candidate(double metric, List<String> actions) {
        public Candidate {
            actions = List.copyOf(actions);
        }
    }

    private static final Pattern FOUND = Pattern.compile("^; Plan found with metric\\s+(-?[0-9.]+(?:e[-+]?\\d+)?)\\s*$");
    private static final Pattern COST = Pattern.compile("^; Cost:\\s+(-?[0-9.]+(?:e[-+]?\\d+)?)\\s*$");

    public OpticTranscript {
        plans = List.copyOf(plans);
    }

    /** The best (last) plan, if any. */
    public Optional<Candidate> best() {
        return plans.isEmpty() ? Optional.empty() : Optional.of(plans.get(plans.size() - 1));
    }

    /**
     * Reads a transcript. A plan counts only when something follows its last action line: a
     * run killed in the middle of printing a plan leaves that plan out.
     */
    public static OpticTranscript parse(List<String> lines) {
        List<Candidate> plans = new ArrayList<>();
        boolean finalSolution = false;
        String unsolvable = null;
        String critical = null;
        Double metric = null;
        List<String> actions = null;
        for (int i = 0; i < lines.size(); i++) {
            String line = lines.get(i);
            String trimmed = line.trim();
            if (actions != null) {
                if (PddlPlanReader.isAction(line)) {
                    actions.add(trimmed);
                    continue;
                }
                if (trimmed.startsWith(";") && actions.isEmpty()) {
                    Matcher c = COST.matcher(trimmed);
                    if (c.matches()) {
                        metric = Double.parseDouble(c.group(1));
                    }
                    continue;
                }
                plans.add(new Candidate(metric, actions));
                actions = null;
            }
            Matcher f = FOUND.matcher(trimmed);
            if (f.matches()) {
                metric = Double.parseDouble(f.group(1));
                actions = new ArrayList<>();
                continue;
            }
            if (trimmed.startsWith(";;;; Solution Found")) {
                finalSolution = true;
                metric = plans.isEmpty() ? null : plans.get(plans.size() - 1).metric();
                actions = new ArrayList<>();
                continue;
            }
            if (trimmed.contains("deemed unsolvable") || trimmed.equals("Problem Unsolvable")) {
                unsolvable = unsolvable == null ? trimmed : unsolvable;
            }
            if (trimmed.matches(".*: line: \\d+: Error:.*") && (critical == null || !critical.contains(": Error:"))) {
                critical = trimmed;
            } else if (critical == null && trimmed.toLowerCase(java.util.Locale.ROOT).contains("critical errors")) {
                critical = trimmed;
            }
        }
        // a plan whose action lines run to the end of the transcript may have been cut off
        // while it was printed; keep it only if it is the final solution's repetition
        if (actions != null && !actions.isEmpty() && finalSolution && metric != null) {
            plans.add(new Candidate(metric, actions));
        }
        if (finalSolution && plans.size() >= 2) {
            // the closing block repeats the best plan: drop the repetition
            Candidate last = plans.get(plans.size() - 1);
            Candidate prev = plans.get(plans.size() - 2);
            if (last.actions().equals(prev.actions())) {
                plans.remove(plans.size() - 1);
            }
        }
        return new OpticTranscript(plans, finalSolution, plans.isEmpty() ? Optional.ofNullable(unsolvable) : Optional.empty(),
                Optional.ofNullable(critical));
    }
}
