package org.uavta.serve;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

import org.uavta.model.Point;
import org.uavta.scenario.GeoFrame;
import org.uavta.scenario.WorldBounds;

/**
 * The slippy-map tiles (Web Mercator, the z/x/y scheme of OpenStreetMap) under a scenario's world
 * placed on the Earth by its origin: which tiles cover it at a zoom that shows it in a few tiles
 * across, and where each tile's corners lie in the local frame. The browser fetches the tiles
 * itself, from the template's server; the console's server only says which.
 *
 * <p>A tile is placed by its north-west and south-east corners, as an axis-parallel rectangle of
 * the local frame: the frame's grid turns against the meridians by the convergence (about
 * 0.1 degree 10 km east or west of the origin at 50 N), which moves a tile's far corner by a few
 * metres at most on a world of the thesis' size: enough for a background map.
 */
public final class Tiles {

    /** OpenStreetMap's standard tiles (their use needs the attribution {@link #OSM_ATTRIBUTION}). */
    public static final String OSM = "https://tile.openstreetmap.org/{z}/{x}/{y}.png";
    /** What the map must show when it shows OpenStreetMap's tiles. */
    public static final String OSM_ATTRIBUTION = "\u00a9 OpenStreetMap contributors";
    /** At most this many tiles are listed. */
    public static final int MAX_TILES = 100;

    private static final double EARTH_CIRCUMFERENCE_M = 40_075_016.686;

    /**
     * One tile.
     *
     * @param url where the browser gets it
     * @param nw  its north-west corner, local metres
     * @param se  its south-east corner, local metres
     */
    public record Tile(int z, int x, int y, String url, Point nw, Point se) {
    }

    private Tiles() {
    }

    /**
     * Checks a tile URL template: http(s), with {@code {z}}, {@code {x}} and {@code {y}}.
     *
     * @throws IllegalArgumentException saying what is wrong
     */
    public static String checkTemplate(String template) {
        Objects.requireNonNull(template, "template");
        if (!(template.startsWith("https://") || template.startsWith("http://"))) {
            throw new IllegalArgumentException("a tile URL starts with http:// or https://, got \"" + template + "\"");
        }
        for (String k : List.of("{z}", "{x}", "{y}")) {
            if (!template.contains(k)) {
                throw new IllegalArgumentException("a tile URL needs " + k + " (as in " + OSM + "), got \"" + template + "\"");
            }
        }
        return template;
    }

    /** The zoom at which the world's width spans about {@code across} tiles, in [1, 19]. */
    static int zoom(WorldBounds w, GeoFrame f, double across) {
        double tileAtZoom0 = EARTH_CIRCUMFERENCE_M * Math.cos(Math.toRadians(f.latitude()));
        double z = Math.log(tileAtZoom0 * across / (w.xMax() - w.xMin())) / Math.log(2);
        return (int) Math.max(1, Math.min(19, Math.round(z)));
    }

    /** The tiles that cover the world, about six across, row by row from the north-west. */
    public static List<Tile> covering(WorldBounds w, GeoFrame f, String template) {
        checkTemplate(template);
        int z = zoom(w, f, 6);
        double[] sw = f.toLonLat(Point.of(w.xMin(), w.yMin()));
        double[] ne = f.toLonLat(Point.of(w.xMax(), w.yMax()));
        double[] nw = f.toLonLat(Point.of(w.xMin(), w.yMax()));
        double[] se = f.toLonLat(Point.of(w.xMax(), w.yMin()));
        double west = Math.min(sw[0], nw[0]);
        double east = Math.max(ne[0], se[0]);
        double north = Math.max(ne[1], nw[1]);
        double south = Math.min(sw[1], se[1]);
        int n = 1 << z;
        int x0 = tileX(west, n);
        int x1 = tileX(east, n);
        int y0 = tileY(north, n);
        int y1 = tileY(south, n);
        List<Tile> out = new ArrayList<>();
        for (int ty = y0; ty <= y1; ty++) {
            for (int tx = x0; tx <= x1; tx++) {
                if (out.size() == MAX_TILES) {
                    return out;
                }
                Point a = f.toLocal(lon(tx, n), lat(ty, n));
                Point b = f.toLocal(lon(tx + 1, n), lat(ty + 1, n));
                String url = template.replace("{z}", Integer.toString(z)).replace("{x}", Integer.toString(tx))
                        .replace("{y}", Integer.toString(ty));
                out.add(new Tile(z, tx, ty, url, a, b));
            }
        }
        return out;
    }

    private static int tileX(double lon, int n) {
        return (int) Math.max(0, Math.min(n - 1, Math.floor((lon + 180) / 360 * n)));
    }

    private static int tileY(double lat, int n) {
        double r = Math.toRadians(lat);
        double y = (1 - Math.log(Math.tan(r) + 1 / Math.cos(r)) / Math.PI) / 2 * n;
        return (int) Math.max(0, Math.min(n - 1, Math.floor(y)));
    }

    private static double lon(int x, int n) {
        return (double) x / n * 360 - 180;
    }

    private static double lat(int y, int n) {
        return Math.toDegrees(Math.atan(Math.sinh(Math.PI * (1 - 2.0 * y / n))));
    }
}
