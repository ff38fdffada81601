package io.envrep.core.io;

/**
 * A malformed or inconsistent map file. The message names the file, where in it (line or byte offset) and what was
 * expected. Extends {@link IllegalArgumentException}, so callers that treat bad input alike need nothing special.
 */
public final class MapFormatException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    /**
     * A new exception.
     *
     * @param message the full message: file, location, problem, expectation
     */
    public MapFormatException(String message) {
        super(message);
    }
}
