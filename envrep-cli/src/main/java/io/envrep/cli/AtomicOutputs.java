package io.envrep.cli;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.security.SecureRandom;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Writes a set of output files all or nothing: each is written to a temporary file in its target folder, and only
 * when every one is complete are they renamed into place (existing targets are moved aside first and restored if a
 * rename fails). On any failure the temporary files are deleted and the targets are left as they were.
 */
final class AtomicOutputs {

    /** Writes the content of one output. */
    @FunctionalInterface
    interface Content {
        void writeTo(OutputStream out) throws IOException;
    }

    private static final SecureRandom RANDOM = new SecureRandom();

    private final Map<Path, Content> outputs = new LinkedHashMap<>();

    /**
     * Adds an output.
     *
     * @param target  the final path
     * @param content what to write
     * @return this
     */
    AtomicOutputs add(Path target, Content content) {
        for (Path other : outputs.keySet()) {
            if (identity(other).equals(identity(target))) {
                throw new CliException(CliException.USAGE, target + ": named for two outputs; expected a file of its "
                        + "own for each");
            }
        }
        outputs.put(target, content);
        return this;
    }

    /**
     * Where a path points, for telling two outputs apart: its folder's real path (links followed) if the folder
     * exists, else the normalised absolute one, and its file name.
     */
    private static Path identity(Path target) {
        Path absolute = target.toAbsolutePath();
        Path parent = absolute.getParent();
        try {
            return parent == null ? absolute : parent.toRealPath().resolve(absolute.getFileName());
        } catch (IOException e) {
            return absolute.normalize();
        }
    }

    /** What went wrong, in words, without the exception's class or the temporary file's name. */
    private static String reason(IOException ex) {
        if (ex instanceof java.nio.file.AccessDeniedException) {
            return "permission denied";
        }
        if (ex instanceof java.nio.file.NoSuchFileException) {
            return "no such file or folder, or the folder does not take new files";
        }
        if (ex instanceof java.nio.file.FileSystemException && ((java.nio.file.FileSystemException) ex).getReason()
                != null) {
            return ((java.nio.file.FileSystemException) ex).getReason();
        }
        return ex.getMessage() != null ? ex.getMessage() : ex.getClass().getSimpleName();
    }

    /**
     * Writes every output, then renames them into place.
     *
     * @return the paths written, in the order added
     * @throws CliException FAILED if any write or rename fails (nothing is left behind)
     */
    List<Path> commit() {
        for (Path target : outputs.keySet()) {
            if (Files.isDirectory(target)) {
                throw new CliException(CliException.USAGE, target + ": is a folder; expected the path of a file to "
                        + "write");
            }
            Path parent = target.toAbsolutePath().getParent();
            if (parent != null && !Files.isDirectory(parent)) {
                prepareFolder(parent, target.toString());
            }
        }
        Map<Path, Path> temps = new LinkedHashMap<>();
        Path writing = null;
        try {
            for (Map.Entry<Path, Content> e : outputs.entrySet()) {
                Path target = e.getKey();
                writing = target;
                Path dir = target.toAbsolutePath().getParent();
                Path temp = newTemporaryFile(dir, "." + shortName(target), ".tmp");
                temps.put(target, temp);
                try (OutputStream out = Files.newOutputStream(temp)) {
                    e.getValue().writeTo(out);
                }
            }
            writing = null;
            return renameAll(temps);
        } catch (IOException ex) {
            deleteTemps(temps);
            throw new CliException(CliException.FAILED, (writing == null ? "cannot put the outputs in place: "
                    : writing + ": cannot write: ") + reason(ex), ex);
        } catch (RuntimeException | Error ex) {
            // a writer refused its data (for example a picture too large): leave nothing behind either
            deleteTemps(temps);
            throw ex;
        }
    }

