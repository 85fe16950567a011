package org.uavta.record;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.function.LongSupplier;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.JsonSerializer;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializerProvider;
import com.fasterxml.jackson.databind.module.SimpleModule;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.Point;
import org.uavta.planning.Plan;
import org.uavta.planning.PlanJson;
import org.uavta.json.StrictJson;

/**
 * The operation journal: an append-only file of JSON lines, one per thing that happened, in
 * order, each with its absolute time {@code at} (ms) and its {@code type}: first {@code Operation}
 * with the scenario that was flown (self-contained JSON: what a restart needs, with no other
 * file), then every {@link RunEvent} (registrations, faults, task starts, plans applied...) under
 * its own name, {@code Command} for an operator's command that is not in the scenario (one from
 * the console: a scenario event, in the scenario's format), {@code TaskEnded} for how each task
 * ended, {@code Plan} with the plan applied, {@code Position} for where each vehicle is and the
 * endurance it has left (once a second), {@code Resumed} where a resumed run goes on.
 *
 * <p>Each entry is written and flushed as one line; the file is forced to the disk (fsync) at
 * most every {@code fsyncMillis} of wall time (0: after every entry). A crash loses at most the
 * entries since the last force, and may cut the last line, which {@link #read} skips.
 *
 * <p>Thread-safe.
 */
public final class Journal implements AutoCloseable {

    private static final ObjectMapper JSON = new ObjectMapper()
            .registerModule(new SimpleModule().addSerializer(AbsoluteTime.class, new JsonSerializer<>() {
                @Override
                public void serialize(AbsoluteTime t, JsonGenerator g, SerializerProvider p) throws IOException {
                    g.writeNumber(t.millis());
                }
            }));

    /** Default fsync period, ms: a crash loses at most the last second. */
    public static final long FSYNC_MILLIS = 1000;

    private final Path file;
    private final boolean wasEmpty;
    private final FileChannel channel;
    private final long fsyncNanos;
    private final LongSupplier wallNanos;
    private long lastForce;

    private Journal(Path file, boolean wasEmpty, FileChannel channel, long fsyncMillis, LongSupplier wallNanos) {
        this.file = file;
        this.wasEmpty = wasEmpty;
        this.channel = channel;
        this.fsyncNanos = fsyncMillis * 1_000_000L;
        this.wallNanos = wallNanos;
        this.lastForce = wallNanos.getAsLong();
    }

