/**
 * Benchmarks ({@code uavta bench}): named instances (the thesis' stress grids and scenarios,
 * generated large ones) solved side by side by every backend that can run here, printed as
 * a table.
 */
package org.uavta.bench;
