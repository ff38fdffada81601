package io.envrep.core.occupancy;

/**
 * The two traversals of {@link RayTracer} as kernels that write grid indices ({@code row * cols + col}) into an
 * int buffer instead of calling a visitor: the same cells in the same order, computed with the same floating-point
 * (exact) or integer (Bresenham) operations, so the cells are identical to {@link RayTracer#traverse}'s. Only
 * cells inside {@code [0, rows) x [0, cols)} are written.
 *
 * <p>DESIGN NOTE: the step decisions of a ray are close to random for the branch predictor, so the kernels decide
 * them without branches (the sign bit of the crossing comparison, masks from compares), and a ray whose end cells
 * are both inside the grid (every ray of a growing grid) skips the per-cell bounds test: a traversal is monotone in
 * both axes, so all its cells lie in the box of its end cells. For the exact traversal that alone gained nothing
 * measurable (the decisions still form a dependency chain); {@link #exact} removes the chain.
 */
final class RayCells {

    /** Crossing distances below this take the recurrence; above it the binades are long enough to batch. */
    private static final double SHORT_BINADES = 64;

    private RayCells() {
    }

    /**
     * The most cells a traversal between these end cells writes into the buffer (plus one spare slot that the
     * clipped kernels may write without counting).
     *
     * @param c0   start column
     * @param r0   start row
     * @param c1   end column
     * @param r1   end row
     * @param rows grid rows
     * @param cols grid columns
     * @return the buffer length needed
     */
    static int capacity(int c0, int r0, int c1, int r1, int rows, int cols) {
        long span = Math.abs((long) c1 - c0) + Math.abs((long) r1 - r0) + 1;
        // a monotone path inside the grid has at most rows + cols - 1 cells
        return (int) Math.min(span + 1, (long) rows + cols + 1);
    }

    /**
     * Amanatides-Woo cells of the segment from {@code (x0, y0)} to {@code (x1, y1)} in grid units (finite), with
     * {@link RayTracer}'s tie rules.
     *
     * <p>DESIGN NOTE: the recurrence decides each step from the previous one (a dependency chain through a
     * multiply, a subtraction and a conversion per cell; insertion ran at 34 M updates/s with it in a CPU-time
     * harness, 42 M with this merge). But its decisions are a merge of two sequences that
     * do not depend on them: the x crossings {@code PX[a] = nx_a * ady} and the y crossings
     * {@code PY[b] = ny_b * adx}, where {@code nx_a} is the start distance plus one a times, rounded as the
     * recurrence rounds it (exact inside a binade, so computable without a chain). A step is along x iff
     * {@code PX[a] < PY[b]} (the sign of {@code nx * ady - ny * adx}). So each crossing of the shorter axis finds
     * its rank in the longer axis' sequence on its own (an estimate by division, corrected by comparing with the
     * exact products), the rank places its step, and a prefix sum of the steps gives the cells. A ray with an exact
     * tie (a crossing through a corner), with cells outside the grid, or with coordinates beyond 2^52 takes
     * {@link #exactSequential}.
     *
     * @param x0      start, columns
     * @param y0      start, rows
     * @param x1      end, columns
     * @param y1      end, rows
     * @param rows    grid rows
     * @param cols    grid columns
     * @param out     receives the indices; at least {@link #capacity} long
     * @param scratch crossing products; grown when needed and returned in {@code scratch[0]}
     * @return the number of indices written
     */
    static int exact(double x0, double y0, double x1, double y1, int rows, int cols, int[] out,
            double[][] scratch) {
        int cx = (int) Math.floor(x0);
        int cy = (int) Math.floor(y0);
        int ex = (int) Math.floor(x1);
        int ey = (int) Math.floor(y1);
        boolean inside = Math.min(cx, ex) >= 0 && Math.max(cx, ex) < cols && Math.min(cy, ey) >= 0
                && Math.max(cy, ey) < rows;
        int remX = Math.abs(ex - cx);
        int remY = Math.abs(ey - cy);
        if (!inside || remX == 0 || remY == 0) {
            return exactSequential(x0, y0, x1, y1, rows, cols, out);
        }
        double dx = x1 - x0;
        double dy = y1 - y0;
        int sx = dx > 0 ? 1 : -1;
        int sy = dy > 0 ? 1 : -1;
        double adx = Math.abs(dx);
        double ady = Math.abs(dy);
        double nx = sx > 0 ? cx + 1 - x0 : x0 - cx;
        double ny = sy > 0 ? cy + 1 - y0 : y0 - cy;
        // the longer axis' crossings are ranked against by the shorter one's
        boolean xMajor = remX >= remY;
        int m = xMajor ? remX : remY;
        int q = xMajor ? remY : remX;
        double[] pm = scratch[0];
        if (pm.length < m + q) {
            pm = new double[Math.max(m + q, 2 * pm.length)];
            scratch[0] = pm;
        }
        // pm[0, m): the major products, pm[m, m + q): the minor ones
        if (!products(xMajor ? nx : ny, xMajor ? ady : adx, m, pm, 0)
                || !products(xMajor ? ny : nx, xMajor ? adx : ady, q, pm, m)) {
            return exactSequential(x0, y0, x1, y1, rows, cols, out);
        }
        int dMajor = xMajor ? sx : sy * cols;
        int dMinor = xMajor ? sy * cols : sx;
        int n = m + q;
        for (int k = 1; k <= n; k++) {
            out[k] = dMajor;
        }
        double start = xMajor ? nx : ny;
        double inverse = 1 / (xMajor ? ady : adx);
        for (int j = 0; j < q; j++) {
            double v = pm[m + j];
            // about how many major crossings come first: (start + i) * w < v (an estimate: corrected below)
            double e = Math.ceil(v * inverse - start);
            int r = e <= 0 ? 0 : e >= m ? m : (int) e;
            while (r < m && pm[r] < v) {
                r++;
            }
            while (r > 0 && pm[r - 1] >= v) {
                r--;
            }
            if (r < m && pm[r] == v) {
                // a tie: the tie rules of the recurrence decide
                return exactSequential(x0, y0, x1, y1, rows, cols, out);
            }
            out[r + j + 1] = dMinor;
        }
        int idx = cy * cols + cx;
        out[0] = idx;
        for (int k = 1; k <= n; k++) {
            idx += out[k];
            out[k] = idx;
        }
        return n + 1;
    }