    /**
     * Opens a journal for appending (created if missing).
     *
     * @param fsyncMillis force to the disk at most this often, ms (0: after every entry)
     * @param wallNanos   the wall clock the period is measured on
     * @throws IOException if the file cannot be opened
     */
    public static Journal open(Path file, long fsyncMillis, LongSupplier wallNanos) throws IOException {
        if (fsyncMillis < 0) {
            throw new IllegalArgumentException("fsyncMillis (" + fsyncMillis + ") must be >= 0");
        }
        Path parent = file.toAbsolutePath().getParent();
        if (parent != null) {
            Files.createDirectories(parent);
        }
        FileChannel ch = FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.WRITE, StandardOpenOption.APPEND);
        // one writer at a time: a second run appending to the same journal would interleave two operations
        java.nio.channels.FileLock lock;
        try {
            lock = ch.tryLock();
        } catch (java.nio.channels.OverlappingFileLockException e) {
            lock = null;
        }
        if (lock == null) {
            ch.close();
            throw new InUseException(file);
        }
        // a line cut by a crash is ended, so that what follows starts a line of its own
        long size = ch.size();
        if (size > 0) {
            try (FileChannel r = FileChannel.open(file, StandardOpenOption.READ)) {
                ByteBuffer last = ByteBuffer.allocate(1);
                r.read(last, size - 1);
                if (last.get(0) != '\n') {
                    ch.write(ByteBuffer.wrap(new byte[]{'\n'}));
                }
            }
        }
        return new Journal(file, size == 0, ch, fsyncMillis, Objects.requireNonNull(wallNanos, "wallNanos"));
    }

    /** Thrown by {@link #open} when another run holds the journal (it is locked while a run writes it). */
    public static final class InUseException extends IOException {
        InUseException(Path file) {
            super(file + ": another run is writing this journal (it is locked); wait for it to end, or stop it first");
        }
    }

    /** The largest journal {@link #read} reads, bytes (1 GiB: a 900 s operation of 16 UAVs journals a few MB). */
    public static final long MAX_BYTES = 1L << 30;

    /** The longest line {@link #read} reads, bytes (the longest entries, whole plans of large operations, take a few MB). */
    public static final int MAX_LINE = 64 << 20;

    /** The file. */
    public Path file() {
        return file;
    }

    /** Whether the file was empty (or new) when opened: a journal of no run yet. */
    public boolean wasEmpty() {
        return wasEmpty;
    }

    /** Whether this journal writes to the file {@code other} names. */
    public boolean writesTo(Path other) {
        try {
            return Files.exists(other) && Files.isSameFile(file, other);
        } catch (IOException e) {
            return file.toAbsolutePath().normalize().equals(other.toAbsolutePath().normalize());
        }
    }

    /** Appends the operation flown: its scenario, as self-contained JSON. */
    public void operation(AbsoluteTime at, JsonNode scenario) {
        ObjectNode n = entry("Operation", at);
        n.set("scenario", scenario);
        write(n);
    }

    /**
     * Appends an operator's command given while the operation flies (not in its scenario):
     * {@code event} is a scenario event ({@code add}, {@code end}, {@code addZone},
     * {@code removeZone}, {@code lose}, {@code land}) with its {@code at}.
     */
    public void command(ObjectNode event) {
        if (!event.path("at").isIntegralNumber()) {
            throw new IllegalArgumentException("a command needs its time \"at\" (ms): " + event);
        }
        ObjectNode n = entry("Command", AbsoluteTime.ofMillis(event.path("at").asLong()));
        n.set("event", event);
        write(n);
    }

    /** Appends entries read from another journal as they were (a resumed run written to a new file). */
    public void copy(List<JsonNode> entries) {
        entries.forEach(e -> write((ObjectNode) e));
    }

    /** Appends an event under its record name. */
    public void event(RunEvent e) {
        write(RunEventJson.toTree(e));
    }

    /** Appends how a task ended. */
    public void taskEnded(String taskId, String vehicleId, TaskOutcome outcome, AbsoluteTime at, String why) {
        ObjectNode n = entry("TaskEnded", at);
        n.put("taskId", taskId);
        if (vehicleId != null) {
            n.put("vehicleId", vehicleId);
        }
        n.put("outcome", outcome.name());
        n.put("why", why);
        write(n);
    }

    /**
     * Appends what a replanning was (all but its problem; its plan, when applied, is the
     * {@code Plan} entry of its generation). A replanning recorded twice (found, then applied)
     * has two entries: the last counts.
     */
    public void replanning(RunRecord.ReplanningDigest r) {
        ObjectNode n = entry("Replanning", r.requestedAt());
        n.put("generation", r.generation());
        n.put("offset", r.offset().millis());
        n.put("reason", r.reason());
        n.put("backend", r.backend());
        r.chosen().ifPresent(v -> n.put("chosen", v.name()));
        putFinite(n, "costInterrupting", r.costInterrupting());
        putFinite(n, "costNonInterrupting", r.costNonInterrupting());
        n.put("planningMs", r.planningTime().toMillis());
        n.put("applied", r.applied());
        n.put("superseded", r.superseded());
        n.put("unassigned", r.unassigned());
        write(n);
    }

    private static void putFinite(ObjectNode n, String name, double v) {
        if (Double.isFinite(v)) {
            n.put(name, v);
        }
    }

    /**
     * The replanning a {@code Replanning} entry records, with {@code plan} if it was applied.
     *
     * @throws IllegalArgumentException naming the entry's field that is missing or of the wrong kind
     */
    public static RunRecord.ReplanningDigest replanning(JsonNode n, java.util.Optional<Plan> plan) {
        String where = "the Replanning entry at " + n.path("at").asText() + " ms";
        for (String f : List.of("generation", "offset", "planningMs")) {
            if (!n.path(f).isIntegralNumber()) {
                throw new IllegalArgumentException(where + ": \"" + f + "\" is " + n.path(f) + ", not a whole number");
            }
        }
        java.util.Optional<org.uavta.planning.Variant> chosen = java.util.Optional.empty();
        if (n.has("chosen")) {
            try {
                chosen = java.util.Optional.of(org.uavta.planning.Variant.valueOf(n.path("chosen").asText()));
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException(where + ": \"chosen\" is " + n.path("chosen") + ", not INTERRUPTING or NON_INTERRUPTING");
            }
        }
        return new RunRecord.ReplanningDigest(n.path("generation").asLong(), AbsoluteTime.ofMillis(n.path("at").asLong()),
                AbsoluteTime.ofMillis(n.path("offset").asLong()), n.path("reason").asText(), n.path("backend").asText(), chosen,
                n.path("costInterrupting").asDouble(Double.NaN), n.path("costNonInterrupting").asDouble(Double.NaN),
                java.time.Duration.ofMillis(n.path("planningMs").asLong()), plan, n.path("applied").asBoolean(),
                n.path("superseded").asBoolean(), n.path("unassigned").asInt());
    }

    /** Appends an applied plan. */
    public void plan(AbsoluteTime at, long generation, Plan plan) {
        ObjectNode n = entry("Plan", at);
        n.put("generation", generation);
        n.set("plan", PlanJson.toTree(plan));
        write(n);
    }

    /** Appends where the vehicles are, and the endurance each has left (s; NaN: not known, left out). */
    public void positions(AbsoluteTime at, Map<String, Point> where, Map<String, Double> enduranceLeft) {
        positions(at, where, enduranceLeft, Map.of());
    }

    /**
     * Appends where each vehicle is: {@code [x, y]}, with the endurance it has left
     * {@code [x, y, left]}, and with its heading (radians counter-clockwise from east) too
     * {@code [x, y, left, heading]}: a restart puts a fixed-wing back on its course, not facing east.
     */
    public void positions(AbsoluteTime at, Map<String, Point> where, Map<String, Double> enduranceLeft, Map<String, Double> headings) {
        ObjectNode n = entry("Position", at);
        ObjectNode ps = n.putObject("vehicles");
        where.forEach((v, p) -> {
            var a = ps.putArray(v).add(p.x()).add(p.y());
            double left = enduranceLeft.getOrDefault(v, Double.NaN);
            if (Double.isFinite(left)) {
                a.add(Math.round(left * 10) / 10.0);
                double h = headings.getOrDefault(v, Double.NaN);
                if (Double.isFinite(h)) {
                    a.add(Math.round(h * 1e4) / 1e4);
                }
            }
        });
        write(n);
    }

    /** Appends the mark of a resumed run going on from {@code at}. */
    public void resumed(AbsoluteTime at, String from) {
        ObjectNode n = entry("Resumed", at);
        n.put("journal", from);
        write(n);
    }

    private static ObjectNode entry(String type, AbsoluteTime at) {
        ObjectNode n = JSON.createObjectNode();
        n.put("type", type);
        n.put("at", at.millis());
        return n;
    }

    private synchronized void write(ObjectNode n) {
        try {
            byte[] line = (JSON.writeValueAsString(n) + "\n").getBytes(StandardCharsets.UTF_8);
            ByteBuffer b = ByteBuffer.wrap(line);
            while (b.hasRemaining()) {
                channel.write(b);
            }
            long now = wallNanos.getAsLong();
            if (now - lastForce >= fsyncNanos) {
                channel.force(false);
                lastForce = now;
            }
        } catch (IOException e) {
            throw new UncheckedIOException(file + ": cannot append to the journal: " + e.getMessage(), e);
        }
    }

    @Override
    public synchronized void close() throws IOException {
        if (channel.isOpen()) {
            channel.force(false);
            channel.close();
        }
    }

    /**
     * A journal as read back.
     *
     * @param file      the file read
     * @param entries   the whole entries, in order
     * @param cutLine   the number (1-based) of a last line cut by a crash and skipped, 0 if none
     */
    public record Read(Path file, List<JsonNode> entries, int cutLine) {

        /**
         * The latest time an entry records, ms (0 for an empty journal): not always the last
         * line's, since a {@code Replanning} entry is written when its plan comes but carries the
         * time it was asked for.
         */
        public long lastMillis() {
            return entries.stream().mapToLong(e -> e.path("at").asLong()).max().orElse(0);
        }

        /** The scenario of the {@code Operation} entry, if the journal has one. */
        public java.util.Optional<JsonNode> operation() {
            return entries.stream().filter(e -> e.path("type").asText().equals("Operation")).findFirst().map(e -> e.get("scenario"));
        }

        /** The entries of a type, in order. */
        public List<JsonNode> ofType(String type) {
            return entries.stream().filter(e -> e.path("type").asText().equals(type)).toList();
        }
    }

    /**
     * Reads a journal up to its last whole entry: a last line that does not parse (cut by a
     * crash mid-write) is skipped and said in {@link Read#cutLine()}.
     *
     * @throws IOException            if the file cannot be read
     * @throws IllegalArgumentException naming the file and line, for a line before the last that
     *                                is no JSON object with {@code type} and {@code at}, is no
     *                                UTF-8 or is longer than {@link #MAX_LINE}; or naming the file when
     *                                it is no regular file or larger than {@link #MAX_BYTES}
     */
    public static Read read(Path file) throws IOException {
        List<String> lines = lines(file);
        List<JsonNode> out = new ArrayList<>();
        int cut = 0;
        for (int i = 0; i < lines.size(); i++) {
            String l = lines.get(i);
            if (l != null && l.isBlank()) {
                continue;
            }
            JsonNode n;
            String why = null;
            try {
                if (l == null) {
                    throw new IllegalArgumentException("not UTF-8 text");
                }
                n = StrictJson.READER.readTree(l);
                if (!n.isObject() || !n.path("type").isTextual() || !n.path("at").isIntegralNumber()) {
                    why = "expected an object with \"type\" and \"at\" (ms)";
                    n = null;
                }
            } catch (JsonProcessingException e) {
                n = null;
                why = e.getOriginalMessage();
            } catch (IllegalArgumentException e) {
                n = null;
                why = e.getMessage();
            }
            if (n == null) {
                boolean last = lines.subList(i + 1, lines.size()).stream().allMatch(x -> x != null && x.isBlank());
                // a line a crash cut short is the last one, or the last before a resumed run's entries
                boolean beforeResume = i + 1 < lines.size() && lines.get(i + 1) != null && lines.get(i + 1).contains("\"type\":\"Resumed\"");
                if (last || beforeResume) {
                    cut = i + 1;
                    continue;
                }
                throw new IllegalArgumentException(file + ":" + (i + 1) + ": not a journal entry: " + why);
            }
            out.add(n);
        }
        return new Read(file, List.copyOf(out), cut);
    }

    /** The lines of a journal file, refused by name when it is too large, no regular file or no UTF-8. */
    private static List<String> lines(Path file) throws IOException {
        if (!Files.isRegularFile(file)) {
            throw new IllegalArgumentException(file + ": not a regular file" + (Files.isDirectory(file) ? " (a folder)" : "")
                    + ": a journal is a file of JSON lines");
        }
        long size = Files.size(file);
        if (size > MAX_BYTES) {
            throw new IllegalArgumentException(String.format(java.util.Locale.ROOT, "%s: %,d bytes, more than the %,d a journal may have"
                    + " (Journal.MAX_BYTES)", file, size, MAX_BYTES));
        }
        java.nio.charset.CharsetDecoder utf8 = StandardCharsets.UTF_8.newDecoder()
                .onMalformedInput(java.nio.charset.CodingErrorAction.REPORT).onUnmappableCharacter(java.nio.charset.CodingErrorAction.REPORT);
        List<String> out = new ArrayList<>();
        try (java.io.InputStream in = new java.io.BufferedInputStream(Files.newInputStream(file))) {
            java.io.ByteArrayOutputStream line = new java.io.ByteArrayOutputStream();
            int b;
            do {
                b = in.read();
                if (b >= 0 && b != '\n') {
                    if (line.size() >= MAX_LINE) {
                        throw new IllegalArgumentException(file + ":" + (out.size() + 1) + ": not a journal entry: longer than "
                                + MAX_LINE + " bytes (Journal.MAX_LINE)");
                    }
                    line.write(b);
                } else if (b >= 0 || line.size() > 0) {
                    String text;
                    try {
                        text = utf8.decode(ByteBuffer.wrap(line.toByteArray())).toString();
                        text = text.endsWith("\r") ? text.substring(0, text.length() - 1) : text;
                    } catch (java.nio.charset.CharacterCodingException e) {
                        text = null;   // no UTF-8: no entry (a crash may cut a last line inside a character)
                    }
                    out.add(text);
                    line.reset();
                }
            } while (b >= 0);
        }
        return out;
    }
}
