package io.envrep.core.internal;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

class StagedBandsTest {

    /** Its workers are daemon threads, which end with the JVM. */
    private static final ForkJoinPool pool = new ForkJoinPool(4);

    @Test
    void run_everyStageSeesAllOfTheStageBefore_andGatedStagesSeeMeanwhile() {
        int bands = 37;
        for (ForkJoinPool where : new ForkJoinPool[] {null, pool}) {
            for (int repeat = 0; repeat < 20; repeat++) {
                int[] first = new int[bands];
                int[] second = new int[bands];
                int[] third = new int[bands];
                int[] given = new int[1];
                AtomicInteger workers = new AtomicInteger();
                StagedBands.run(where, 4, () -> given[0] = 1000, 2,
                        // band 0 is slow, so that other tasks reach the next stage while it runs
                        new StagedBands.Stage(bands, () -> b -> {
                            if (b == 0) {
                                spin(2_000_000L);
                            }
                            first[b] = b + 1;
                        }),
                        // every band of the second stage sums the whole first one
                        new StagedBands.Stage(bands, () -> {
                            workers.incrementAndGet();
                            return b -> {
                                int sum = 0;
                                for (int v : first) {
                                    sum += v;
                                }
                                second[b] = sum;
                            };
                        }),
                        new StagedBands.Stage(bands, () -> b -> third[b] = second[bands - 1 - b] + given[0]));
                int sum = bands * (bands + 1) / 2;
                int[] sums = new int[bands];
                java.util.Arrays.fill(sums, sum);
                assertArrayEquals(sums, second);
                java.util.Arrays.fill(sums, sum + 1000);
                assertArrayEquals(sums, third);
                assertTrue(workers.get() >= 1 && workers.get() <= 4, "workers made " + workers.get());
            }
        }
    }

    @Test
    void run_aBandThatThrows_failsTheCallWithoutHanging() {
        assertThrows(IllegalStateException.class, () -> org.junit.jupiter.api.Assertions.assertTimeoutPreemptively(
                Duration.ofSeconds(30), () -> StagedBands.run(pool, 4, () -> { }, 0,
                        new StagedBands.Stage(8, () -> b -> {
                            if (b == 5) {
                                throw new IllegalStateException("band 5");
                            }
                        }),
                        new StagedBands.Stage(8, () -> b -> { }))));
    }

    @Test
    void run_meanwhileThatThrows_failsTheCallAndStopsTheGatedStages() {
        AtomicBoolean gatedRan = new AtomicBoolean();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> org.junit.jupiter.api.Assertions.assertTimeoutPreemptively(Duration.ofSeconds(30),
                        () -> StagedBands.run(pool, 4, () -> {
                            throw new IllegalArgumentException("no output");
                        }, 1, new StagedBands.Stage(8, () -> b -> { }),
                                new StagedBands.Stage(8, () -> b -> gatedRan.set(true)))));
        assertEquals("no output", e.getMessage());
        assertTrue(!gatedRan.get(), "a gated stage ran after meanwhile failed");
    }

    private static void spin(long nanos) {
        long end = System.nanoTime() + nanos;
        while (System.nanoTime() < end) {
            Thread.onSpinWait();
        }
    }
}
