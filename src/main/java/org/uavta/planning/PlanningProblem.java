package org.uavta.planning;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;

import org.uavta.model.Timeline;

/**
 * A snapshot for one replanning: the vehicles and the open elementary tasks, all in
 * plan-relative seconds from the start of {@link #timeline()}, the objective and the travel
 * model. Every backend takes one and returns a {@link Plan} with the same meaning:
 * a vehicle starts at its start point when it is available, flies every move at v_opt along
 * the travel model, does each task once inside its window, and ends every action before its
 * endurance runs out; a track task is only for a capable vehicle and is its last.
 */
public final class PlanningProblem {

    /** How long the track task itself lasts in a plan, seconds (the vehicle then tracks for ever). */
    public static final double TRACK_DURATION = 1.0;

    private final String name;
    private final Timeline timeline;
    private final Variant variant;
    private final List<ProblemVehicle> vehicles;
    private final List<ProblemTask> tasks;
    private final Objective objective;
    private final TravelModel travel;
    private final org.uavta.model.Wind wind;
    private final Map<String, ProblemVehicle> vehicleById;
    private final Map<String, ProblemTask> taskById;
    private final Map<String, List<String>> initialRoutes;
    private final Stability stability;
    private final Map<String, String> keepWith;
    private final Map<String, Double> keepStart;
    private final Map<String, Double> moveWeights;
    private List<Unassigned> airspaceLeftOut;

    private PlanningProblem(Builder b) {
        this.name = b.name;
        this.timeline = b.timeline;
        this.variant = b.variant;
        this.vehicles = List.copyOf(b.vehicles);
        this.tasks = List.copyOf(b.tasks);
        this.objective = b.objective;
        this.travel = b.travel;
        this.wind = b.wind;
        Map<String, ProblemVehicle> vs = new LinkedHashMap<>();
        vehicles.forEach(v -> vs.put(v.id(), v));
        Map<String, ProblemTask> ts = new LinkedHashMap<>();
        tasks.forEach(t -> ts.put(t.id(), t));
        this.vehicleById = vs;
        this.taskById = ts;
        Map<String, List<String>> ir = new LinkedHashMap<>();
        b.initialRoutes.forEach((k, v) -> ir.put(k, List.copyOf(v)));
        this.initialRoutes = java.util.Collections.unmodifiableMap(ir);
        this.stability = b.stability;
        this.keepWith = Map.copyOf(b.keepWith);
        this.moveWeights = Map.copyOf(b.moveWeights);
        this.keepStart = Map.copyOf(b.keepStart);
    }

    /**
     * What the embedded planner does to keep the tasks of {@link #keepWith()} with those
     * vehicles and at the starts of {@link #keepStart()} ({@link Stability#NONE}: nothing, the
     * objective alone). Other backends plan by the objective alone.
     */
    public Stability stability() {
        return stability;
    }

    /** The vehicle the plan being flown gives each task that starts soon (see {@link #stability()}). */
    public Map<String, String> keepWith() {
        return keepWith;
    }

    /**
     * What the stability term charges for moving task {@code taskId} to another vehicle than
     * {@link #keepWith()} gives it: its mission's own weight where it has one, else
     * {@link Stability#moveWeight()}.
     */
    public double moveWeight(String taskId) {
        return moveWeights.getOrDefault(taskId, stability.moveWeight());
    }

    /** The tasks whose mission has its own move weight, and that weight (see {@link #moveWeight}). */
    public Map<String, Double> moveWeights() {
        return moveWeights;
    }

    /** When the plan being flown starts each task of {@link #keepWith()}, in seconds of this problem's plan time. */
    public Map<String, Double> keepStart() {
        return keepStart;
    }

    /**
     * A plan to start from (a warm start): per vehicle, the tasks in the order it is to do them,
     * usually those of the plan being flown; empty for none. A planner may ignore it, and must
     * drop what no longer fits.
     */
    public Map<String, List<String>> initialRoutes() {
        return initialRoutes;
    }

    /** The steady wind the plan is made for ({@link org.uavta.model.Wind#CALM}: still air). */
    public org.uavta.model.Wind wind() {
        return wind;
    }

    /**
     * Seconds {@code v} travels from {@code a} (heading {@code ha}, NaN: any) to {@code b}
     * ({@code hb}) under the travel model in this problem's wind ({@link InWind#moveTime}).
     */
    public double moveTime(ProblemVehicle v, org.uavta.model.Point a, double ha, org.uavta.model.Point b, double hb) {
        return InWind.moveTime(travel, wind, v, a, ha, b, hb);
    }

