package io.envrep.core.internal;

import java.util.Arrays;
import java.util.concurrent.ForkJoinPool;

/**
 * Exact Manhattan (L1, 4-neighbour brushfire) distance in cells to the nearest seed cell, separably and in the
 * order that lets the min-plus pass vectorise: first, per row, the distance {@code G} to the nearest seed of the
 * same row; then along the columns {@code d(r) = min_r' |r - r'| + G(r')}, by a sweep up and one down over whole
 * rows at a time, which are loops over the columns that C2 vectorises.
 *
 * <p>DESIGN NOTE: the kernel this replaced did the columns first (vertical distances from seed runs) and the
 * min-plus pass along the rows, a chain of dependent steps per row (four rows side by side): 2.4 ns a cell of
 * its 3.7-4.3 ms at 1024^2. This order needs {@code G} per row, which comes from the packed seed bits, one
 * ramp copied per half of each gap between seeds, and a sweep up that writes the output and one down that
 * reads and rewrites it (twice the memory traffic of writing it once). JMH {@code DistanceBenchmark.brushfireL1}
 * on the office maps, the jars before and after, one after the other: at 1024^2 2.89 against 4.10 ms on one
 * thread and 2.98 against 3.49 with a pool of two (which this kernel runs on one worker at that size); but at
 * 4096^2 48.2 against 44.7 ms and 36.6 against 32.3, and at 8192^2 (stand-alone medians of 8, one thread) 187
 * against 113-167 ms, where the second pass's traffic outweighs the vectorised sweeps. One kernel is kept for
 * all sizes: each is below OpenCV's {@code DIST_L1} in docs/benchmarks.md. Bands of rows that each run both
 * passes and then repair their edges from the other bands' results were slower still (at 4096^2 56-71 ms: the
 * repairs reach deep into rooms that span a band edge).
 */
public final class ManhattanKernel {

    /**
     * The parallel kernel takes one worker per this many cells or part of them (so a grid of up to 2^20 cells runs
     * on one). DESIGN NOTE: on the 2-core VM, two strips of an office map against one, the output reused:
     * 1.75-1.96 against 1.80-1.87 ms at 1024^2 (nothing gained: the per-row work of a strip shrinks less than its
     * width), 3.35 against 3.66 ms at 1448^2, 4.6 against 7.0 ms at 2048^2 (medians of 300, 150 and 100).
     */
    private static final long MIN_PARALLEL_CELLS = 1L << 20;

    private ManhattanKernel() {
    }

    /**
     * Exact Manhattan distance in cells to the nearest seed, {@link DistanceKernels#NO_SEED} everywhere when there
     * is no seed. O(rows * cols) time; scratch of {@code rows * cols / 8} bytes of seed bits, two ramps of
     * {@code cols + 1} ints and two ints per column of each strip. With a pool, bands of rows pack the seeds and
     * strips of columns (whole words, one per worker, at most one per {@link #MIN_PARALLEL_CELLS} cells or part of
     * them) run the passes, with the same integers as sequentially.
     *
     * @param codes    cell codes of an occupancy grid (0 free, 1 occupied, 255 unknown), row-major; not modified
     * @param rows     number of rows
     * @param cols     number of columns
     * @param free     whether free cells are seeds
     * @param occupied whether occupied cells are seeds
     * @param unknown  whether unknown cells are seeds
     * @param out      distances in cells, {@code rows * cols}; overwritten
     * @param pool     the pool to run bands and strips on, or null to run sequentially
     * @throws IllegalArgumentException if {@code rows + cols} exceeds {@code 2^29}
     */
    public static void manhattan(byte[] codes, int rows, int cols, boolean free, boolean occupied, boolean unknown,
            int[] out, ForkJoinPool pool) {
        int workers = Bands.workers(pool, (long) rows * cols, MIN_PARALLEL_CELLS);
        manhattan(codes, rows, cols, free, occupied, unknown, out, pool, workers);
    }

    /** The kernel with a given number of bands and strips (for tests: several on small grids). */
    static void manhattan(byte[] codes, int rows, int cols, boolean free, boolean occupied, boolean unknown,
            int[] out, ForkJoinPool pool, int workers) {
        DistanceKernels.requireManhattanFits(rows, cols);
        int words = SeedBits.words(cols);
        long[] bits = new long[rows * words];
        int band = Math.max(1, (rows + workers - 1) / workers);
        Bands.run(pool, rows, band, (r0, r1) -> SeedBits.pack(codes, cols, free, occupied, unknown, bits, r0, r1));
        boolean seeded = false;
        for (int i = 0; i < bits.length && !seeded; i++) {
            seeded = bits[i] != 0;
        }
        if (!seeded) {
            Arrays.fill(out, DistanceKernels.NO_SEED);
            return;
        }
        int strips = Math.min(words, workers);
        Ramps ramps = new Ramps(cols);
        Bands.run(pool, strips, 1, (s0, s1) -> {
            for (int s = s0; s < s1; s++) {
                int c0 = Math.min(cols, (int) ((long) words * s / strips) << 6);
                int c1 = Math.min(cols, (int) ((long) words * (s + 1) / strips) << 6);
                strip(bits, rows, cols, out, c0, c1, ramps);
            }
        });
    }

