package org.uavta.model;

/**
 * Constants of an operation (thesis 6.1, 7.1).
 *
 * @param flightLength   target length of a mapping flight task in metres ({@code FLIGHT_LENGTH}, 200 in the thesis)
 * @param planAheadLimit how far ahead patrol periods are generated, seconds ({@code PLAN_AHEAD_LIMIT})
 */
public record Constants(double flightLength, double planAheadLimit) {

    /** The thesis' values: 200 m flights, periods 150 s ahead. */
    public static final Constants DEFAULT = new Constants(200.0, 150.0);

    public Constants {
        if (!(flightLength > 0) || !Double.isFinite(flightLength)) {
            throw new IllegalArgumentException("flightLength (" + flightLength + ") must be > 0 m");
        }
        if (!(planAheadLimit > 0) || !Double.isFinite(planAheadLimit)) {
            throw new IllegalArgumentException("planAheadLimit (" + planAheadLimit + ") must be > 0 s");
        }
    }
}
