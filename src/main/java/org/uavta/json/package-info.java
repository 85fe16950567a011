/**
 * How the project reads JSON and says what is wrong with it: the one strict reader
 * configuration ({@link org.uavta.json.StrictJson}: a key given twice, or text after the value, is
 * an error), reading a file or request into a tree within size limits ({@link org.uavta.json.Json}),
 * and the problems an input has, each naming the file or request, the JSON path and the value
 * ({@link org.uavta.json.InputProblem}, {@link org.uavta.json.LoadResult},
 * {@link org.uavta.json.InvalidInputException}). The codecs of the project's own types live beside
 * them and read through it: {@code planning.PlanJson} (plans), {@code record.RunEventJson} (the
 * events of a run, typed with Jackson's {@code @JsonTypeInfo}), {@code report.GeoJson} (GeoJSON);
 * {@code scenario.JsonInput} walks a scenario file with its paths. It uses no other package of the
 * project.
 */
package org.uavta.json;
