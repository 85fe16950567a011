package org.uavta.planning.lns;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.function.IntUnaryOperator;

import org.uavta.model.Point;
import org.uavta.planning.Objective;
import org.uavta.planning.PlanningProblem;
import org.uavta.planning.ProblemTask;
import org.uavta.planning.ProblemVehicle;
import org.uavta.planning.TaskKind;

/**
 * A planning problem as flat arrays: distinct places, distances, per-task modes (directions).
 * With a turn-aware travel model a place is a pose, a point and the heading a vehicle has
 * there (a flight's direction; none, NaN, at a visit or track), and vehicles with a turn radius
 * travel by it; otherwise a place is a point.
 */
final class Instance {

    final PlanningProblem problem;
    final Objective objective;
    final boolean wc;
    final int nV;
    final int nT;
    final int nP;
    final Point[] points;
    /** Straight-line travel: distances come from the coordinates (cheaper than a matrix that misses the cache). */
    final boolean euclid;
    final double[] px;
    final double[] py;
    /** Distances of another travel model, row by row; null for straight lines. */
    final double[] dist;
    final double[] vAvail;
    final double[] vEndCap;
    /** The vehicle each task stays with for free under the stability term (-1: any), and the charge otherwise. */
    final int[] keepWith;
    private final double[] keepWeight;
    /** Whether some task is charged for moving. */
    final boolean anyMoveWeight;
    /**
     * The latest start of each task free of the stability term's shift charge (+inf: any), and
     * the charge for a later one.
     */
    final double[] keepStartBy;
    final double shiftWeight;
    /** See {@link org.uavta.planning.Stability#price()}. */
    final double stabilityPrice;
    /** Each vehicle's home, as a place index; -1 for none (its endurance bounds its last task's end). */
    final int[] vHome;
    final double[] vInvSpeed;
    /** The heading of each place, NaN for any (all NaN without a turn-aware travel model). */
    final double[] heading;
    /** Per vehicle, its row of {@link #turnDist}, or -1 when it travels straight. */
    private final int[] turnGroup;
    /** Per group of vehicles with one turn radius, pose-to-pose lengths, computed when first asked (NaN until then). */
    private final float[][] turnDist;
    private final ProblemVehicle[] groupVehicle;
    /** Task index by id, vehicle index by id. */
    final Map<String, Integer> taskIndex = new HashMap<>();
    final Map<String, Integer> vehicleIndex = new HashMap<>();
    final int[] vStart;
    final int[] modeCount;
    final int[][] entry;
    final int[][] exit;
    final double[] earliest;
    final double[] latest;
    final boolean[] track;
    final boolean[] flight;
    /**
     * Duration of each task on each vehicle, {@code [v * nT + t]}: flights take their length at
     * v_opt (over the ground in the wind), the second mode (a reversible flight flown back) in
     * {@link #durationsBack}.
     */
    private final double[] durations;
    private final double[] durationsBack;
    /** Whether the problem has wind: then every vehicle is in a group of {@link #turnDist}, which holds times. */
    private final boolean windy;
    final double[] priority;
    final boolean[][] capable;
    /** See {@link #neighbours(int)} and {@link #nearestStarts(int)}. */
    private final int[][] neighbours;
    private final int[][] nearestStarts;

