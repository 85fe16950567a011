package org.uavta.model;

/**
 * A point on the fixed simulation timeline, in milliseconds (thesis 7.3.2). Missions, the
 * operator and the controller work in absolute time. It is a distinct type from
 * {@link PlanTime} so that the two cannot be mixed without an explicit {@link Timeline}.
 *
 * @param millis milliseconds since the start of the simulation
 */
public record AbsoluteTime(long millis) implements Comparable<AbsoluteTime> {

    /** The start of the simulation. */
    public static final AbsoluteTime ZERO = new AbsoluteTime(0);

    /** Absolute time from milliseconds. */
    public static AbsoluteTime ofMillis(long millis) {
        return new AbsoluteTime(millis);
    }

    /** Absolute time from whole seconds. */
    public static AbsoluteTime ofSeconds(double seconds) {
        return new AbsoluteTime(Math.round(seconds * 1000.0));
    }

    /** This time moved by {@code millis} milliseconds (negative moves back). */
    public AbsoluteTime plusMillis(long millis) {
        return new AbsoluteTime(Math.addExact(this.millis, millis));
    }

    /** This time moved by {@code seconds} seconds, rounded to the millisecond. */
    public AbsoluteTime plusSeconds(double seconds) {
        return plusMillis(Math.round(seconds * 1000.0));
    }

    /** Seconds from {@code earlier} to this time. */
    public double secondsSince(AbsoluteTime earlier) {
        return (millis - earlier.millis) / 1000.0;
    }

    /** Whether this time lies strictly before {@code other}. */
    public boolean isBefore(AbsoluteTime other) {
        return millis < other.millis;
    }

    /** Whether this time lies strictly after {@code other}. */
    public boolean isAfter(AbsoluteTime other) {
        return millis > other.millis;
    }

    @Override
    public int compareTo(AbsoluteTime o) {
        return Long.compare(millis, o.millis);
    }

    @Override
    public String toString() {
        return millis + " ms";
    }
}
