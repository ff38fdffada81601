package io.envrep.core.occupancy;

/**
 * The two traversals of {@link RayTracer} as kernels without a visitor, computed with the same floating-point
 * (exact) or integer (Bresenham) operations, so the cells are identical to {@link RayTracer#traverse}'s: either
 * grid indices ({@code row * cols + col}) in an int buffer, only cells inside {@code [0, rows) x [0, cols)} written
 * ({@link #exactSequential}, {@link #bresenham}), or, for a ray whose end cells are both inside the grid, runs of
 * cells along the ray's major axis, one per line of the minor axis ({@link #exactBreaks}, {@link #bresenhamBreaks}).
 *
 * <p>DESIGN NOTE: the step decisions of a ray are close to random for the branch predictor, so the kernels decide
 * them without branches (the sign bit of the crossing comparison, masks from compares). A traversal is monotone in
 * both axes, so all its cells lie in the box of its end cells: a ray whose box misses the grid is not walked, one
 * that has left the grid stops there, and a ray whose end cells are both inside the grid (every ray of a growing
 * grid) goes to the run kernels, which need no bounds test and, for the exact traversal, no dependency chain
 * through the step decisions. The cell-by-cell kernels serve clipped rays and the rays {@link #exactBreaks}
 * refuses.
 */
final class RayCells {

    /** The most major cells {@link #exactBreaks} takes: its fixed-point crossings stay below {@code 2^62}. */
    static final int MAX_FIXED_CELLS = 1 << 29;

