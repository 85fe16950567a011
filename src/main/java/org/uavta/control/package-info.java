/**
 * The controller (thesis 6.3, 7.3, 7.4): it registers vehicles, forwards the operator's
 * missions to the model, decides when to replan, applies the newest plan as way-points, and
 * follows their completion. {@link org.uavta.control.Simulator} and
 * {@link org.uavta.control.SimulationListener} are the port a simulator implements to embed
 * the system; {@link org.uavta.record.RunRecord} is what a run leaves.
 */
package org.uavta.control;
