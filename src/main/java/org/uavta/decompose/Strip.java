package org.uavta.decompose;

import java.util.Objects;

import org.uavta.model.Point;

/**
 * One sweep of a coverage pattern: a straight centre line from {@code a} to {@code b} whose
 * swath is {@code width} metres wide.
 *
 * @param index position of the sweep line across the area, 0 at the lowest offset
 * @param a     start of the centre line
 * @param b     end of the centre line
 * @param width swath width in metres
 */
public record Strip(int index, Point a, Point b, double width) {

    public Strip {
        Objects.requireNonNull(a, "a");
        Objects.requireNonNull(b, "b");
        if (!(width > 0)) {
            throw new IllegalArgumentException("width (" + width + ") must be > 0");
        }
    }

    /** Length of the centre line in metres. */
    public double length() {
        return a.distanceTo(b);
    }

    /** The point at fraction {@code f} (0 = a, 1 = b) of the centre line. */
    public Point at(double f) {
        return Point.of(a.x() + f * (b.x() - a.x()), a.y() + f * (b.y() - a.y()));
    }
}
