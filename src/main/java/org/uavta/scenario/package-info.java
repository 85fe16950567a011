/**
 * Scenario and fleet files: reading them with one message per problem (file, JSON path,
 * value), and the values they hold — the UAV type catalogue, the fleet, and the operator's
 * timed actions.
 */
package org.uavta.scenario;
