package io.envrep.core.internal;

import io.envrep.core.distance.DistanceMetric;
import io.envrep.core.distance.UnknownCells;
import io.envrep.core.grid.CellState;
import java.util.concurrent.ForkJoinPool;

/**
 * Distance-transform kernels on a flat row-major grid of byte codes. A cell is a <em>seed</em> when
 * {@code seed[code & 0xFF]} is true; every kernel writes, for every cell, a distance to the nearest seed cell
 * centre, or {@link #NO_SEED} when the grid has no seed at all.
 *
 * <p>Inputs are not modified except {@code out}, which is overwritten completely. The kernels assume valid input
 * ({@code out.length == rows * cols}, and for the Euclidean kernel {@code (rows-1)^2 + (cols-1)^2 <=
 * Integer.MAX_VALUE}).
 */
public final class DistanceKernels {

    /** Written to every cell when there is no seed anywhere. */
    public static final int NO_SEED = Integer.MAX_VALUE;

    private DistanceKernels() {
    }

    /**
     * Seed flags per cell code: the obstacle cells ({@code obstacles == true}: occupied, and unknown when unknown
     * cells count as occupied) or the complement ({@code obstacles == false}).
     *
     * @param unknownCells how unknown cells count
     * @param obstacles    which side the seeds are
     * @return 256 flags indexed by unsigned code
     */
    public static boolean[] seedFlags(UnknownCells unknownCells, boolean obstacles) {
        boolean[] seed = new boolean[256];
        seed[CellState.OCCUPIED.code()] = obstacles;
        seed[CellState.FREE.code()] = !obstacles;
        seed[CellState.UNKNOWN.code()] = (unknownCells == UnknownCells.OCCUPIED) == obstacles;
        return seed;
    }

    /**
     * Runs the kernel of a metric, after checking that the Euclidean squared distances fit in an int.
     *
     * @param metric the metric
     * @param codes  cell codes, row-major; not modified
     * @param rows   number of rows
     * @param cols   number of columns
     * @param seed   256 flags, indexed by unsigned code; not modified
     * @param out    squared distances (Euclidean) or distances (brushfire) in cells; modified (overwritten)
     * @param pool   the pool for the Euclidean and Manhattan kernels' bands, or null for sequential (chessboard is
     *               always sequential)
     * @throws IllegalArgumentException if the metric is Euclidean and {@code (rows-1)^2 + (cols-1)^2} exceeds
     *                                  {@code Integer.MAX_VALUE}
     */
    public static void transform(DistanceMetric metric, byte[] codes, int rows, int cols, boolean[] seed, int[] out,
            ForkJoinPool pool) {
        switch (metric) {
            case EUCLIDEAN:
                requireEuclideanFits(rows, cols);
                squaredEuclidean(codes, rows, cols, seed, out, null, pool);
                break;
            case MANHATTAN:
                manhattan(codes, rows, cols, seed, out, pool);
                break;
            case CHESSBOARD:
                chessboard(codes, rows, cols, seed, out);
                break;
            default:
                throw new IllegalArgumentException("unknown metric " + metric);
        }
    }

