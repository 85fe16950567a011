package org.uavta.json;

import java.util.List;
import java.util.Objects;

/**
 * Outcome of reading an input file: the value, or every problem found in it.
 *
 * @param <T> the value read
 */
public sealed interface LoadResult<T> permits LoadResult.Loaded, LoadResult.Rejected {

    /** The file was read without problems. */
    record Loaded<T>(T value) implements LoadResult<T> {
        public Loaded {
            Objects.requireNonNull(value, "value");
        }
    }

    /** The file has problems; nothing was read. */
    record Rejected<T>(List<InputProblem> problems) implements LoadResult<T> {
        public Rejected {
            problems = List.copyOf(problems);
            if (problems.isEmpty()) {
                throw new IllegalArgumentException("a rejection needs at least one problem");
            }
        }
    }

    /**
     * The value, or an {@link InvalidInputException} listing the problems.
     */
    default T orElseThrow() throws InvalidInputException {
        if (this instanceof Loaded<T> l) {
            return l.value();
        }
        throw new InvalidInputException(((Rejected<T>) this).problems());
    }
}
