package org.uavta.scenario;

import org.uavta.model.Point;

/**
 * The rectangle the vehicles fly in, metres.
 *
 * @param xMin west edge
 * @param xMax east edge
 * @param yMin south edge
 * @param yMax north edge
 */
public record WorldBounds(double xMin, double xMax, double yMin, double yMax) {

    /** The world of the thesis' experiments (chapter 8). */
    public static final WorldBounds THESIS = new WorldBounds(-1024, 1024, -643, 643);

    /**
     * How far from the origin, in metres along either axis, the local frame reaches: the world
     * and every mission lie within it. Local x east / y north metres are a flat approximation
     * that is meaningless at continental scale.
     */
    public static final double LOCAL_FRAME_LIMIT = 1_000_000;

    public WorldBounds {
        if (!(xMin < xMax) || !(yMin < yMax)) {
            throw new IllegalArgumentException("world bounds need xMin < xMax and yMin < yMax, got ["
                    + xMin + ", " + xMax + "] x [" + yMin + ", " + yMax + "]");
        }
        if (Math.max(Math.max(-xMin, xMax), Math.max(-yMin, yMax)) > LOCAL_FRAME_LIMIT) {
            throw new IllegalArgumentException("world bounds [" + xMin + ", " + xMax + "] x [" + yMin + ", " + yMax
                    + "] reach more than " + (long) LOCAL_FRAME_LIMIT + " m from the origin");
        }
    }

    /** Whether the point lies inside or on the edge. */
    public boolean contains(Point p) {
        return p.x() >= xMin && p.x() <= xMax && p.y() >= yMin && p.y() <= yMax;
    }
}
