/**
 * Third-party solvers for the benchmark only (Maven profile {@code peers}): jsprit and
 * OR-Tools routing, each given the visit problems they can express, with the thesis' metric
 * (makespan + move time) as their objective.
 */
package org.uavta.bench.peers;
