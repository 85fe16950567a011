package org.uavta.scenario;

import java.util.Locale;
import java.util.Objects;

import org.locationtech.proj4j.CRSFactory;
import org.locationtech.proj4j.CoordinateReferenceSystem;
import org.locationtech.proj4j.CoordinateTransform;
import org.locationtech.proj4j.CoordinateTransformFactory;
import org.locationtech.proj4j.ProjCoordinate;
import org.uavta.model.Point;

/**
 * A scenario's local frame on the Earth: x east and y north metres from an origin given in
 * WGS84 latitude and longitude, as a transverse Mercator projection centred on the origin (proj4j,
 * on the WGS84 ellipsoid; its scale error is below 1e-5 within 10 km of the origin). Converts
 * local points to and from longitude/latitude, for GeoJSON (RFC 7946) and GIS tools. Thread-safe
 * for reading: each conversion makes its own coordinates.
 *
 * @param latitude  of the origin, degrees north, in [-80, 84]
 * @param longitude of the origin, degrees east, in [-180, 180]
 */
public record GeoFrame(double latitude, double longitude) {

    /**
     * The origin of a scenario that gives none: Prague (50.0755 N, 14.4378 E), where the
     * thesis' experiments were made. A scenario's own {@code origin} places it elsewhere.
     */
    public static final GeoFrame DEFAULT = new GeoFrame(50.0755, 14.4378);

    private static final CRSFactory CRS = new CRSFactory();
    private static final CoordinateTransformFactory TRANSFORMS = new CoordinateTransformFactory();

    public GeoFrame {
        if (!(latitude >= -80 && latitude <= 84) || !(longitude >= -180 && longitude <= 180)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "origin (lat %s, lon %s) must lie in lat [-80, 84] and lon [-180, 180] (the frame is a transverse Mercator)",
                    latitude, longitude));
        }
    }

    /** The two transforms of each frame, made once: local to WGS84 and back (used under their own lock). */
    private static final java.util.Map<GeoFrame, CoordinateTransform[]> TRANSFORM_CACHE = new java.util.concurrent.ConcurrentHashMap<>();

    private CoordinateTransform[] transforms() {
        return TRANSFORM_CACHE.computeIfAbsent(this, f -> new CoordinateTransform[]{
            TRANSFORMS.createTransform(f.local(), wgs84()), TRANSFORMS.createTransform(wgs84(), f.local())});
    }

    private CoordinateReferenceSystem local() {
        return CRS.createFromParameters("local", String.format(Locale.ROOT,
                "+proj=tmerc +lat_0=%.10f +lon_0=%.10f +k=1 +x_0=0 +y_0=0 +ellps=WGS84 +datum=WGS84 +units=m +no_defs",
                latitude, longitude));
    }

    private static CoordinateReferenceSystem wgs84() {
        return CRS.createFromParameters("WGS84", "+proj=longlat +datum=WGS84 +no_defs");
    }

    /** The longitude and latitude, degrees, of a local point: {@code [lon, lat]} as GeoJSON orders them. */
    public double[] toLonLat(Point p) {
        Objects.requireNonNull(p, "p");
        CoordinateTransform[] t = transforms();
        ProjCoordinate out = new ProjCoordinate();
        synchronized (t) {
            t[0].transform(new ProjCoordinate(p.x(), p.y()), out);
        }
        return new double[]{out.x, out.y};
    }

    /** The local point of a longitude and latitude, degrees. */
    public Point toLocal(double lon, double lat) {
        CoordinateTransform[] t = transforms();
        ProjCoordinate out = new ProjCoordinate();
        synchronized (t) {
            t[1].transform(new ProjCoordinate(lon, lat), out);
        }
        return Point.of(out.x, out.y);
    }
}
