package org.uavta.bench;

/**
 * One line of the benchmark table.
 *
 * @param instance    instance name
 * @param tasks       tasks
 * @param vehicles    vehicles
 * @param backend     backend name
 * @param outcome     solved, or how it failed
 * @param firstPlanS  seconds to the first plan (NaN if none)
 * @param finalPlanS  seconds to the returned plan (NaN if none)
 * @param metric      the plan's makespan + move time (NaN if none)
 * @param unassigned  tasks left out
 * @param violations  violations found by the plan validator
 * @param bestKnown   best known metric (NaN if none)
 */
public record BenchRow(String instance, int tasks, int vehicles, String backend, String outcome, double firstPlanS,
                       double finalPlanS, double metric, int unassigned, int violations, double bestKnown) {

    /** Metric over best known. */
    public double ratio() {
        return metric / bestKnown;
    }
}
