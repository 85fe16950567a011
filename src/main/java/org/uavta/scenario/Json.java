package org.uavta.scenario;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.function.Function;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;

/**
 * The project's strict JSON reading of its inputs: scenario and fleet files, console requests,
 * the planner configuration ({@code control.Journal} and {@code planning.PlanJson}, below this
 * package, read journal lines and plans with the same features). A key given twice and anything after the value are
 * errors (Jackson's defaults keep the last key and ignore what follows); an error names the
 * input, the JSON path {@code $} and where the text breaks, without Jackson's own source
 * description.
 */
public final class Json {

    static final ObjectMapper MAPPER = JsonMapper.builder()
            .enable(JsonParser.Feature.STRICT_DUPLICATE_DETECTION)
            .enable(DeserializationFeature.FAIL_ON_READING_DUP_TREE_KEY)
            .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
            .build();

    private Json() {
    }

    /** A parsed tree, or the problem that stopped parsing. */
    record Tree(JsonNode node, List<InputProblem> problems) {
        <R> R map(Function<JsonNode, R> ok, Function<List<InputProblem>, R> failed) {
            return node != null ? ok.apply(node) : failed.apply(problems);
        }
    }

    /**
     * Jackson's message without its own location, and with "[Source: ...; line: L, column: C]"
     * inside it (the start of an unclosed array or object) shortened to "line: L, column: C".
     */
    static String parserMessage(JsonProcessingException e) {
        return e.getOriginalMessage().replaceAll("\\[Source: [^;\\]]*; (line: \\d+, column: \\d+)\\]", "$1");
    }

    /** "not valid JSON (line L, column C): what" for a parser's error. */
    private static String notValid(JsonProcessingException e) {
        JsonLocation loc = e.getLocation();
        String where = loc == null ? "" : " (line " + loc.getLineNr() + ", column " + loc.getColumnNr() + ")";
        return "not valid JSON" + where + ": " + parserMessage(e);
    }

    /**
     * The JSON of {@code text}, strictly (see the class); a rejection naming {@code source} and
     * {@code $} otherwise, also for an empty text.
     */
    public static LoadResult<JsonNode> parse(String source, String text) {
        try {
            JsonNode n = MAPPER.readTree(text);
            if (n == null || n.isMissingNode()) {
                return new LoadResult.Rejected<>(List.of(new InputProblem(source, "$", "no JSON value (the text is empty)")));
            }
            return new LoadResult.Loaded<>(n);
        } catch (JsonProcessingException e) {
            return new LoadResult.Rejected<>(List.of(new InputProblem(source, "$", notValid(e))));
        }
    }

    /** The JSON of a file, strictly; a rejection naming the file and {@code $} otherwise (no file, empty, unreadable). */
    public static LoadResult<JsonNode> read(Path file) {
        return readTree(file).map(LoadResult.Loaded::new, LoadResult.Rejected::new);
    }

    static Tree readTree(Path file) {
        String name = file.toString();
        try {
            byte[] bytes = Files.readAllBytes(file);
            JsonNode n = MAPPER.readTree(bytes);
            if (n == null || n.isMissingNode()) {
                return new Tree(null, List.of(new InputProblem(name, "$", "the file is empty")));
            }
            return new Tree(n, List.of());
        } catch (NoSuchFileException e) {
            return new Tree(null, List.of(new InputProblem(name, "$", "no such file")));
        } catch (JsonProcessingException e) {
            return new Tree(null, List.of(new InputProblem(name, "$", notValid(e))));
        } catch (IOException e) {
            return new Tree(null, List.of(new InputProblem(name, "$", "cannot read the file: " + e.getMessage())));
        }
    }
}