    /**
     * Exact squared Euclidean distance transform, in squared cells (integers), by the separable algorithm of
     * Meijster, Roerdink and Hesselink (2000): a column pass computing the vertical distance g to the nearest seed,
     * then a row pass taking the lower envelope of the parabolas {@code (x - s)^2 + g(s)^2} with the integer
     * separator {@code Sep(i, u) = (u^2 - i^2 + f(u) - f(i)) div (2 (u - i))}. O(rows * cols) time; scratch of a
     * few {@code cols}-sized int arrays per worker, allocated once and reused for every row.
     *
     * <p>With a pool, the column pass runs in bands of columns and the row pass in bands of rows, one task per band.
     * Every cell is computed by exactly one task with the same integer arithmetic, so the result is identical to
     * the sequential one.
     *
     * @param codes    cell codes, row-major; not modified
     * @param rows     number of rows
     * @param cols     number of columns
     * @param seed     256 flags, indexed by unsigned code; not modified
     * @param out      squared distances; modified (overwritten)
     * @param features if not null, receives for every cell the row-major index of one nearest seed (ties: the
     *                 seed the envelope meets first, and of two seeds in one column the lower row); modified
     * @param pool     the pool to run bands in, or null to run sequentially
     */
    public static void squaredEuclidean(byte[] codes, int rows, int cols, boolean[] seed, int[] out, int[] features,
            ForkJoinPool pool) {
        final int none = rows;
        if (pool == null) {
            RowScratch scratch = new RowScratch(cols);
            boolean seeded = fusedBottomUp(codes, rows, cols, seed, out, none, (lower, upper) -> {
                for (int r = upper; r >= lower; r--) {
                    euclideanRow(codes, rows, cols, seed, out, features, r, scratch);
                }
            });
            if (!seeded) {
                java.util.Arrays.fill(out, NO_SEED);
                if (features != null) {
                    java.util.Arrays.fill(features, -1);
                }
            }
            return;
        }
        Bands.run(pool, cols, COLUMN_BAND, (c0, c1) -> verticalDistances(codes, rows, cols, seed, out, c0, c1));
        if (!anyColumnHasSeed(out, 0, cols, none)) {
            java.util.Arrays.fill(out, NO_SEED);
            if (features != null) {
                java.util.Arrays.fill(features, -1);
            }
            return;
        }
        Bands.run(pool, rows, Math.max(1, ROW_BAND_CELLS / cols),
                (r0, r1) -> euclideanRows(codes, rows, cols, seed, out, features, r0, r1));
    }

    /**
     * Exact squared distance from every cell centre to the nearest seed cell's closed square (the border
     * convention of grid_map_sdf: per axis {@code max(|d| - 0.5, 0)}), stored as 4 times the squared distance in
     * cells so that it stays an integer: a 4-neighbour of a seed gets 1 (0.5 cells), a diagonal neighbour 2, a seed
     * 0.
     *
     * <p>Algorithm: the column pass gives the vertical centre distance g, hence the doubled vertical border
     * distance {@code G = max(2 g - 1, 0)}. In doubled coordinates the horizontal term from column s to column u
     * is {@code (2 |u - s| - 1)^2} for {@code u != s}, a parabola about {@code 2 s + 1} (u right of s) or
     * {@code 2 s - 1} (left of s), and 0 for {@code u == s}. So each row is the lower envelope of parabolas on a
     * doubled axis of {@code 2 cols + 1} points, evaluated at the cell centres, and the minimum with the column's own
     * {@code G(u)^2}. Exact, O(rows * cols).
     *
     * @param codes cell codes, row-major; not modified
     * @param rows  number of rows
     * @param cols  number of columns
     * @param seed  256 flags, indexed by unsigned code; not modified
     * @param out   4 x squared border distances; modified (overwritten)
     * @param pool  the pool to run bands in, or null to run sequentially
     */
    public static void quadrupledSquaredBorder(byte[] codes, int rows, int cols, boolean[] seed, int[] out,
            ForkJoinPool pool) {
        final int none = rows;
        Bands.run(pool, cols, COLUMN_BAND, (c0, c1) -> verticalDistances(codes, rows, cols, seed, out, c0, c1));
        if (!anyColumnHasSeed(out, 0, cols, none)) {
            java.util.Arrays.fill(out, NO_SEED);
            return;
        }
        Bands.run(pool, rows, Math.max(1, ROW_BAND_CELLS / cols), (r0, r1) -> borderRows(out, cols, none, r0, r1));
    }

    /**
     * Checks that exact squared Euclidean distances fit in an int.
     *
     * @param rows number of rows
     * @param cols number of columns
     * @throws IllegalArgumentException if {@code (rows-1)^2 + (cols-1)^2} exceeds {@code Integer.MAX_VALUE}
     */
    public static void requireEuclideanFits(int rows, int cols) {
        long r = rows - 1L;
        long c = cols - 1L;
        if (r * r + c * c > Integer.MAX_VALUE) {
            throw new IllegalArgumentException("grid of " + rows + " x " + cols
                    + " cells is too large for exact squared distances in an int: (rows-1)^2 + (cols-1)^2 "
                    + "must be <= " + Integer.MAX_VALUE + ", got " + (r * r + c * c));
        }
    }

