package io.envrep.cli;

import picocli.CommandLine.Option;

/** The {@code --verbose} option every command takes (a picocli mixin); {@link Main} reads it. */
final class Verbosity {

    @Option(names = "--verbose", description = "print stack traces with errors")
    boolean verbose;
}
