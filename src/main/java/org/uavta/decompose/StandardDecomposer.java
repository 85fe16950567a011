package org.uavta.decompose;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.uavta.model.DecompositionContext;
import org.uavta.model.Mission;
import org.uavta.model.MissionDecomposer;
import org.uavta.model.Task;

/**
 * The decomposer of the operation model: dispatches each mission to the decomposer of its
 * type. The five thesis mission types are registered by {@link #standard()}; a user may
 * register others with {@link #with(Decomposer)}.
 */
public final class StandardDecomposer implements MissionDecomposer {

    private final Map<Class<?>, Decomposer<?>> byType;

    private StandardDecomposer(Map<Class<?>, Decomposer<?>> byType) {
        this.byType = Map.copyOf(byType);
    }

    /** Mapping, search, tracking, patrol and measurement, as in thesis 7.1. */
    public static StandardDecomposer standard() {
        Map<Class<?>, Decomposer<?>> m = new LinkedHashMap<>();
        for (Decomposer<?> d : List.of(new MappingDecomposer(), new SearchDecomposer(), new TrackingDecomposer(),
                new PatrolDecomposer(), new MeasurementDecomposer())) {
            m.put(d.missionType(), d);
        }
        return new StandardDecomposer(m);
    }

    /** This registry with {@code d} added (replacing any decomposer of the same type). */
    public StandardDecomposer with(Decomposer<?> d) {
        Map<Class<?>, Decomposer<?>> m = new LinkedHashMap<>(byType);
        m.put(d.missionType(), d);
        return new StandardDecomposer(m);
    }

    @Override
    public List<Task> decompose(Mission mission, DecompositionContext context) {
        Decomposer<?> d = byType.get(mission.getClass());
        if (d == null) {
            throw new IllegalArgumentException("no decomposer for mission type " + mission.getClass().getSimpleName());
        }
        return run(d, mission, context);
    }

    private static <M extends Mission> List<Task> run(Decomposer<M> d, Mission mission, DecompositionContext context) {
        return d.decompose(d.missionType().cast(mission), context);
    }
}