    /**
     * Checks that the border transform's quadrupled squared distances fit in an int.
     *
     * @param rows number of rows
     * @param cols number of columns
     * @throws IllegalArgumentException if {@code (2 rows)^2 + (2 cols)^2} exceeds {@code Integer.MAX_VALUE}
     */
    public static void requireBorderFits(int rows, int cols) {
        long r = 2L * rows;
        long c = 2L * cols + 1;
        if (r * r + c * c > Integer.MAX_VALUE) {
            throw new IllegalArgumentException("grid of " + rows + " x " + cols
                    + " cells is too large for exact border distances in an int: (2 rows)^2 + (2 cols + 1)^2 must be"
                    + " <= " + Integer.MAX_VALUE + ", got " + (r * r + c * c));
        }
    }

    /** The row pass of one or two adjacent rows ({@code lower == upper} for one). */
    @FunctionalInterface
    private interface RowPair {
        void run(int lower, int upper);
    }

    /**
     * The sequential column pass fused with a row pass. DESIGN NOTE: after the top-down half, rows are finished
     * bottom up two at a time: their bottom-up column steps (from a copy of the row below, since the row pass
     * overwrites it), then the row pass on both while they are in cache; two passes over the output instead of
     * three, and the pair lets a row pass interleave two independent rows.
     *
     * @return false if the grid has no seed (nothing is done then; the caller fills "no seed")
     */
    private static boolean fusedBottomUp(byte[] codes, int rows, int cols, boolean[] seed, int[] out, int none,
            RowPair pass) {
        downward(codes, rows, cols, seed, out, 0, cols, none);
        if (!anyColumnHasSeed(out, (rows - 1) * cols, cols, none)) {
            return false;
        }
        int[] vertical = new int[cols];
        for (int upper = rows - 1; upper >= 0; upper -= 2) {
            int lower = Math.max(upper - 1, 0);
            for (int r = upper; r >= lower; r--) {
                int offset = r * cols;
                if (r < rows - 1) {
                    for (int c = 0; c < cols; c++) {
                        out[offset + c] = Math.min(out[offset + c], vertical[c] + 1);
                    }
                }
                System.arraycopy(out, offset, vertical, 0, cols);
            }
            pass.run(lower, upper);
        }
        return true;
    }

    /** Columns per band of the parallel column pass. */
    private static final int COLUMN_BAND = 256;
    /** Cells per band of the parallel row pass. */
    private static final int ROW_BAND_CELLS = 1 << 16;
    /** Marks a position without a parabola in {@link #buildEnvelope}. */
    private static final int ABSENT = Integer.MAX_VALUE;

    /**
     * Column pass over columns {@code [c0, c1)}: distance in rows to the nearest seed in the same column; {@code rows}
     * means "no seed in this column". Done row by row so both sweeps run along contiguous memory.
     */
    private static void verticalDistances(byte[] codes, int rows, int cols, boolean[] seed, int[] out, int c0,
            int c1) {
        verticalDistances(codes, rows, cols, seed, out, c0, c1, rows);
    }

    /** As above, with "no seed in this column" written as {@code none} ({@code >= rows}, far below overflow). */
    private static void verticalDistances(byte[] codes, int rows, int cols, boolean[] seed, int[] out, int c0,
            int c1, int none) {
        downward(codes, rows, cols, seed, out, c0, c1, none);
        for (int r = rows - 2; r >= 0; r--) {
            upwardRow(out, r, cols, c0, c1);
        }
    }

    /** The top-down half of the column pass: distance to the nearest seed at or below each cell's row index. */
    private static void downward(byte[] codes, int rows, int cols, boolean[] seed, int[] out, int c0, int c1,
            int none) {
        int[] start = startValues(seed, none);
        for (int c = c0; c < c1; c++) {
            out[c] = start[codes[c] & 0xFF];
        }
        for (int r = 1; r < rows; r++) {
            int offset = r * cols;
            int above = offset - cols;
            for (int c = c0; c < c1; c++) {
                out[offset + c] = Math.min(out[above + c] + 1, start[codes[offset + c] & 0xFF]);
            }
        }
    }

