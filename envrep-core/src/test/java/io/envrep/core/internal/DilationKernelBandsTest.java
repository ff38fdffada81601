package io.envrep.core.internal;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;

import java.util.Random;
import java.util.concurrent.ForkJoinPool;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** The dilation kernel in bands of rows must give results identical to the sequential kernel. */
class DilationKernelBandsTest {

    private static ForkJoinPool pool;

    @BeforeAll
    static void startPool() {
        pool = new ForkJoinPool(4);
    }

    @AfterAll
    static void stopPool() {
        pool.shutdown();
    }

    @Test
    void bandedDilation_smallBandsOnSeededGrids_isIdenticalToSequential() {
        Random random = new Random(20261213L);
        int[][] shapes = {{1, 300}, {300, 1}, {1, 1}, {37, 65}, {64, 64}, {129, 70}, {200, 3}};
        for (int[] shape : shapes) {
            for (double density : new double[] {-1, 0.0, 0.002, 0.05, 0.4, 2}) {
                byte[] codes = TestCodes.random(random, shape[0] * shape[1], density);
                for (double t : new double[] {0, 1, 2, 9, 36, 40.5, 200}) {
                    for (boolean closed : new boolean[] {false, true}) {
                        int[] w = DilationKernel.halfWidths(t, closed);
                        for (boolean unknown : new boolean[] {false, true}) {
                            byte[] expected = new byte[codes.length];
                            DilationKernel.dilate(codes, shape[0], shape[1], unknown, w, expected);
                            for (int band : new int[] {1, 2, 3, 7, 50}) {
                                byte[] actual = new byte[codes.length];
                                DilationKernel.dilate(codes, shape[0], shape[1], unknown, w, actual, pool, band);
                                assertArrayEquals(expected, actual, shape[0] + " x " + shape[1] + " density "
                                        + density + " t " + t + " closed " + closed + " band " + band);
                            }
                        }
                    }
                }
            }
        }
    }

    @Test
    void pooledDilation_largeGrids_isIdenticalToSequential() {
        Random random = new Random(20261214L);
        int[][] shapes = {{1, 70000}, {70000, 1}, {700, 300}, {513, 1029}, {1100, 2000}};
        for (int[] shape : shapes) {
            for (double density : new double[] {0.001, 0.05}) {
                byte[] codes = TestCodes.random(random, shape[0] * shape[1], density);
                for (double t : new double[] {0, 36, 3600}) {
                    int[] w = DilationKernel.halfWidths(t, false);
                    byte[] expected = new byte[codes.length];
                    DilationKernel.dilate(codes, shape[0], shape[1], true, w, expected);
                    byte[] actual = new byte[codes.length];
                    DilationKernel.dilate(codes, shape[0], shape[1], true, w, actual, pool);
                    assertArrayEquals(expected, actual, shape[0] + " x " + shape[1] + " t " + t);
                }
            }
        }
    }
}
