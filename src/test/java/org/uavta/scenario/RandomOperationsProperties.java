package org.uavta.scenario;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.SplittableRandom;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.LongRange;
import net.jqwik.api.statistics.Statistics;
import org.uavta.record.RunEvent;
import org.uavta.record.TaskOutcome;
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
import org.uavta.testkit.RandomOperations;
import org.uavta.testkit.RunAssert;
import org.uavta.testkit.RunResult;
import org.uavta.testkit.ScenarioRuns;
import org.uavta.operation.ScenarioPlayer;
import org.uavta.json.LoadResult;

/**
 * Random operations flown in virtual time: fleets of 2-20 UAVs of the bundled types, 1-10
 * missions of every kind added at random times, some of them ended, a random t_rep. After
 * every replanning and at the end: every plan is valid, no task that had ended is in a later
 * problem, every task ends exactly once with its reason, and the record, the events, the
 * model and the summary agree ({@link RunAssert#booksAreStraight()}).
 */
class RandomOperationsProperties {

    private static final WorldBounds WORLD = RandomOperations.WORLD;

    @Property(tries = 20, seed = "20261215")
    void theBooksOfARandomOperationAgree(@ForAll @LongRange(min = 1, max = 1_000_000) long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        Scenario s = operation(rnd, "random-" + seed);
        double tRep = 3 + rnd.nextDouble() * 17;
        RunResult r = ScenarioRuns.of(s).seed(seed).iterations(150).tRep(tRep).run();
        RunAssert.assertThat(r).everyPlanIsValid().booksAreStraight().neverInNoFlyZone();
        for (TaskOutcome o : TaskOutcome.values()) {
            Statistics.label(o.name()).collect(r.summary().tasks().stream().anyMatch(t -> t.outcome() == o));
        }
        Statistics.label("abandoned").collect(r.record().events().stream().anyMatch(e -> e instanceof RunEvent.TaskAbandoned));
        // the runs must reach every way a task can end, or the property checks less than it says
        for (TaskOutcome o : List.of(TaskOutcome.DONE, TaskOutcome.MISSED, TaskOutcome.DROPPED, TaskOutcome.LEFT_OUT)) {
            Statistics.label(o.name()).coverage(c -> c.check(true).percentage(p -> p > 0));
        }
    }

    /**
     * The same with faults at random times: vehicles lost (some rejoining later), sent home to
     * land, links down for 2-30 s, and some with an endurance short enough to run out. Besides
     * the books: no applied plan gives a task to a vehicle out of the operation, and no vehicle
     * flies below its reserve unless it was sent home.
     */
    @Property(tries = 15, seed = "20261217")
    void faultsKeepTheBooksStraight(@ForAll @LongRange(min = 1, max = 1_000_000) long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        Scenario s = withFaults(rnd, operation(rnd, "faults-" + seed));
        RunResult r = ScenarioRuns.of(s).seed(seed).iterations(150).tRep(3 + rnd.nextDouble() * 17).run();
        RunAssert.assertThat(r).everyPlanIsValid().booksAreStraight().neverInNoFlyZone().nothingPlannedForVehiclesOut()
                .neverBelowReserve();
        Statistics.label("wind").collect(!s.winds().isEmpty());
        Statistics.label("lost").collect(r.record().events().stream().anyMatch(e -> e instanceof RunEvent.VehicleLost));
        Statistics.label("sent home").collect(r.record().events().stream().anyMatch(e -> e instanceof RunEvent.VehicleSentHome));
        Statistics.label("lost").coverage(c -> c.check(true).percentage(p -> p > 0));
        Statistics.label("sent home").coverage(c -> c.check(true).percentage(p -> p > 0));
    }

