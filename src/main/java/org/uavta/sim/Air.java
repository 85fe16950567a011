package org.uavta.sim;

import java.util.SplittableRandom;

import org.uavta.model.Wind;

/**
 * The air the bundled simulator's vehicles fly in: the steady wind and, about it, gusts as a
 * first-order Gauss-Markov process per axis (correlation time {@link #GUST_SECONDS}, standard
 * deviation the wind's {@code gust}), the same over the whole area, from a fixed seed so that
 * a run is repeated exactly. Autopilots know the steady wind (they crab for it); the gusts
 * they do not.
 */
final class Air {

    /** How long a gust lasts, about: its correlation time, s (a Dryden-like low-altitude scale over a UAV's speed). */
    static final double GUST_SECONDS = 8;
    private static final long SEED = 0x57494e44L;

    private Wind wind = Wind.CALM;
    private final SplittableRandom random = new SplittableRandom(SEED);
    private double gx;
    private double gy;

    Wind wind() {
        return wind;
    }

    void set(Wind w) {
        this.wind = w;
    }

    /** Advances the gusts by {@code dt} seconds. */
    void step(double dt) {
        if (wind.gust() <= 0) {
            gx = 0;
            gy = 0;
            return;
        }
        double a = Math.exp(-dt / GUST_SECONDS);
        double b = wind.gust() * Math.sqrt(1 - a * a);
        gx = a * gx + b * gaussian();
        gy = a * gy + b * gaussian();
    }

    private double gaussian() {
        // Box-Muller from the seeded stream
        double u = 1 - random.nextDouble();
        double v = random.nextDouble();
        return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * v);
    }

    /** East motion of the air now, steady and gust, m/s. */
    double x() {
        return wind.x() + gx;
    }

    /** North motion of the air now, m/s. */
    double y() {
        return wind.y() + gy;
    }

    /** The heading that holds ground course {@code course} at airspeed {@code v} in the steady wind. */
    double headingFor(double v, double course) {
        return wind.heading(v, course);
    }

    /** The airspeed that makes {@code g} m/s on {@code course} in the steady wind. */
    double airspeedFor(double g, double course) {
        return wind.isCalm() ? g : wind.airspeedFor(g, course);
    }

    /** Ground speed on {@code course} at airspeed {@code v} in the steady wind; 0 where it makes no way. */
    double groundSpeed(double v, double course) {
        if (wind.isCalm()) {
            return v;
        }
        double g = wind.groundSpeed(v, course);
        return Double.isNaN(g) ? 0 : g;
    }
}
