package io.envrep.core.distance;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.sdf.SignedDistanceField;
import java.util.Random;
import java.util.concurrent.ForkJoinPool;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** Parallel kernels must give results identical to the sequential ones (BoofCV's CompareIdenticalFunctions). */
class ParallelTransformTest {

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
    void parallelEdt_onSeededGridsOfManyShapes_isIdenticalToSequential() {
        Random random = new Random(20261213L);
        // shapes below and above the band sizes (256 columns, 65536 cells per row band), including 1 x N and N x 1
        int[][] shapes = {{1, 3000}, {3000, 1}, {700, 300}, {300, 700}, {513, 1029}, {1200, 1200}};
        for (int[] shape : shapes) {
            for (double density : new double[] {0.0, 0.0005, 0.05, 0.4}) {
                OccupancyGrid grid = RandomGrids.random(random, shape[0], shape[1], density, 0.02);
                for (DistanceMetric metric : DistanceMetric.values()) {
                    DistanceTransform.Options sequential = DistanceTransform.Options.of(metric);
                    DistanceTransform.Options parallel = sequential.withParallelism(Parallelism.of(pool));
                    DistanceField a = DistanceTransform.of(sequential).apply(grid);
                    DistanceField b = DistanceTransform.of(parallel).apply(grid);
                    assertArrayEquals(a.copyStoredValues(), b.copyStoredValues(), metric + " " + shape[0] + " x "
                            + shape[1]);
                    assertEquals(SignedDistanceField.compute(grid, sequential),
                            SignedDistanceField.compute(grid, parallel));
                }
                DistanceTransform.Options pooled = DistanceTransform.Options.DEFAULT.withParallelism(
                        Parallelism.of(pool));
                DistanceField f1 = DistanceTransform.of(DistanceTransform.Options.DEFAULT).applyWithFeatures(grid);
                DistanceField f2 = DistanceTransform.of(pooled).applyWithFeatures(grid);
                for (int r = 0; r < shape[0]; r += 7) {
                    for (int c = 0; c < shape[1]; c += 7) {
                        assertEquals(f1.nearestObstacle(r, c), f2.nearestObstacle(r, c));
                    }
                }
            }
        }
    }

    @Test
    void parallelEdt_calledFromInsideThePool_completesAndIsIdenticalToSequential() throws Exception {
        // the caller's join runs the transform's tasks itself when no other worker is free: a pool of one whose only
        // worker asks, and a pool of two whose other worker is held busy until the transform is done
        OccupancyGrid grid = RandomGrids.random(new Random(7L), 900, 700, 0.05, 0.02);
        int[] expected = DistanceTransform.compute(grid).copyStoredValues();
        ForkJoinPool single = new ForkJoinPool(1);
        try {
            DistanceTransform pooled = DistanceTransform.of(
                    DistanceTransform.Options.DEFAULT.withParallelism(Parallelism.of(single)));
            int[] got = single.submit(() -> pooled.apply(grid).copyStoredValues())
                    .get(60, java.util.concurrent.TimeUnit.SECONDS);
            assertArrayEquals(expected, got);
        } finally {
            single.shutdownNow();
        }
        ForkJoinPool pair = new ForkJoinPool(2);
        try {
            java.util.concurrent.CountDownLatch done = new java.util.concurrent.CountDownLatch(1);
            java.util.concurrent.CountDownLatch busy = new java.util.concurrent.CountDownLatch(1);
            pair.execute(() -> {
                busy.countDown();
                try {
                    done.await();
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            });
            busy.await();
            DistanceTransform pooled = DistanceTransform.of(
                    DistanceTransform.Options.DEFAULT.withParallelism(Parallelism.of(pair)));
            int[] got = pair.submit(() -> pooled.apply(grid).copyStoredValues())
                    .get(60, java.util.concurrent.TimeUnit.SECONDS);
            done.countDown();
            assertArrayEquals(expected, got);
        } finally {
            pair.shutdownNow();
        }
    }
}
