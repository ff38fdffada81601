package io.envrep.core.io;

import io.envrep.core.grid.Pose2D;
import io.envrep.core.occupancy.LaserScan;
import java.io.BufferedInputStream;
import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Objects;
import java.util.zip.GZIPInputStream;

/**
 * CARMEN text logs: the {@code FLASER} lines
 * {@code FLASER n r_0 .. r_{n-1} x y theta odom_x odom_y odom_theta ipc_timestamp ipc_hostname logger_timestamp},
 * with the laser pose {@code x y theta}. Beam i points at {@code theta - pi/2 + i * inc}, where the increment is
 * CARMEN's guess from n: {@code pi / (n - n % 2)} (1 degree for 180 or 181 beams, 0.5 degree for 360 or 361).
 * Other lines ({@code ODOM}, {@code PARAM}, {@code NEFF}, comments) are skipped. A {@code .gz} file is read
 * directly (detected by its magic bytes).
 */
public final class CarmenLog {

    /** The most readings a FLASER line may have. */
    private static final int MAX_READINGS = 100_000;
    /** The longest line read (100 000 readings of 20 characters and the other fields fit easily). */
    static final int MAX_LINE_CHARS = 4 << 20;

    /** Receives the scans of a log in order. */
    @FunctionalInterface
    public interface ScanConsumer {
        /**
         * One scan.
         *
         * @param scan the scan
         * @param line its line number in the log
         */
        void accept(LaserScan scan, long line);
    }

    private CarmenLog() {
    }

    /**
     * Reads the FLASER lines of a log file.
     *
     * @param log      the log, plain or gzip
     * @param rangeMax readings at or above this are no-return beams, metres
     * @param consumer receives each scan
     * @return the number of scans
     * @throws IOException        if reading fails
     * @throws MapFormatException if a FLASER line is malformed (the message names the file and line)
     */
    public static long read(Path log, double rangeMax, ScanConsumer consumer) throws IOException {
        Objects.requireNonNull(consumer, "consumer");
        try (InputStream raw = new BufferedInputStream(Files.newInputStream(log), 1 << 16)) {
            raw.mark(2);
            int b0 = raw.read();
            int b1 = raw.read();
            raw.reset();
            try {
                InputStream in = b0 == 0x1f && b1 == 0x8b ? new GZIPInputStream(raw, 1 << 16) : raw;
                try (BufferedReader reader = new BufferedReader(new InputStreamReader(in, StandardCharsets.US_ASCII),
                        1 << 16)) {
                    return read(reader, log.toString(), rangeMax, consumer);
                }
            } catch (java.util.zip.ZipException | java.io.EOFException e) {
                throw new MapFormatException(log + ": corrupt or truncated compressed log: " + (e.getMessage() == null
                        ? "it ends early" : e.getMessage()));
            }
        }
    }

    /**
     * Reads the FLASER lines of a log.
     *
     * @param reader   the log text
     * @param source   its name, for messages
     * @param rangeMax readings at or above this are no-return beams, metres
     * @param consumer receives each scan
     * @return the number of scans
     * @throws IOException        if reading fails
     * @throws MapFormatException if a FLASER line is malformed
     */
    public static long read(BufferedReader reader, String source, double rangeMax, ScanConsumer consumer)
            throws IOException {
        String line;
        long lineNo = 0;
        long scans = 0;
        Lines lines = new Lines(reader, source);
        while ((line = lines.next(lineNo + 1)) != null) {
            lineNo++;
            String text = line.strip();
            if (!text.startsWith("FLASER")) {
                continue;
            }
            String[] t = text.split("[ \t]+");
            if (!t[0].equals("FLASER")) {
                continue;
            }
            if (t.length < 2) {
                throw new MapFormatException(source + ": line " + lineNo + ": FLASER without a reading count");
            }
            long count = integer(t[1], source, lineNo, 2);
            if (count < 1 || count > MAX_READINGS) {
                throw new MapFormatException(source + ": line " + lineNo + ": reading count " + count
                        + " out of range; expected 1.." + MAX_READINGS);
            }
            int n = (int) count;
            if (t.length != n + 11) {
                throw new MapFormatException(source + ": line " + lineNo + ": FLASER with " + n + " readings needs "
                        + (n + 11) + " fields, got " + t.length);
            }
            float[] ranges = new float[n];
            for (int i = 0; i < n; i++) {
                ranges[i] = (float) number(t[2 + i], source, lineNo, 3 + i);
            }
            double x = number(t[n + 2], source, lineNo, n + 3);
            double y = number(t[n + 3], source, lineNo, n + 4);
            double theta = number(t[n + 4], source, lineNo, n + 5);
            double increment = Math.PI / (n - n % 2 == 0 ? 1 : n - n % 2);
            consumer.accept(new LaserScan(new Pose2D(x, y, theta), -Math.PI / 2, increment, ranges, rangeMax), lineNo);
            scans++;
        }
        return scans;
    }

    /**
     * The lines of a log, read in blocks (not a character at a time), each refused once it passes
     * {@link #MAX_LINE_CHARS}: a log without line breaks would otherwise be read whole into one string.
     */
    private static final class Lines {
        private final BufferedReader reader;
        private final String source;
        private final char[] block = new char[1 << 16];
        private int at;
        private int end;
        private boolean skipLineFeed;

        Lines(BufferedReader reader, String source) {
            this.reader = reader;
            this.source = source;
        }

        /** The next line without its terminator ({@code \n}, {@code \r\n} or {@code \r}), or null at the end. */
        String next(long lineNo) throws IOException {
            StringBuilder line = null;
            while (true) {
                if (at == end) {
                    end = reader.read(block, 0, block.length);
                    at = 0;
                    if (end <= 0) {
                        end = 0;
                        return line == null ? null : line.toString();
                    }
                }
                if (skipLineFeed) {
                    skipLineFeed = false;
                    if (block[at] == '\n') {
                        at++;
                        continue;
                    }
                }
                int from = at;
                while (at < end && block[at] != '\n' && block[at] != '\r') {
                    at++;
                }
                if (line == null) {
                    line = new StringBuilder();
                }
                if (line.length() + (at - from) > MAX_LINE_CHARS) {
                    throw new MapFormatException(source + ": line " + lineNo + ": longer than " + MAX_LINE_CHARS
                            + " characters; a FLASER line of " + MAX_READINGS + " readings is far shorter");
                }
                line.append(block, from, at - from);
                if (at < end) {
                    skipLineFeed = block[at] == '\r';
                    at++;
                    return line.toString();
                }
            }
        }
    }

    private static double number(String s, String source, long line, int field) {
        try {
            double v = Double.parseDouble(s);
            if (!Double.isFinite(v)) {
                throw new NumberFormatException();
            }
            return v;
        } catch (NumberFormatException e) {
            throw new MapFormatException(source + ": line " + line + ", field " + field + ": '" + s
                    + "' is not a finite number");
        }
    }

    private static long integer(String s, String source, long line, int field) {
        try {
            return Long.parseLong(s);
        } catch (NumberFormatException e) {
            throw new MapFormatException(source + ": line " + line + ", field " + field + ": '" + s
                    + "' is not an integer reading count");
        }
    }
}
