package org.uavta.cli;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import org.uavta.model.AbsoluteTime;
import org.uavta.model.FlightTask;
import org.uavta.model.OperationModel;
import org.uavta.model.Task;
import org.uavta.model.TimeWindow;
import org.uavta.model.TrackTask;
import org.uavta.model.VisitTask;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioModels;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code uavta decompose SCENARIO}: each mission's elementary tasks. */
@Command(name = "decompose", mixinStandardHelpOptions = true,
        description = {"Print the elementary tasks of every mission of a scenario, as decomposed when it is added.",
                "Windows are in seconds of the simulation timeline (plan time 0 = 0 ms)."})
final class DecomposeCommand extends ScenarioCommand {

    @Option(names = "--json", description = "print JSON instead of a table")
    boolean json;

    @Option(names = "--at", paramLabel = "MS", description = "apply the operator's actions up to this absolute time "
            + "in ms (default: all of them)")
    Long at;

    @Override
    public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        Optional<Scenario> s = scenario(null);
        if (s.isEmpty()) {
            return Main.EXIT_BAD_INPUT;
        }
        AbsoluteTime upTo = at != null ? AbsoluteTime.ofMillis(at) : s.get().events().stream()
                .map(e -> e.at()).max(AbsoluteTime::compareTo).orElse(s.get().spawnAt());
        OperationModel model;
        try {
            model = ScenarioModels.at(s.get(), upTo);
        } catch (IllegalArgumentException e) {
            err.println(scenarioFile + ": " + e.getMessage());
            return Main.EXIT_BAD_INPUT;
        }
        if (json) {
            printJson(model, out);
        } else {
            printTable(model, out);
        }
        out.flush();
        return 0;
    }

    private static void printJson(OperationModel model, PrintWriter out) throws Exception {
        ObjectMapper m = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
        List<Map<String, Object>> rows = new ArrayList<>();
        for (Task t : model.tasks()) {
            Map<String, Object> r = new LinkedHashMap<>();
            r.put("id", t.id());
            r.put("mission", t.missionId());
            if (t instanceof FlightTask f) {
                    r.put("kind", "flight");
                    r.put("a", List.of(f.a().x(), f.a().y()));
                    r.put("b", List.of(f.b().x(), f.b().y()));
                    r.put("height", f.height());
                    r.put("length", f.length());
                    r.put("reversible", f.reversible());
            } else if (t instanceof VisitTask v) {
                    r.put("kind", "visit");
                    r.put("at", List.of(v.at().x(), v.at().y()));
                    r.put("height", v.height());
                    r.put("duration", v.duration());
            } else if (t instanceof TrackTask k) {
                    r.put("kind", "track");
                    r.put("at", List.of(k.at().x(), k.at().y()));
                    r.put("targetMinSpeed", k.targetMinSpeed());
                    r.put("targetMaxSpeed", k.targetMaxSpeed());
            }
            r.put("delay", t.window().delay().seconds());
            r.put("deadline", t.window().hasDeadline() ? t.window().deadline().seconds() : null);
            r.put("requires", t.requires().describe());
            rows.add(r);
        }
        out.println(m.writeValueAsString(rows));
    }

    private static void printTable(OperationModel model, PrintWriter out) {
        for (var entry : model.missions()) {
            List<Task> tasks = model.tasksOf(entry.mission().id());
            out.printf(Locale.ROOT, "%s (%s, added at %d ms): %d tasks%n", entry.mission().id(), entry.mission().kind(),
                    entry.addedAt().millis(), tasks.size());
            out.printf(Locale.ROOT, "  %-14s %-7s %-18s %-18s %8s %8s  %-20s %s%n",
                    "task", "kind", "from", "to", "length", "height", "window [s]", "notes");
            for (Task t : tasks) {
                String window = window(t.window());
                if (t instanceof FlightTask f) {
                    out.printf(Locale.ROOT, "  %-14s %-7s %-18s %-18s %8.1f %8.1f  %-20s %s%s%n",
                            f.id(), "flight", f.a(), f.b(), f.length(), f.height(), window, f.reversible() ? "reversible" : "A->B only",
                            requires(t));
                } else if (t instanceof VisitTask v) {
                    out.printf(Locale.ROOT, "  %-14s %-7s %-18s %-18s %8s %8.1f  %-20s %s%s%n",
                            v.id(), "visit", v.at(), "", "", v.height(), window, String.format(Locale.ROOT, "%.1f s", v.duration()),
                            requires(t));
                } else if (t instanceof TrackTask k) {
                    out.printf(Locale.ROOT, "  %-14s %-7s %-18s %-18s %8s %8s  %-20s %s%s%n",
                            k.id(), "track", k.at(), "", "", "", window,
                            String.format(Locale.ROOT, "target %.1f-%.1f m/s", k.targetMinSpeed(), k.targetMaxSpeed()), requires(t));
                }
            }
        }
    }

    private static String requires(Task t) {
        return t.requires().isNone() ? "" : ", requires " + t.requires().describe();
    }

    private static String window(TimeWindow w) {
        if (w.delay().seconds() <= 0 && !w.hasDeadline()) {
            return "-";
        }
        return String.format(Locale.ROOT, "[%.1f, %s]", w.delay().seconds(),
                w.hasDeadline() ? String.format(Locale.ROOT, "%.1f", w.deadline().seconds()) : "-");
    }
}
