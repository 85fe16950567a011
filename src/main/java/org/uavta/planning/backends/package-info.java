/** Choosing a planning backend by name: {@code auto}, {@code native}, {@code optic}, {@code lpg}. */
package org.uavta.planning.backends;
