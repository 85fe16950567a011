package org.uavta.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Iterator;
import java.util.Map;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.uavta.TestScenarios;
import org.uavta.json.LoadResult;

/** Random corruptions of real scenarios: the loader reports problems and never throws. */
class ScenarioLoaderProperties {

    private static final JsonNode[] JUNK = {
            JsonNodeFactory.instance.textNode("fastest"), JsonNodeFactory.instance.numberNode(-1),
            JsonNodeFactory.instance.numberNode(1e308), JsonNodeFactory.instance.nullNode(),
            JsonNodeFactory.instance.arrayNode(), JsonNodeFactory.instance.objectNode(),
            JsonNodeFactory.instance.booleanNode(true), JsonNodeFactory.instance.numberNode(0),
            JsonNodeFactory.instance.numberNode(2.5)};

    @Property(tries = 300, seed = "20261213")
    void corruptedScenariosGiveProblemsNotExceptions(@ForAll @IntRange(min = 0, max = 5) int scenario,
                                                     @ForAll @IntRange(min = 0, max = 10_000) int where,
                                                     @ForAll @IntRange(min = 0, max = 8) int junk,
                                                     @ForAll boolean delete) throws Exception {
        String[] names = {"mapping", "tracking", "search", "patrol", "measurement", "replan"};
        JsonNode tree = org.uavta.json.StrictJson.READER.readTree(java.nio.file.Files.readAllBytes(TestScenarios.path(names[scenario])));
        int[] counter = {where % count(tree)};
        corrupt(tree, counter, JUNK[junk], delete);
        LoadResult<Scenario> r = ScenarioLoader.read("f.json", tree, TestScenarios.path("mapping").getParent());
        assertThat(r).isNotNull();
        if (r instanceof LoadResult.Rejected<Scenario> rej) {
            assertThat(rej.problems()).allSatisfy(p -> {
                assertThat(p.file()).isEqualTo("f.json");
                assertThat(p.path()).startsWith("$");
                assertThat(p.message()).doesNotContain("internal error");
            });
        }
    }

    private static int count(JsonNode n) {
        int c = 1;
        for (JsonNode child : n) {
            c += count(child);
        }
        return c;
    }

    /** Replaces (or deletes) the counter-th node below the root in pre-order. */
    private static boolean corrupt(JsonNode n, int[] counter, JsonNode junk, boolean delete) {
        if (n instanceof ObjectNode o) {
            for (Iterator<Map.Entry<String, JsonNode>> it = o.fields(); it.hasNext(); ) {
                Map.Entry<String, JsonNode> e = it.next();
                if (counter[0]-- == 0) {
                    if (delete) {
                        it.remove();
                    } else {
                        e.setValue(junk.deepCopy());
                    }
                    return true;
                }
                if (corrupt(e.getValue(), counter, junk, delete)) {
                    return true;
                }
            }
        } else if (n instanceof ArrayNode a) {
            for (int i = 0; i < a.size(); i++) {
                if (counter[0]-- == 0) {
                    if (delete) {
                        a.remove(i);
                    } else {
                        a.set(i, junk.deepCopy());
                    }
                    return true;
                }
                if (corrupt(a.get(i), counter, junk, delete)) {
                    return true;
                }
            }
        }
        return false;
    }
}
