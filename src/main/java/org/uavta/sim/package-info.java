/**
 * The bundled 2D flight simulator: deterministic kinematics per vehicle (cruise at v_opt,
 * speed kept in [v_min, v_max] to keep the plan's times, bounded turn rate for fixed-wings,
 * hover for VTOLs, loiter circles for fixed-wings), a virtual clock in fixed steps, and the
 * {@link org.uavta.control.Simulator} port the controller commands.
 */
package org.uavta.sim;