    /**
     * A random operation with faults stopped at a random moment (as by a crash: nothing more is
     * written) and resumed from its journal: the resumed run's plans are valid, its books
     * straight (what was done before counted once), no task done before is done again.
     */
    @Property(tries = 8, seed = "20261218")
    void aRestartAnywhereKeepsTheBooks(@ForAll @LongRange(min = 1, max = 1_000_000) long seed) throws Exception {
        SplittableRandom rnd = new SplittableRandom(seed);
        Scenario s = withFaults(rnd, operation(rnd, "restart-" + seed));
        long stop = 6_000 + rnd.nextLong(s.endAt().orElseThrow().millis() - 6_000);
        java.nio.file.Path j = java.nio.file.Files.createTempFile("journal-" + seed, ".jsonl");
        try {
            ScenarioPlayer.Options o = new ScenarioPlayer.Options(new org.uavta.planning.lns.NativeBackend(),
                    org.uavta.control.ControllerConfig.thesis(org.uavta.planning.SolveLimits.iterations(150, seed)),
                    org.uavta.sim.FlightSimulator.Config.DEFAULT, Optional.of(AbsoluteTime.ofMillis(stop)), false, 1000,
                    ScenarioPlayer.Progress.NONE);
            try (org.uavta.record.Journal w = org.uavta.record.Journal.open(j, 1000, System::nanoTime)) {
                ScenarioPlayer.play(s, o, w);
            }
            org.uavta.record.Journal.Read before = org.uavta.record.Journal.read(j);
            java.util.Set<String> done = new java.util.HashSet<>();
            before.ofType("TaskEnded").stream().filter(e -> e.path("outcome").asText().startsWith("DONE"))
                    .forEach(e -> done.add(e.path("taskId").asText()));
            ScenarioPlayer.Options rest = new ScenarioPlayer.Options(o.backend(), o.controller(), o.simulator(), Optional.empty(), false,
                    1000, ScenarioPlayer.Progress.NONE);
            org.uavta.record.RunRecord resumed = ScenarioPlayer.resume(s, rest, before, null);
            RunAssert.assertThat(new RunResult(s, resumed)).booksAreStraight().neverInNoFlyZone().nothingPlannedForVehiclesOut();
            if (!resumed.replannings().isEmpty()) {
                RunAssert.assertThat(new RunResult(s, resumed)).everyPlanIsValid();
            }
            org.assertj.core.api.Assertions.assertThat(resumed.events().stream().filter(e -> e instanceof RunEvent.TaskCompleted c
                    && done.contains(c.taskId()) && c.at().millis() > before.lastMillis())).as("done twice").isEmpty();
        } finally {
            java.nio.file.Files.deleteIfExists(j);
        }
    }

    /**
     * Everything together, under the command line's defaults (turn-aware travel): a fleet of
     * quads and fixed-wings with payloads, missions of every kind that require sensors or
     * equipment, zones from the start and zones added during the run (some ending), losses,
     * rejoins, links down, landings, short endurance, wind (steady, changing, gusty), and a crash at
     * a random moment resumed from the journal. Over the whole operation: every plan after the restart valid, the books
     * straight (every task ends once, across the restart), no flown position inside an active
     * zone, nothing planned for a vehicle out, none below its reserve unless heading home, no task
     * flown by two vehicles at once.
     */
    @Property(tries = 200, seed = "20261219")
    void everythingTogetherSurvivesARestart(@ForAll @LongRange(min = 1, max = 1_000_000) long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        Scenario s = withWind(rnd, withZones(rnd, withFaults(rnd, withPayloads(rnd, operation(rnd, "together-" + seed)))));
        long end = s.endAt().orElseThrow().millis();
        java.time.Duration crash = java.time.Duration.ofMillis(6_000 + rnd.nextLong(end - 6_000));
        RunResult r = ScenarioRuns.of(s).seed(seed).iterations(150).tRep(3 + rnd.nextDouble() * 17).runWithRestartAt(crash);
        RunAssert a = RunAssert.assertThat(r).booksAreStraight().neverInNoFlyZone().nothingPlannedForVehiclesOut().neverBelowReserve()
                .noTaskFlownByTwoVehicles();
        if (!r.record().replannings().isEmpty()) {
            a.everyPlanIsValid();
        }
        Statistics.label("zone added").collect(r.record().events().stream().anyMatch(e -> e instanceof RunEvent.ZoneAdded z
                && z.at().millis() > 0));
        Statistics.label("wind").collect(!s.winds().isEmpty());
        Statistics.label("lost").collect(r.record().events().stream().anyMatch(e -> e instanceof RunEvent.VehicleLost));
        Statistics.label("replanned before the crash").collect(!r.record().earlier().isEmpty());
        Statistics.label("replanned before the crash").coverage(c -> c.check(true).percentage(p -> p > 0));
    }

