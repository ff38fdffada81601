package io.envrep.core.internal;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;
import java.util.concurrent.ForkJoinPool;

/**
 * Exact dilation of the obstacle cells by a disc of cell offsets, without a distance transform: a cell collides
 * iff some obstacle cell lies at an offset (dy, dx) with {@code dx^2 + dy^2 < t} (or {@code <= t}). For each row
 * offset dy the disc spans {@code |dx| <= w(dy)}.
 *
 * <p>Rows are bit-packed, 64 cells per {@code long}. Each row is dilated horizontally once for every distinct
 * half-width (shift-or doubling, O(log w) word operations), and each output row is the OR of the
 * {@code 2R + 1} horizontally dilated rows around it, at the half-width of their offset. Packing reads 8 cells per
 * long and gathers their bits with a multiply, without branches; unpacking copies the row's codes and rewrites
 * only the groups of 8 cells with a set bit (with the spreads in registers below: 1.22 against 1.74 ms at 1024^2
 * and 19.6 against 22.6 ms at 4096^2 for the branchy packing, spreads through a copy and unpacking of every
 * 8 cells of a word with a set bit that this replaced; sequential, office maps, r = 6 cells, both in one JVM,
 * calls interleaved, medians of 1 125 and 75). By operation count (not a measurement), about
 * {@code (2R + 1 + 5 k) / 64} word operations per cell for k distinct half-widths; one bit per cell per distinct
 * half-width of scratch. With a pool, bands of rows run each of the two passes (packing and the horizontal
 * dilations; the vertical OR and unpacking) as {@link StagedBands} stages, on one worker per
 * {@link #MIN_PARALLEL_CELLS} cells or part of them.
 */
public final class DilationKernel {

    /** The largest half-width in cells this kernel accepts (larger discs go through the EDT). */
    public static final int MAX_HALF_WIDTH = 254;
    /** The most distinct half-widths (one bit-plane each: at most 8 bytes of scratch per cell). */
    public static final int MAX_DISTINCT_WIDTHS = 64;

    /** Bands per pool worker of the parallel kernel. */
    private static final int BANDS_PER_WORKER = 2;
    /**
     * The parallel kernel takes one worker per this many cells or part of them (so a grid of up to 2^19 cells runs
     * on one, on the calling thread). DESIGN NOTE: on the 2-core VM, with a fork-join per pass, the pool of 2
     * against the calling thread (output reused, interleaved in one JVM, medians of 400, 1 000 and 100): 1.19
     * against 1.14-1.18 ms at 1024^2 and 0.39 against 0.37 ms at 512^2 (nothing gained), 3.3-3.6 against 4.1-4.2
     * ms at 2048^2. With the passes as {@link StagedBands} stages (DiscInflation.inflate, r = 0.30 m, the jars in one
     * JVM, calls interleaved, medians of 1 000, 1 500 and 300): 1.36-1.45 against 1.53-1.62 ms at 1024^2 (two
     * workers against the calling thread), 0.83-0.89 against 0.88-0.90 ms at 724^2 (2^19 cells, nothing gained), and
     * 4.56-4.67 against 4.83-5.29 ms at 2048^2 (two workers each, against a fork-join per pass).
     */
    private static final long MIN_PARALLEL_CELLS = 1L << 19;

    private static final VarHandle LONGS = MethodHandles.byteArrayViewVarHandle(long[].class,
            ByteOrder.LITTLE_ENDIAN);
    /** SPREAD[b] has byte k = bit k of b (0x00 or 0x01). */
    private static final long[] SPREAD = new long[256];

    static {
        for (int b = 0; b < 256; b++) {
            long v = 0;
            for (int k = 0; k < 8; k++) {
                if ((b >> k & 1) != 0) {
                    v |= 1L << (8 * k);
                }
            }
            SPREAD[b] = v;
        }
    }

    private DilationKernel() {
    }

    /**
     * The half-widths {@code w(dy)} of the disc for {@code dy = 0..R}: the largest {@code dx >= 0} with
     * {@code dx^2 + dy^2 < t} ({@code <= t} when closed), up to {@code MAX_HALF_WIDTH + 1}.
     *
     * @param threshold the squared radius in cells, {@code t >= 0}
     * @param closed    whether the boundary belongs to the disc
     * @return w(0..R); empty if even the offset (0, 0) is outside the disc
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

    /**
     * Whether this kernel takes a disc: half-widths within {@link #MAX_HALF_WIDTH} and at most
     * {@link #MAX_DISTINCT_WIDTHS} distinct ones.
     *
     * @param halfWidths w(0..R) from {@link #halfWidths}
     * @return true if {@link #dilate} may be called with them
     */
    public static boolean suits(int[] halfWidths) {
        if (halfWidths.length > MAX_HALF_WIDTH + 1 || (halfWidths.length > 0 && halfWidths[0] > MAX_HALF_WIDTH)) {
            return false;
        }
        return java.util.Arrays.stream(halfWidths).distinct().count() <= MAX_DISTINCT_WIDTHS;
    }