    Instance(PlanningProblem p) {
        this.problem = p;
        this.objective = p.objective();
        this.wc = objective.usesCompletionTimes();
        List<ProblemVehicle> vs = p.vehicles();
        List<ProblemTask> ts = p.tasks();
        nV = vs.size();
        nT = ts.size();
        boolean turnAware = p.travel().turnAware();
        Places places = new Places();
        vAvail = new double[nV];
        vEndCap = new double[nV];
        vInvSpeed = new double[nV];
        vStart = new int[nV];
        vHome = new int[nV];
        readVehicles(vs, places, turnAware);
        modeCount = new int[nT];
        entry = new int[nT][];
        exit = new int[nT][];
        earliest = new double[nT];
        latest = new double[nT];
        track = new boolean[nT];
        flight = new boolean[nT];
        durations = new double[nV * nT];
        durationsBack = new double[nV * nT];
        windy = !p.wind().isCalm();
        priority = new double[nT];
        capable = new boolean[nV][nT];
        readTasks(p, places, turnAware);
        org.uavta.planning.Stability st = p.stability();
        shiftWeight = st.shiftWeight();
        stabilityPrice = st.price();
        keepWith = new int[nT];
        keepWeight = new double[nT];
        keepStartBy = new double[nT];
        anyMoveWeight = readStability(p);
        if (turnAware) {
            // places in a Z-order of the plane: a route's neighbours are near in the pose-to-pose matrices too
            renumber(places.sortSpatially());
        }
        nP = places.pts.size();
        points = places.pts.toArray(new Point[0]);
        heading = new double[nP];
        for (int i = 0; i < nP; i++) {
            heading[i] = places.hds.get(i);
        }
        // vehicles of one turn radius share a matrix of pose-to-pose lengths
        turnGroup = new int[nV];
        groupVehicle = turnGroups(p, turnAware);
        turnDist = new float[groupVehicle.length][];
        for (int g = 0; g < groupVehicle.length; g++) {
            turnDist[g] = new float[nP * nP];
            java.util.Arrays.fill(turnDist[g], Float.NaN);
        }
        px = new double[nP];
        py = new double[nP];
        for (int i = 0; i < nP; i++) {
            px[i] = points[i].x();
            py[i] = points[i].y();
        }
        euclid = p.travel().airspace().isEmpty() && (p.travel() == org.uavta.planning.TravelModel.STRAIGHT_LINE || turnAware);
        if (euclid) {
            dist = null;
        } else {
            dist = new double[nP * nP];
            double[][] m = p.travel().distances(java.util.Arrays.asList(points));
            for (int i = 0; i < nP; i++) {
                System.arraycopy(m[i], 0, dist, i * nP, nP);
            }
        }
        neighbours = nearestToEachTask(nT, b -> entry[b][0], NEIGHBOURS);
        nearestStarts = nearestToEachTask(nV, v -> vStart[v], NEAREST_STARTS);
    }

    private void readVehicles(List<ProblemVehicle> vs, Places places, boolean turnAware) {
        for (int v = 0; v < nV; v++) {
            ProblemVehicle pv = vs.get(v);
            vAvail[v] = pv.availableFrom();
            vEndCap[v] = pv.enduranceEnd();
            vInvSpeed[v] = 1.0 / pv.vOpt();
            vStart[v] = places.indexOf(pv.start(), turnAware && pv.turnRadius() > 0 ? pv.startHeading() : Double.NaN);
            vHome[v] = pv.home().map(h -> places.indexOf(h, Double.NaN)).orElse(-1);
            vehicleIndex.put(pv.id(), v);
        }
    }

    private void readTasks(PlanningProblem p, Places places, boolean turnAware) {
        List<ProblemVehicle> vs = p.vehicles();
        for (int t = 0; t < nT; t++) {
            ProblemTask pt = p.tasks().get(t);
            flight[t] = pt.kind() == TaskKind.FLIGHT;
            track[t] = pt.kind() == TaskKind.TRACK;
            double forward = flight[t] && turnAware ? pt.a().headingTo(pt.b()) : Double.NaN;
            int a = places.indexOf(pt.a(), forward);
            int b = places.indexOf(pt.b(), forward);
            if (flight[t] && pt.reversible()) {
                double back = Double.isNaN(forward) ? Double.NaN : forward + Math.PI;
                modeCount[t] = 2;
                entry[t] = new int[]{a, places.indexOf(pt.b(), back)};
                exit[t] = new int[]{b, places.indexOf(pt.a(), back)};
            } else {
                modeCount[t] = 1;
                entry[t] = new int[]{a};
                exit[t] = new int[]{b};
            }
            earliest[t] = Math.max(0.0, pt.earliest());
            latest[t] = pt.latest();
            priority[t] = pt.priority();
            for (int v = 0; v < nV; v++) {
                capable[v][t] = p.capable(pt, vs.get(v)) && p.airspaceAllows(vs.get(v), pt);
                durations[v * nT + t] = p.taskTime(pt, vs.get(v), false);
                durationsBack[v * nT + t] = modeCount[t] == 2 ? p.taskTime(pt, vs.get(v), true) : durations[v * nT + t];
            }
            taskIndex.put(pt.id(), t);
        }
    }

    /** The stability term's per-task vehicle, weight and latest free start; whether some task is charged for moving. */
    private boolean readStability(PlanningProblem p) {
        org.uavta.planning.Stability st = p.stability();
        boolean anyWeight = false;
        for (int t = 0; t < nT; t++) {
            String id = p.tasks().get(t).id();
            String v = p.keepWith().get(id);
            Integer vi = v == null ? null : vehicleIndex.get(v);
            keepWeight[t] = p.moveWeight(id);
            keepWith[t] = (keepWeight[t] > 0 || stabilityPrice > 0) && vi != null ? vi : -1;
            anyWeight |= keepWith[t] >= 0 && keepWeight[t] > 0;
            Double at = p.keepStart().get(id);
            keepStartBy[t] = shiftWeight > 0 && at != null ? at + st.shiftAfterSeconds() : Double.POSITIVE_INFINITY;
        }
        return anyWeight;
    }