    /** The fleet of the payload scenario's types (quads and a fixed-wing, cameras of two spectra, gas, radios), missions requiring them. */
    static Scenario withPayloads(SplittableRandom rnd, Scenario base) {
        UavTypeCatalog types = ((LoadResult.Loaded<UavTypeCatalog>) UavTypeCatalog.load(org.uavta.TestScenarios.path("payload")
                .resolveSibling("payload-types.json"))).value();
        List<String> names = List.of("quad-rgb", "quad-ir", "quad-gas", "wing-wide");
        List<FleetEntry> fleet = new ArrayList<>();
        for (FleetEntry f : base.fleet()) {
            UavType t = types.type(names.get(rnd.nextInt(names.size()))).orElseThrow();
            fleet.add(new FleetEntry(t.name(), t.vehicle(f.id(), f.vehicle().position(), t.endurance())));
        }
        List<ScenarioEvent> events = new ArrayList<>();
        for (ScenarioEvent e : base.events()) {
            if (e instanceof ScenarioEvent.AddMission a && rnd.nextInt(3) == 0) {
                Mission m = requiring(a.mission(), rnd);
                events.add(new ScenarioEvent.AddMission(a.at(), m, m.defaultPriority()));
            } else {
                events.add(e);
            }
        }
        return new Scenario(base.name(), base.description() + ", payloads", WORLD, Constants.DEFAULT, base.spawnAt(), fleet, events,
                base.endAt());
    }

    private static Mission requiring(Mission m, SplittableRandom rnd) {
        org.uavta.model.Requirement ir = new org.uavta.model.Requirement(Optional.of("camera"), Optional.of("ir"),
                java.util.OptionalDouble.empty(), java.util.Map.of());
        org.uavta.model.Requirement gas = new org.uavta.model.Requirement(Optional.of("gas"), Optional.empty(),
                java.util.OptionalDouble.empty(), java.util.Map.of());
        org.uavta.model.Requirement radio = new org.uavta.model.Requirement(Optional.empty(), Optional.empty(),
                java.util.OptionalDouble.empty(), java.util.Map.of("radioRangeM", 2000.0));
        org.uavta.model.Requirement r = List.of(ir, gas, radio).get(rnd.nextInt(3));
        if (m instanceof MappingMission x) {
            return new MappingMission(x.id(), x.area(), x.rez(), r == gas ? ir : r);
        } else if (m instanceof SearchMission x) {
            return new SearchMission(x.id(), x.area(), x.rez(), x.start(), r == gas ? ir : r);
        } else if (m instanceof MeasurementMission x) {
            return new MeasurementMission(x.id(), x.area(), x.spacing(), x.height(), x.duration(), r);
        } else if (m instanceof PatrolMission x) {
            return new PatrolMission(x.id(), x.route(), x.height(), x.period(), r);
        } else if (m instanceof TrackingMission x) {
            return new TrackingMission(x.id(), x.target(), x.vMin(), x.vMax(), x.deadline(), r);
        }
        return m;
    }

    /**
     * One to three small zones from the start, away from where the fleet starts and rejoins, and zero to two
     * announced during the run (active a minute after they become known), some of them ending.
     */
    static Scenario withZones(SplittableRandom rnd, Scenario base) {
        List<ScenarioEvent> events = new ArrayList<>();
        long end = base.endAt().orElseThrow().millis();
        int n = 0;
        for (int k = 1 + rnd.nextInt(3) + rnd.nextInt(3); k > 0; k--) {
            boolean later = n > 0 && rnd.nextBoolean();
            Point c = point(rnd, 150);
            // away from where the fleet starts and rejoins
            if (base.fleet().stream().anyMatch(f -> f.vehicle().position().distanceTo(c) < 250) || base.events().stream()
                    .anyMatch(e -> e instanceof ScenarioEvent.Rejoin r && r.vehicle().position().distanceTo(c) < 250)) {
                continue;
            }
            double h = 20 + rnd.nextDouble() * 50;
            List<Point> ring = List.of(Point.of(c.x() - h, c.y() - h), Point.of(c.x() + h, c.y() - h), Point.of(c.x() + h, c.y() + h),
                    Point.of(c.x() - h, c.y() + h));
            long known = later ? 10_000 + rnd.nextLong(end / 2) : 0;
            long from = later ? known + 60_000 : 0;
            Optional<AbsoluteTime> until = rnd.nextInt(3) == 0 ? Optional.of(AbsoluteTime.ofMillis(from + 30_000 + rnd.nextLong(120_000)))
                    : Optional.empty();
            events.add(new ScenarioEvent.AddZone(AbsoluteTime.ofMillis(known), new org.uavta.model.NoFlyZone("Z" + n++, ring,
                    AbsoluteTime.ofMillis(from), until)));
        }
        events.addAll(base.events());
        events.sort(java.util.Comparator.comparing(ScenarioEvent::at));
        return new Scenario(base.name(), base.description() + ", zones", WORLD, Constants.DEFAULT, base.spawnAt(), base.fleet(), events,
                base.endAt());
    }

