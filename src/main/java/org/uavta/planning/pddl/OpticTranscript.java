package org.uavta.planning.pddl;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.function.Predicate;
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
 * @param trailing       a plan block that runs to the end of the transcript, with nothing after it: OPTIC
 *                       may have been killed after it printed the plan's last line, or in the middle of
 *                       it; whether it is whole is for its reader to decide against the problem
 *                       ({@link #best(Predicate)})
 * @param finalSolution  whether the closing block came (the search ended by itself)
 * @param unsolvable     the line saying no plan exists, when there is no plan
 * @param criticalError  the line of a critical error in the input (a syntax error), if any
 */
public record OpticTranscript(List<Candidate> plans, Optional<Candidate> trailing, boolean finalSolution,
                              Optional<String> unsolvable, Optional<String> criticalError) {

    /** One plan: its metric and its action lines. */
    public record Candidate(double metric, List<String> actions) {
        public Candidate {
            actions = List.copyOf(actions);
        }
    }

    private static final Pattern FOUND = Pattern.compile("^; Plan found with metric\\s+(-?[0-9.]+(?:e[-+]?\\d+)?)\\s*$");
    private static final Pattern COST = Pattern.compile("^; Cost:\\s+(-?[0-9.]+(?:e[-+]?\\d+)?)\\s*$");

    /** How an action line begins: its start time and the colon, or a part of it. */
    private static final Pattern CUT_ACTION = Pattern.compile("^\\d+(?:\\.\\d*)?(?:\\s*:|$)");

    public OpticTranscript {
        plans = List.copyOf(plans);
    }

    /** The best (last) complete plan, if any. */
    public Optional<Candidate> best() {
        return plans.isEmpty() ? Optional.empty() : Optional.of(plans.get(plans.size() - 1));
    }

    /**
     * The best plan when the trailing block counts if {@code whole} accepts it (every line an
     * action of the problem, and the plan valid against it): the trailing block, else
     * {@link #best()}.
     */
    public Optional<Candidate> best(Predicate<Candidate> whole) {
        return trailing.filter(whole).or(this::best);
    }

    /** How many plans the transcript holds when the trailing block counts if {@code whole} accepts it. */
    public int plansFound(Predicate<Candidate> whole) {
        return plans.size() + (trailing.filter(whole).isPresent() ? 1 : 0);
    }

    /**
     * Reads a transcript. A plan is complete when a line that closes it follows its last
     * action line (a blank line, a comment, OPTIC's progress marks). A plan block at the very
     * end, or closed only by a last line begun as an action and cut in the middle,
     * becomes {@link #trailing()}: OPTIC killed by its CPU limit while it searched silently
     * leaves its best plan there.
     */
    public static OpticTranscript parse(List<String> lines) {
        List<Candidate> plans = new ArrayList<>();
        boolean finalSolution = false;
        String unsolvable = null;
        String critical = null;
        Double metric = null;
        List<String> actions = null;
        Candidate trailing = null;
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
                // the transcript's last line, begun as an action line and cut before its end
                boolean cutLine = i == lines.size() - 1 && CUT_ACTION.matcher(trimmed).lookingAt();
                if (cutLine && !actions.isEmpty()) {
                    trailing = new Candidate(metric, actions);
                } else {
                    plans.add(new Candidate(metric, actions));
                }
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
            // "the problem has been deemed unsolvable", "Problem Unsolvable", ";; Problem unsolvable!"
            String lower = trimmed.toLowerCase(java.util.Locale.ROOT);
            if (lower.contains("deemed unsolvable") || lower.matches("^(;+\\s*)?problem unsolvable!?$")) {
                unsolvable = unsolvable == null ? trimmed : unsolvable;
            }
            if (trimmed.matches(".*: line: \\d+: Error:.*") && (critical == null || !critical.contains(": Error:"))) {
                critical = trimmed;
            } else if (critical == null && trimmed.toLowerCase(java.util.Locale.ROOT).contains("critical errors")) {
                critical = trimmed;
            }
        }
        // a plan whose action lines run to the end of the transcript may have been cut off
        // while it was printed: it is the final solution's repetition, or a trailing block
        if (actions != null && !actions.isEmpty() && metric != null) {
            if (finalSolution) {
                plans.add(new Candidate(metric, actions));
            } else {
                trailing = new Candidate(metric, actions);
            }
        }
        if (finalSolution && plans.size() >= 2) {
            // the closing block repeats the best plan: drop the repetition
            Candidate last = plans.get(plans.size() - 1);
            Candidate prev = plans.get(plans.size() - 2);
            if (last.actions().equals(prev.actions())) {
                plans.remove(plans.size() - 1);
            }
        }
        boolean none = plans.isEmpty() && trailing == null;
        return new OpticTranscript(plans, Optional.ofNullable(trailing), finalSolution,
                none ? Optional.ofNullable(unsolvable) : Optional.empty(), Optional.ofNullable(critical));
    }
}
