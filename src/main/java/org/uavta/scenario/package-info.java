/**
 * Scenario and fleet files: reading them with one message per problem (file, JSON path,
 * value), and the values they hold — the UAV type catalogue, the fleet, and the operator's
 * timed actions, and the model a scenario describes at a time ({@code ScenarioModels}). Running
 * one is {@link org.uavta.operation}.
 */
package org.uavta.scenario;
