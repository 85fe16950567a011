package org.uavta.testkit;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.SplittableRandom;

import org.uavta.model.AbsoluteTime;
import org.uavta.model.Area;
import org.uavta.model.Constants;
import org.uavta.model.MappingMission;
import org.uavta.model.MeasurementMission;
import org.uavta.model.Mission;
import org.uavta.model.PatrolMission;
import org.uavta.model.Point;
import org.uavta.model.SearchMission;
import org.uavta.model.TrackingMission;
import org.uavta.scenario.FleetEntry;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioEvent;
import org.uavta.scenario.UavType;
import org.uavta.scenario.UavTypeCatalog;
import org.uavta.scenario.WorldBounds;

/**
 * Random operations, drawn from a seed: 2 to 20 UAVs of the bundled types and 1 to 10 missions of
 * every kind added at random times (a quarter of them ended later), in the thesis' world, for 4
 * to 7 minutes. The property tests fly them; {@code uavta bench replan --random} measures the
 * replanning's churn on them. The same seed gives the same operation.
 */
public final class RandomOperations {

    /** The world they lie in (the thesis'). */
    public static final WorldBounds WORLD = WorldBounds.THESIS;

    private static final String[] TYPES = {"slow", "normal", "fast"};

    private RandomOperations() {
    }

    /** The operation {@code rnd} draws, named {@code name}. */
    public static Scenario operation(SplittableRandom rnd, String name) {
        UavTypeCatalog types = UavTypeCatalog.bundled();
        List<FleetEntry> fleet = new ArrayList<>();
        int uavs = 2 + rnd.nextInt(19);
        for (int i = 0; i < uavs; i++) {
            UavType t = types.type(TYPES[rnd.nextInt(TYPES.length)]).orElseThrow();
            fleet.add(new FleetEntry(t.name(), t.vehicle("U" + (i + 1), point(rnd, 0), t.endurance())));
        }
        List<ScenarioEvent> events = new ArrayList<>();
        int missions = 1 + rnd.nextInt(10);
        long spawn = 5_000;
        long end = 240_000 + rnd.nextInt(180_000);
        for (int i = 0; i < missions; i++) {
            long at = 6_000 + rnd.nextLong(Math.max(1, end / 2));
            Mission m = mission(rnd, i, at);
            events.add(new ScenarioEvent.AddMission(AbsoluteTime.ofMillis(at), m, m.defaultPriority()));
            if (rnd.nextInt(4) == 0) {
                long endAt = at + 1_000 + rnd.nextLong(Math.max(1, end - at - 1_000));
                events.add(new ScenarioEvent.EndMission(AbsoluteTime.ofMillis(endAt), m.id()));
            }
        }
        events.sort(java.util.Comparator.comparing(ScenarioEvent::at));
        return new Scenario(name, "random operation", WORLD, Constants.DEFAULT, AbsoluteTime.ofMillis(spawn), fleet, events,
                Optional.of(AbsoluteTime.ofMillis(end)));
    }

    private static Mission mission(SplittableRandom rnd, int i, long at) {
        return switch (rnd.nextInt(5)) {
            case 0 -> new MappingMission("M" + i, box(rnd, 150, 500), 0.1 + rnd.nextDouble() * 0.3);
            case 1 -> new SearchMission("S" + i, box(rnd, 150, 400), 0.1 + rnd.nextDouble() * 0.3,
                    AbsoluteTime.ofMillis(at + 20_000 + rnd.nextInt(40_000)));
            case 2 -> new MeasurementMission("ME" + i, box(rnd, 100, 400), 60 + rnd.nextDouble() * 100, 50, 2 + rnd.nextInt(8));
            case 3 -> {
                List<Point> route = new ArrayList<>();
                int n = 2 + rnd.nextInt(3);
                for (int k = 0; k < n; k++) {
                    route.add(point(rnd, 100));
                }
                yield new PatrolMission("P" + i, route, 100, 40 + rnd.nextInt(100));
            }
            default -> {
                double lo = 5 + rnd.nextDouble() * 20;
                yield new TrackingMission("T" + i, point(rnd, 100), lo, lo + rnd.nextDouble() * 10,
                        rnd.nextBoolean() ? Optional.of(AbsoluteTime.ofMillis(at + 30_000 + rnd.nextInt(90_000))) : Optional.empty());
            }
        };
    }

    /** A rectangle of sides in [min, max] m, inside the world. */
    public static Area box(SplittableRandom rnd, double min, double max) {
        double w = min + rnd.nextDouble() * (max - min);
        double h = min + rnd.nextDouble() * (max - min);
        Point c = point(rnd, Math.max(w, h) / 2 + 10);
        return Area.rectangle(c.x() - w / 2, c.y() - h / 2, c.x() + w / 2, c.y() + h / 2);
    }

    /** A point of the world, {@code margin} m from its edges. */
    public static Point point(SplittableRandom rnd, double margin) {
        return Point.of(WORLD.xMin() + margin + rnd.nextDouble() * (WORLD.xMax() - WORLD.xMin() - 2 * margin),
                WORLD.yMin() + margin + rnd.nextDouble() * (WORLD.yMax() - WORLD.yMin() - 2 * margin));
    }
}