    /**
     * In three operations of four, a wind of up to 40 % of the slowest fixed-wing's v_opt from
     * anywhere (faster than some quads: they make no way against it), in half of those changing
     * once during the run, with gusts of up to 1 m/s.
     */
    static Scenario withWind(SplittableRandom rnd, Scenario base) {
        if (rnd.nextInt(4) == 0) {
            return base;
        }
        double slowest = base.slowestFixedWingSpeed().orElse(10);
        List<ScenarioEvent> events = new ArrayList<>();
        events.add(new ScenarioEvent.SetWind(AbsoluteTime.ZERO, new org.uavta.model.Wind(rnd.nextDouble() * 0.4 * slowest,
                rnd.nextDouble() * 360, rnd.nextDouble())));
        if (rnd.nextBoolean()) {
            events.add(new ScenarioEvent.SetWind(AbsoluteTime.ofMillis(10_000 + rnd.nextLong(base.endAt().orElseThrow().millis() / 2)),
                    new org.uavta.model.Wind(rnd.nextDouble() * 0.4 * slowest, rnd.nextDouble() * 360, rnd.nextDouble())));
        }
        events.addAll(base.events());
        events.sort(java.util.Comparator.comparing(ScenarioEvent::at));
        return new Scenario(base.name(), base.description() + ", wind", WORLD, Constants.DEFAULT, base.spawnAt(), base.fleet(), events,
                base.endAt());
    }

    /** The operation with faults at random times, and one vehicle in four short of endurance. */
    static Scenario withFaults(SplittableRandom rnd, Scenario base) {
        List<FleetEntry> fleet = new ArrayList<>();
        for (FleetEntry f : base.fleet()) {
            // one vehicle in four runs out of endurance during the run
            double endurance = rnd.nextInt(4) == 0 ? 60 + rnd.nextInt(240) : f.vehicle().tRem();
            fleet.add(new FleetEntry(f.type(), f.vehicle().withRemaining(endurance)));
        }
        List<ScenarioEvent> events = new ArrayList<>(base.events());
        long end = base.endAt().orElseThrow().millis();
        int faults = 1 + rnd.nextInt(4);
        java.util.Set<String> used = new java.util.HashSet<>();
        for (int k = 0; k < faults; k++) {
            FleetEntry f = fleet.get(rnd.nextInt(fleet.size()));
            if (!used.add(f.id())) {
                continue;
            }
            long at = 10_000 + rnd.nextLong(end / 2);
            switch (rnd.nextInt(3)) {
                case 0 -> {
                    events.add(new ScenarioEvent.Lose(AbsoluteTime.ofMillis(at), f.id()));
                    if (rnd.nextBoolean()) {
                        events.add(new ScenarioEvent.Rejoin(AbsoluteTime.ofMillis(at + 5_000 + rnd.nextLong(60_000)),
                                f.vehicle().at(point(rnd, 0))));
                    }
                }
                case 1 -> events.add(new ScenarioEvent.Land(AbsoluteTime.ofMillis(at), f.id()));
                default -> events.add(new ScenarioEvent.LinkLoss(AbsoluteTime.ofMillis(at), f.id(), 2 + rnd.nextInt(29)));
            }
        }
        events.sort(java.util.Comparator.comparing(ScenarioEvent::at));
        return new Scenario(base.name(), "random operation with faults", WORLD, Constants.DEFAULT, base.spawnAt(), fleet, events,
                base.endAt());
    }

    private static Scenario operation(SplittableRandom rnd, String name) {
        return RandomOperations.operation(rnd, name);
    }

    private static Point point(SplittableRandom rnd, double margin) {
        return RandomOperations.point(rnd, margin);
    }
}
