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
            InputStream in = b0 == 0x1f && b1 == 0x8b ? new GZIPInputStream(raw, 1 << 16) : raw;
            try (BufferedReader reader = new BufferedReader(new InputStreamReader(in, StandardCharsets.US_ASCII),
                    1 << 16)) {
                return read(reader, log.toString(), rangeMax, consumer);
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
        while ((line = reader.readLine()) != null) {
            lineNo++;
            if (!line.startsWith("FLASER")) {
                continue;
            }
            String[] t = line.trim().split(" +");
            if (t.length < 2) {
                throw new MapFormatException(source + ": line " + lineNo + ": FLASER without a reading count");
            }
            int n = (int) integer(t[1], source, lineNo, 2);
            if (n < 1 || n > 100_000) {
                throw new MapFormatException(source + ": line " + lineNo + ": reading count " + n
                        + " out of range; expected 1..100000");
            }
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
