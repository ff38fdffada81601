package io.envrep.core.io;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.Pose2D;
import io.envrep.core.sdf.SignedDistanceField;
import java.io.BufferedReader;
import java.io.BufferedWriter;
import java.io.IOException;
import java.io.Reader;
import java.io.Writer;
import java.math.BigDecimal;
import java.math.RoundingMode;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * The seed lab's CSV format: one grid row per line, values separated by commas, lines ended by {@code \n}, the
 * first line is row 0 (the bottom row, y min). Exactly what {@code numpy.savetxt(name, a, fmt=..., delimiter=",")}
 * writes:
 * <ul>
 *   <li>grids: integers, {@code 1} occupied, {@code 0} free, {@code -1} unknown (the seed has no unknown cells);</li>
 *   <li>fields: {@code %.6f} in metres, correctly rounded (round half to even on the exact binary value, as C's
 *       {@code printf}), {@code inf} / {@code -inf} for infinite values.</li>
 * </ul>
 * The format carries no frame: reading needs the resolution and origin.
 */
public final class SeedCsv {

    private SeedCsv() {
    }

    /**
     * Writes a grid.
     *
     * @param grid the grid; not modified
     * @param out  the destination; written, not closed
     * @throws IOException if writing fails
     */
    public static void writeGrid(OccupancyGrid grid, Writer out) throws IOException {
        Objects.requireNonNull(grid, "grid");
        GridGeometry g = grid.geometry();
        byte[] codes = grid.codesView();
        writeRows(g.rows(), g.cols(), out, i -> {
            int code = codes[i] & 0xFF;
            return code == CellState.UNKNOWN.code() ? "-1" : code == CellState.OCCUPIED.code() ? "1" : "0";
        });
    }

    /**
     * Writes unsigned byte values (for example nav2 costs 0..255) as integers, in the same layout.
     *
     * @param values row-major unsigned bytes; not modified
     * @param rows   number of rows
     * @param cols   number of columns
     * @param out    the destination; written, not closed
     * @throws IOException              if writing fails
     * @throws IllegalArgumentException if {@code values.length != rows * cols}
     */
    public static void writeUnsigned(byte[] values, int rows, int cols, Writer out) throws IOException {
        Objects.requireNonNull(values, "values");
        if ((long) rows * cols != values.length) {
            throw new IllegalArgumentException("values must have rows * cols = " + ((long) rows * cols)
                    + " entries, got " + values.length);
        }
        writeRows(rows, cols, out, i -> Integer.toString(values[i] & 0xFF));
    }

    /**
     * Writes a signed distance field in metres with {@code %.6f}.
     *
     * @param sdf the field; not modified
     * @param out the destination; written, not closed
     * @throws IOException if writing fails
     */
    public static void writeField(SignedDistanceField sdf, Writer out) throws IOException {
        Objects.requireNonNull(sdf, "sdf");
        GridGeometry g = sdf.geometry();
        writeValues(sdf.toMetersArray(), g.rows(), g.cols(), out);
    }

    /**
     * Writes a row-major array of values with {@code %.6f}.
     *
     * @param values row-major values; not modified
     * @param rows   number of rows
     * @param cols   number of columns
     * @param out    the destination; written, not closed
     * @throws IOException              if writing fails
     * @throws IllegalArgumentException if {@code values.length != rows * cols}
     */
    public static void writeValues(double[] values, int rows, int cols, Writer out) throws IOException {
        Objects.requireNonNull(values, "values");
        if ((long) rows * cols != values.length) {
            throw new IllegalArgumentException("values must have rows * cols = " + ((long) rows * cols)
                    + " entries, got " + values.length);
        }
        writeRows(rows, cols, out, i -> formatFixed6(values[i]));
    }

    /** The text of the cell with a row-major index. */
    private interface CellText {
        String of(int index);
    }

    /** One line per row, cells separated by commas, each line ended by a newline (numpy.savetxt's layout). */
    private static void writeRows(int rows, int cols, Writer out, CellText text) throws IOException {
        BufferedWriter w = new BufferedWriter(Objects.requireNonNull(out, "out"), 1 << 16);
        for (int r = 0; r < rows; r++) {
            int offset = r * cols;
            for (int c = 0; c < cols; c++) {
                if (c > 0) {
                    w.write(',');
                }
                w.write(text.of(offset + c));
            }
            w.write('\n');
        }
        w.flush();
    }

    /**
     * Formats a value as C's / Python's {@code "%.6f"}: exactly rounded half to even, {@code -} kept on negative
     * values that round to zero, {@code inf}, {@code -inf} and {@code nan} for non-finite values.
     *
     * @param v the value
     * @return the text
     */
    public static String formatFixed6(double v) {
        if (Double.isNaN(v)) {
            return "nan";
        }
        if (Double.isInfinite(v)) {
            return v > 0 ? "inf" : "-inf";
        }
        String s = new BigDecimal(v).setScale(6, RoundingMode.HALF_EVEN).toPlainString();
        boolean negative = v < 0 || (v == 0 && 1 / v < 0);
        if (negative && s.charAt(0) != '-') {
            s = "-" + s;
        }
        return s;
    }

