package io.envrep.core.io;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.OccupancyValues;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.util.Locale;
import java.util.Objects;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * NumPy {@code .npy} files (format versions 1, 2 and 3) holding 2-D arrays, row 0 = the grid's bottom row (the
 * seed's and ROS's order), as {@code numpy.save} writes and {@code numpy.load} reads:
 * <ul>
 *   <li>{@code uint8} grids: 1 occupied, 0 free, 255 unknown (also used for nav2 costs 0..255);</li>
 *   <li>{@code int8} ROS occupancy values: -1 unknown, 0..100;</li>
 *   <li>{@code float64} fields in metres (little-endian).</li>
 * </ul>
 * Fortran-ordered arrays are read too (transposed into row-major order). The frame (resolution, origin) is not part
 * of the format.
 */
public final class Npy {

    /** Element types envrep reads and writes. */
    public enum DType {
        /** {@code |u1}. */
        UINT8("|u1", 1),
        /** {@code |i1}. */
        INT8("|i1", 1),
        /** {@code <i4} (read only: exact squared distances in golden files). */
        INT32("<i4", 4),
        /** {@code <f8}. */
        FLOAT64("<f8", 8);

        private final String descr;
        private final int size;

        DType(String descr, int size) {
            this.descr = descr;
            this.size = size;
        }
    }

    /**
     * A 2-D array read from a file.
     *
     * @param dtype the element type
     * @param rows  the first dimension
     * @param cols  the second dimension
     * @param bytes the elements, row-major, as bytes ({@code INT8}/{@code UINT8}); null for {@code FLOAT64}
     * @param doubles the elements, row-major ({@code FLOAT64} and {@code INT32}, exactly); null otherwise
     */
    public record Array(DType dtype, int rows, int cols, byte[] bytes, double[] doubles) {
    }

    private static final byte[] MAGIC = {(byte) 0x93, 'N', 'U', 'M', 'P', 'Y'};
    private static final Pattern DESCR = Pattern.compile("'descr'\\s*:\\s*'([^']*)'");
    private static final Pattern FORTRAN = Pattern.compile("'fortran_order'\\s*:\\s*(True|False)");
    private static final Pattern SHAPE = Pattern.compile("'shape'\\s*:\\s*\\(([^)]*)\\)");
    /** How NumPy writes each header key, for messages. */
    private static final java.util.Map<String, String> FORMS = java.util.Map.of(
            "'descr'", "'descr': '<f8', a simple dtype in single quotes; structured dtypes are not read",
            "'fortran_order'", "'fortran_order': False or True",
            "'shape'", "'shape': (rows, cols)");

    private Npy() {
    }

    /**
     * Writes a grid as {@code uint8}: 1 occupied, 0 free, 255 unknown.
     *
     * @param grid the grid; not modified
     * @param out  the destination; written, not closed
     * @throws IOException if writing fails
     */
    public static void writeGrid(OccupancyGrid grid, OutputStream out) throws IOException {
        writeBytes(grid.codesView(), grid.geometry().rows(), grid.geometry().cols(), DType.UINT8, out);
    }

    /**
     * Writes ROS occupancy values as {@code int8}.
     *
     * @param values the values; not modified
     * @param out    the destination; written, not closed
     * @throws IOException if writing fails
     */
    public static void writeValues(OccupancyValues values, OutputStream out) throws IOException {
        writeBytes(values.valuesView(), values.geometry().rows(), values.geometry().cols(), DType.INT8, out);
    }

    /**
     * Writes bytes as a 2-D {@code uint8} or {@code int8} array.
     *
     * @param data  row-major elements; not modified
     * @param rows  rows
     * @param cols  columns
     * @param dtype {@code UINT8} or {@code INT8}
     * @param out   the destination; written, not closed
     * @throws IOException if writing fails
     */
    public static void writeBytes(byte[] data, int rows, int cols, DType dtype, OutputStream out) throws IOException {
        if (dtype.size != 1 || (long) rows * cols != data.length) {
            throw new IllegalArgumentException("expected " + rows + " x " + cols + " one-byte elements, got "
                    + data.length + " of " + dtype);
        }
        writeHeader(dtype, rows, cols, out);
        out.write(data);
    }

