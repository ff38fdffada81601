package io.envrep.core.internal;

/**
 * Exact dilation of the obstacle cells by a disc of cell offsets, without a distance transform. A cell collides
 * iff some obstacle cell lies at an offset (dy, dx) with {@code dx^2 + dy^2 < t} (or {@code <= t}). For each row
 * offset dy the largest admissible |dx| is {@code w(dy)}; with {@code h} the horizontal distance (cells, capped at
 * 255) from each cell to the nearest obstacle in its own row, a cell (r, c) collides iff
 * {@code h[r + dy][c] <= w(dy)} for some dy. O(rows * cols * (2R + 1)) for a half-width of R cells, one byte of
 * scratch per cell.
 */
public final class DilationKernel {

    /** The largest half-width in cells this kernel accepts (h is stored in a byte). */
    public static final int MAX_HALF_WIDTH = 254;

    private DilationKernel() {
    }

    /**
     * The half-widths {@code w(dy)} of the disc for {@code dy = 0..R}: the largest {@code dx >= 0} with
     * {@code dx^2 + dy^2 < t} ({@code <= t} when closed), or -1 where there is none.
     *
     * @param threshold the squared radius in cells, {@code t >= 0}
     * @param closed    whether the boundary belongs to the disc
     * @return w(0..R), where R is the last dy with an admissible dx; empty if even dy = dx = 0 is excluded
     */
    public static int[] halfWidths(double threshold, boolean closed) {
        int[] w = new int[MAX_HALF_WIDTH + 2];
        int n = 0;
        for (int dy = 0; dy <= MAX_HALF_WIDTH + 1; dy++) {
            int dx = -1;
            while (dx + 1 <= MAX_HALF_WIDTH + 1 && admissible((double) (dx + 1) * (dx + 1) + (double) dy * dy,
                    threshold, closed)) {
                dx++;
            }
            if (dx < 0) {
                break;
            }
            w[n++] = dx;
        }
        return java.util.Arrays.copyOf(w, n);
    }

    private static boolean admissible(double d2, double threshold, boolean closed) {
        return closed ? d2 <= threshold : d2 < threshold;
    }

    /**
     * Marks every cell within the disc of an obstacle cell.
     *
     * @param codes      cell codes; not modified
     * @param rows       number of rows
     * @param cols       number of columns
     * @param obstacle   256 flags, indexed by unsigned code; not modified
     * @param halfWidths w(0..R) from {@link #halfWidths}, each {@code <= MAX_HALF_WIDTH}; not modified
     * @param out        codes of the result; modified: a colliding cell gets {@code mark}, others keep the input
     * @param mark       the code for colliding cells
     */
    public static void dilate(byte[] codes, int rows, int cols, boolean[] obstacle, int[] halfWidths, byte[] out,
            byte mark) {
        byte[] h = new byte[rows * cols];
        for (int r = 0; r < rows; r++) {
            int o = r * cols;
            int d = 255;
            for (int c = 0; c < cols; c++) {
                d = obstacle[codes[o + c] & 0xFF] ? 0 : Math.min(d + 1, 255);
                h[o + c] = (byte) d;
            }
            d = 255;
            for (int c = cols - 1; c >= 0; c--) {
                int here = h[o + c] & 0xFF;
                d = here == 0 ? 0 : Math.min(d + 1, 255);
                if (d < here) {
                    h[o + c] = (byte) d;
                }
            }
        }
        int radius = halfWidths.length - 1;
        int[] slack = new int[cols];
        for (int r = 0; r < rows; r++) {
            java.util.Arrays.fill(slack, Integer.MAX_VALUE);
            int from = Math.max(0, r - radius);
            int to = Math.min(rows - 1, r + radius);
            for (int rr = from; rr <= to; rr++) {
                int w = halfWidths[Math.abs(rr - r)];
                int o = rr * cols;
                for (int c = 0; c < cols; c++) {
                    slack[c] = Math.min(slack[c], (h[o + c] & 0xFF) - w);
                }
            }
            int o = r * cols;
            for (int c = 0; c < cols; c++) {
                out[o + c] = slack[c] <= 0 || obstacle[codes[o + c] & 0xFF] ? mark : codes[o + c];
            }
        }
    }
}
