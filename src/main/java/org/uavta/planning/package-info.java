/**
 * The planning step shared by every backend: the {@link org.uavta.planning.PlanningProblem}
 * (a snapshot for one replanning, in plan-relative seconds), the {@link org.uavta.planning.Plan}
 * a backend returns, the independent {@link org.uavta.planning.PlanValidator}, the
 * {@link org.uavta.planning.PlanningBackend} extension point and its sealed
 * {@link org.uavta.planning.PlanningOutcome}. Backends live in sub-packages.
 */
package org.uavta.planning;
