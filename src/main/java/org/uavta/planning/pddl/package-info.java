/**
 * PDDL planning backends (thesis 5, 7.2, 7.3): the temporal domain {@code pddl/domain.pddl},
 * the {@link org.uavta.planning.pddl.ProblemBuilder} that writes a planning problem as PDDL,
 * the supervision of an external planner process (argument list, both streams drained, a
 * wall-clock deadline, the whole process tree ended), and the readers of OPTIC's anytime
 * transcript and LPG-td's plan files.
 */
package org.uavta.planning.pddl;
