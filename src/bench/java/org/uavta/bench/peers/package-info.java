/**
 * Third-party solvers for the benchmark only (Maven profile {@code peers}), with the thesis'
 * metric (makespan + move time) as their objective: OR-Tools routing on the whole planning
 * problem (flights in either direction, windows, tracks last on capable vehicles, per-speed
 * travel and flight times), jsprit on the visit problems it can express.
 */
package org.uavta.bench.peers;
