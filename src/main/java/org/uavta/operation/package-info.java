/**
 * Running an operation: putting it together ({@link org.uavta.operation.Operation}: the
 * simulator, the recorder and journal, the planner and the controller, wired once), playing a
 * scenario's timed actions on it ({@link org.uavta.operation.ScenarioPlayer}) and restoring a run
 * from its journal ({@link org.uavta.operation.Restoration}). The scenario it runs comes from
 * {@link org.uavta.scenario}.
 */
package org.uavta.operation;
