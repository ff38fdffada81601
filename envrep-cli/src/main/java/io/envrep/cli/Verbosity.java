package io.envrep.cli;

import picocli.CommandLine.Option;

/** The {@code --verbose} option every command takes (a picocli mixin); {@link Main} reads it. */
final class Verbosity {

    @Option(names = "--verbose", description = "print stack traces with errors")
    boolean verbose;

    /**
     * Whether stderr is a terminal (where progress goes): on Linux by what file descriptor 2 refers to; elsewhere,
     * as a guess, whether the JVM has a console (which asks of stdin and stdout, not stderr).
     */
    static boolean stderrIsTerminal() {
        java.nio.file.Path fd = java.nio.file.Path.of("/proc/self/fd/2");
        try {
            String target = java.nio.file.Files.readSymbolicLink(fd).toString();
            return target.startsWith("/dev/pts/") || target.startsWith("/dev/tty") || target.equals("/dev/console");
        } catch (java.io.IOException | UnsupportedOperationException | SecurityException e) {
            return System.console() != null;
        }
    }
}
