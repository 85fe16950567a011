/**
 * Geometry of the paths vehicles fly between places: shortest paths of bounded curvature
 * ({@link org.uavta.planning.travel.Dubins}) for fixed-wings.
 */
package org.uavta.planning.travel;