    /**
     * Columns {@code [c0, c1)}: the sweep up (from the last row) writes {@code min_{r' >= r} r' - r + G(r')} into
     * {@code out}, the sweep down makes it {@code d(r) = min(up(r), d(r - 1) + 1)}, which is the whole minimum.
     * Values stay within {@code rows + cols} ("far", above every real distance), so nothing overflows.
     */
    private static void strip(long[] bits, int rows, int cols, int[] out, int c0, int c1, Ramps ramps) {
        int words = SeedBits.words(cols);
        int width = c1 - c0;
        int far = rows + cols;
        // rows of their own, column c0 at index 0: C2 on JDK 17 vectorises only loops over arrays indexed alike
        int[] row = new int[width];
        int[] carry = new int[width];
        Arrays.fill(carry, far);
        for (int r = rows - 1; r >= 0; r--) {
            rowDistances(bits, r * words, c0, c1, cols, far, row, ramps);
            minPlusOne(row, carry, width);
            System.arraycopy(carry, 0, out, r * cols + c0, width);
        }
        for (int r = 1; r < rows; r++) {
            System.arraycopy(out, r * cols + c0, row, 0, width);
            minPlusOne(row, carry, width);
            System.arraycopy(carry, 0, out, r * cols + c0, width);
        }
    }

    /** {@code carry[u] = min(row[u], carry[u] + 1)} by masks (C2 vectorises it, not {@code Math.min}). */
    private static void minPlusOne(int[] row, int[] carry, int width) {
        for (int u = 0; u < width; u++) {
            int q = carry[u] + 1;
            int d = row[u] - q;
            carry[u] = q + (d & (d >> 31));
        }
    }

    /** {@code up[k] = k} and {@code down[j] = n - j} for {@code n = cols + 1}: the ramps a gap copies. */
    private static final class Ramps {
        final int[] up;
        final int[] down;
        final int n;

        Ramps(int cols) {
            n = cols + 1;
            up = new int[n];
            down = new int[n];
            for (int k = 0; k < n; k++) {
                up[k] = k;
                down[k] = n - k;
            }
        }
    }

    /**
     * {@code g[u - c0]} for {@code u} in {@code [c0, c1)}: the distance to the nearest seed of the row (seeds
     * outside the strip count), {@code far} in a row without seed.
     */
    private static void rowDistances(long[] bits, int o, int c0, int c1, int cols, int far, int[] g,
            Ramps ramps) {
        int left = SeedBits.previousSet(bits, o, c0);
        int c = c0;
        while (true) {
            int s = SeedBits.nextSet(bits, o, c, c1);
            int right = s < c1 ? s : SeedBits.nextSet(bits, o, c1, cols);
            if (right == cols) {
                right = -1;
            }
            gap(g, c0, c, s, left, right, far, ramps);
            if (s == c1) {
                return;
            }
            int e = SeedBits.nextClear(bits, o, s, c1);
            Arrays.fill(g, s - c0, e - c0, 0);
            left = e - 1;
            c = e;
        }
    }

    /**
     * The cells {@code [a, b)} of a gap between the seeds at columns {@code left} and {@code right} (-1: none),
     * into {@code g} from column {@code c0}: {@code u - left} up to the middle (ties to the left),
     * {@code right - u} after it, each a copy of a ramp.
     */
    private static void gap(int[] g, int c0, int a, int b, int left, int right, int far, Ramps ramps) {
        if (a >= b) {
            return;
        }
        if (left < 0 && right < 0) {
            Arrays.fill(g, a - c0, b - c0, far);
            return;
        }
        int split = right < 0 ? b : left < 0 ? a : Math.min(b, Math.max(a, ((left + right) >>> 1) + 1));
        if (split > a) {
            System.arraycopy(ramps.up, a - left, g, a - c0, split - a);
        }
        if (b > split) {
            System.arraycopy(ramps.down, ramps.n - right + split, g, split - c0, b - split);
        }
    }
}
