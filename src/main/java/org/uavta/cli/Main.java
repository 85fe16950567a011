package org.uavta.cli;

import java.io.PrintWriter;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/** Entry point of the {@code uavta} command. */
@Command(name = "uavta", mixinStandardHelpOptions = true, versionProvider = Main.Version.class,
        description = "Mission decomposition, task allocation and replanning for a team of heterogeneous UAVs.",
        subcommands = {RunCommand.class, ServeCommand.class, DecomposeCommand.class, PlanCommand.class, PddlCommand.class, ValidateCommand.class, BenchCommand.class, CommandLine.HelpCommand.class})
public final class Main implements Runnable {

    /** Exit code: the run finished but a mission failed or a problem was unsolvable. */
    public static final int EXIT_FAILED = 1;
    /** Exit code: bad input. */
    public static final int EXIT_BAD_INPUT = 2;
    /** Exit code: an internal error. */
    public static final int EXIT_INTERNAL = 3;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    /** The version the build wrote into {@code org/uavta/version.properties}. */
    static final class Version implements CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() throws java.io.IOException {
            return new String[]{"uavta " + of()};
        }

        /** The project's version, as the build gives it ("unknown" for classes not built by Maven). */
        static String of() throws java.io.IOException {
            java.util.Properties p = new java.util.Properties();
            try (java.io.InputStream in = Main.class.getResourceAsStream("/org/uavta/version.properties")) {
                if (in == null) {
                    return "unknown";
                }
                p.load(in);
            }
            return p.getProperty("version", "unknown");
        }
    }

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }

    /** A configured command line; tests call it with their own writers. */
    public static CommandLine commandLine(PrintWriter out, PrintWriter err) {
        CommandLine cl = new CommandLine(new Main());
        cl.setOut(out);
        cl.setErr(err);
        // a bad flag or value: its message and where to look, without the whole usage text
        cl.setParameterExceptionHandler((ex, args) -> {
            CommandLine cmd = ex.getCommandLine();
            cmd.getErr().println(ex.getMessage());
            cmd.getErr().println("(" + cmd.getCommandSpec().qualifiedName() + " --help lists the options)");
            cmd.getErr().flush();
            return EXIT_BAD_INPUT;
        });
        cl.setExecutionExceptionHandler((ex, cmd, parseResult) -> {
            cmd.getErr().println("uavta: internal error: " + ex);
            if (System.getenv("UAVTA_DEBUG") != null) {
                ex.printStackTrace(cmd.getErr());
            } else {
                cmd.getErr().println("(set UAVTA_DEBUG=1 to see where)");
            }
            cmd.getErr().flush();
            return EXIT_INTERNAL;
        });
        return cl;
    }

    private static PrintWriter systemOut;

    /** Whether the command line writes to this process's standard output (not a test's writer). */
    static boolean usesSystemOut(CommandLine cl) {
        return systemOut != null && cl.getOut() == systemOut;
    }

    /** Runs the command line and exits with its code. */
    public static void main(String[] args) {
        // the command line's own Logback configuration (the library jar ships none that would
        // configure an application's logging); a user's -Dlogback.configurationFile wins
        if (System.getProperty("logback.configurationFile") == null) {
            System.setProperty("logback.configurationFile", "uavta-logback.xml");
        }
        PrintWriter out = new PrintWriter(System.out, true);
        systemOut = out;
        PrintWriter err = new PrintWriter(System.err, true);
        int code = commandLine(out, err).execute(args);
        out.flush();
        err.flush();
        System.exit(code);
    }
}
