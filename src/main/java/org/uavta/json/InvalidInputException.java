package org.uavta.json;

import java.util.List;
import java.util.stream.Collectors;

/** Thrown by {@link LoadResult#orElseThrow()} for a rejected file; carries every problem. */
public final class InvalidInputException extends Exception {

    private final List<InputProblem> problems;

    /** An exception for these problems (at least one). */
    public InvalidInputException(List<InputProblem> problems) {
        super(problems.stream().map(InputProblem::toString).collect(Collectors.joining("\n")));
        this.problems = List.copyOf(problems);
    }

    /** The problems, one per mistake in the file. */
    public List<InputProblem> problems() {
        return problems;
    }
}