    /**
     * Reads a grid: integers 1 occupied, 0 free, -1 unknown; every line the same length.
     *
     * @param in       the source; read, not closed
     * @param source   the name of the source, for error messages (a file name)
     * @param resolution metres per cell
     * @param origin   world pose of the outer corner of cell (0, 0)
     * @return the grid, sized by the file
     * @throws IOException              if reading fails
     * @throws IllegalArgumentException if the text is malformed (the message names the source, line and column)
     */
    public static OccupancyGrid readGrid(Reader in, String source, double resolution, Pose2D origin)
            throws IOException {
        return readGrid(in, source, resolution, origin, new ReadLimits(GridGeometry.MAX_CELLS));
    }

    /**
     * Reads a grid, refusing it as soon as it holds more cells than a limit (before the grid is allocated).
     *
     * @param in         the source; read, not closed
     * @param source     the name of the source, for error messages (a file name)
     * @param resolution metres per cell
     * @param origin     world pose of the outer corner of cell (0, 0)
     * @param limits     the largest grid accepted
     * @return the grid, sized by the file
     * @throws IOException              if reading fails
     * @throws IllegalArgumentException if the text is malformed or too large (the message names the source and line)
     */
    public static OccupancyGrid readGrid(Reader in, String source, double resolution, Pose2D origin,
            ReadLimits limits) throws IOException {
        Objects.requireNonNull(limits, "limits");
        Objects.requireNonNull(origin, "origin");
        GridGeometry.of(1, 1, resolution); // validates the resolution before any reading
        BufferedReader reader = new BufferedReader(Objects.requireNonNull(in, "in"), 1 << 16);
        List<byte[]> rows = new ArrayList<>();
        int cols = -1;
        long cells = 0;
        String line;
        int lineNo = 0;
        while ((line = nextLine(reader, source, lineNo + 1)) != null) {
            lineNo++;
            if (lineNo == 1 && line.startsWith("\uFEFF")) {
                // a byte order mark
                line = line.substring(1);
            }
            if (line.isEmpty()) {
                throw new IllegalArgumentException(source + ": line " + lineNo
                        + ": empty line; expected comma-separated cell values 0, 1 or -1");
            }
            String[] parts = line.split(",", -1);
            if (cols < 0) {
                cols = parts.length;
            } else if (parts.length != cols) {
                throw new IllegalArgumentException(source + ": line " + lineNo + ": " + parts.length
                        + " values, expected " + cols + " as on line 1");
            }
            cells += cols;
            if (cells > limits.maxCells()) {
                throw new MapFormatException(source + ": line " + lineNo + ": more than " + limits.maxCells()
                        + " cells, the limit");
            }
            byte[] row = new byte[cols];
            for (int c = 0; c < cols; c++) {
                String v = parts[c].trim();
                switch (v) {
                    case "0":
                        row[c] = (byte) CellState.FREE.code();
                        break;
                    case "1":
                        row[c] = (byte) CellState.OCCUPIED.code();
                        break;
                    case "-1":
                        row[c] = (byte) CellState.UNKNOWN.code();
                        break;
                    default:
                        throw new IllegalArgumentException(source + ": line " + lineNo + ", value " + (c + 1)
                                + ": '" + v + "' is not a cell value; expected 0 (free), 1 (occupied) or -1 (unknown)");
                }
            }
            rows.add(row);
        }
        if (rows.isEmpty()) {
            throw new IllegalArgumentException(source + ": no rows; expected at least one line of cell values");
        }
        GridGeometry sized = new GridGeometry(rows.size(), cols, resolution, origin);
        OccupancyGrid.Builder b = OccupancyGrid.builder(sized);
        byte[] dst = b.codesView();
        for (int r = 0; r < rows.size(); r++) {
            System.arraycopy(rows.get(r), 0, dst, r * cols, cols);
        }
        return b.build();
    }

    /** The next line, or null at the end; text the reader cannot decode is bad data. */
    private static String nextLine(BufferedReader reader, String source, int lineNo) throws IOException {
        try {
            return reader.readLine();
        } catch (java.nio.charset.CharacterCodingException e) {
            // (the reader decodes a block ahead, so the bad byte is on this line or a later one)
            throw new MapFormatException(source + ": at or after line " + lineNo + ": not text in the file's "
                    + "encoding (UTF-8 for the command line); expected comma-separated cell values 0, 1 or -1");
        }
    }
}
