package org.uavta.model;

import java.util.List;
import java.util.Objects;

/**
 * A mission area: a simple polygon given by its vertices in order (not closed: the last
 * vertex joins the first). Simplicity (no self-intersection) is checked where the area is
 * read from user input, by the decomposition's geometry.
 *
 * @param vertices at least three vertices, in metres
 */
public record Area(List<Point> vertices) {

    public Area {
        vertices = List.copyOf(Objects.requireNonNull(vertices, "vertices"));
        if (vertices.size() < 3) {
            throw new IllegalArgumentException("an area needs at least 3 vertices, got " + vertices.size());
        }
    }

    /** The axis-aligned rectangle with lower-left (x1, y1) and upper-right (x2, y2), the thesis' form. */
    public static Area rectangle(double x1, double y1, double x2, double y2) {
        if (!(x1 < x2) || !(y1 < y2)) {
            throw new IllegalArgumentException(String.format(java.util.Locale.ROOT,
                    "rectangle [%s, %s, %s, %s] needs x1 < x2 and y1 < y2", x1, y1, x2, y2));
        }
        return new Area(List.of(Point.of(x1, y1), Point.of(x2, y1), Point.of(x2, y2), Point.of(x1, y2)));
    }

    /** Smallest x of the vertices. */
    public double minX() {
        return vertices.stream().mapToDouble(Point::x).min().orElseThrow();
    }

    /** Smallest y of the vertices. */
    public double minY() {
        return vertices.stream().mapToDouble(Point::y).min().orElseThrow();
    }

    /** Largest x of the vertices. */
    public double maxX() {
        return vertices.stream().mapToDouble(Point::x).max().orElseThrow();
    }

    /** Largest y of the vertices. */
    public double maxY() {
        return vertices.stream().mapToDouble(Point::y).max().orElseThrow();
    }
}