    /**
     * The column pass's start value per cell code: 0 for a seed, {@code none} otherwise. DESIGN NOTE: the top-down
     * step is then {@code min(above + 1, start[code])}, one table load and no branch. It replaced a test on the
     * signed byte with sign-bit masks (itself faster than a conditional: 21 ms against 47 ms stand-alone): 0.90 ms
     * against 2.76 ms at 1024^2 and 18.6 ms against 41.7 ms at 4096^2 for the top-down half alone (a scratch JMH
     * run on the office maps, sequential, on a loaded machine).
     */
    private static int[] startValues(boolean[] seed, int none) {
        int[] start = new int[256];
        for (int i = 0; i < 256; i++) {
            start[i] = seed[i] ? 0 : none;
        }
        return start;
    }

    /** The bottom-up half for one row (row r + 1 already final): the nearest seed in either direction. */
    private static void upwardRow(int[] out, int r, int cols, int c0, int c1) {
        int offset = r * cols;
        int below = offset + cols;
        for (int c = c0; c < c1; c++) {
            out[offset + c] = Math.min(out[offset + c], out[below + c] + 1);
        }
    }

    /**
     * Lower envelope of the parabolas {@code (x - q)^2 + f[q]} over the positions q in {@code [0, n)} with
     * {@code f[q] != ABSENT} (Meijster's scan with the integer separator).
     *
     * @param f     heights; not modified
     * @param n     number of positions
     * @param site  receives the envelope's parabolas left to right; modified
     * @param start receives the first position each parabola is lowest at; modified
     * @return the index of the last parabola, or -1 if there is none
     */
    private static int buildEnvelope(int[] f, int n, int[] site, int[] start) {
        int k = -1;
        for (int u = 0; u < n; u++) {
            int fu = f[u];
            if (fu == ABSENT) {
                continue;
            }
            while (k >= 0) {
                int s = site[k];
                long t = start[k];
                if ((t - s) * (t - s) + f[s] > (t - u) * (t - u) + fu) {
                    k--;
                } else {
                    break;
                }
            }
            if (k < 0) {
                k = 0;
                site[0] = u;
                start[0] = 0;
            } else {
                // The separator as a double division (cheaper than a 64-bit integer one; no measurable change at
                // 4096^2, see docs/benchmarks.md) is exact here: the quotient is >= start[k] >= 0 (the pop loop left
                // s at least as low at start[k]) and only
                // matters below n < 2^17, where its rounding error (< 2^-36) is smaller than the distance
                // 1 / (2 (u - s)) from any non-integer quotient to the next integer, so truncation is the floor.
                int s = site[k];
                double q = ((double) u * u - (double) s * s + fu - f[s]) / (2.0 * (u - s));
                if (q < n - 1) {
                    k++;
                    site[k] = u;
                    start[k] = 1 + (int) q;
                }
            }
        }
        return k;
    }

    /** Row pass of the Euclidean transform over rows {@code [r0, r1)}, with optional feature indices. */
    private static void euclideanRows(byte[] codes, int rows, int cols, boolean[] seed, int[] out, int[] features,
            int r0, int r1) {
        RowScratch scratch = new RowScratch(cols);
        for (int r = r0; r < r1; r++) {
            euclideanRow(codes, rows, cols, seed, out, features, r, scratch);
        }
    }

    /** Scratch of one worker for the Euclidean row pass, reused for every row. */
    private static final class RowScratch {
        final int[] f;
        final int[] g;
        final int[] site;
        final int[] start;

        RowScratch(int cols) {
            f = new int[cols];
            g = new int[cols];
            site = new int[cols];
            start = new int[cols];
        }
    }