    /** Gives every place index {@code i} the index {@code to[i]}. */
    private void renumber(int[] to) {
        for (int v = 0; v < nV; v++) {
            vStart[v] = to[vStart[v]];
            vHome[v] = vHome[v] < 0 ? -1 : to[vHome[v]];
        }
        for (int t = 0; t < nT; t++) {
            for (int m = 0; m < modeCount[t]; m++) {
                entry[t][m] = to[entry[t][m]];
                exit[t][m] = to[exit[t][m]];
            }
        }
    }

    /**
     * Fills {@link #turnGroup}; the first vehicle of each group. In wind every vehicle is in the
     * group of its turn radius and speed (its times depend on both).
     */
    private ProblemVehicle[] turnGroups(PlanningProblem p, boolean turnAware) {
        List<ProblemVehicle> groups = new java.util.ArrayList<>();
        for (int v = 0; v < nV; v++) {
            ProblemVehicle pv = p.vehicles().get(v);
            turnGroup[v] = -1;
            // under straight travel too, a fixed-wing whose clearance is wider than the problem's has paths of its own
            if (windy || pv.turnRadius() > 0 && (turnAware || p.travel().airspace(pv) != p.travel().airspace())) {
                for (int g = 0; g < groups.size() && turnGroup[v] < 0; g++) {
                    if (groups.get(g).turnRadius() == pv.turnRadius() && (!windy || groups.get(g).vOpt() == pv.vOpt())) {
                        turnGroup[v] = g;
                    }
                }
                if (turnGroup[v] < 0) {
                    turnGroup[v] = groups.size();
                    groups.add(pv);
                }
            }
        }
        return groups.toArray(new ProblemVehicle[0]);
    }

    /** What the stability term charges for task {@code t} on vehicle {@code v}: its weight if the plan flown gives t to another. */
    double keepCost(int v, int t) {
        int k = keepWith[t];
        return k >= 0 && k != v ? keepWeight[t] : 0.0;
    }

    /** What the stability term charges for task {@code t} starting at {@code start}: its shift weight if that is too late. */
    double shiftCost(int t, double start) {
        return start > keepStartBy[t] + Route.EPS ? shiftWeight : 0.0;
    }

    /** Seconds vehicle {@code v} needs to fly home from place {@code at}; 0 without a home. */
    double homeTime(int v, int at) {
        return vHome[v] < 0 ? 0.0 : travel(v, at, vHome[v]);
    }

    /** Distance in metres between two places. */
    double distance(int from, int to) {
        if (euclid) {
            double dx = px[from] - px[to];
            double dy = py[from] - py[to];
            return Math.sqrt(dx * dx + dy * dy);
        }
        return dist[from * nP + to];
    }

    /** How many nearest tasks each task keeps as neighbours. */
    static final int NEIGHBOURS = 64;

    /**
     * The tasks nearest to {@code t} (by their first entry points), nearest first, itself
     * included; at most {@link #NEIGHBOURS}. Computed with the instance, shared by threads.
     */
    int[] neighbours(int t) {
        return neighbours[t];
    }

    /** For each task, the {@code k} of {@code 0 .. count - 1} nearest to its first entry point (see {@link #nearest}). */
    private int[][] nearestToEachTask(int count, IntUnaryOperator place, int k) {
        int[][] all = new int[nT][];
        for (int t = 0; t < nT; t++) {
            all[t] = nearest(entry[t][0], count, place, k);
        }
        return all;
    }

    /**
     * The {@code k} (at most {@code count}) of the indices {@code 0 .. count - 1} whose places
     * ({@code place}) are nearest to {@code from}, nearest first, the lower index first on a tie.
     */
    private int[] nearest(int from, int count, IntUnaryOperator place, int k) {
        k = Math.min(k, count);
        int[] best = new int[k];
        double[] bd = new double[k];
        int n = 0;
        for (int b = 0; b < count; b++) {
            double d = distance(from, place.applyAsInt(b));
            if (n == k && d >= bd[k - 1]) {
                continue;
            }
            int i = n < k ? n++ : k - 1;
            while (i > 0 && bd[i - 1] > d) {
                bd[i] = bd[i - 1];
                best[i] = best[i - 1];
                i--;
            }
            bd[i] = d;
            best[i] = b;
        }
        return best;
    }

    /** How many vehicles {@link #nearestStarts} gives. */
    static final int NEAREST_STARTS = 3;

