package org.uavta.planning.travel;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

import org.uavta.model.Point;

/**
 * Shortest paths of bounded curvature between two oriented points (Dubins, 1957): a vehicle that
 * flies forward at a constant speed and turns with a radius of at least {@code rho} goes from one
 * pose to another along one of six words of at most three segments, each a left turn (L), a
 * straight line (S) or a right turn (R). Closed forms of each word's segment lengths as in Shkel
 * and Lumelsky, "Classification of the Dubins set" (2001), in units of {@code rho} after the
 * start is moved to the origin and the goal onto the x axis.
 *
 * <p>Headings are radians counter-clockwise from +x (east). No maintained Java library on Maven
 * Central computes these paths; this one is tested against an independent implementation
 * ({@code DubinsTest}, 2000 reference pairs).
 */
public final class Dubins {

    private static final double TWO_PI = 2 * Math.PI;

    private Dubins() {
    }

    /** The six words: the kind of each of the three segments. */
    public enum Word {
        LSL('L', 'S', 'L'), LSR('L', 'S', 'R'), RSL('R', 'S', 'L'), RSR('R', 'S', 'R'), RLR('R', 'L', 'R'), LRL('L', 'R', 'L');

        private final char[] segments;

        Word(char a, char b, char c) {
            this.segments = new char[]{a, b, c};
        }

        char segment(int i) {
            return segments[i];
        }
    }

    /**
     * A pose: a place and a heading.
     *
     * @param x       east, metres
     * @param y       north, metres
     * @param heading radians counter-clockwise from east
     */
    public record Pose(double x, double y, double heading) {

        /** The pose at a point. */
        public static Pose of(Point p, double heading) {
            return new Pose(p.x(), p.y(), heading);
        }

        /** Its point. */
        public Point point() {
            return Point.of(x, y);
        }
    }

    /**
     * A path: its word and the lengths of its three segments in units of {@code rho} (a turn's
     * length is its angle in radians).
     *
     * @param start the pose it starts at
     * @param word  its word
     * @param t     first segment
     * @param p     second segment
     * @param q     third segment
     * @param rho   the turn radius, metres
     */
    public record Path(Pose start, Word word, double t, double p, double q, double rho) {

        /** Its length in metres. */
        public double length() {
            return (t + p + q) * rho;
        }

        /** The pose after {@code s} metres along it (clamped to its ends). */
        public Pose at(double s) {
            double u = Math.max(0, Math.min(s, length())) / rho;
            double[] seg = {t, p, q};
            double x = 0;
            double y = 0;
            double h = start.heading();
            for (int i = 0; i < 3 && u > 0; i++) {
                double l = Math.min(u, seg[i]);
                char kind = word.segment(i);
                if (kind == 'L') {
                    x += Math.sin(h + l) - Math.sin(h);
                    y += -Math.cos(h + l) + Math.cos(h);
                    h += l;
                } else if (kind == 'R') {
                    x += -Math.sin(h - l) + Math.sin(h);
                    y += Math.cos(h - l) - Math.cos(h);
                    h -= l;
                } else {
                    x += Math.cos(h) * l;
                    y += Math.sin(h) * l;
                }
                u -= l;
            }
            return new Pose(start.x() + x * rho, start.y() + y * rho, mod2pi(h));
        }

        /** Points along it at most {@code step} metres apart, its start and end included. */
        public List<Point> sample(double step) {
            if (!(step > 0)) {
                throw new IllegalArgumentException("step (" + step + ") must be > 0");
            }
            int n = Math.max(1, (int) Math.ceil(length() / step));
            List<Point> out = new ArrayList<>(n + 1);
            for (int i = 0; i <= n; i++) {
                out.add(at(length() * i / n).point());
            }
            return out;
        }
    }

    /**
     * The shortest path from {@code from} to {@code to} with turns of radius {@code rho}.
     *
     * @throws IllegalArgumentException if {@code rho} is not positive
     */
    public static Path shortest(Pose from, Pose to, double rho) {
        Objects.requireNonNull(from, "from");
        Objects.requireNonNull(to, "to");
        if (!(rho > 0) || !Double.isFinite(rho)) {
            throw new IllegalArgumentException("turn radius (" + rho + ") must be > 0");
        }
        Frame f = frame(from, to, rho);
        Path best = null;
        double[] tpq = new double[3];
        for (Word w : WORDS) {
            if (segments(w, f, tpq)) {
                double len = tpq[0] + tpq[1] + tpq[2];
                if (best == null || len < best.t() + best.p() + best.q()) {
                    best = new Path(from, w, tpq[0], tpq[1], tpq[2], rho);
                }
            }
        }
        return best;
    }