    private static boolean admissible(double d2, double threshold, boolean closed) {
        return closed ? d2 <= threshold : d2 < threshold;
    }

    /**
     * Marks every cell within the disc of an obstacle cell, on the calling thread.
     *
     * @param codes             cell codes (0 free, 1 occupied, 255 unknown); not modified
     * @param rows              number of rows
     * @param cols              number of columns
     * @param unknownIsObstacle whether code 255 counts as an obstacle
     * @param halfWidths        w(0..R) from {@link #halfWidths}, each {@code <= MAX_HALF_WIDTH}; not modified
     * @param out               codes of the result; modified: colliding cells get code 1 (occupied), others keep
     *                          their input code
     */
    public static void dilate(byte[] codes, int rows, int cols, boolean unknownIsObstacle, int[] halfWidths,
            byte[] out) {
        dilate(codes, rows, cols, unknownIsObstacle, halfWidths, out, null);
    }

    /**
     * Marks every cell within the disc of an obstacle cell, in bands of rows on a pool when one is given. The
     * result is identical to the sequential one: every band writes its own rows only.
     *
     * @param codes             cell codes (0 free, 1 occupied, 255 unknown); not modified
     * @param rows              number of rows
     * @param cols              number of columns
     * @param unknownIsObstacle whether code 255 counts as an obstacle
     * @param halfWidths        w(0..R) from {@link #halfWidths}, each {@code <= MAX_HALF_WIDTH}; not modified
     * @param out               codes of the result; modified: colliding cells get code 1 (occupied), others keep
     *                          their input code
     * @param pool              the pool to run bands in, or null to run sequentially
     */
    public static void dilate(byte[] codes, int rows, int cols, boolean unknownIsObstacle, int[] halfWidths,
            byte[] out, ForkJoinPool pool) {
        int workers = Bands.workers(pool, (long) rows * cols, MIN_PARALLEL_CELLS);
        int band = workers == 1 ? rows : Math.max(1, (rows + BANDS_PER_WORKER * workers - 1)
                / (BANDS_PER_WORKER * workers));
        dilate(codes, rows, cols, unknownIsObstacle, halfWidths, out, workers == 1 ? null : pool, workers, band);
    }

    /**
     * The kernel with a given band height (for tests: small bands on small grids). Two {@link StagedBands} stages
     * of bands: packing and the horizontal dilations of the band's rows, then the vertical OR and unpacking of its
     * rows (which reads the horizontally dilated rows of the neighbouring bands).
     *
     * @param workers the most pool workers to take
     */
    static void dilate(byte[] codes, int rows, int cols, boolean unknownIsObstacle, int[] halfWidths, byte[] out,
            ForkJoinPool pool, int workers, int band) {
        int words = SeedBits.words(cols);
        long lastMask = (cols & 63) == 0 ? -1L : (1L << (cols & 63)) - 1;
        long[] packed = new long[rows * words];
        int bands = (rows + band - 1) / band;
        int tasks = Math.min(workers, bands);
        if (halfWidths.length == 0) {
            // an empty disc (radius 0, open rule): only the obstacle cells themselves collide
            StagedBands.run(pool, tasks, () -> { }, 0, new StagedBands.Stage(bands, () -> {
                long[] row = new long[words];
                return b -> {
                    int r0 = b * band;
                    int r1 = Math.min(rows, r0 + band);
                    SeedBits.pack(codes, cols, false, true, unknownIsObstacle, packed, r0, r1);
                    for (int r = r0; r < r1; r++) {
                        System.arraycopy(packed, r * words, row, 0, words);
                        unpackRow(row, codes, r * cols, cols, out);
                    }
                };
            }));
            return;
        }
        int radius = halfWidths.length - 1;
        // one horizontally dilated copy of every row for each distinct half-width, smallest first: the next one
        // grows from the previous by unit spreads when that is cheaper than doubling from the row again
        int[] distinct = java.util.Arrays.stream(halfWidths).distinct().sorted().toArray();
        long[][] dilated = new long[distinct.length][];
        for (int k = 0; k < distinct.length; k++) {
            dilated[k] = new long[rows * words];
        }
        int[] slotOf = new int[halfWidths.length];
        for (int dy = 0; dy <= radius; dy++) {
            slotOf[dy] = java.util.Arrays.binarySearch(distinct, halfWidths[dy]);
        }
        StagedBands.Stage horizontal = new StagedBands.Stage(bands, () -> {
            long[] scratch = new long[words];
            return b -> {
                int r0 = b * band;
                int r1 = Math.min(rows, r0 + band);
                SeedBits.pack(codes, cols, false, true, unknownIsObstacle, packed, r0, r1);
                for (int k = 0; k < distinct.length; k++) {
                    int grow = k == 0 ? Integer.MAX_VALUE : distinct[k] - distinct[k - 1];
                    boolean incremental = grow <= 2 * (32 - Integer.numberOfLeadingZeros(Math.max(distinct[k], 1)));
                    for (int r = r0; r < r1; r++) {
                        int o = r * words;
                        if (incremental) {
                            System.arraycopy(dilated[k - 1], o, dilated[k], o, words);
                            for (int step = 0; step < grow; step++) {
                                spread(dilated[k], o, words, 1, lastMask, scratch);
                            }
                        } else {
                            horizontal(packed, o, words, distinct[k], lastMask, dilated[k], scratch);
                        }
                    }
                }
            };
        });
        StagedBands.Stage vertical = new StagedBands.Stage(bands, () -> {
            long[] row = new long[words];
            return b -> {
                int r0 = b * band;
                int r1 = Math.min(rows, r0 + band);
                for (int r = r0; r < r1; r++) {
                    java.util.Arrays.fill(row, 0L);
                    int from = Math.max(0, r - radius);
                    int to = Math.min(rows - 1, r + radius);
                    for (int rr = from; rr <= to; rr++) {
                        long[] src = dilated[slotOf[Math.abs(rr - r)]];
                        int o = rr * words;
                        for (int i = 0; i < words; i++) {
                            row[i] |= src[o + i];
                        }
                    }
                    unpackRow(row, codes, r * cols, cols, out);
                }
            };
        });
        StagedBands.run(pool, tasks, () -> { }, 0, horizontal, vertical);
    }

