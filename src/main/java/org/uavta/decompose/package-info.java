/**
 * Mission decomposition (thesis 7.1): one decomposer per mission type turns a mission into
 * elementary flight, visit and track tasks. Geometry (JTS) is used here and only here; the
 * rest of the project sees {@link org.uavta.model.Point} and {@link org.uavta.model.Area}.
 */
package org.uavta.decompose;