    /**
     * Writes a field in metres as {@code float64}.
     *
     * @param values row-major values; not modified
     * @param rows   rows
     * @param cols   columns
     * @param out    the destination; written, not closed
     * @throws IOException if writing fails
     */
    public static void writeDoubles(double[] values, int rows, int cols, OutputStream out) throws IOException {
        Objects.requireNonNull(values, "values");
        if ((long) rows * cols != values.length) {
            throw new IllegalArgumentException("expected " + rows + " x " + cols + " values, got " + values.length);
        }
        writeHeader(DType.FLOAT64, rows, cols, out);
        ByteBuffer buf = ByteBuffer.allocate(1 << 16).order(ByteOrder.LITTLE_ENDIAN);
        for (double v : values) {
            if (!buf.hasRemaining()) {
                out.write(buf.array(), 0, buf.position());
                buf.clear();
            }
            buf.putDouble(v);
        }
        out.write(buf.array(), 0, buf.position());
    }

    /**
     * Reads a 2-D array.
     *
     * @param data   the file's bytes; not modified
     * @param source the file name, for messages
     * @param limits the size limit, checked before the elements are copied
     * @return the array
     * @throws MapFormatException if the file is malformed, not 2-D, of another type, truncated or too large
     */
    public static Array read(byte[] data, String source, ReadLimits limits) {
        for (int i = 0; i < MAGIC.length; i++) {
            if (data.length <= i || data[i] != MAGIC[i]) {
                throw new MapFormatException(source + ": byte " + i + ": not a .npy file; expected the magic "
                        + "\\x93NUMPY");
            }
        }
        if (data.length < 10) {
            throw new MapFormatException(source + ": byte " + data.length + ": truncated header");
        }
        int major = data[6] & 0xFF;
        int headerStart;
        long headerLength;
        if (major == 1) {
            headerLength = (data[8] & 0xFF) | ((data[9] & 0xFF) << 8);
            headerStart = 10;
        } else if (major == 2 || major == 3) {
            if (data.length < 12) {
                throw new MapFormatException(source + ": byte " + data.length + ": truncated header");
            }
            headerLength = ByteBuffer.wrap(data, 8, 4).order(ByteOrder.LITTLE_ENDIAN).getInt() & 0xFFFFFFFFL;
            headerStart = 12;
        } else {
            throw new MapFormatException(source + ": byte 6: format version " + major + " is unknown; expected 1, "
                    + "2 or 3");
        }
        if (headerStart + headerLength > data.length) {
            throw new MapFormatException(source + ": byte " + headerStart + ": header of " + headerLength
                    + " bytes runs past the end of the file");
        }
        String header = new String(data, headerStart, (int) headerLength, StandardCharsets.ISO_8859_1);
        String descr = group(DESCR, header, source, "'descr'");
        boolean fortran = "True".equals(group(FORTRAN, header, source, "'fortran_order'"));
        String[] dims = group(SHAPE, header, source, "'shape'").split(",");
        long[] shape = new long[2];
        int n = 0;
        for (String d : dims) {
            String t = d.trim();
            if (t.isEmpty()) {
                continue;
            }
            if (n == 2 || !t.matches("\\d{1,10}")) {
                throw new MapFormatException(source + ": header: shape (" + String.join(",", dims)
                        + ") is not a 2-D shape; expected (rows, cols)");
            }
            shape[n++] = Long.parseLong(t);
        }
        if (n != 2) {
            throw new MapFormatException(source + ": header: shape has " + n + " dimensions; expected 2 (rows, cols)");
        }
        DType dtype = null;
        for (DType t : DType.values()) {
            if (t.descr.equals(descr) || (t.size == 1 && descr.equals(t.descr.replace('|', '<')))) {
                dtype = t;
            }
        }
        if (dtype == null) {
            throw new MapFormatException(source + ": header: dtype '" + descr + "' is not supported; expected |u1 "
                    + "(uint8 grid or costs), |i1 (int8 ROS values), <i4 (int32) or <f8 (float64 field)");
        }
        limits.check(source + ": header", shape[1], shape[0]);
        int rows = (int) shape[0];
        int cols = (int) shape[1];
        long bodyStart = headerStart + headerLength;
        long need = (long) rows * cols * dtype.size;
        if (data.length - bodyStart < need) {
            throw new MapFormatException(source + ": truncated data: " + rows + " x " + cols + " " + descr + " needs "
                    + need + " bytes after byte " + bodyStart + ", got " + (data.length - bodyStart));
        }
        int count = rows * cols;
        if (dtype == DType.FLOAT64 || dtype == DType.INT32) {
            ByteBuffer b = ByteBuffer.wrap(data, (int) bodyStart, (int) need).order(ByteOrder.LITTLE_ENDIAN);
            double[] v = new double[count];
            for (int i = 0; i < count; i++) {
                v[fortran ? transposed(i, rows, cols) : i] = dtype == DType.INT32 ? b.getInt() : b.getDouble();
            }
            return new Array(dtype, rows, cols, null, v);
        }
        byte[] v = new byte[count];
        for (int i = 0; i < count; i++) {
            v[fortran ? transposed(i, rows, cols) : i] = data[(int) bodyStart + i];
        }
        return new Array(dtype, rows, cols, v, null);
    }

