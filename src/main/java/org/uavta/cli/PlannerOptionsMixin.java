package org.uavta.cli;

import picocli.CommandLine.ArgGroup;

/** Holder so that commands can mix in {@link PlannerOptions}. */
final class PlannerOptionsMixin {

    @ArgGroup(exclusive = false, heading = "Planning options:%n")
    PlannerOptions options = new PlannerOptions();
}
