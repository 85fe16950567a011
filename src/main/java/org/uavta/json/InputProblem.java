package org.uavta.json;

import java.util.Objects;

/**
 * One problem found in an input file.
 *
 * @param file    the file as the user named it
 * @param path    JSON path of the offending field, e.g. {@code $.fleet[2].type}
 * @param message what is wrong, naming the value
 */
public record InputProblem(String file, String path, String message) {

    public InputProblem {
        Objects.requireNonNull(file, "file");
        Objects.requireNonNull(path, "path");
        Objects.requireNonNull(message, "message");
    }

    @Override
    public String toString() {
        return file + ": " + path + ": " + message;
    }
}