    /** Whether {@code v} may take {@code t} in this problem's wind: its payload, and a track's speed range over the ground. */
    public boolean capable(ProblemTask t, ProblemVehicle v) {
        return t.capable(v, wind);
    }

    /** Seconds {@code v} takes for task {@code t} flown forward or {@code reversed}, in this problem's wind. */
    public double taskTime(ProblemTask t, ProblemVehicle v, boolean reversed) {
        return InWind.taskTime(wind, t, v, reversed);
    }

    /** A builder for a problem on {@code timeline}. */
    public static Builder builder(String name, Timeline timeline) {
        return new Builder(name, timeline);
    }

    /** A name for messages and files, e.g. {@code mapping#1-interrupting}. */
    public String name() {
        return name;
    }

    /** Plan time 0 of this problem. */
    public Timeline timeline() {
        return timeline;
    }

    /** Which treatment of executing tasks made this problem. */
    public Variant variant() {
        return variant;
    }

    /** The vehicles, in a stable order. */
    public List<ProblemVehicle> vehicles() {
        return vehicles;
    }

    /** The tasks, in a stable order. */
    public List<ProblemTask> tasks() {
        return tasks;
    }

    /** The objective plans are compared by. */
    public Objective objective() {
        return objective;
    }

    /** The travel model every move distance comes from. */
    public TravelModel travel() {
        return travel;
    }

    /**
     * The tasks no plan may hold because of restricted airspace, with the reason: a task whose
     * place lies inside a zone (grown by the clearance) or whose own flight crosses one
     * ({@link Unassigned.Reason#IN_NO_FLY_ZONE}), or one no path outside the zones joins to any
     * vehicle's start ({@link Unassigned.Reason#NO_PATH}). Empty without zones. Every backend
     * leaves these out and plans the rest.
     */
    public synchronized List<Unassigned> leftOutByAirspace() {
        if (airspaceLeftOut == null) {
            airspaceLeftOut = AirspaceRules.leftOut(this);
        }
        return airspaceLeftOut;
    }

    /**
     * Whether vehicle {@code v}'s own airspace ({@link TravelModel#airspace(ProblemVehicle)}: the
     * zones grown by what its turn needs) lets it fly task {@code t}: a task close to a zone may be
     * a quad's and not a fixed-wing's.
     */
    public boolean airspaceAllows(ProblemVehicle v, ProblemTask t) {
        return travel.airspace().isEmpty() || AirspaceRules.forbidden(travel.airspace(v), t) == null;
    }

    /**
     * This problem with one airspace for every vehicle, the widest clearance of its vehicles
     * ({@link TravelModel#uniformFor}): for a backend that cannot give vehicles airspace of their
     * own; its plans keep every vehicle's (this one when all share one).
     */
    public PlanningProblem withUniformAirspace() {
        TravelModel u = travel.uniformFor(vehicles);
        return u.airspace() == travel.airspace() ? this : toBuilder().travel(u).build();
    }

    /** This problem without the tasks of {@link #leftOutByAirspace()} (this one when there are none). */
    public PlanningProblem withoutLeftOutByAirspace() {
        List<Unassigned> out = leftOutByAirspace();
        if (out.isEmpty()) {
            return this;
        }
        Set<String> gone = new HashSet<>();
        out.forEach(u -> gone.add(u.taskId()));
        Builder b = withoutTasks();
        tasks.stream().filter(t -> !gone.contains(t.id())).forEach(b::task);
        return b.build();
    }

    /** A vehicle by id. */
    public Optional<ProblemVehicle> vehicle(String id) {
        return Optional.ofNullable(vehicleById.get(id));
    }

    /** A task by id. */
    public Optional<ProblemTask> task(String id) {
        return Optional.ofNullable(taskById.get(id));
    }

    /** A copy of this problem with another objective. */
    public PlanningProblem withObjective(Objective o) {
        Builder b = toBuilder();
        b.objective(o);
        return b.build();
    }

    /** A copy of this problem with each task replaced by {@code f} of it (same ids). */
    public PlanningProblem withTasks(java.util.function.UnaryOperator<ProblemTask> f) {
        Builder b = withoutTasks();
        tasks.forEach(t -> b.task(f.apply(t)));
        return b.build();
    }

    /** A builder holding this problem's contents. */
    public Builder toBuilder() {
        Builder b = withoutTasks();
        tasks.forEach(b::task);
        return b;
    }

