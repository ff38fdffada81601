package io.envrep.core.internal;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;

/**
 * A 256-entry byte lookup table that is piecewise constant with at most three runs ({@code a} below {@code t1},
 * {@code b} from {@code t1} below {@code t2}, {@code c} from {@code t2}), applied eight bytes at a time in a long
 * (SIMD within a register) instead of one table load per byte.
 *
 * <p>DESIGN NOTE: a trinary map's table is three runs (occupied, unknown, free, in grey order: the thresholds
 * compare a probability that is monotone in the grey value). The per-byte lookup was the whole difference between
 * loading the warehouse map and reading its bytes; the comparisons {@code x >= t} of all eight bytes at once take
 * a dozen long operations (the high bit and the low seven bits compared separately, so no borrow crosses bytes).
 */
public final class ByteRuns {

    private static final VarHandle LONGS = MethodHandles.byteArrayViewVarHandle(long[].class,
            ByteOrder.LITTLE_ENDIAN);
    private static final long HIGH = 0x8080808080808080L;
    private static final long ONES = 0x0101010101010101L;

    private final byte[] table;
    private final long a;
    private final long aXorB;
    private final long bXorC;
    private final long low1;
    private final long low2;
    private final boolean high1;
    private final boolean high2;

    private ByteRuns(byte[] table, int t1, int t2) {
        this.table = table;
        int va = table[0];
        int vb = table[t1];
        int vc = table[t2];
        this.a = broadcast(va);
        this.aXorB = broadcast(va ^ vb);
        this.bXorC = broadcast(vb ^ vc);
        this.low1 = broadcast(t1 & 0x7F);
        this.low2 = broadcast(t2 & 0x7F);
        this.high1 = t1 >= 128;
        this.high2 = t2 >= 128;
    }

    private static long broadcast(int b) {
        return (b & 0xFFL) * ONES;
    }

    /**
     * The runs of a table, if it has at most three.
     *
     * @param table 256 entries; not modified, and not to be modified afterwards
     * @return the runs, or null if the table has more than three
     * @throws IllegalArgumentException if the table does not have 256 entries
     */
    public static ByteRuns of(byte[] table) {
        if (table.length != 256) {
            throw new IllegalArgumentException("a byte table has 256 entries, got " + table.length);
        }
        int[] starts = new int[3];
        int runs = 1;
        for (int v = 1; v < 256; v++) {
            if (table[v] != table[v - 1]) {
                if (runs == 3) {
                    return null;
                }
                starts[runs++] = v;
            }
        }
        // one run: every threshold 0 (all bytes >= 0 take c = a); two runs: the second threshold repeats the first
        int t1 = runs > 1 ? starts[1] : 0;
        int t2 = runs > 2 ? starts[2] : t1;
        return new ByteRuns(table, t1, t2);
    }

    /** The mapping of the eight bytes of a long. */
    private long map8(long x) {
        // the high bit of each byte of (x | HIGH) - low: the byte's low seven bits >= the threshold's (no borrow
        // crosses a byte: each byte of x | HIGH is at least 128, each byte of low at most 127)
        long d1 = (x | HIGH) - low1;
        long d2 = (x | HIGH) - low2;
        // with the high bits: x >= t iff (x's high bit or low bits >= t's) for t below 128, (both) from 128
        long ge1 = (high1 ? x & d1 : x | d1) & HIGH;
        long ge2 = (high2 ? x & d2 : x | d2) & HIGH;
        long m1 = (ge1 >>> 7) * 0xFF;
        long m2 = (ge2 >>> 7) * 0xFF;
        return a ^ (m1 & aXorB) ^ (m2 & bXorC);
    }

    /**
     * {@code dst[dstOffset + i] = table[src[srcOffset + i] & 0xFF]} for {@code i < length}.
     *
     * @param src       the bytes to map
     * @param srcOffset where they start
     * @param dst       receives the mapped bytes
     * @param dstOffset where they go
     * @param length    how many
     * @throws IndexOutOfBoundsException if a range is outside its array
     */
    public void apply(byte[] src, int srcOffset, byte[] dst, int dstOffset, int length) {
        int i = 0;
        // maps are mostly long stretches of one grey value: eight bytes equal to the previous eight map as they did
        long previous = 0;
        long mapped = map8(0);
        for (; i <= length - 8; i += 8) {
            long x = (long) LONGS.get(src, srcOffset + i);
            if (x != previous) {
                mapped = map8(x);
                previous = x;
            }
            LONGS.set(dst, dstOffset + i, mapped);
        }
        for (; i < length; i++) {
            dst[dstOffset + i] = table[src[srcOffset + i] & 0xFF];
        }
    }
}
