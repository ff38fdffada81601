package io.envrep.cli;

/**
 * A failure that ends a command with a given exit code and one line on stderr.
 */
final class CliException extends IllegalStateException {
    private static final long serialVersionUID = 1L;

    /** Exit code: the work failed (I/O error, no route, memory guard). */
    static final int FAILED = 1;
    /** Exit code: usage error. */
    static final int USAGE = 2;
    /** Exit code: bad input data. */
    static final int DATA = 3;

    private final int exitCode;

    CliException(int exitCode, String message, Throwable cause) {
        super(message, cause);
        this.exitCode = exitCode;
    }

    CliException(int exitCode, String message) {
        this(exitCode, message, null);
    }

    int exitCode() {
        return exitCode;
    }
}