    /**
     * dst row = the src row dilated by {@code [-w, w]} columns, within the row. Symmetric doubling:
     * {@code D(2k) = D(k) | up(D(k), k) | down(D(k), k)} and {@code D(k + 1) = D(k) | up(D(k), 1) | down(D(k), 1)},
     * following the bits of w from the top. Cutting each step at the row's ends loses nothing: every cell of
     * {@code [c - 2k, c + 2k]} inside the row is within k of a cell of {@code [c - k, c + k]} inside the row.
     */
    private static void horizontal(long[] src, int offset, int words, int w, long lastMask, long[] dst,
            long[] scratch) {
        System.arraycopy(src, offset, dst, offset, words);
        int k = 0;
        for (int bit = Integer.highestOneBit(Math.max(w, 1)); bit > 0; bit >>= 1) {
            if (k > 0) {
                spread(dst, offset, words, k, lastMask, scratch);
                k *= 2;
            }
            if ((w & bit) != 0) {
                spread(dst, offset, words, 1, lastMask, scratch);
                k += 1;
            }
        }
    }

    /**
     * row |= up(row, s) | down(row, s), in place. Shifts within a word ({@code s < 64}, every spread of a disc up to
     * 63 cells wide) carry the neighbouring words in registers; longer ones read a copy in scratch.
     */
    private static void spread(long[] row, int offset, int words, int s, long lastMask, long[] scratch) {
        if (s < 64) {
            int back = 64 - s;
            long previous = 0;
            long current = row[offset];
            int last = offset + words - 1;
            for (int i = offset; i < last; i++) {
                long next = row[i + 1];
                row[i] = current | (current << s) | (previous >>> back) | (current >>> s) | (next << back);
                previous = current;
                current = next;
            }
            row[last] = (current | (current << s) | (previous >>> back) | (current >>> s)) & lastMask;
            return;
        }
        System.arraycopy(row, offset, scratch, 0, words);
        int q = s >>> 6;
        int b = s & 63;
        for (int i = 0; i < words; i++) {
            long up = 0;
            int j = i - q;
            if (j >= 0) {
                up = b == 0 ? scratch[j] : (scratch[j] << b) | (j >= 1 ? scratch[j - 1] >>> (64 - b) : 0L);
            }
            long down = 0;
            j = i + q;
            if (j < words) {
                down = b == 0 ? scratch[j] : (scratch[j] >>> b) | (j + 1 < words ? scratch[j + 1] << (64 - b) : 0L);
            }
            row[offset + i] |= up | down;
        }
        row[offset + words - 1] &= lastMask;
    }

    /**
     * out row = 1 where the bit is set, else the input code: the row's codes are copied, then only the groups of
     * eight cells with a set bit are rewritten, one long each.
     */
    private static void unpackRow(long[] row, byte[] codes, int base, int cols, byte[] out) {
        System.arraycopy(codes, base, out, base, cols);
        for (int i = 0, c = 0; c < cols; i++, c += 64) {
            long word = row[i];
            if (c + 64 <= cols) {
                while (word != 0) {
                    int k = Long.numberOfTrailingZeros(word) & ~7;
                    long spread = SPREAD[(int) (word >>> k) & 0xFF];
                    int p = base + c + k;
                    long v = (long) LONGS.get(out, p);
                    LONGS.set(out, p, (v & ~(spread * 0xFF)) | spread);
                    word &= ~(0xFFL << k);
                }
            } else {
                for (int k = 0; c + k < cols; k++) {
                    if ((word >>> k & 1) != 0) {
                        out[base + c + k] = 1;
                    }
                }
            }
        }
    }
}
