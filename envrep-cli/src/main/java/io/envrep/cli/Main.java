package io.envrep.cli;

import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.util.List;
import picocli.CommandLine;

/**
 * Entry point of {@code java -jar envrep-cli.jar}. Exit codes: 0 done, 1 the work failed, 2 usage error, 3 bad
 * input data. Errors are one line on stderr, {@code envrep: <input or option>: <what is wrong>}; {@code --verbose}
 * adds the stack trace.
 */
public final class Main {

    private Main() {
    }

    /**
     * Runs the tool and exits with its exit code.
     *
     * @param args command-line arguments
     */
    public static void main(String[] args) {
        System.exit(run(args, new PrintWriter(System.out, true), new PrintWriter(System.err, true)));
    }

    /**
     * Runs the tool without exiting, for tests and embedding.
     *
     * @param args command-line arguments
     * @param out  standard output
     * @param err  standard error
     * @return the exit code
     */
    public static int run(String[] args, PrintWriter out, PrintWriter err) {
        CommandLine cmd = new CommandLine(new EnvrepCommand());
        // `envrep COMMAND --version` prints the same as `envrep --version`
        for (CommandLine sub : cmd.getSubcommands().values()) {
            sub.getCommandSpec().versionProvider(new VersionProvider());
        }
        cmd.setOut(out);
        cmd.setErr(err);
        cmd.setCaseInsensitiveEnumValuesAllowed(true);
        cmd.setParameterExceptionHandler((ex, arguments) -> {
            err.println("envrep: " + ex.getMessage());
            return CliException.USAGE;
        });
        cmd.setExecutionExceptionHandler((ex, commandLine, parseResult) -> {
            CommandLine.ParseResult leaf = parseResult;
            while (leaf.hasSubcommand()) {
                leaf = leaf.subcommand();
            }
            boolean verbose = leaf.hasMatchedOption("--verbose");
            int code;
            String message;
            if (ex instanceof CliException) {
                code = ((CliException) ex).exitCode();
                message = ex.getMessage();
            } else if (ex instanceof IllegalArgumentException) {
                code = CliException.DATA;
                message = ex.getMessage();
            } else if (ex instanceof java.util.zip.ZipException) {
                code = CliException.DATA;
                message = "corrupt compressed input: " + ex.getMessage();
            } else if (ex instanceof IllegalStateException || ex instanceof UncheckedIOException
                    || ex instanceof java.io.IOException) {
                code = CliException.FAILED;
                message = ex.getMessage();
            } else {
                code = CliException.FAILED;
                message = ex.toString();
            }
            err.println("envrep: " + message);
            if (verbose) {
                ex.printStackTrace(err);
            }
            err.flush();
            return code;
        });
        int code;
        try {
            code = cmd.execute(args);
        } catch (OutOfMemoryError e) {
            err.println("envrep: " + firstInput(cmd, args) + "out of memory; give the JVM more heap (-Xmx) or use a "
                    + "smaller input");
            code = CliException.FAILED;
        }
        out.flush();
        err.flush();
        return code;
    }

    /**
     * The command's first positional argument (its input) and ": ", for a message that cannot otherwise know it
     * (an OutOfMemoryError escapes the command's own handling), or "" if there is none.
     */
    private static String firstInput(CommandLine cmd, String[] args) {
        try {
            CommandLine.ParseResult leaf = cmd.parseArgs(args);
            while (leaf.hasSubcommand()) {
                leaf = leaf.subcommand();
            }
            List<String> values = leaf.matchedPositionals().isEmpty() ? List.of()
                    : leaf.matchedPositionals().get(0).stringValues();
            return values.isEmpty() ? "" : values.get(0) + ": ";
        } catch (RuntimeException | OutOfMemoryError e) {
            return "";
        }
    }
}