    /**
     * Renames every temporary file onto its target. Targets that existed are first moved aside; if any rename fails,
     * the new files are removed and the old ones put back, so the targets end as they began.
     */
    private static List<Path> renameAll(Map<Path, Path> temps) throws IOException {
        Map<Path, Path> backups = new LinkedHashMap<>();
        List<Path> written = new ArrayList<>();
        try {
            for (Path target : temps.keySet()) {
                if (Files.exists(target)) {
                    Path backup = newTemporaryFile(target.toAbsolutePath().getParent(), "." + shortName(target),
                            ".old");
                    Files.move(target, backup, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
                    backups.put(target, backup);
                }
            }
            for (Map.Entry<Path, Path> e : temps.entrySet()) {
                Files.move(e.getValue(), e.getKey(), StandardCopyOption.ATOMIC_MOVE);
                written.add(e.getKey());
            }
        } catch (IOException ex) {
            for (Path target : written) {
                try {
                    Files.deleteIfExists(target);
                } catch (IOException e) {
                    ex.addSuppressed(e);
                }
            }
            for (Map.Entry<Path, Path> b : backups.entrySet()) {
                try {
                    Files.move(b.getValue(), b.getKey(), StandardCopyOption.REPLACE_EXISTING,
                            StandardCopyOption.ATOMIC_MOVE);
                } catch (IOException e) {
                    ex.addSuppressed(e);
                }
            }
            throw ex;
        }
        for (Path backup : backups.values()) {
            Files.deleteIfExists(backup);
        }
        return written;
    }

    /**
     * A new empty file in a folder, named from the prefix and a random number, with the default permissions of a new
     * file (as the umask leaves them, like map_saver's outputs), not the owner-only ones of
     * {@link Files#createTempFile}, since it becomes an output.
     */
    private static Path newTemporaryFile(Path dir, String prefix, String suffix) throws IOException {
        for (int attempt = 0; ; attempt++) {
            Path temp = dir.resolve(prefix + "." + Long.toUnsignedString(RANDOM.nextLong(), 36) + suffix);
            try {
                return Files.createFile(temp);
            } catch (FileAlreadyExistsException e) {
                if (attempt >= 100) {
                    throw e;
                }
            }
        }
    }

    /**
     * The start of a target's file name for its temporary files (at most 32 characters, so that a name near the
     * file system's limit still leaves room for the random part).
     */
    private static String shortName(Path target) {
        String name = target.getFileName().toString();
        return name.length() <= 32 ? name : name.substring(0, 32);
    }

    private static void deleteTemps(Map<Path, Path> temps) {
        for (Path temp : temps.values()) {
            try {
                Files.deleteIfExists(temp);
            } catch (IOException ignored) {
                // best effort: the original failure is what the user needs to see
            }
        }
    }

    /**
     * Refuses outputs that would overwrite an input.
     *
     * @param inputs the files the command read
     * @return this
     * @throws CliException USAGE if an output is one of the inputs
     */
    AtomicOutputs refuseOverwriting(List<Path> inputs) {
        // the same file, whatever the path says: symbolic links, hard links, "..", relative paths
        for (Path target : outputs.keySet()) {
            for (Path input : inputs) {
                if (sameFile(target, input)) {
                    throw new CliException(CliException.USAGE, target + ": refusing to write over an input file");
                }
            }
        }
        return this;
    }

    private static boolean sameFile(Path target, Path input) {
        if (target.toAbsolutePath().normalize().equals(input.toAbsolutePath().normalize())) {
            return true;
        }
        try {
            return Files.exists(target) && Files.exists(input) && Files.isSameFile(target, input);
        } catch (IOException e) {
            throw new CliException(CliException.FAILED, target + ": cannot compare with the input " + input + ": "
                    + e.getMessage(), e);
        }
    }

    /**
     * Checks that a folder can take outputs, creating it (and missing parents) if needed.
     *
     * @param dir    the folder
     * @param option the option that named it, for the error message
     * @throws CliException USAGE if it exists as a non-folder or cannot be created
     */
    static void prepareFolder(Path dir, String option) {
        if (Files.exists(dir) && !Files.isDirectory(dir)) {
            throw new CliException(CliException.USAGE, option + ": " + dir + " exists and is not a folder");
        }
        try {
            Files.createDirectories(dir);
        } catch (IOException ex) {
            throw new CliException(CliException.USAGE, option + ": cannot create folder " + dir + " (" + ex + ")");
        }
        if (!Files.isWritable(dir)) {
            throw new CliException(CliException.USAGE, option + ": folder " + dir + " is not writable");
        }
    }
}
