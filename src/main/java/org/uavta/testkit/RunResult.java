package org.uavta.testkit;

import java.util.Objects;

import org.uavta.record.RunRecord;
import org.uavta.report.RunSummary;
import org.uavta.scenario.Scenario;

/**
 * A finished run: the scenario and what happened.
 *
 * @param scenario the scenario played
 * @param record   what happened
 */
public record RunResult(Scenario scenario, RunRecord record) {

    public RunResult {
        Objects.requireNonNull(scenario, "scenario");
        Objects.requireNonNull(record, "record");
    }

    /** The summary the reports show. */
    public RunSummary summary() {
        return RunSummary.of(scenario, record);
    }
}
