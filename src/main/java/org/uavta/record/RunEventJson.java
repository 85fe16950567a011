package org.uavta.record;

import java.io.IOException;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.databind.DeserializationContext;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonDeserializer;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.JsonSerializer;
import com.fasterxml.jackson.databind.SerializerProvider;
import com.fasterxml.jackson.databind.json.JsonMapper;
import com.fasterxml.jackson.databind.module.SimpleModule;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.uavta.model.AbsoluteTime;

/**
 * The one JSON form of a {@link RunEvent}, shared by the journal, the report's
 * {@code events.jsonl} and the console: an object whose {@code type} is the event's record name
 * (Jackson's {@code @JsonTypeInfo} on the sealed {@link RunEvent}, whose permitted records are its
 * subtypes), then its components under their names, times in milliseconds. {@link #fromTree}
 * reads it back, so a resumed run's report holds what happened before its restart.
 */
public final class RunEventJson {

    private static final Map<String, Class<? extends RunEvent>> TYPES = types();

    private static final JsonMapper JSON = JsonMapper.builder()
            .disable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
            .addModule(new SimpleModule()
                    .addSerializer(AbsoluteTime.class, new JsonSerializer<>() {
                        @Override
                        public void serialize(AbsoluteTime t, JsonGenerator g, SerializerProvider p) throws IOException {
                            g.writeNumber(t.millis());
                        }
                    })
                    .addDeserializer(AbsoluteTime.class, new JsonDeserializer<>() {
                        @Override
                        public AbsoluteTime deserialize(JsonParser p, DeserializationContext c) throws IOException {
                            return AbsoluteTime.ofMillis(p.getLongValue());
                        }
                    }))
            .registerSubtypes(RunEvent.class.getPermittedSubclasses())
            .build();

    private RunEventJson() {
    }

    @SuppressWarnings("unchecked")
    private static Map<String, Class<? extends RunEvent>> types() {
        Map<String, Class<? extends RunEvent>> m = new LinkedHashMap<>();
        for (Class<?> c : RunEvent.class.getPermittedSubclasses()) {
            m.put(c.getSimpleName(), (Class<? extends RunEvent>) c);
        }
        return Map.copyOf(m);
    }

    /** The event's {@code type}: its record name. */
    public static String type(RunEvent e) {
        return e.getClass().getSimpleName();
    }

    /** Whether {@code type} names an event (and not another journal entry). */
    public static boolean isEvent(String type) {
        return TYPES.containsKey(type);
    }

    /** The event as JSON: {@code type} first, then its components. */
    public static ObjectNode toTree(RunEvent e) {
        return JSON.valueToTree(e);
    }

    /**
     * The event a tree of {@link #toTree} holds; empty if its {@code type} names no event.
     *
     * @throws IllegalArgumentException naming the type and what does not fit, if its fields do not make that event
     */
    public static Optional<RunEvent> fromTree(JsonNode n) {
        Class<? extends RunEvent> c = TYPES.get(n.path("type").asText());
        if (c == null) {
            return Optional.empty();
        }
        try {
            return Optional.of(JSON.treeToValue(n, RunEvent.class));
        } catch (IOException | RuntimeException e) {
            String why = e instanceof com.fasterxml.jackson.core.JsonProcessingException j ? j.getOriginalMessage() : e.getMessage();
            throw new IllegalArgumentException("the " + c.getSimpleName() + " entry at " + n.path("at").asText() + " ms is not one: " + why);
        }
    }
}