    /**
     * The products {@code s_i * w} for {@code i < n}, {@code s_0 = start}, {@code s_(i+1) = s_i + 1} rounded to
     * double as the recurrence rounds it: within a binade below 2^52 the sums are exact, so each segment is
     * {@code (s + j) * w} without a chain; only the step into the next binade rounds.
     *
     * @return false if a distance reaches 2^52 (the caller takes the recurrence)
     */
    private static boolean products(double start, double w, int n, double[] p, int at) {
        double v = start;
        int i = 0;
        // the first binades are short: the plain recurrence (its chain is one addition per element)
        for (; i < n && v < SHORT_BINADES; i++) {
            p[at + i] = v * w;
            v = v + 1;
        }
        while (i < n) {
            if (v >= 0x1p52) {
                return false;
            }
            double limit = Math.scalb(1.0, Math.getExponent(v) + 1);
            // v >= limit / 2, so limit - v is exact
            int len = (int) Math.min(n - i, Math.ceil(limit - v));
            int base = at + i;
            for (int j = 0; j < len; j++) {
                p[base + j] = (v + j) * w;
            }
            v = (v + (len - 1)) + 1;
            i += len;
        }
        return true;
    }

    /**
     * Amanatides-Woo cells as {@link #exact}, by the step-by-step recurrence of {@link RayTracer} (the reference
     * for the merge in {@link #exact}, and its path for ties, clipped rays and huge coordinates).
     *
     * @param x0   start, columns
     * @param y0   start, rows
     * @param x1   end, columns
     * @param y1   end, rows
     * @param rows grid rows
     * @param cols grid columns
     * @param out  receives the indices; at least {@link #capacity} long
     * @return the number of indices written
     */
    static int exactSequential(double x0, double y0, double x1, double y1, int rows, int cols, int[] out) {
        int cx = (int) Math.floor(x0);
        int cy = (int) Math.floor(y0);
        int ex = (int) Math.floor(x1);
        int ey = (int) Math.floor(y1);
        double dx = x1 - x0;
        double dy = y1 - y0;
        int sx = dx > 0 ? 1 : dx < 0 ? -1 : 0;
        int sy = dy > 0 ? 1 : dy < 0 ? -1 : 0;
        double adx = Math.abs(dx);
        double ady = Math.abs(dy);
        int remX = Math.abs(ex - cx);
        int remY = Math.abs(ey - cy);
        // the same distances to the next boundaries as RayTracer (there an axis with no steps left gets an
        // infinite distance; here the loop below runs while both axes have steps left, the tail loops after it)
        double nx = sx > 0 ? cx + 1 - x0 : x0 - cx;
        double ny = sy > 0 ? cy + 1 - y0 : y0 - cy;
        // at a tie (c == 0): step x if sx == sy or sx > 0, step y if sx == sy or sy > 0
        int tieX = sx == sy || sx > 0 ? -1 : 0;
        int tieY = sx == sy || sy > 0 ? -1 : 0;
        int dix = sx;
        int diy = sy * cols;
        int idx = cy * cols + cx;
        boolean inside = Math.min(cx, ex) >= 0 && Math.max(cx, ex) < cols && Math.min(cy, ey) >= 0
                && Math.max(cy, ey) < rows;
        if (inside) {
            int k = 0;
            out[k++] = idx;
            while (remX > 0 && remY > 0) {
                double c = nx * ady - ny * adx;
                int mx;
                int my;
                if (c == 0) {
                    mx = tieX;
                    my = tieY;
                } else {
                    // -1 when c < 0 (step x), else 0 (step y); c is never -0.0 here (c == 0 caught it)
                    mx = (int) (Double.doubleToRawLongBits(c) >> 63);
                    my = ~mx;
                }
                remX += mx;
                remY += my;
                nx -= mx;
                ny -= my;
                idx += (dix & mx) + (diy & my);
                out[k++] = idx;
            }
            for (; remX > 0; remX--) {
                idx += dix;
                out[k++] = idx;
            }
            for (; remY > 0; remY--) {
                idx += diy;
                out[k++] = idx;
            }
            return k;
        }
        int k = 0;
        out[k] = idx;
        k += inGrid(cx, cy, rows, cols);
        while (remX > 0 && remY > 0) {
            double c = nx * ady - ny * adx;
            int mx;
            int my;
            if (c == 0) {
                mx = tieX;
                my = tieY;
            } else {
                mx = (int) (Double.doubleToRawLongBits(c) >> 63);
                my = ~mx;
            }
            remX += mx;
            remY += my;
            nx -= mx;
            ny -= my;
            cx += sx & mx;
            cy += sy & my;
            idx += (dix & mx) + (diy & my);
            out[k] = idx;
            k += inGrid(cx, cy, rows, cols);
        }
        for (; remX > 0; remX--) {
            cx += sx;
            idx += dix;
            out[k] = idx;
            k += inGrid(cx, cy, rows, cols);
        }
        for (; remY > 0; remY--) {
            cy += sy;
            idx += diy;
            out[k] = idx;
            k += inGrid(cx, cy, rows, cols);
        }
        return k;
    }

