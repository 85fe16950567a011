/**
 * The {@code uavta} command line (picocli). Exit codes: 0 success, 1 the run finished but a
 * mission failed or a problem was unsolvable, 2 bad input (a file, a flag), 3 an internal
 * error. Annotations of picocli live only here.
 */
package org.uavta.cli;