    /**
     * The vehicles that start nearest to task {@code t}'s first entry point, nearest first; at
     * most {@link #NEAREST_STARTS}. Computed with the instance, shared by threads.
     */
    int[] nearestStarts(int t) {
        return nearestStarts[t];
    }

    /**
     * A new index for each place: the places sorted by the Z-order (Morton) code of their point
     * on a 2^16 grid over their bounding box, ties in their first order.
     */
    private static int[] spatialOrder(List<Point> pts) {
        double x0 = Double.POSITIVE_INFINITY;
        double y0 = Double.POSITIVE_INFINITY;
        double x1 = Double.NEGATIVE_INFINITY;
        double y1 = Double.NEGATIVE_INFINITY;
        for (Point q : pts) {
            x0 = Math.min(x0, q.x());
            y0 = Math.min(y0, q.y());
            x1 = Math.max(x1, q.x());
            y1 = Math.max(y1, q.y());
        }
        double scale = 65535 / Math.max(1e-9, Math.max(x1 - x0, y1 - y0));
        long[] key = new long[pts.size()];
        for (int i = 0; i < key.length; i++) {
            long gx = (long) ((pts.get(i).x() - x0) * scale);
            long gy = (long) ((pts.get(i).y() - y0) * scale);
            long z = 0;
            for (int b = 0; b < 16; b++) {
                z |= ((gx >> b) & 1L) << (2 * b) | ((gy >> b) & 1L) << (2 * b + 1);
            }
            key[i] = z;
        }
        Integer[] byKey = new Integer[key.length];
        for (int i = 0; i < byKey.length; i++) {
            byKey[i] = i;
        }
        java.util.Arrays.sort(byKey, java.util.Comparator.comparingLong((Integer i) -> key[i]).thenComparingInt(i -> i));
        int[] to = new int[key.length];
        for (int k = 0; k < byKey.length; k++) {
            to[byKey[k]] = k;
        }
        return to;
    }

    /** A place: a point and a heading quantised to a microradian, or none. */
    private record PlaceKey(Point p, long heading) {
        static PlaceKey of(Point p, double h) {
            return new PlaceKey(p, Double.isNaN(h) ? Long.MIN_VALUE : Math.round(org.uavta.planning.travel.Dubins.normalise(h) * 1e6));
        }
    }

    /** The distinct places (poses) of the problem as they are found. */
    private static final class Places {
        final Map<PlaceKey, Integer> index = new HashMap<>();
        final java.util.ArrayList<Point> pts = new java.util.ArrayList<>();
        final java.util.ArrayList<Double> hds = new java.util.ArrayList<>();

        int indexOf(Point p, double h) {
            PlaceKey key = PlaceKey.of(p, h);
            Integer i = index.get(key);
            if (i == null) {
                i = pts.size();
                index.put(key, i);
                pts.add(p);
                // the heading itself, not its key: the length of a Dubins path jumps where its type changes, and a
                // vehicle on its planned curve sits on such a boundary (the rest of its path): the validator uses the heading as given
                hds.add(h);
            }
            return i;
        }

        /** Puts the places in {@link #spatialOrder}; the new index of each old one. */
        int[] sortSpatially() {
            int[] to = spatialOrder(pts);
            Point[] p2 = new Point[pts.size()];
            Double[] h2 = new Double[pts.size()];
            for (int i = 0; i < to.length; i++) {
                p2[to[i]] = pts.get(i);
                h2[to[i]] = hds.get(i);
            }
            pts.clear();
            pts.addAll(java.util.Arrays.asList(p2));
            hds.clear();
            hds.addAll(java.util.Arrays.asList(h2));
            return to;
        }
    }

    /** Travel time of vehicle {@code v} between two places, seconds. */
    double travel(int v, int from, int to) {
        int g = turnGroup[v];
        if (g < 0 || from == to) {
            return distance(from, to) * vInvSpeed[v];
        }
        float[] row = turnDist[g];
        int k = from * nP + to;
        float d = row[k];
        if (Float.isNaN(d)) {
            // computed once per pair and group; two threads may both compute it, to the same value
            d = windy ? (float) problem.moveTime(groupVehicle[g], points[from], heading[from], points[to], heading[to])
                    : (float) problem.travel().distance(groupVehicle[g], points[from], heading[from], points[to], heading[to]);
            row[k] = d;
        }
        return windy ? d : d * vInvSpeed[v];
    }

    /** Seconds vehicle {@code v} takes for task {@code t} in mode {@code m}. */
    double duration(int v, int t, int m) {
        return m == 0 ? durations[v * nT + t] : durationsBack[v * nT + t];
    }
}