    /** The path of one word, or null when that word has none between these poses. */
    public static Path shortestOfWord(Pose from, Pose to, double rho, Word w) {
        double[] tpq = new double[3];
        return segments(w, frame(from, to, rho), tpq) ? new Path(from, w, tpq[0], tpq[1], tpq[2], rho) : null;
    }

    /**
     * The length of the shortest path from {@code from} to the point {@code to} with any final
     * heading ({@link #pathToPoint}).
     */
    public static double toPoint(Pose from, Point to, double rho) {
        // the candidates of pathToPoint, measured in closed form (a planner asks for many of these)
        double h0 = from.heading();
        double best = Double.POSITIVE_INFINITY;
        for (int side = -1; side <= 1; side += 2) {
            double cx = from.x() - side * rho * Math.sin(h0);
            double cy = from.y() + side * rho * Math.cos(h0);
            double dc = Math.hypot(to.x() - cx, to.y() - cy);
            double towards = Math.atan2(to.y() - cy, to.x() - cx);
            if (dc >= rho - 1e-9) {
                double h = towards - side * Math.acos(Math.min(1, rho / dc)) + side * Math.PI / 2;
                best = Math.min(best, rho * turn(side, h0, h) + Math.sqrt(Math.max(0, dc * dc - rho * rho)));
            }
            if (dc >= rho - 1e-9 && dc <= 3 * rho + 1e-9) {
                double a = Math.acos(Math.max(-1, Math.min(1, (3 * rho * rho + dc * dc) / (4 * rho * dc))));
                for (int s2 = -1; s2 <= 1; s2 += 2) {
                    double c2x = cx + 2 * rho * Math.cos(towards + s2 * a);
                    double c2y = cy + 2 * rho * Math.sin(towards + s2 * a);
                    // the heading where the circles touch, then the other circle the other way round to the point
                    double h1 = towards + s2 * a + side * Math.PI / 2;
                    double hf = Math.atan2(to.y() - c2y, to.x() - c2x) - side * Math.PI / 2;
                    best = Math.min(best, rho * (turn(side, h0, h1) + turn(-side, h1, hf)));
                }
            }
        }
        return best;
    }

    /** The angle turned from heading {@code a} to {@code b} turning left (side 1) or right (-1); almost a full circle is none. */
    private static double turn(int side, double a, double b) {
        double t = side > 0 ? mod2pi(b - a) : mod2pi(a - b);
        return t > TWO_PI - 1e-9 ? 0 : t;
    }

    /**
     * The path a fixed-wing flies from {@code a}, heading {@code ha}, to {@code b}: to the pose
     * ({@code b}, {@code hb}), or with any final heading when {@code hb} is NaN.
     */
    public static Path between(Point a, double ha, Point b, double hb, double rho) {
        Pose start = Pose.of(a, ha);
        return Double.isNaN(hb) ? pathToPoint(start, b, rho) : shortest(start, Pose.of(b, hb), rho);
    }

    /**
     * The path {@link #toPoint} measures. With the final heading free, a shortest path of bounded
     * curvature is of type CS or CC (Bui, Boissonnat, Soueres and Laumond, 1994): for each side
     * the start can turn to, the turn onto the tangent through the point (when the point is not
     * inside that turning circle) and the two turns onto a circle tangent to it that passes
     * through the point (when the point is within three radii of its centre). Each candidate's
     * final heading gives a pose, the shortest Dubins path to each is measured, the shortest kept.
     */
    public static Path pathToPoint(Pose from, Point to, double rho) {
        Path best = null;
        for (int side = -1; side <= 1; side += 2) {
            // the centre of the turning circle on this side (left: +1)
            double cx = from.x() - side * rho * Math.sin(from.heading());
            double cy = from.y() + side * rho * Math.cos(from.heading());
            double dc = Math.hypot(to.x() - cx, to.y() - cy);
            double towards = Math.atan2(to.y() - cy, to.x() - cx);
            if (dc >= rho - 1e-9) {
                // CS: leave the circle on the tangent through the point
                double psi = towards - side * Math.acos(Math.min(1, rho / dc));
                best = shorter(best, from, to, psi + side * Math.PI / 2, rho);
            }
            if (dc >= rho - 1e-9 && dc <= 3 * rho + 1e-9) {
                // CC: onto a circle 2 rho from this centre that passes through the point, turning the other way
                double a = Math.acos(Math.max(-1, Math.min(1, (3 * rho * rho + dc * dc) / (4 * rho * dc))));
                for (int s2 = -1; s2 <= 1; s2 += 2) {
                    double c2x = cx + 2 * rho * Math.cos(towards + s2 * a);
                    double c2y = cy + 2 * rho * Math.sin(towards + s2 * a);
                    best = shorter(best, from, to, Math.atan2(to.y() - c2y, to.x() - c2x) - side * Math.PI / 2, rho);
                }
            }
        }
        return best;
    }

