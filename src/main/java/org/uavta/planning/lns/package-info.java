/**
 * The embedded planner, the default backend: a large neighbourhood search for the
 * vehicle-routing problem with time windows behind a {@link org.uavta.planning.PlanningProblem}
 * (heterogeneous speeds, a choice of direction for reversible flights, track tasks that end
 * a route, endurance limits). A first solution comes from regret insertion; ruin operators
 * (random, radial, worst, string, route) and regret-k recreation with noise improve it under
 * simulated annealing. Insertions are checked in constant time from precomputed travel times,
 * latest start times and end-time functions of each route suffix. On large instances the search
 * weighs candidates by a smoothed makespan (a log-sum-exp of the route ends instead of their maximum) and
 * returns the best plan by the objective itself.
 */
package org.uavta.planning.lns;
