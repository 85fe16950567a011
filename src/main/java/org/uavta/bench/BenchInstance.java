package org.uavta.bench;

import java.util.OptionalDouble;

import org.uavta.planning.PlanningProblem;

/**
 * A named benchmark instance.
 *
 * @param name      short name
 * @param problem   the problem
 * @param bestKnown best known metric, if one is known
 */
public record BenchInstance(String name, PlanningProblem problem, OptionalDouble bestKnown) {
}
