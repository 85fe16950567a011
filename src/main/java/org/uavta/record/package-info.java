/**
 * The record of a run: what happened ({@link org.uavta.record.RunEvent}, written and read by
 * {@link org.uavta.record.RunEventJson}), every replanning, task and trajectory
 * ({@link org.uavta.record.RunRecord}, collected by {@link org.uavta.record.RunRecorder}), and the
 * operation journal on disk ({@link org.uavta.record.Journal}) that a crashed run resumes from.
 * The controller writes it; reports, the console and the resume read it. It knows nothing of the
 * controller.
 */
package org.uavta.record;