    /** The Euclidean row pass for row r, whose vertical distances are in {@code out}. */
    private static void euclideanRow(byte[] codes, int rows, int cols, boolean[] seed, int[] out, int[] features,
            int r, RowScratch scratch) {
        final int none = rows;
        int[] f = scratch.f;
        int[] g = scratch.g;
        int[] site = scratch.site;
        int[] start = scratch.start;
        int offset = r * cols;
        for (int c = 0; c < cols; c++) {
            int gc = out[offset + c];
            g[c] = gc;
            f[c] = gc == none ? ABSENT : gc * gc;
        }
        int k = buildEnvelope(f, cols, site, start);
        for (int u = cols - 1; u >= 0; u--) {
            int s = site[k];
            int dx = u - s;
            out[offset + u] = dx * dx + f[s];
            if (features != null) {
                // the nearest seed in column s is g rows above or below; prefer the lower row index
                int up = r - g[s];
                int seedRow = up >= 0 && seed[codes[up * cols + s] & 0xFF] ? up : r + g[s];
                features[offset + u] = seedRow * cols + s;
            }
            if (u == start[k]) {
                k--;
            }
        }
    }

    /** Row pass of the border transform over rows {@code [r0, r1)}: see {@link #quadrupledSquaredBorder}. */
    private static void borderRows(int[] out, int cols, int none, int r0, int r1) {
        int n = 2 * cols + 1;
        int[] f = new int[n];
        int[] own = new int[cols];
        int[] site = new int[n];
        int[] start = new int[n];
        for (int r = r0; r < r1; r++) {
            int offset = r * cols;
            java.util.Arrays.fill(f, ABSENT);
            for (int s = 0; s < cols; s++) {
                int g = out[offset + s];
                if (g == none) {
                    own[s] = ABSENT;
                    continue;
                }
                int big = Math.max(2 * g - 1, 0);
                int h = big * big;
                own[s] = h;
                // the parabola for columns left of s sits at doubled position 2s - 1, shifted by one: 2s;
                // the one for columns right of s at 2s + 1, shifted: 2s + 2
                f[2 * s] = Math.min(f[2 * s], h);
                f[2 * s + 2] = Math.min(f[2 * s + 2], h);
            }
            int k = buildEnvelope(f, n, site, start);
            // evaluate at the doubled, shifted cell centres x = 2u + 1, right to left
            for (int u = cols - 1; u >= 0; u--) {
                int x = 2 * u + 1;
                while (start[k] > x) {
                    k--;
                }
                int s = site[k];
                int d = (x - s) * (x - s) + f[s];
                out[offset + u] = Math.min(d, own[u]);
            }
        }
    }

    /**
     * Exact Manhattan (L1, 4-neighbour brushfire) distance in cells, separably: the column pass gives the vertical
     * distance g, and the L1 distance {@code min_s |u - s| + g(s)} of each row is two sweeps
     * {@code f(u) = min(g(u), f(u - 1) + 1)} then right to left. O(rows * cols), branch-free inner loops; equal to
     * a breadth-first brushfire from all seeds at once. Bands of rows run on the pool when one is given, with the
     * same result.
     *
     * @param codes cell codes, row-major; not modified
     * @param rows  number of rows
     * @param cols  number of columns
     * @param seed  256 flags, indexed by unsigned code; not modified
     * @param out   distances in cells; modified (overwritten)
     * @param pool  the pool to run bands in, or null to run sequentially
     */
    public static void manhattan(byte[] codes, int rows, int cols, boolean[] seed, int[] out, ForkJoinPool pool) {
        // a column without a seed must not look near: "far" exceeds every real L1 distance
        final int far = rows + cols;
        if (pool == null) {
            boolean seeded = fusedBottomUp(codes, rows, cols, seed, out, far, (lower, upper) -> {
                if (lower < upper) {
                    manhattanRowPair(out, lower * cols, upper * cols, cols, far);
                } else {
                    manhattanRow(out, upper * cols, cols, far);
                }
            });
            if (!seeded) {
                java.util.Arrays.fill(out, NO_SEED);
            }
            return;
        }
        Bands.run(pool, cols, COLUMN_BAND, (c0, c1) -> verticalDistances(codes, rows, cols, seed, out, c0, c1, far));
        if (!anyColumnHasSeed(out, 0, cols, far)) {
            java.util.Arrays.fill(out, NO_SEED);
            return;
        }
        Bands.run(pool, rows, Math.max(1, ROW_BAND_CELLS / cols), (r0, r1) -> {
            int r = r0;
            for (; r + 1 < r1; r += 2) {
                manhattanRowPair(out, r * cols, (r + 1) * cols, cols, far);
            }
            if (r < r1) {
                manhattanRow(out, r * cols, cols, far);
            }
        });
    }

