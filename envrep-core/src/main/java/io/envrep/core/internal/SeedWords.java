package io.envrep.core.internal;

import io.envrep.core.grid.CellState;
import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;

/**
 * Whether eight consecutive cell codes contain a seed, in a few long operations. Grid codes are only
 * {@link CellState}'s three (0, 1, 255), so a seed set is empty, all codes, one code X (some byte equals X) or all
 * but one code Y (some byte differs from Y).
 */
final class SeedWords {

    private static final VarHandle LONGS = MethodHandles.byteArrayViewVarHandle(long[].class,
            ByteOrder.LITTLE_ENDIAN);
    private static final long ONES = 0x0101010101010101L;
    private static final long HIGH = 0x8080808080808080L;
    private static final int[] CODES = {CellState.FREE.code(), CellState.OCCUPIED.code(), CellState.UNKNOWN.code()};

    private final int seeds;
    // the one seed code, or the one code that is not a seed, in every byte
    private final long pattern;

    private SeedWords(int seeds, long pattern) {
        this.seeds = seeds;
        this.pattern = pattern;
    }

    /**
     * The test for a seed set.
     *
     * @param seed 256 flags, indexed by unsigned code
     * @return the test
     */
    static SeedWords of(boolean[] seed) {
        int count = 0;
        int in = 0;
        int out = 0;
        for (int code : CODES) {
            if (seed[code]) {
                count++;
                in = code;
            } else {
                out = code;
            }
        }
        return new SeedWords(count, ONES * (count == 1 ? in : out));
    }

    /**
     * Whether one of the eight codes from {@code at} is a seed ({@code at + 8 <= codes.length}).
     *
     * @param codes grid codes
     * @param at    the first of the eight
     * @return whether one is a seed
     */
    boolean anySeed(byte[] codes, int at) {
        switch (seeds) {
            case 0:
                return false;
            case 1:
                long v = (long) LONGS.get(codes, at) ^ pattern;
                // some byte of v is zero
                return ((v - ONES) & ~v & HIGH) != 0;
            case 2:
                return (long) LONGS.get(codes, at) != pattern;
            default:
                return true;
        }
    }
}
