package io.envrep.core.internal;

import io.envrep.core.distance.DistanceMetric;
import io.envrep.core.distance.UnknownCells;
import io.envrep.core.grid.CellState;
import java.util.concurrent.ForkJoinPool;

/**
 * Distance-transform kernels on a flat row-major grid of byte codes. A cell is a <em>seed</em> when
 * {@code seed[code & 0xFF]} is true (the Manhattan kernel takes occupancy-grid codes only, 0, 1 and 255, and reads
 * only their three flags); every kernel writes, for every cell, a distance to the nearest seed cell
 * centre, or {@link #NO_SEED} when the grid has no seed at all.
 *
 * <p>Inputs are not modified except {@code out}, which is overwritten completely. The kernels assume
 * {@code out.length == rows * cols} and check their size limits ({@link #requireFits}).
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
     * Runs the kernel of a metric, after checking its size limit ({@link #requireFits}).
     *
     * @param metric the metric
     * @param codes  cell codes, row-major; not modified; for Manhattan those of an occupancy grid (0, 1, 255)
     * @param rows   number of rows
     * @param cols   number of columns
     * @param seed   256 flags, indexed by unsigned code; not modified
     * @param out    squared distances (Euclidean) or distances (brushfire) in cells; modified (overwritten)
     * @param pool   the pool for the Euclidean kernel's bands and the Manhattan kernel's strips, or null for
     *               sequential (chessboard is always sequential)
     * @throws IllegalArgumentException if the grid is too large for the metric's kernel
     */
    public static void transform(DistanceMetric metric, byte[] codes, int rows, int cols, boolean[] seed, int[] out,
            ForkJoinPool pool) {
        transform(metric, codes, rows, cols, seed, () -> out, pool);
    }

    /**
     * {@link #transform(DistanceMetric, byte[], int, int, boolean[], int[], ForkJoinPool)} into a new array, which the
     * Euclidean kernel on a pool allocates while the pool finds the seed runs (the zeroing of a fresh array is
     * serial: 0.46-0.49 ms for 4 MB on the 2-core VM).
     *
     * @param metric the metric
     * @param codes  cell codes, row-major; not modified; for Manhattan those of an occupancy grid (0, 1, 255)
     * @param rows   number of rows
     * @param cols   number of columns
     * @param seed   256 flags, indexed by unsigned code; not modified
     * @param pool   the pool, or null for sequential
     * @return the squared distances (Euclidean) or distances (brushfire) in cells, {@code rows * cols}
     * @throws IllegalArgumentException if the grid is too large for the metric's kernel
     */
    public static int[] transform(DistanceMetric metric, byte[] codes, int rows, int cols, boolean[] seed,
            ForkJoinPool pool) {
        return transform(metric, codes, rows, cols, seed, () -> new int[rows * cols], pool);
    }

    /** The kernel of a metric into the array {@code output} gives (asked for once); returns that array. */
    private static int[] transform(DistanceMetric metric, byte[] codes, int rows, int cols, boolean[] seed,
            java.util.function.Supplier<int[]> output, ForkJoinPool pool) {
        requireFits(metric, rows, cols);
        switch (metric) {
            case EUCLIDEAN:
                return euclideanByRuns(codes, rows, cols, seed, output, pool);
            case MANHATTAN: {
                int[] out = output.get();
                ManhattanKernel.manhattan(codes, rows, cols, seed[CellState.FREE.code()],
                        seed[CellState.OCCUPIED.code()], seed[CellState.UNKNOWN.code()], out, pool);
                return out;
            }
            case CHESSBOARD: {
                int[] out = output.get();
                chessboard(codes, rows, cols, seed, out);
                return out;
            }
            default:
                throw new IllegalArgumentException("unknown metric " + metric);
        }
    }

    /**
     * Exact squared Euclidean distance transform, in squared cells (integers), by the separable algorithm of
     * Meijster, Roerdink and Hesselink (2000): a column pass computing the vertical distance g to the nearest seed,
     * then a row pass taking the lower envelope of the parabolas {@code (x - s)^2 + g(s)^2} with the integer
     * separator {@code Sep(i, u) = (u^2 - i^2 + f(u) - f(i)) div (2 (u - i))}. O(rows * cols) time; scratch of a
     * few {@code cols}-sized int arrays per worker, allocated once and reused for every row, and without features
     * the seed-run events of {@link #columnsThenRows} (3 ints for every place where a run of seeds ends along a
     * column: 0.25-1 % of the cells on the office maps, at most half of them).
     *
     * <p>Without features the row pass works on runs of equal g and needs the lower envelope only at one cell per
     * run boundary (see {@code euclideanRowByRuns}). With a pool, bands of rows run the column pass and the row
     * pass (with features: the column pass in bands of columns, then the row pass in bands of rows). Every cell is
     * computed by exactly one task with the same integer arithmetic, so the result is identical to the sequential
     * one.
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
        if (features == null) {
            euclideanByRuns(codes, rows, cols, seed, () -> out, pool);
            return;
        }
        if (pool == null) {
            RowScratch scratch = new RowScratch(cols);
            boolean seeded = fusedBottomUp(codes, rows, cols, seed, out, none, (lower, upper) -> {
                for (int r = upper; r >= lower; r--) {
                    euclideanRow(codes, rows, cols, seed, out, features, r, scratch);
                }
            });
            if (!seeded) {
                java.util.Arrays.fill(out, NO_SEED);
                java.util.Arrays.fill(features, -1);
            }
            return;
        }
        Bands.run(pool, cols, COLUMN_BAND, (c0, c1) -> verticalDistances(codes, rows, cols, seed, out, c0, c1));
        if (!anyColumnHasSeed(out, 0, cols, none)) {
            java.util.Arrays.fill(out, NO_SEED);
            java.util.Arrays.fill(features, -1);
            return;
        }
        Bands.run(pool, rows, Math.max(1, ROW_BAND_CELLS / cols),
                (r0, r1) -> euclideanRows(codes, rows, cols, seed, out, features, r0, r1));
    }

    /**
     * The squared Euclidean transform by the row pass by runs, into the array that {@code output} gives: on a pool
     * it is asked for while the pool finds the seed runs, so that a new array's zeroing overlaps them. DESIGN
     * NOTE: with a pool of 2, against allocating first, 3.59-4.20 against 3.86-4.72 ms at 1024^2 and 34.7-35.0
     * against 36.8-38.1 ms at 4096^2 (office maps, both in one JVM, calls interleaved, medians of 400 and 30).
     *
     * @return the array {@code output} gave
     */
    private static int[] euclideanByRuns(byte[] codes, int rows, int cols, boolean[] seed,
            java.util.function.Supplier<int[]> output, ForkJoinPool pool) {
        final int none = rows;
        int[] index = indices(cols);
        int[][] target = new int[1][];
        int unseededSet = columnsThenRows(codes, rows, cols, new boolean[][] {seed}, none, pool,
                () -> target[0] = output.get(), () -> {
                    int[] out = target[0];
                    RunScratch scratch = new RunScratch(cols, index);
                    int[] row = new int[cols];
                    return (block, top, count) -> {
                        for (int i = 0; i < count; i++) {
                            euclideanRowByRuns(block.distances[0][i], block.changes[0][i], row, cols, none,
                                    scratch);
                            System.arraycopy(row, 0, out, (top + i) * cols, cols);
                        }
                    };
                });
        if (unseededSet >= 0) {
            java.util.Arrays.fill(target[0], NO_SEED);
        }
        return target[0];
    }

    /**
     * The exact signed squared Euclidean distance of cell centres in one pass: for every cell the squared distance
     * to the nearest {@code outside} seed minus the squared distance to the nearest {@code inside} seed, in squared
     * cells ({@link #squaredEuclidean} of each, subtracted). For complementary seed sets (obstacles and the rest)
     * each term is 0 on its own seeds, so the value is {@code +d^2} off the obstacles and {@code -d^2} on them.
     * Both column passes and both row passes run on the same rows while they are in cache, and the output is
     * written once, with no second field. With a pool, bands of rows run on it, with the same integers as
     * sequentially.
     *
     * @param codes   cell codes, row-major; not modified
     * @param rows    number of rows
     * @param cols    number of columns
     * @param outside 256 flags of the first seed set, indexed by unsigned code; not modified
     * @param inside  256 flags of the second seed set; not modified
     * @param out     the differences; modified (overwritten) unless a set has no seed
     * @param pool    the pool to run bands in, or null to run sequentially
     * @return -1 if {@code out} was written; 0 if no cell is an {@code outside} seed, 1 if none is an
     *         {@code inside} seed (then {@code out} is left as it was)
     */
    public static int signedSquaredEuclidean(byte[] codes, int rows, int cols, boolean[] outside, boolean[] inside,
            int[] out, ForkJoinPool pool) {
        requireEuclideanFits(rows, cols);
        final int none = rows;
        int[] index = indices(cols);
        return columnsThenRows(codes, rows, cols, new boolean[][] {outside, inside}, none, pool, () -> { }, () -> {
            RunScratch scratch = new RunScratch(cols, index);
            int[] plus = new int[cols];
            int[] minus = new int[cols];
            return (block, top, count) -> {
                for (int i = 0; i < count; i++) {
                    euclideanRowByRuns(block.distances[0][i], block.changes[0][i], plus, cols, none, scratch);
                    euclideanRowByRuns(block.distances[1][i], block.changes[1][i], minus, cols, none, scratch);
                    for (int u = 0; u < cols; u++) {
                        plus[u] -= minus[u];
                    }
                    System.arraycopy(plus, 0, out, (top + i) * cols, cols);
                }
            };
        });
    }

    /** {@code 0, 1, ..., n - 1}. */
    private static int[] indices(int n) {
        int[] index = new int[n];
        for (int i = 0; i < n; i++) {
            index[i] = i;
        }
        return index;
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
     * Checks that a metric's kernel can take a grid of this size: {@link #requireEuclideanFits} for Euclidean,
     * {@link #requireManhattanFits} for Manhattan; chessboard takes every grid.
     *
     * @param metric the metric
     * @param rows   number of rows
     * @param cols   number of columns
     * @throws IllegalArgumentException if the kernel's integers would overflow
     */
    public static void requireFits(DistanceMetric metric, int rows, int cols) {
        if (metric == DistanceMetric.EUCLIDEAN) {
            requireEuclideanFits(rows, cols);
        } else if (metric == DistanceMetric.MANHATTAN) {
            requireManhattanFits(rows, cols);
        }
    }

    /** The largest {@code rows + cols} of the Manhattan kernel (its values stay within {@code rows + cols}). */
    static final int MAX_MANHATTAN_EXTENT = 1 << 29;

    /**
     * Checks that the Manhattan kernel's integers fit: {@code rows + cols <= 2^29}.
     *
     * @param rows number of rows
     * @param cols number of columns
     * @throws IllegalArgumentException if {@code rows + cols} exceeds {@code 2^29}
     */
    public static void requireManhattanFits(int rows, int cols) {
        if ((long) rows + cols > MAX_MANHATTAN_EXTENT) {
            throw new IllegalArgumentException("grid of " + rows + " x " + cols
                    + " cells is too large for the Manhattan kernel: rows + cols must be <= " + MAX_MANHATTAN_EXTENT
                    + ", got " + ((long) rows + cols));
        }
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

    /** Rows handed together to a {@link RowWorker} by {@link #columnsThenRows}. */
    private static final int BLOCK = 4;
    /** Fewest rows per band of the parallel {@link #columnsThenRows}. */
    private static final int MIN_BAND_ROWS = 32;
    /** Most cells per band of {@link #columnsThenRows}. */
    private static final long MAX_BAND_CELLS = 1L << 29;

    /** The row pass of {@link #columnsThenRows}: makes one worker, with its own scratch, per task that runs rows. */
    @FunctionalInterface
    private interface RowPass {
        /** A worker. */
        RowWorker worker();
    }

    /** Finishes rows whose vertical distances are known. */
    @FunctionalInterface
    private interface RowWorker {
        /** Rows {@code top .. top + count - 1}, {@code count <= BLOCK}; row {@code top + i}'s vertical distances
         * to seed set k are {@code block.distances[k][i]}. */
        void rows(VerticalBlock block, int top, int count);
    }

    /**
     * A block of rows' vertical distances, per seed set and row, and where along each row they may change: bit
     * {@code c} of {@code changes[k][i]} is clear only if column c has the same last seed above and first seed
     * below as column {@code c - 1} in that row (then both have the same distance). DESIGN NOTE: the bits change
     * only where a seed run ends, so the row pass looks for the boundaries between runs of equal g only at the set
     * bits instead of comparing every pair of neighbours: the sequential EDT took 8 % less at 1024^2 and 15 % less
     * at 4096^2 (stand-alone medians, three and two pairs in alternation; the scan over every column had cost
     * about 1.7 ns a cell at 4096^2).
     */
    private static final class VerticalBlock {
        final int[][][] distances;
        final long[][][] changes;

        VerticalBlock(int sets, int cols) {
            distances = new int[sets][BLOCK][cols];
            changes = new long[sets][BLOCK][(cols + 63) >>> 6];
        }
    }

    /**
     * The seed runs of one band of rows {@code [top, end)} along every column, found bottom up: where a run ends
     * (a seed above a non-seed, rows {@code top - 1 .. end - 2}) an event for the row after it, with the first
     * seed below it in the band ({@code -1}: none in the band); and per column the first and the last seed row in
     * the band ({@code -1}: none).
     */
    private static final class SeedRuns {
        final int top;
        final int end;
        final int[] first;
        final int[] last;
        // triples (row, column, next seed row or -1) in decreasing row order
        int[] events = new int[3 * 64];
        int count;

        SeedRuns(byte[] codes, int cols, boolean[] seed, int top, int end) {
            this.top = top;
            this.end = end;
            first = new int[cols];
            last = new int[cols];
            java.util.Arrays.fill(first, -1);
            java.util.Arrays.fill(last, -1);
            // the pairs of rows (r, r + 1) from the band's bottom up; first[] holds the latest run start so far
            for (int r = end - 2; r >= Math.max(top - 1, 0); r--) {
                int upper = r * cols;
                int lower = upper + cols;
                // the rows differ only at a few cells (the edges of walls): jump from difference to difference,
                // then look at the 16 cells from each
                for (int c = 0; c < cols;) {
                    int m = java.util.Arrays.mismatch(codes, upper + c, upper + cols, codes, lower + c, lower + cols);
                    if (m < 0) {
                        break;
                    }
                    c += m;
                    int to = Math.min(c + 16, cols);
                    pair(codes, seed, upper, lower, r, c, to);
                    c = to;
                }
            }
            int bottom = (end - 1) * cols;
            int head = top * cols;
            for (int c = 0; c < cols; c++) {
                if (seed[codes[bottom + c] & 0xFF]) {
                    last[c] = end - 1;
                }
                if (seed[codes[head + c] & 0xFF]) {
                    first[c] = top;
                }
            }
        }

        private void pair(byte[] codes, boolean[] seed, int upper, int lower, int r, int from, int to) {
            for (int c = from; c < to; c++) {
                boolean above = seed[codes[upper + c] & 0xFF];
                if (above != seed[codes[lower + c] & 0xFF]) {
                    if (above) {
                        // a run ends at row r: the row after it learns the next seed below
                        if (r >= top && last[c] < 0) {
                            last[c] = r;
                        }
                        if (count == events.length) {
                            events = java.util.Arrays.copyOf(events, 2 * count);
                        }
                        events[count++] = r + 1;
                        events[count++] = c;
                        events[count++] = first[c];
                    } else {
                        first[c] = r + 1;
                    }
                }
            }
        }
    }

    /**
     * The column pass (vertical distance to the nearest seed of the same column, {@code none} for a column without
     * seed) of one or more seed sets, fused with a row pass, which gets the rows {@link #BLOCK} at a time top down
     * with every set's distances.
     *
     * <p>DESIGN NOTE: the vertical distance is {@code min(r - P, max(S - r, 0))}, P the last seed row above the
     * run of non-seeds r is in and S the first seed row at or below r, and P and S change only where a run of
     * seeds ends. So a first pass finds the run ends bottom up (two rows compared with {@code Arrays.mismatch},
     * which jumps over equal cells many at a time: the EDT at 1024^2 took 5-15 % less than with a loop over
     * eight-byte words, stand-alone medians of 100, three pairs in alternation; the cells where a seed run ends
     * become events that carry the next seed row), and the second,
     * top down, applies each row's events to P and S and computes the row's distances in one vectorisable loop
     * into a small scratch that the row pass reads while it is in cache. The output is written once, by the row
     * pass; the top-down and bottom-up sweeps this replaced wrote and read it as an intermediate (at 4096^2 they
     * took 40 % of the transform, bound by memory). With the fill below, the sequential EDT of the office maps went
     * from 7.2 to 3.7-4.7 ms at 1024^2 and from 100-106 to 56-61 ms at 4096^2 (stand-alone medians of 60 and 20,
     * old and new jars in alternation). With a pool, three {@link StagedBands} stages: bands of rows find their
     * events, one task joins the bands (per column the last seed above each band and the first seed below it, from
     * the bands' first and last seed rows), and bands of rows run the row pass; every cell gets the same integer as
     * sequentially.
     *
     * @param seeds     the seed sets, each 256 flags indexed by unsigned code; the worker gets each set's distances
     * @param meanwhile run on the calling thread while the pool finds the seed runs (before them when sequential)
     * @return -1 if every set has a seed; else the first set without any (nothing is written then)
     */
    private static int columnsThenRows(byte[] codes, int rows, int cols, boolean[][] seeds, int none,
            ForkJoinPool pool, Runnable meanwhile, RowPass pass) {
        int wanted = pool == null ? 1
                : Math.max(1, Math.min(BANDS_PER_WORKER * pool.getParallelism(), rows / MIN_BAND_ROWS));
        // a band's events take at most 1.5 ints per cell: bands of at most 2^29 cells keep them (and the doubling
        // of their array) within an int array
        int bands = (int) Math.min(rows, Math.max(wanted, ((long) rows * cols + MAX_BAND_CELLS - 1) / MAX_BAND_CELLS));
        BandSeeds found = new BandSeeds(codes, rows, cols, seeds, none, bands);
        StagedBands.run(pool, pool == null ? 1 : Math.min(pool.getParallelism(), bands), meanwhile, 2,
                new StagedBands.Stage(bands, () -> found::find),
                new StagedBands.Stage(1, () -> b -> found.join()),
                new StagedBands.Stage(bands, () -> {
                    if (found.unseeded >= 0) {
                        return b -> { };
                    }
                    RowWorker worker = pass.worker();
                    return b -> verticalRows(found.runs[b], cols, none, found.above[b], found.below[b], worker);
                }));
        return found.unseeded;
    }

    /** Bands of rows per pool worker in {@link #columnsThenRows}. */
    private static final int BANDS_PER_WORKER = 4;
    /** Envelope intervals at least this long are filled by a loop that C2 vectorises, shorter ones 8 cells a step. */
    private static final int FILL_LOOP = 64;

    /**
     * The seed runs of the bands of rows of {@link #columnsThenRows}, found band by band, then joined: per band,
     * set and column the last seed above the band and the first below it.
     */
    private static final class BandSeeds {
        final byte[] codes;
        final int rows;
        final int cols;
        final boolean[][] seeds;
        final int none;
        final int bands;
        final int[] tops;
        final SeedRuns[][] runs;
        // above[b][k][c]: the last seed row of set k above band b (-none if none); below[b][k][c]: the first seed
        // row under it (rows + none if none, so that S - r > none)
        final int[][][] above;
        final int[][][] below;
        /** -1, or the first seed set without any seed (known once joined). */
        int unseeded = -1;

        BandSeeds(byte[] codes, int rows, int cols, boolean[][] seeds, int none, int bands) {
            this.codes = codes;
            this.rows = rows;
            this.cols = cols;
            this.seeds = seeds;
            this.none = none;
            this.bands = bands;
            tops = new int[bands + 1];
            for (int b = 0; b <= bands; b++) {
                tops[b] = (int) ((long) rows * b / bands);
            }
            runs = new SeedRuns[bands][seeds.length];
            above = new int[bands][][];
            below = new int[bands][][];
        }

        void find(int b) {
            for (int k = 0; k < seeds.length; k++) {
                runs[b][k] = new SeedRuns(codes, cols, seeds[k], tops[b], tops[b + 1]);
            }
        }

        void join() {
            int sets = seeds.length;
            for (int b = 0; b < bands; b++) {
                above[b] = new int[sets][cols];
                below[b] = new int[sets][cols];
            }
            for (int k = 0; k < sets; k++) {
                java.util.Arrays.fill(above[0][k], -none);
                for (int b = 1; b < bands; b++) {
                    int[] last = runs[b - 1][k].last;
                    for (int c = 0; c < cols; c++) {
                        above[b][k][c] = last[c] >= 0 ? last[c] : above[b - 1][k][c];
                    }
                }
                java.util.Arrays.fill(below[bands - 1][k], rows + none);
                for (int b = bands - 2; b >= 0; b--) {
                    int[] first = runs[b + 1][k].first;
                    for (int c = 0; c < cols; c++) {
                        below[b][k][c] = first[c] >= 0 ? first[c] : below[b + 1][k][c];
                    }
                }
                boolean seeded = false;
                int[] lastBand = runs[bands - 1][k].last;
                for (int c = 0; c < cols && !seeded; c++) {
                    seeded = lastBand[c] >= 0 || above[bands - 1][k][c] >= 0;
                }
                if (!seeded) {
                    unseeded = k;
                    return;
                }
            }
        }
    }

    /**
     * The vertical distances of one band's rows from its seed runs (one per seed set), {@link #BLOCK} rows at a
     * time top down, each block handed to the worker.
     *
     * @param above per set and column the last seed row above the band ({@code -none} if none); not modified
     * @param below per set and column the first seed row under the band ({@code rows + none} if none); not
     *              modified
     */
    private static void verticalRows(SeedRuns[] runs, int cols, int none, int[][] above, int[][] below,
            RowWorker worker) {
        int sets = runs.length;
        int top0 = runs[0].top;
        int end = runs[0].end;
        int[][] lastSeed = new int[sets][];
        int[][] nextSeed = new int[sets][cols];
        int[] e = new int[sets];
        for (int k = 0; k < sets; k++) {
            lastSeed[k] = above[k].clone();
            for (int c = 0; c < cols; c++) {
                nextSeed[k][c] = runs[k].first[c] >= 0 ? runs[k].first[c] : below[k][c];
            }
            e[k] = runs[k].count - 3;
        }
        // per set, bit c: column c's (last, next) differs from column c - 1's
        long[][] changes = new long[sets][(cols + 63) >>> 6];
        for (int k = 0; k < sets; k++) {
            for (int c = 1; c < cols; c++) {
                markChange(lastSeed[k], nextSeed[k], changes[k], c);
            }
        }
        VerticalBlock block = new VerticalBlock(sets, cols);
        for (int top = top0; top < end; top += BLOCK) {
            int count = Math.min(BLOCK, end - top);
            for (int i = 0; i < count; i++) {
                int r = top + i;
                for (int k = 0; k < sets; k++) {
                    int[] events = runs[k].events;
                    int[] last = lastSeed[k];
                    int[] next = nextSeed[k];
                    int j = e[k];
                    for (; j >= 0 && events[j] == r; j -= 3) {
                        int c = events[j + 1];
                        last[c] = r - 1;
                        next[c] = events[j + 2] >= 0 ? events[j + 2] : below[k][c];
                        if (c > 0) {
                            markChange(last, next, changes[k], c);
                        }
                        if (c + 1 < cols) {
                            markChange(last, next, changes[k], c + 1);
                        }
                    }
                    e[k] = j;
                    verticalRow(last, next, r, none, block.distances[k][i], cols);
                    System.arraycopy(changes[k], 0, block.changes[k][i], 0, changes[k].length);
                }
            }
            worker.rows(block, top, count);
        }
    }

    /** Sets bit c of {@code changes} iff column c's last or next seed differs from column {@code c - 1}'s. */
    private static void markChange(int[] last, int[] next, long[] changes, int c) {
        long bit = 1L << c;
        if (last[c] != last[c - 1] || next[c] != next[c - 1]) {
            changes[c >>> 6] |= bit;
        } else {
            changes[c >>> 6] &= ~bit;
        }
    }

    /**
     * One row's vertical distances {@code min(r - last, max(next - r, 0), none)}, with masks and into a row of its
     * own: C2 on JDK 17 vectorises that, not {@code Math.min} nor a store at an offset (the operands are at most
     * {@code 2 rows + none}, which the callers keep below 2^30, so the differences do not overflow).
     */
    private static void verticalRow(int[] lastSeed, int[] nextSeed, int r, int none, int[] row, int cols) {
        for (int c = 0; c < cols; c++) {
            int down = nextSeed[c] - r;
            down &= ~(down >> 31);
            int d = r - lastSeed[c] - down;
            int g = down + (d & (d >> 31)) - none;
            row[c] = none + (g & (g >> 31));
        }
    }

    /** Scratch of one worker for the Euclidean row pass by runs, reused for every row. */
    private static final class RunScratch {
        final int[] sites;
        final int[] site;
        final int[] start;
        final int[] index;
        final int[] nearest;
        final int[] height;

        RunScratch(int cols, int[] index) {
            nearest = new int[cols + 7];
            height = new int[cols + 7];
            sites = new int[cols];
            site = new int[cols];
            start = new int[cols + 1];
            this.index = index;
        }
    }

    /**
     * The Euclidean row pass by runs of equal vertical distance. DESIGN NOTE: along a row of an office map the
     * column pass's g changes at only 1.4 % (4096^2) to 5.4 % (1024^2) of the cells. Inside a run of equal g, the
     * run's own cells give every cell {@code g^2}; outside, a run is never nearer than through its end cell, and at
     * a boundary between two runs the end cell with the larger g is beaten beyond the boundary by the cell across
     * it (equal step, lower height). So {@code d(u) = min(g(u)^2, E(u))} where E is the lower envelope of the
     * parabolas at one cell per boundary (the side with the smaller g): Meijster's scan over about 1.4-5.4 % of the
     * cells instead of all, then a branch-free fill {@code min(g(u)^2, (u - s)^2 + g(s)^2)}. The fill writes every
     * cell's site s and height g(s)^2, then the row in one loop into an array of its own (the caller copies it into
     * the output), with u from an array of indices and the minimum by masks: C2 on JDK 17 vectorises that loop,
     * but not one with {@code Math.min}, the loop index in the arithmetic, or arrays read or written at different
     * offsets (the table of squares and the output row this replaced: about 1.5 against 0.6 ns a cell
     * stand-alone); one loop per envelope interval was about 5 % slower at 1024^2 (40 intervals of 26 cells a
     * row, mostly outside the vectorised part; interleaved calls in one JVM, medians of 300). Earlier, scratch JMH
     * on a loaded machine, office maps, sequential: the whole transform took 56-58 ms against 274 ms for the scan
     * over every column at 4096^2, and 4.0-4.8 ms against 22 ms at
     * 1024^2 (fastest samples of one run); the row pass alone 33-43 ms at 4096^2. Tried and dropped: a scan over
     * every column with the separators compared as fractions (no division) still took 172 ms for the row pass
     * alone at 4096^2 (average); finding the boundaries with {@code Arrays.mismatch} (vectorised) instead of the
     * scalar loop was not faster (8.2-8.7 ms against 7.3-7.7 ms fastest samples at 1024^2, in alternation).
     *
     * @param g       vertical distances of the row; not modified
     * @param changes bit c clear where {@code g[c] == g[c - 1]} is known (see {@link VerticalBlock}); not modified
     * @param row  receives the squared distances
     * @param none the vertical distance of a column without seed (no own term there, and never a site)
     */
    private static void euclideanRowByRuns(int[] g, long[] changes, int[] row, int cols, int none,
            RunScratch scratch) {
        int[] sites = scratch.sites;
        int[] site = scratch.site;
        int[] start = scratch.start;
        int[] index = scratch.index;
        // the boundaries between runs, among the columns where g may change
        int n = 0;
        for (int w = 0; w < changes.length; w++) {
            for (long bits = changes[w]; bits != 0; bits &= bits - 1) {
                int u = (w << 6) + Long.numberOfTrailingZeros(bits);
                int x = g[u];
                int prev = g[u - 1];
                if (x != prev) {
                    // a one-cell run lower than both neighbours is chosen by both its boundaries: keep it once
                    int chosen = x < prev ? u : u - 1;
                    if (n == 0 || sites[n - 1] != chosen) {
                        sites[n++] = chosen;
                    }
                }
            }
        }
        int k = -1;
        for (int i = 0; i < n; i++) {
            int u = sites[i];
            int gu = g[u];
            int fu = gu * gu;
            while (k >= 0) {
                int s = site[k];
                long t = start[k];
                int gs = g[s];
                if ((t - s) * (t - s) + (long) gs * gs > (t - u) * (t - u) + fu) {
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
                // exact integer separator, >= start[k] >= 0 after the pop loop, so truncation is the floor; the
                // numerator fits in an int since u^2 + g(u)^2 does (requireEuclideanFits)
                int s = site[k];
                int gs = g[s];
                int q = (u * u - s * s + fu - gs * gs) / (2 * (u - s));
                if (q < cols - 1) {
                    k++;
                    site[k] = u;
                    start[k] = q + 1;
                }
            }
        }
        if (k < 0) {
            // a single run, of a column distance (all columns without seed is excluded by the caller)
            java.util.Arrays.fill(row, 0, cols, g[0] * g[0]);
            return;
        }
        start[k + 1] = cols;
        // every cell's envelope site and its height, then one loop over the whole row: the intervals are short
        // (26 cells on average at 1024^2), too short for the vectorised part of a loop per interval. Short ones
        // are filled 8 cells a step, up to 7 cells past their end (the next interval overwrites them; the scratch
        // has 7 cells more): the sequential EDT took 5.9-6.0 against 6.3-6.6 ms at 1024^2; 8 a step for every
        // interval made 4096^2 (intervals of 100 cells on average) 12 % slower (medians of 300 and 20, the jars in
        // one JVM, calls interleaved)
        int[] nearest = scratch.nearest;
        int[] height = scratch.height;
        for (int j = 0; j <= k; j++) {
            int s = site[j];
            int h = g[s] * g[s];
            int to = start[j + 1];
            if (to - start[j] >= FILL_LOOP) {
                for (int u = start[j]; u < to; u++) {
                    nearest[u] = s;
                    height[u] = h;
                }
                continue;
            }
            for (int u = start[j]; u < to; u += 8) {
                fill8(nearest, u, s);
                fill8(height, u, h);
            }
        }
        // min(g(u)^2, e) where g(u) < none, else e (a column without seed has no own term): below none, g(u)^2 <=
        // (rows - 1)^2 and e = (u - s)^2 + g(s)^2 are at most Integer.MAX_VALUE (requireEuclideanFits), so their
        // difference does not overflow; at none it is masked out
        for (int u = 0; u < cols; u++) {
            int own = g[u];
            int x = index[u] - nearest[u];
            int e = x * x + height[u];
            int d = own * own - e;
            row[u] = e + (d & (d >> 31) & ((own - none) >> 31));
        }
    }

    /** {@code a[u .. u + 7] = v}, as eight stores (a loop this short would not be vectorised). */
    private static void fill8(int[] a, int u, int v) {
        a[u] = v;
        a[u + 1] = v;
        a[u + 2] = v;
        a[u + 3] = v;
        a[u + 4] = v;
        a[u + 5] = v;
        a[u + 6] = v;
        a[u + 7] = v;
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
        downward(codes, rows, cols, seed, out, c0, c1, rows);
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