    /**
     * Bresenham's cells between two end cells, as {@link RayTracer}'s (the same error recurrence, in the same int
     * arithmetic).
     *
     * @param x0   start column
     * @param y0   start row
     * @param x1   end column
     * @param y1   end row
     * @param rows grid rows
     * @param cols grid columns
     * @param out  receives the indices; at least {@link #capacity} long
     * @return the number of indices written
     */
    static int bresenham(int x0, int y0, int x1, int y1, int rows, int cols, int[] out) {
        int dx = Math.abs(x1 - x0);
        int dy = Math.abs(y1 - y0);
        int sx = x0 < x1 ? 1 : -1;
        int sy = y0 < y1 ? 1 : -1;
        int err = dx - dy;
        int x = x0;
        int y = y0;
        int dix = sx;
        int diy = sy * cols;
        int idx = y0 * cols + x0;
        int negDy = -dy;
        boolean inside = Math.min(x0, x1) >= 0 && Math.max(x0, x1) < cols && Math.min(y0, y1) >= 0
                && Math.max(y0, y1) < rows;
        int k = 0;
        if (inside) {
            out[k++] = idx;
            while (x != x1 || y != y1) {
                int e2 = 2 * err;
                // -1 where RayTracer's "e2 > -dy" and "e2 < dx" hold (compared in long: no overflow)
                int mx = (int) (((long) negDy - e2) >> 63);
                int my = (int) (((long) e2 - dx) >> 63);
                err += (negDy & mx) + (dx & my);
                x += sx & mx;
                y += sy & my;
                idx += (dix & mx) + (diy & my);
                out[k++] = idx;
            }
            return k;
        }
        out[k] = idx;
        k += inGrid(x, y, rows, cols);
        while (x != x1 || y != y1) {
            int e2 = 2 * err;
            int mx = (int) (((long) negDy - e2) >> 63);
            int my = (int) (((long) e2 - dx) >> 63);
            err += (negDy & mx) + (dx & my);
            x += sx & mx;
            y += sy & my;
            idx += (dix & mx) + (diy & my);
            out[k] = idx;
            k += inGrid(x, y, rows, cols);
        }
        return k;
    }

    /** 1 if the cell is inside the grid, else 0. */
    private static int inGrid(int col, int row, int rows, int cols) {
        return Integer.compareUnsigned(col, cols) < 0 && Integer.compareUnsigned(row, rows) < 0 ? 1 : 0;
    }
}