    /**
     * The L1 row pass of two rows at once. DESIGN NOTE: each sweep is a chain of dependent min-plus steps (about 3
     * cycles each); two independent chains in one loop run in parallel on the core (from 40 ms for the
     * row sweeps of a 4096^2 grid to 25 ms in a stand-alone measurement on the benchmark machine).
     */
    private static void manhattanRowPair(int[] out, int a, int b, int cols, int far) {
        int fa = far;
        int fb = far;
        for (int c = 0; c < cols; c++) {
            fa = Math.min(out[a + c], fa + 1);
            fb = Math.min(out[b + c], fb + 1);
            out[a + c] = fa;
            out[b + c] = fb;
        }
        fa = far;
        fb = far;
        for (int c = cols - 1; c >= 0; c--) {
            fa = Math.min(out[a + c], fa + 1);
            fb = Math.min(out[b + c], fb + 1);
            out[a + c] = fa;
            out[b + c] = fb;
        }
    }

    /** The L1 row pass of one row: {@code f(u) = min(g(u), f(u - 1) + 1)}, then right to left. */
    private static void manhattanRow(int[] out, int offset, int cols, int far) {
        int f = far;
        for (int c = 0; c < cols; c++) {
            f = Math.min(out[offset + c], f + 1);
            out[offset + c] = f;
        }
        f = far;
        for (int c = cols - 1; c >= 0; c--) {
            f = Math.min(out[offset + c], f + 1);
            out[offset + c] = f;
        }
    }

    /**
     * Exact chessboard (L-infinity, 8-neighbour brushfire) distance in cells, by a two-pass raster scan (Rosenfeld
     * and Pfaltz 1966). O(rows * cols), sequential.
     *
     * @param codes cell codes, row-major; not modified
     * @param rows  number of rows
     * @param cols  number of columns
     * @param seed  256 flags, indexed by unsigned code; not modified
     * @param out   distances in cells; modified (overwritten)
     */
    public static void chessboard(byte[] codes, int rows, int cols, boolean[] seed, int[] out) {
        // "far" exceeds every real distance (at most rows + cols - 2) and far + 1 cannot overflow.
        final int far = rows + cols;
        for (int r = 0; r < rows; r++) {
            int offset = r * cols;
            int above = offset - cols;
            for (int c = 0; c < cols; c++) {
                int i = offset + c;
                if (seed[codes[i] & 0xFF]) {
                    out[i] = 0;
                    continue;
                }
                int d = far;
                if (c > 0) {
                    d = Math.min(d, out[i - 1] + 1);
                }
                if (r > 0) {
                    d = Math.min(d, out[above + c] + 1);
                    if (c > 0) {
                        d = Math.min(d, out[above + c - 1] + 1);
                    }
                    if (c + 1 < cols) {
                        d = Math.min(d, out[above + c + 1] + 1);
                    }
                }
                out[i] = Math.min(d, far);
            }
        }
        for (int r = rows - 1; r >= 0; r--) {
            int offset = r * cols;
            int below = offset + cols;
            for (int c = cols - 1; c >= 0; c--) {
                int i = offset + c;
                int d = out[i];
                if (d == 0) {
                    continue;
                }
                if (c + 1 < cols) {
                    d = Math.min(d, out[i + 1] + 1);
                }
                if (r + 1 < rows) {
                    d = Math.min(d, out[below + c] + 1);
                    if (c + 1 < cols) {
                        d = Math.min(d, out[below + c + 1] + 1);
                    }
                    if (c > 0) {
                        d = Math.min(d, out[below + c - 1] + 1);
                    }
                }
                out[i] = d;
            }
        }
        if (out[0] >= far) {
            java.util.Arrays.fill(out, NO_SEED);
        }
    }

    /**
     * After the whole column pass row 0 (offset 0), and after the top-down half the last row, holds a finite vertical
     * distance in every column that has a seed.
     */
    private static boolean anyColumnHasSeed(int[] vertical, int offset, int cols, int none) {
        for (int c = 0; c < cols; c++) {
            if (vertical[offset + c] != none) {
                return true;
            }
        }
        return false;
    }
}
