package io.envrep.core.internal;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** The eight-at-a-time mapping against the plain table lookup it replaces. */
class ByteRunsTest {

    private static byte[] table(int t1, int t2, int a, int b, int c) {
        byte[] t = new byte[256];
        for (int v = 0; v < 256; v++) {
            t[v] = (byte) (v < t1 ? a : v < t2 ? b : c);
        }
        return t;
    }

    private static void assertMapsLikeTheTable(byte[] table, byte[] src, int srcOffset, int dstOffset, int length) {
        byte[] expected = new byte[dstOffset + length + 3];
        byte[] actual = expected.clone();
        for (int i = 0; i < length; i++) {
            expected[dstOffset + i] = table[src[srcOffset + i] & 0xFF];
        }
        ByteRuns runs = ByteRuns.of(table);
        assertNotNull(runs);
        runs.apply(src, srcOffset, actual, dstOffset, length);
        assertArrayEquals(expected, actual);
    }

    @Test
    void everyPairOfThresholds_mapsEveryByteLikeTheTable() {
        // every byte value, at every position within a long and in the tail
        byte[] src = new byte[256 + 13];
        for (int i = 0; i < src.length; i++) {
            src[i] = (byte) (i * 7 + 3);
        }
        Random random = new Random(11L);
        for (int t1 = 0; t1 <= 256; t1++) {
            for (int t2 = t1; t2 <= 256; t2++) {
                int[] values = {random.nextInt(256) - 128, 0, 100, -1};
                byte[] t = table(t1, t2, values[random.nextInt(4)], values[random.nextInt(4)],
                        values[random.nextInt(4)]);
                assertMapsLikeTheTable(t, src, (t1 + t2) % 5, t2 % 3, src.length - 5);
            }
        }
    }

    @Test
    void seededRandomRows_mapLikeTheTable() {
        Random random = new Random(12L);
        for (int k = 0; k < 2000; k++) {
            int t1 = random.nextInt(257);
            int t2 = t1 + random.nextInt(257 - t1);
            byte[] t = table(t1, t2, 100, -1, 0);
            byte[] src = new byte[random.nextInt(300)];
            random.nextBytes(src);
            if (k % 2 == 0) {
                // stretches of one value (zeros among them), as in maps: the repeated-long path
                byte[] values = {0, (byte) 254, (byte) 205, (byte) random.nextInt(256)};
                for (int i = 0; i < src.length; ) {
                    int run = 1 + random.nextInt(40);
                    byte v = values[random.nextInt(values.length)];
                    for (int j = 0; j < run && i < src.length; j++) {
                        src[i++] = v;
                    }
                }
            }
            int offset = src.length == 0 ? 0 : random.nextInt(src.length);
            assertMapsLikeTheTable(t, src, offset, random.nextInt(9), src.length - offset);
        }
    }

    @Test
    void moreThanThreeRuns_isRefused() {
        byte[] t = table(10, 20, 1, 2, 3);
        t[255] = 4;
        assertNull(ByteRuns.of(t));
        byte[] alternating = table(10, 20, 1, 2, 1);
        alternating[200] = 2;
        assertNull(ByteRuns.of(alternating));
    }
}
