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

/** The project's JSON mapper for input files, and reading a file into a tree or a problem. */
final class Json {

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
            JsonLocation loc = e.getLocation();
            String where = loc == null ? "" : " (line " + loc.getLineNr() + ", column " + loc.getColumnNr() + ")";
            return new Tree(null, List.of(new InputProblem(name, "$", "not valid JSON" + where + ": " + parserMessage(e))));
        } catch (IOException e) {
            return new Tree(null, List.of(new InputProblem(name, "$", "cannot read the file: " + e.getMessage())));
        }
    }
}