    private static Path shorter(Path best, Pose from, Point to, double heading, double rho) {
        Path p = shortest(from, new Pose(to.x(), to.y(), heading), rho);
        return best == null || p.length() < best.length() ? p : best;
    }

    /** The length of the shortest path from the point {@code from}, any first heading, to {@code to}: the reverse of {@link #toPoint}. */
    public static double fromPoint(Point from, Pose to, double rho) {
        return toPoint(new Pose(to.x(), to.y(), to.heading() + Math.PI), from, rho);
    }

    /** The length of {@link #shortest}, metres. */
    public static double length(Pose from, Pose to, double rho) {
        if (!(rho > 0) || !Double.isFinite(rho)) {
            throw new IllegalArgumentException("turn radius (" + rho + ") must be > 0");
        }
        // as shortest(...).length(), without building the paths
        Frame f = frame(from, to, rho);
        double[] tpq = new double[3];
        double best = Double.POSITIVE_INFINITY;
        for (Word w : WORDS) {
            if (segments(w, f, tpq)) {
                best = Math.min(best, tpq[0] + tpq[1] + tpq[2]);
            }
        }
        return best * rho;
    }

    private static final Word[] WORDS = Word.values();

    /**
     * The pair in the frame of the standard Dubins formulas, what every word needs: the distance
     * in turn radii, the two headings relative to the line between the points, and their sines
     * and cosines ({d, alpha, beta, sin alpha, sin beta, cos alpha, cos beta, cos(alpha - beta)}).
     */
    /** Two poses in the normalised frame: their distance in turn radii, both headings from the line between them, and their sines and cosines. */
    private record Frame(double d, double alpha, double beta, double sa, double sb, double ca, double cb, double cab) {
    }

    private static Frame frame(Pose from, Pose to, double rho) {
        double dx = to.x() - from.x();
        double dy = to.y() - from.y();
        double d = Math.hypot(dx, dy) / rho;
        double theta = d > 0 ? mod2pi(Math.atan2(dy, dx)) : 0.0;
        double alpha = mod2pi(from.heading() - theta);
        double beta = mod2pi(to.heading() - theta);
        return new Frame(d, alpha, beta, Math.sin(alpha), Math.sin(beta), Math.cos(alpha), Math.cos(beta), Math.cos(alpha - beta));
    }

    /** Writes the three segment lengths of word {@code w} into {@code out}; false when the word has no path here. */
    private static boolean segments(Word w, Frame frame, double[] out) {
        boolean exists = switch (w) {
            case LSL, RSR, LSR, RSL -> turnStraightTurn(w, frame, out);
            case RLR, LRL -> threeTurns(w, frame, out);
        };
        if (!exists) {
            return false;
        }
        // a turn of almost a full circle from rounding (a goal dead ahead) is no turn
        for (int i = 0; i < 3; i += 2) {
            if (out[i] > TWO_PI - 1e-9) {
                out[i] = 0;
            }
        }
        return true;
    }

