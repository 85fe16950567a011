/**
 * What a run leaves for people and tools: the summary, the map and the timeline (SVG and
 * PNG), the plans, the events, a GeoJSON file and one HTML page.
 */
package org.uavta.report;