    /**
     * Reads a grid: {@code uint8} codes (1 occupied, 0 free, 255 unknown) or {@code int8} ROS values (converted by
     * {@link OccupancyValues#toGrid()}).
     *
     * @param data       the file's bytes
     * @param source     the file name, for messages
     * @param limits     the size limit
     * @param resolution metres per cell
     * @param origin     the pose of cell (0, 0)'s outer corner
     * @return the grid
     * @throws MapFormatException if the file is not such a grid
     */
    public static OccupancyGrid readGrid(byte[] data, String source, ReadLimits limits, double resolution,
            io.envrep.core.grid.Pose2D origin) {
        Array a = read(data, source, limits);
        GridGeometry g = new GridGeometry(a.rows(), a.cols(), resolution, origin);
        if (a.dtype() == DType.INT8) {
            try {
                return OccupancyValues.of(g, a.bytes()).toGrid();
            } catch (IllegalArgumentException e) {
                throw new MapFormatException(source + ": " + e.getMessage());
            }
        }
        if (a.dtype() != DType.UINT8) {
            throw new MapFormatException(source + ": a " + a.dtype().descr + " array is a field, not a grid; expected "
                    + "uint8 cells (1 occupied, 0 free, 255 unknown) or int8 ROS values");
        }
        for (int i = 0; i < a.bytes().length; i++) {
            int c = a.bytes()[i] & 0xFF;
            if (c != CellState.FREE.code() && c != CellState.OCCUPIED.code() && c != CellState.UNKNOWN.code()) {
                throw new MapFormatException(source + ": element " + i + " (row " + (i / a.cols()) + ", col "
                        + (i % a.cols()) + ") is " + c + "; expected 0 (free), 1 (occupied) or 255 (unknown)");
            }
        }
        // validated above, and the array is ours
        return io.envrep.core.internal.GridAccess.factory().grid(g, a.bytes());
    }

    private static int transposed(int i, int rows, int cols) {
        // element i of a column-major array is (row i % rows, col i / rows)
        return (i % rows) * cols + (i / rows);
    }

    private static String group(Pattern p, String header, String source, String key) {
        Matcher m = p.matcher(header);
        if (!m.find()) {
            String shown = header.trim().length() <= 120 ? header.trim() : header.trim().substring(0, 117) + "...";
            String bare = key.substring(1, key.length() - 1);
            if (header.contains(bare)) {
                // there, but not as NumPy writes it
                throw new MapFormatException(source + ": header: " + key + " is not in NumPy's form ("
                        + FORMS.get(key) + ") in " + shown);
            }
            throw new MapFormatException(source + ": header: missing " + key + " in " + shown);
        }
        return m.group(1);
    }

    private static void writeHeader(DType dtype, int rows, int cols, OutputStream out) throws IOException {
        String dict = String.format(Locale.ROOT, "{'descr': '%s', 'fortran_order': False, 'shape': (%d, %d), }",
                dtype.descr, rows, cols);
        int total = 10 + dict.length() + 1;
        int pad = (64 - total % 64) % 64;
        StringBuilder h = new StringBuilder(dict);
        for (int i = 0; i < pad; i++) {
            h.append(' ');
        }
        h.append('\n');
        byte[] hb = h.toString().getBytes(StandardCharsets.ISO_8859_1);
        out.write(MAGIC);
        out.write(1);
        out.write(0);
        out.write(hb.length & 0xFF);
        out.write((hb.length >> 8) & 0xFF);
        out.write(hb);
    }
}
