package io.envrep.core.internal;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;

import java.util.Random;
import java.util.concurrent.ForkJoinPool;
import org.junit.jupiter.api.Test;

/**
 * The kernels on packed seed bits, the disc dilation in bands of rows and the Manhattan distance in bands and strips
 * of columns, must give results identical to the sequential kernels (which the inflation and distance tests
 * compare with brute force). Small grids are split as large ones would be, so the edges of bands and strips, where
 * the nearest seed of a row may lie in another strip, are crossed often.
 */
class PackedKernelsParallelTest {

    /** Its workers are daemon threads, which end with the JVM. */
    private static final ForkJoinPool pool = new ForkJoinPool(4);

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
                                DilationKernel.dilate(codes, shape[0], shape[1], unknown, w, actual, pool, 4, band);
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

    @Test
    void strips_onSeededGrids_areIdenticalToSequential() {
        Random random = new Random(20261217L);
        int[][] shapes = {{1, 300}, {300, 1}, {1, 1}, {37, 65}, {64, 129}, {129, 200}, {20, 1000}};
        boolean[][] selections = {{false, true, true}, {false, true, false}, {true, false, false},
            {true, false, true}};
        for (int[] shape : shapes) {
            for (double density : new double[] {-1, 0.0, 0.0005, 0.002, 0.05, 0.4, 2}) {
                byte[] codes = TestCodes.random(random, shape[0] * shape[1], density);
                for (boolean[] s : selections) {
                    int[] expected = new int[codes.length];
                    ManhattanKernel.manhattan(codes, shape[0], shape[1], s[0], s[1], s[2], expected, null);
                    for (int workers : new int[] {2, 3, 5, 16}) {
                        int[] actual = new int[codes.length];
                        ManhattanKernel.manhattan(codes, shape[0], shape[1], s[0], s[1], s[2], actual, pool,
                                workers);
                        assertArrayEquals(expected, actual, shape[0] + " x " + shape[1] + " density " + density
                                + " seeds free/occupied/unknown " + s[0] + "/" + s[1] + "/" + s[2] + ", "
                                + workers + " workers");
                    }
                }
            }
        }
    }

    /** Grids of more than 2^21 cells take two workers of the pool by default (one per 2^20 cells). */
    @Test
    void defaultSplit_largeGrid_isIdenticalToSequential() {
        Random random = new Random(20261218L);
        int[][] shapes = {{1100, 2000}, {3000, 700}};
        for (int[] shape : shapes) {
            byte[] codes = TestCodes.random(random, shape[0] * shape[1], 0.002);
            int[] expected = new int[codes.length];
            ManhattanKernel.manhattan(codes, shape[0], shape[1], false, true, true, expected, null);
            int[] actual = new int[codes.length];
            ManhattanKernel.manhattan(codes, shape[0], shape[1], false, true, true, actual, pool);
            assertArrayEquals(expected, actual, shape[0] + " x " + shape[1]);
        }
    }
}