    /** The most minor steps {@link #bresenhamBreaks} takes in fixed point: {@code q^2 < 2^31}. */
    static final int MAX_FIXED_BRESENHAM_STEPS = 46_340;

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
     * Amanatides-Woo cells of a segment whose end cells both lie in the grid, as runs along its major axis (x if
     * {@code |ex - cx| >= |ey - cy|} in end cells, else y), with {@link RayTracer}'s decisions: run {@code j}, for
     * {@code j} in {@code [0, q]}, is the {@code j}-th line of the minor axis from the start cell, and covers the
     * major offsets {@code breaks[j] .. breaks[j + 1]} (inclusive) from the start cell, {@code breaks[0] = 0},
     * {@code breaks[q + 1] = m}, where m and q are the major and minor cell counts. O(q).
     *
     * <p>DESIGN NOTE: the recurrence ({@link #exactSequential}) decides each step from the previous one: a step is
     * along the major axis iff {@code PX[a] < PY[b]}, {@code PX[a] = fl(X_a * w)} the a-th major crossing ({@code X_a}
     * the start distance plus one a times, rounded as the recurrence rounds it, {@code w} the minor extent) and
     * {@code PY[b]} the b-th minor one. So the minor crossing b starts its run at its rank
     * {@code #{a < m : PX[a] < PY[b]}}, which is {@code ceil(t)} for {@code t = PY[b] / w - X_0} (clamped to
     * {@code [0, m]}) unless t is within a rounding tolerance of an integer:
     * {@code |X_a - (X_0 + a)| <= 2^-51 (a + 1)}, a product or quotient is off by a relative {@code 2^-52}, so
     * {@code 2^-47 (m + q + 4)} bounds every error of t computed in floating point ({@code fl(Y_b W (1 / w)) - X_0},
     * {@code Y_b} the minor crossings rounded as the recurrence rounds them, W the major extent), and t farther than
     * that from an integer decides every comparison as exact arithmetic would, strictly (no tie). Such a crossing (rare
     * but for dyadic coordinates: a corner or a near-corner) makes the ray take {@link #exactSequential}. The kernel
     * computes t in fixed point, {@code T_b = T_0 + b D} with 32 fraction bits, {@code T_0} and {@code D = W / w}
     * truncated and the sum exact. Against the floating-point t that adds, in units of {@code 2^-32}: below
     * {@code b + 1} for the truncations, {@code (m + 2) 2^-20} for the rounding of D (since
     * {@code (q - 1) D <= m + 2}), and {@code 3 (m + 2) 2^-19} for taking {@code Y_0 + b} for {@code Y_b} (they differ
     * by at most {@code 2^-51 (b + 1)}, times D); a tolerance of {@code 2 q + 16 + (m + q + 8) / 2^12} units covers
     * these and twice the floating-point bound (the floating-point t is computed with errors far below that bound, so
     * twice it covers the distance from the fixed-point t to the exact decision). For {@code b = 0} only the truncation
     * of {@code T_0} counts, so q = 1, where D may be unbounded, is covered too. Rays of more than
     * {@link #MAX_FIXED_CELLS} major cells (fixed point beyond {@code 2^62}) are refused. The loop has no
     * floating-point operation: the breaks of the benchmark's beams took 13.0-13.4 against 14.9-15.1 ms with the
     * floating-point t it replaced (interleaved in one JVM, medians of 40), the whole insertion 80.8-82.1 against
     * 83.0-83.9 ms a log (medians of 60), the same runs, and 12 M seeded random rays (long, near the axes, on cell
     * edges, dyadic: the generator of the slow RunKernelStressTest, which checks 4 M) gave the cells of
     * {@link #exactSequential} wherever taken. Earlier, for the floating-point t, measured on the benchmark's 163 800
     * beams (a stand-alone loop, median of 25): 16-18 ms; 52-57 ms with the merge this replaced, which found each rank
     * from an estimate corrected against an array of the major crossings (30 ms of that to fill the array); 55-83 ms
     * with the crossings of a correction computed on the fly from a table of binades. (Earlier, in a CPU-time harness,
     * insertion ran at 34 M updates/s with the recurrence and 42 M with that merge.) The floor by a conversion and the
     * tolerance test by one comparison took 16.9-17.2 against 20.4-20.5 ms (interleaved in one JVM, medians of 60),
     * against {@code Math.floor}, a clamp of t to {@code [-0.5, m + 0.5]} and two comparisons; the results are the same
     * but for rays refused where t is within the tolerance of -1 (start on a corner), which go cell by cell. Then the
     * floor by rounding against {@code 1.5 * 2^52}, with no conversion between double and long: 15.8-16.4 against
     * 18.9-19.0 ms (21.6-22.2 against 24.7-24.9 in a noisier run), the same runs. Then the two floors compared as one
     * unsigned test of the fraction of {@code t - tolerance}, and no clamp to m (an accepted break cannot exceed it,
     * see the loop): the whole exact insertion 47.8-67.7 against 51.1-69.8 ms a log in six rounds of 30 logs
     * interleaved in one JVM (the machine's speed changed between rounds; five rounds faster, one equal), the same
     * updates; the slow RunKernelStressTest passes.
     *
     * @param x0     start, columns
     * @param y0     start, rows
     * @param x1     end, columns
     * @param y1     end, rows
     * @param breaks receives the q + 2 run bounds; at least {@link #capacity} long
     * @return q, the number of minor steps, or -1 if the ray needs {@link #exactSequential}
     */
    static int exactBreaks(double x0, double y0, double x1, double y1, int[] breaks) {
        return exactBreaks(x0, y0, (int) Math.floor(x0), (int) Math.floor(y0), x1, y1, (int) Math.floor(x1),
                (int) Math.floor(y1), breaks);
    }

    /**
     * {@link #exactBreaks(double, double, double, double, int[])} with the start and end cells given (the floors of
     * the coordinates), as a scan's beams share their start.
     *
     * @param x0     start, columns
     * @param y0     start, rows
     * @param cx     {@code floor(x0)}
     * @param cy     {@code floor(y0)}
     * @param x1     end, columns
     * @param y1     end, rows
     * @param ex     {@code floor(x1)}
     * @param ey     {@code floor(y1)}
     * @param breaks receives the q + 2 run bounds; at least {@link #capacity} long
     * @return q, the number of minor steps, or -1 if the ray needs {@link #exactSequential}
     */
    static int exactBreaks(double x0, double y0, int cx, int cy, double x1, double y1, int ex, int ey,
            int[] breaks) {
        int remX = Math.abs(ex - cx);
        int remY = Math.abs(ey - cy);
        boolean xMajor = remX >= remY;
        int m = xMajor ? remX : remY;
        int q = xMajor ? remY : remX;
        breaks[0] = 0;
        breaks[q + 1] = m;
        if (q == 0) {
            return 0;
        }
        double dx = x1 - x0;
        double dy = y1 - y0;
        double adx = Math.abs(dx);
        double ady = Math.abs(dy);
        double nx = dx > 0 ? cx + 1 - x0 : x0 - cx;
        double ny = dy > 0 ? cy + 1 - y0 : y0 - cy;
        if (m > MAX_FIXED_CELLS) {
            return -1;
        }
        double start = xMajor ? nx : ny;
        double inverse = 1 / (xMajor ? ady : adx);
        double weight = xMajor ? adx : ady;
        // t_j = (u_0 + j) D - start, D = W / w, in fixed point (32 fraction bits): t_0 and D truncated, the sum
        // exact; within `tolerance` units of t_j (see the note) for every j < q. t_0 is in [-1, W] (u_0 <= w) but
        // for a minor extent so small that 1 / w overflows (a subnormal one): then t_0 is NaN, which converts to 0,
        // an integer, or infinite, which saturates to a value whose tolerance window wraps round, so the first
        // test below refuses the ray either way
        double u = xMajor ? ny : nx;
        long t = (long) ((u * weight * inverse - start) * 0x1p32);
        long step = (long) (weight * inverse * 0x1p32);
        long tolerance = 2L * q + 16 + (((long) m + q + 8) >> 12);
        // floor(t) unless t is within the tolerance of an integer (refused): t - tolerance and t + tolerance have
        // one floor iff the fraction of t - tolerance is below 2^32 - 2 tolerance (> 0: tolerance < 2^31 as
        // m <= 2^29); t_j >= -1 (the crossing distance u is >= 0 and start <= 1), so an accepted floor is >= -1
        int span = (int) ((1L << 32) - 2 * tolerance);
        t -= tolerance;
        for (int j = 0; j < q; j++, t += step) {
            if (Integer.compareUnsigned((int) t, span) >= 0) {
                return -1;
            }
            // <= m: minor crossing j < q is not past the end, so exactly t_j <= W - start <= m (the end's major
            // distance beyond the start cell), and t_j = m is an integer, refused; an accepted floor is the exact one
            breaks[j + 1] = (int) (t >> 32) + 1;
        }
        return q;
    }

    /**
     * Amanatides-Woo cells as {@link #exactBreaks}, by the step-by-step recurrence of {@link RayTracer} (the
     * reference for the merge in {@link #exactBreaks}, and the path for ties, clipped rays and huge coordinates).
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
        if (Math.max(cx, ex) < 0 || Math.min(cx, ex) >= cols || Math.max(cy, ey) < 0 || Math.min(cy, ey) >= rows) {
            // the cells lie in the box of the end cells, which misses the grid
            return 0;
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
                // -1 when c < 0 (step x), else 0 (step y); c is never -0.0 here (c == 0 caught it)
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
            if (inGrid(cx, cy, rows, cols) != 0) {
                k++;
            } else if (k > 0) {
                return k;
            }
        }
        for (; remX > 0; remX--) {
            cx += sx;
            idx += dix;
            out[k] = idx;
            if (inGrid(cx, cy, rows, cols) != 0) {
                k++;
            } else if (k > 0) {
                return k;
            }
        }
        for (; remY > 0; remY--) {
            cy += sy;
            idx += diy;
            out[k] = idx;
            if (inGrid(cx, cy, rows, cols) != 0) {
                k++;
            } else if (k > 0) {
                return k;
            }
        }
        return k;
    }

    /**
     * Bresenham's cells between two end cells, as {@link RayTracer}'s: the same error recurrence, in int arithmetic,
     * which takes the values of RayTracer's long terms for end cells within {@link LogOddsGrid#MAX_COORDINATE} of
     * the origin.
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
        if (Math.max(x0, x1) < 0 || Math.min(x0, x1) >= cols || Math.max(y0, y1) < 0 || Math.min(y0, y1) >= rows) {
            return 0;
        }
        int k = 0;
        out[k] = idx;
        k += inGrid(x, y, rows, cols);
        while (x != x1 || y != y1) {
            int e2 = 2 * err;
            // -1 where RayTracer's "e2 > -dy" and "e2 < dx" hold (compared in long: no overflow)
            int mx = (int) (((long) negDy - e2) >> 63);
            int my = (int) (((long) e2 - dx) >> 63);
            err += (negDy & mx) + (dx & my);
            x += sx & mx;
            y += sy & my;
            idx += (dix & mx) + (diy & my);
            out[k] = idx;
            if (inGrid(x, y, rows, cols) != 0) {
                k++;
            } else if (k > 0) {
                return k;
            }
        }
        return k;
    }

    /**
     * Bresenham's cells ({@link #bresenham}) as runs along the major axis (x if {@code m = |dx| >= |dy|}, else y;
     * {@code q} the other count): run {@code j}, for {@code j} in {@code [0, q]}, is the {@code j}-th minor line
     * from the start cell and covers the major offsets {@code breaks[j] .. breaks[j + 1] - 1}. The error recurrence
     * of {@link #bresenham} steps the major axis every time and the minor one after {@code k} major steps
     * {@code floor((2 k q + m - 1) / (2 m))} times in all (by induction on its error term), so run {@code j >= 1}
     * starts at {@code floor((2 j - 1) m / (2 q)) + 1}; these are computed exactly, in fixed point for
     * {@code q <= } {@link #MAX_FIXED_BRESENHAM_STEPS}, else by a running division. O(q).
     *
     * <p>DESIGN NOTE: the running division took four 64-bit divisions a line to set up; the fixed point takes one
     * (the loop is an addition and a shift): Bresenham insertion 79.6 against 84.6 ms and 78.0 against 82.3 ms a
     * log, the two interleaved in one JVM (medians of 60), the same updates (with two divisions, 79.9-80.0 against
     * 84.5). (Two interleaved chains for
     * odd and even j in the division, to halve the carry's dependency chain, had changed nothing measurable:
     * minimum 67-70 against 66-68 ms a log.)
     *
     * @param m      the major cell count
     * @param q      the minor cell count, {@code <= m}
     * @param breaks receives the q + 2 run bounds, {@code breaks[q + 1] = m + 1}
     */
    static void bresenhamBreaks(int m, int q, int[] breaks) {
        breaks[0] = 0;
        breaks[q + 1] = m + 1;
        if (q == 0) {
            return;
        }
        if (q <= MAX_FIXED_BRESENHAM_STEPS && m <= 1 << 30) {
            // (2 j - 1) m / (2 q) in fixed point, 32 fraction bits, m / q and m / (2 q) rounded up (the second is
            // ceil(ceil(2 y) / 2) = ceil(y), y = m / (2 q)): the excess is below j 2^-32 <= 1 / (2 q), so it never
            // reaches the next multiple of 1 / (2 q) and the floors are exact; one division instead of four
            long step = (((long) m << 32) + q - 1) / q;
            long t = (step + 1) >> 1;
            for (int j = 1; j <= q; j++, t += step) {
                breaks[j] = (int) (t >>> 32) + 1;
            }
            return;
        }
        // (2 j - 1) m / (2 q) for j = 1, 2, ...: quotient k and remainder rem of a numerator growing by 2 m
        long den = 2L * q;
        long k = m / den;
        long rem = m % den;
        long stepQuotient = 2L * m / den;
        long stepRemainder = 2L * m % den;
        for (int j = 1; j <= q; j++) {
            breaks[j] = (int) k + 1;
            k += stepQuotient;
            rem += stepRemainder;
            // carry without a branch: all ones if rem >= den
            long carry = ~((rem - den) >> 63);
            rem -= den & carry;
            k -= carry;
        }
    }

    /** 1 if the cell is inside the grid, else 0. */
    private static int inGrid(int col, int row, int rows, int cols) {
        return Integer.compareUnsigned(col, cols) < 0 && Integer.compareUnsigned(row, rows) < 0 ? 1 : 0;
    }
}