    /** The words of a turn, a straight and a turn (LSL, RSR, LSR, RSL), in the normalised frame. */
    private static boolean turnStraightTurn(Word w, Frame f, double[] out) {
        switch (w) {
            case LSL -> {
                double pSq = 2 + f.d() * f.d() - 2 * f.cab() + 2 * f.d() * (f.sa() - f.sb());
                if (pSq < -ANGLE_EPS) {
                    return false;
                }
                pSq = Math.max(0, pSq);
                double a = Math.atan2(f.cb() - f.ca(), f.d() + f.sa() - f.sb());
                out[0] = mod2pi(a - f.alpha());
                out[1] = Math.sqrt(pSq);
                out[2] = mod2pi(f.beta() - a);
            }
            case RSR -> {
                double pSq = 2 + f.d() * f.d() - 2 * f.cab() + 2 * f.d() * (f.sb() - f.sa());
                if (pSq < -ANGLE_EPS) {
                    return false;
                }
                pSq = Math.max(0, pSq);
                double a = Math.atan2(f.ca() - f.cb(), f.d() - f.sa() + f.sb());
                out[0] = mod2pi(f.alpha() - a);
                out[1] = Math.sqrt(pSq);
                out[2] = mod2pi(a - f.beta());
            }
            case LSR -> {
                double pSq = -2 + f.d() * f.d() + 2 * f.cab() + 2 * f.d() * (f.sa() + f.sb());
                if (pSq < -ANGLE_EPS) {
                    return false;
                }
                pSq = Math.max(0, pSq);
                double p = Math.sqrt(pSq);
                double a = Math.atan2(-f.ca() - f.cb(), f.d() + f.sa() + f.sb()) - Math.atan2(-2.0, p);
                out[0] = mod2pi(a - f.alpha());
                out[1] = p;
                out[2] = mod2pi(a - f.beta());
            }
            case RSL -> {
                double pSq = -2 + f.d() * f.d() + 2 * f.cab() - 2 * f.d() * (f.sa() + f.sb());
                if (pSq < -ANGLE_EPS) {
                    return false;
                }
                pSq = Math.max(0, pSq);
                double p = Math.sqrt(pSq);
                double a = Math.atan2(f.ca() + f.cb(), f.d() - f.sa() - f.sb()) - Math.atan2(2.0, p);
                out[0] = mod2pi(f.alpha() - a);
                out[1] = p;
                out[2] = mod2pi(f.beta() - a);
            }
            default -> throw new IllegalStateException("word " + w);
        }
        return true;
    }

    /** The words of three turns (RLR, LRL), in the normalised frame. */
    private static boolean threeTurns(Word w, Frame f, double[] out) {
        switch (w) {
            case RLR -> {
                double c = (6 - f.d() * f.d() + 2 * f.cab() + 2 * f.d() * (f.sa() - f.sb())) / 8;
                if (Math.abs(c) > 1 + ANGLE_EPS) {
                    return false;
                }
                c = Math.max(-1, Math.min(1, c));
                double p = mod2pi(TWO_PI - Math.acos(c));
                out[0] = mod2pi(f.alpha() - Math.atan2(f.ca() - f.cb(), f.d() - f.sa() + f.sb()) + p / 2);
                out[1] = p;
                out[2] = mod2pi(f.alpha() - f.beta() - out[0] + p);
            }
            case LRL -> {
                double c = (6 - f.d() * f.d() + 2 * f.cab() + 2 * f.d() * (f.sb() - f.sa())) / 8;
                if (Math.abs(c) > 1 + ANGLE_EPS) {
                    return false;
                }
                c = Math.max(-1, Math.min(1, c));
                double p = mod2pi(TWO_PI - Math.acos(c));
                out[0] = mod2pi(-f.alpha() - Math.atan2(f.ca() - f.cb(), f.d() + f.sa() - f.sb()) + p / 2);
                out[1] = p;
                out[2] = mod2pi(f.beta() - f.alpha() - out[0] + p);
            }
            default -> throw new IllegalStateException("word " + w);
        }
        return true;
    }

    /** An angle in [0, 2 pi). */
    public static double normalise(double a) {
        return mod2pi(a);
    }

    /** An angle in [0, 2 pi). */
    static double mod2pi(double a) {
        double r = a % TWO_PI;
        r = r < 0 ? r + TWO_PI : r;
        // an angle a rounding short of a full turn is none: else an arc of no length becomes a loop, and two
        // headings equal but for the last bit give paths a loop apart
        return r > TWO_PI - ANGLE_EPS ? 0 : r;
    }

    /**
     * Angles closer than this to a full turn, radians, are no turn; a word whose feasibility test
     * misses by less than this (circles that touch, rounded) is feasible: else two headings equal
     * but for the last bit give paths a loop apart.
     */
    private static final double ANGLE_EPS = 1e-9;
}
