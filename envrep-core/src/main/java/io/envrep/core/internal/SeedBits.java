package io.envrep.core.internal;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;

/**
 * Rows of cell codes packed into bits, 64 cells per {@code long}: bit {@code c & 63} of word
 * {@code r * words + (c >>> 6)} is cell (r, c), {@code words = ceil(cols / 64)}, the bits past the last column
 * clear. For the kernels that work on whole words of cells (disc dilation, Manhattan distance).
 */
final class SeedBits {

    private static final VarHandle LONGS = MethodHandles.byteArrayViewVarHandle(long[].class,
            ByteOrder.LITTLE_ENDIAN);
    private static final long LOW_BITS = 0x0101010101010101L;
    /** Gathers bit 0 of each byte into the top byte (bit k from byte k). */
    private static final long GATHER = 0x0102040810204080L;

    private SeedBits() {
    }

    /**
     * Words per packed row.
     *
     * @param cols number of columns
     * @return {@code ceil(cols / 64)}
     */
    static int words(int cols) {
        return (cols + 63) >>> 6;
    }

    /**
     * Packs rows {@code [r0, r1)}: a bit is set iff its cell's code is selected. The codes must be those of an
     * occupancy grid (0 free, 1 occupied, 255 unknown); eight cells are read as one long and their bits gathered
     * by a multiply, without branches. Per byte, bit 0 is set for occupied and unknown and bit 1 for unknown only,
     * so the selection is {@code a ^ (b & bit0) ^ (c & bit1)} with {@code a = free},
     * {@code b = free ^ occupied}, {@code c = occupied ^ unknown}. DESIGN NOTE: this replaced (in the disc
     * dilation) skipping runs of free cells with {@code Arrays.mismatch}, one call per difference, and a dense map
     * has a difference every few cells: the dilation took 1.53 against 1.72 ms at 1024^2 and the same at 4096^2
     * (office maps, r = 6 cells, both in one JVM, calls interleaved).
     *
     * @param codes    cell codes, row-major; not modified
     * @param cols     number of columns
     * @param free     whether free cells (code 0) are selected
     * @param occupied whether occupied cells (code 1) are selected
     * @param unknown  whether unknown cells (code 255) are selected
     * @param bits     the packed rows; rows {@code [r0, r1)} are overwritten
     * @param r0       the first row
     * @param r1       the end row (exclusive)
     */
    static void pack(byte[] codes, int cols, boolean free, boolean occupied, boolean unknown, long[] bits, int r0,
            int r1) {
        int words = words(cols);
        long a = free ? LOW_BITS : 0;
        long b = free != occupied ? LOW_BITS : 0;
        long c = occupied != unknown ? LOW_BITS : 0;
        int whole = cols >>> 6;
        for (int r = r0; r < r1; r++) {
            int base = r * cols;
            int o = r * words;
            for (int w = 0; w < whole; w++) {
                int p = base + (w << 6);
                long word = 0;
                for (int k = 0; k < 8; k++) {
                    long v = (long) LONGS.get(codes, p + 8 * k);
                    long t = a ^ (v & b) ^ ((v >>> 1) & c);
                    word |= ((t * GATHER) >>> 56) << (8 * k);
                }
                bits[o + w] = word;
            }
            if (whole < words) {
                long word = 0;
                for (int col = whole << 6; col < cols; col++) {
                    int code = codes[base + col] & 0xFF;
                    boolean selected = code == 0 ? free : code == 1 ? occupied : unknown;
                    if (selected) {
                        word |= 1L << (col & 63);
                    }
                }
                bits[o + whole] = word;
            }
        }
    }

    /**
     * The first set bit at or after c in a packed row, before {@code limit}.
     *
     * @param bits   packed rows
     * @param o      the row's first word
     * @param c      the first column to look at
     * @param limit  the end column (exclusive), at most the row's column count
     * @return the column, or {@code limit} if none
     */
    static int nextSet(long[] bits, int o, int c, int limit) {
        return next(bits, o, c, limit, 0L);
    }

    /**
     * The first clear bit at or after c in a packed row, before {@code limit}.
     *
     * @param bits   packed rows
     * @param o      the row's first word
     * @param c      the first column to look at
     * @param limit  the end column (exclusive), at most the row's column count
     * @return the column, or {@code limit} if none
     */
    static int nextClear(long[] bits, int o, int c, int limit) {
        return next(bits, o, c, limit, -1L);
    }

    private static int next(long[] bits, int o, int c, int limit, long flip) {
        if (c >= limit) {
            return limit;
        }
        int w = c >>> 6;
        int lastWord = (limit - 1) >>> 6;
        long word = (bits[o + w] ^ flip) & (-1L << (c & 63));
        while (word == 0) {
            if (++w > lastWord) {
                return limit;
            }
            word = bits[o + w] ^ flip;
        }
        return Math.min(limit, (w << 6) + Long.numberOfTrailingZeros(word));
    }

    /**
     * The last set bit before c in a packed row.
     *
     * @param bits packed rows
     * @param o    the row's first word
     * @param c    the end column (exclusive)
     * @return the column, or -1 if none
     */
    static int previousSet(long[] bits, int o, int c) {
        if (c <= 0) {
            return -1;
        }
        int w = (c - 1) >>> 6;
        long word = bits[o + w] & (-1L >>> (63 - ((c - 1) & 63)));
        while (word == 0) {
            if (--w < 0) {
                return -1;
            }
            word = bits[o + w];
        }
        return (w << 6) + 63 - Long.numberOfLeadingZeros(word);
    }
}
