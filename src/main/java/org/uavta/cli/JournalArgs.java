package org.uavta.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Optional;

import org.uavta.record.Journal;
import org.uavta.json.InvalidInputException;
import org.uavta.operation.Restoration;
import org.uavta.scenario.Scenario;
import picocli.CommandLine.Option;

/**
 * The options {@code run} and {@code serve} share for the operation journal ({@code --journal},
 * {@code --fsync}, {@code --resume}), and what they make of them: the scenario, fresh or restored.
 */
final class JournalArgs {

    @Option(names = "--journal", paramLabel = "FILE", description = "write the operation journal (JSON lines) to FILE, a new file")
    Path journalFile;

    @Option(names = "--fsync", paramLabel = "MS", description = "force the journal to the disk at most every MS ms of wall time; 0: after every entry (default: 1000)")
    long fsyncMillis = Journal.FSYNC_MILLIS;

    @Option(names = "--resume", paramLabel = "JOURNAL", description = {"go on with the operation JOURNAL records (after a crash, a kill or a restart),",
            "appending to it unless --journal names another file; SCENARIO may be left out (the journal holds it)"})
    Path resume;

    /**
     * How a run starts.
     *
     * @param scenario    the scenario (as played, for a resumed run)
     * @param read        the journal read, null for a fresh run
     * @param restoration the run restored from it, null for a fresh run
     */
    record Start(Scenario scenario, Journal.Read read, Restoration restoration) {
    }

    /** The file the journal goes to: {@code --journal}, else the journal resumed; null for none. */
    Path path() {
        return journalFile != null ? journalFile : resume;
    }

    /** The journal opened for appending, or null for none. */
    Journal open() throws IOException {
        return path() == null ? null : Journal.open(path(), fsyncMillis, System::nanoTime);
    }

    /** Whether {@code --fsync} is usable; prints the problem otherwise. */
    private boolean valid(PrintWriter err) {
        if (fsyncMillis < 0) {
            err.println("--fsync: value " + fsyncMillis + " out of range: must be >= 0 ms");
            return false;
        }
        return true;
    }

    /** A fresh run of a scenario already loaded (empty: not loaded), journaled to {@code --journal} (if given). */
    Optional<Start> fresh(Optional<Scenario> s, PrintWriter err) throws IOException {
        if (s.isEmpty() || !valid(err) || !newJournal(journalFile, null, err)) {
            return Optional.empty();
        }
        return Optional.of(new Start(s.get(), null, null));
    }

    /** Whether {@code journalFile} may take a journal: none named, a new or empty file, or the journal resumed. */
    private static boolean newJournal(Path journalFile, Path resume, PrintWriter err) throws IOException {
        if (journalFile != null && Files.isRegularFile(journalFile) && Files.size(journalFile) > 0
                && (resume == null || !Files.isSameFile(journalFile, resume))) {
            err.println("--journal: " + journalFile + " holds the journal of an earlier run: go on with it by --resume "
                    + journalFile + ", or name a new file");
            return false;
        }
        return true;
    }

    /**
     * The scenario of {@code command} (or of the journal, when it resumes without one), the
     * journal read and the run restored from it; empty after printing what is wrong.
     */
    Optional<Start> start(ScenarioCommand command, TRepOption tRep, PrintWriter o, PrintWriter err) throws IOException {
        if (!valid(err)) {
            return Optional.empty();
        }
        Journal.Read read = null;
        if (resume != null) {
            try {
                read = Journal.read(resume);
            } catch (NoSuchFileException e) {
                err.println(resume + ": no such journal");
                return Optional.empty();
            } catch (IOException e) {
                err.println(resume + ": cannot read the journal: " + e.getMessage());
                return Optional.empty();
            } catch (IllegalArgumentException e) {
                err.println(e.getMessage());
                return Optional.empty();
            }
        }
        Scenario s = null;
        if (command.scenarioFile != null || read == null) {
            Optional<Scenario> loaded = command.scenario(tRep);
            if (loaded.isEmpty()) {
                return Optional.empty();
            }
            s = loaded.get();
        } else if (!tRep.valid(err)) {
            return Optional.empty();
        }
        if (!newJournal(journalFile, resume, err)) {
            return Optional.empty();
        }
        if (read == null) {
            return Optional.of(new Start(s, null, null));
        }
        Restoration r;
        try {
            r = Restoration.of(read, Optional.ofNullable(s));
        } catch (InvalidInputException e) {
            e.problems().forEach(err::println);
            return Optional.empty();
        }
        o.println("resume: " + read.entries().size() + " entries of " + resume + " up to "
                + String.format(Locale.ROOT, "%.1f s", read.lastMillis() / 1000.0)
                + (read.cutLine() > 0 ? "; line " + read.cutLine() + " was cut short (a crash mid-write) and is skipped" : ""));
        return Optional.of(new Start(r.scenario(), read, r));
    }
}
