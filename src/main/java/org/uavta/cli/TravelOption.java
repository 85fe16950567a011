package org.uavta.cli;

import org.uavta.planning.TravelModel;
import picocli.CommandLine.Option;

/**
 * The {@code --travel} option of the commands that write or read a scenario's problems without
 * planning ({@code pddl}, {@code validate}): the same problem as {@code plan --travel} solves.
 */
final class TravelOption {

    @Option(names = "--travel", paramLabel = "MODEL", defaultValue = PlannerOptions.DEFAULT_TRAVEL,
            converter = PlannerOptions.TravelConverter.class, completionCandidates = PlannerOptions.TravelNames.class,
            description = PlannerOptions.TRAVEL_DESCRIPTION)
    TravelModel travel;
}
