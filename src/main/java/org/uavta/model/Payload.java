package org.uavta.model;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * What a UAV carries (thesis 2.2): its sensors and its equipment, each piece of equipment a
 * named number (a flag is 1 when on board, 0 when not; {@code radioRangeM} a range in metres).
 *
 * @param sensors   the sensors
 * @param equipment named values
 */
public record Payload(List<PayloadSensor> sensors, Map<String, Double> equipment) {

    /** Nothing on board: such a vehicle meets only {@link Requirement#NONE}. */
    public static final Payload EMPTY = new Payload(List.of(), Map.of());

    public Payload {
        sensors = List.copyOf(sensors);
        Objects.requireNonNull(equipment, "equipment");
        equipment = Collections.unmodifiableMap(new LinkedHashMap<>(equipment));
        for (Map.Entry<String, Double> e : equipment.entrySet()) {
            if (e.getValue() == null || !Double.isFinite(e.getValue())) {
                throw new IllegalArgumentException("equipment " + e.getKey() + " (" + e.getValue() + ") must be a finite number");
            }
        }
    }

    /** The thesis' payload: one visible-light camera. */
    public static Payload camera(Sensor optics) {
        return new Payload(List.of(PayloadSensor.camera("visible", optics)), Map.of());
    }

    /** The cameras on board. */
    public List<PayloadSensor> cameras() {
        List<PayloadSensor> out = new ArrayList<>();
        for (PayloadSensor s : sensors) {
            if (s.isCamera()) {
                out.add(s);
            }
        }
        return out;
    }

    /** E.g. {@code camera visible 640 px, gas; radioRangeM 2000}. */
    public String describe() {
        if (sensors.isEmpty() && equipment.isEmpty()) {
            return "nothing";
        }
        StringBuilder b = new StringBuilder();
        for (PayloadSensor s : sensors) {
            b.append(b.length() == 0 ? "" : ", ").append(s.describe());
        }
        if (!equipment.isEmpty()) {
            b.append(";");
            equipment.forEach((k, v) -> b.append(' ').append(k).append(' ').append(v == Math.rint(v) ? Long.toString(v.longValue()) : v));
        }
        return b.toString();
    }
}
