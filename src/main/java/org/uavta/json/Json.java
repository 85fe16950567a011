package org.uavta.json;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.function.Function;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;

/**
 * Reading the JSON of an input file or request into a tree or a problem, strictly
 * ({@link StrictJson}): a key given twice and anything after the value are errors; an error
 * names the input, the JSON path {@code $} and where the text breaks.
 */
public final class Json {

    private Json() {
    }

    /** A parsed tree (null if it could not be parsed), or the problem that stopped parsing. */
    public record Tree(JsonNode node, List<InputProblem> problems) {

        /** {@code ok} of the tree, or {@code failed} of the problems. */
        public <R> R map(Function<JsonNode, R> ok, Function<List<InputProblem>, R> failed) {
            return node != null ? ok.apply(node) : failed.apply(problems);
        }
    }

    /**
     * The JSON of {@code text}, strictly (see the class); a rejection naming {@code source} and
     * {@code $} otherwise, also for an empty text.
     */
    public static LoadResult<JsonNode> parse(String source, String text) {
        try {
            JsonNode n = StrictJson.READER.readTree(text);
            if (n == null || n.isMissingNode()) {
                return new LoadResult.Rejected<>(List.of(new InputProblem(source, "$", "no JSON value (the text is empty)")));
            }
            return new LoadResult.Loaded<>(n);
        } catch (JsonProcessingException e) {
            return new LoadResult.Rejected<>(List.of(new InputProblem(source, "$", StrictJson.notValid(e))));
        }
    }

    /** The JSON of a file, strictly; a rejection naming the file and {@code $} otherwise (no file, empty, unreadable). */
    public static LoadResult<JsonNode> read(Path file) {
        return readTree(file).map(LoadResult.Loaded::new, LoadResult.Rejected::new);
    }

    /** The largest input file read, bytes (64 MiB: the largest bundled scenario is a few kB, a fleet file less). */
    public static final long MAX_BYTES = 64L << 20;

    /** The tree of a JSON file (a regular file of at most {@link #MAX_BYTES}), strictly, or why it cannot be read. */
    public static Tree readTree(Path file) {
        String name = file.toString();
        try {
            if (Files.exists(file) && !Files.isRegularFile(file)) {
                return new Tree(null, List.of(new InputProblem(name, "$", "not a regular file" + (Files.isDirectory(file) ? " (a folder)" : ""))));
            }
            long size = Files.exists(file) ? Files.size(file) : 0;
            if (size > MAX_BYTES) {
                return new Tree(null, List.of(new InputProblem(name, "$", String.format(java.util.Locale.ROOT,
                        "%,d bytes, more than the %,d an input file may have (Json.MAX_BYTES)", size, MAX_BYTES))));
            }
            byte[] bytes = Files.readAllBytes(file);
            JsonNode n = StrictJson.READER.readTree(bytes);
            if (n == null || n.isMissingNode()) {
                return new Tree(null, List.of(new InputProblem(name, "$", "the file is empty")));
            }
            return new Tree(n, List.of());
        } catch (NoSuchFileException e) {
            return new Tree(null, List.of(new InputProblem(name, "$", "no such file")));
        } catch (JsonProcessingException e) {
            return new Tree(null, List.of(new InputProblem(name, "$", StrictJson.notValid(e))));
        } catch (IOException e) {
            return new Tree(null, List.of(new InputProblem(name, "$", "cannot read the file: " + e.getMessage())));
        }
    }
}