    /** A builder holding everything of this problem but its tasks. */
    private Builder withoutTasks() {
        Builder b = new Builder(name, timeline).variant(variant).objective(objective).travel(travel).wind(wind).initialRoutes(initialRoutes)
                .stability(stability, keepWith, keepStart).moveWeights(moveWeights);
        vehicles.forEach(b::vehicle);
        return b;
    }

    @Override
    public String toString() {
        return "PlanningProblem[" + name + ", " + vehicles.size() + " vehicles, " + tasks.size() + " tasks, "
                + variant + ", " + objective.name() + "]";
    }

    /** Validating builder: rejects duplicate ids, naming them. */
    public static final class Builder {
        private final String name;
        private final Timeline timeline;
        private Variant variant = Variant.INTERRUPTING;
        private final List<ProblemVehicle> vehicles = new ArrayList<>();
        private final List<ProblemTask> tasks = new ArrayList<>();
        private final Set<String> vehicleIds = new HashSet<>();
        private final Set<String> taskIds = new HashSet<>();
        private Objective objective = Objective.THESIS;
        private TravelModel travel = TravelModel.STRAIGHT_LINE;
        private org.uavta.model.Wind wind = org.uavta.model.Wind.CALM;
        private Map<String, List<String>> initialRoutes = Map.of();
        private Stability stability = Stability.NONE;
        private Map<String, String> keepWith = Map.of();
        private Map<String, Double> keepStart = Map.of();
        private Map<String, Double> moveWeights = Map.of();

        private Builder(String name, Timeline timeline) {
            this.name = Objects.requireNonNull(name, "name");
            this.timeline = Objects.requireNonNull(timeline, "timeline");
        }

        /** Sets the variant (default interrupting). */
        public Builder variant(Variant v) {
            this.variant = Objects.requireNonNull(v, "variant");
            return this;
        }

        /** Sets the objective (default {@link Objective#THESIS}). */
        public Builder objective(Objective o) {
            this.objective = Objects.requireNonNull(o, "objective");
            return this;
        }

        /** A plan to start from: per vehicle id, task ids in order (see {@link PlanningProblem#initialRoutes()}). */
        public Builder initialRoutes(Map<String, List<String>> routes) {
            this.initialRoutes = Objects.requireNonNull(routes, "routes");
            return this;
        }

        /**
         * Sets what the planner does to keep the plan being flown (see {@link PlanningProblem#stability()}).
         *
         * @param keepWith  task id to the vehicle the plan being flown gives it
         * @param keepStart task id to when that plan starts it, s of plan time
         */
        public Builder stability(Stability s, Map<String, String> keepWith, Map<String, Double> keepStart) {
            this.stability = Objects.requireNonNull(s, "stability");
            this.keepWith = Objects.requireNonNull(keepWith, "keepWith");
            this.keepStart = Objects.requireNonNull(keepStart, "keepStart");
            return this;
        }

        /**
         * Per task, its mission's own move weight in place of the stability's (see
         * {@link PlanningProblem#moveWeight}); each finite and >= 0.
         */
        public Builder moveWeights(Map<String, Double> weights) {
            Objects.requireNonNull(weights, "weights").forEach((t, w) -> {
                if (w == null || !(w >= 0) || !Double.isFinite(w)) {
                    throw new IllegalArgumentException("move weight of task " + t + " (" + w + ") must be finite and >= 0");
                }
            });
            this.moveWeights = weights;
            return this;
        }

        /** Sets the travel model (default straight lines). */
        public Builder travel(TravelModel t) {
            this.travel = Objects.requireNonNull(t, "travel");
            return this;
        }

        /** Sets the steady wind plans are made for (default still air). */
        public Builder wind(org.uavta.model.Wind w) {
            this.wind = Objects.requireNonNull(w, "wind");
            return this;
        }

        /**
         * Adds a vehicle.
         *
         * @throws IllegalArgumentException on a duplicate id
         */
        public Builder vehicle(ProblemVehicle v) {
            if (!vehicleIds.add(v.id())) {
                throw new IllegalArgumentException("duplicate vehicle id " + v.id() + " in problem " + name);
            }
            vehicles.add(v);
            return this;
        }

        /**
         * Adds a task.
         *
         * @throws IllegalArgumentException on a duplicate id
         */
        public Builder task(ProblemTask t) {
            if (!taskIds.add(t.id())) {
                throw new IllegalArgumentException("duplicate task id " + t.id() + " in problem " + name);
            }
            tasks.add(t);
            return this;
        }

        /** The problem. */
        public PlanningProblem build() {
            return new PlanningProblem(this);
        }
    }
}
