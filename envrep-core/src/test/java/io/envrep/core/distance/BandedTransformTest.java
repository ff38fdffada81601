package io.envrep.core.distance;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.sdf.SignedDistanceField;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.ForkJoinPool;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The kernels' code paths that small oracle grids do not reach: the parallel column pass in bands of rows (at least
 * 32 rows per band, so grids of 64 rows and more), whose bands learn the seeds above and below them from the other
 * bands, the Euclidean row pass by runs of equal column distance on grids with long runs, and the L1 kernel's
 * packed rows on grids wider than 64 cells.
 */
class BandedTransformTest {

    private static ForkJoinPool pool;

    @BeforeAll
    static void startPool() {
        pool = new ForkJoinPool(4);
    }

    @AfterAll
    static void stopPool() {
        pool.shutdown();
    }

    /** Grids of 64 to 130 rows: random at several densities, and seeds only in a few rows of one band. */
    private static List<OccupancyGrid> tallGrids() {
        Random random = new Random(20261214L);
        List<OccupancyGrid> grids = new ArrayList<>();
        int[][] shapes = {{64, 5}, {100, 37}, {130, 1}, {97, 29}};
        for (int[] shape : shapes) {
            for (double density : new double[] {0.002, 0.02, 0.3}) {
                grids.add(RandomGrids.random(random, shape[0], shape[1], density, 0.01));
            }
        }
        // seeds only near the top, only near the bottom, only in a middle band: columns without any seed, and
        // bands that see seeds only through other bands
        int[] seedRows = {0, 3, 127, 70};
        for (int seedRow : seedRows) {
            OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(128, 23, 0.05));
            for (int c = 0; c < 23; c += 1 + random.nextInt(5)) {
                b.set(seedRow, c, CellState.OCCUPIED);
            }
            grids.add(b.build());
        }
        // one obstacle cell: one seeded column, every row a single parabola
        grids.add(OccupancyGrid.builder(GridGeometry.of(90, 31, 0.05)).set(45, 30, CellState.OCCUPIED).build());
        grids.add(OccupancyGrid.filled(GridGeometry.of(70, 9, 0.05), CellState.FREE));
        grids.add(OccupancyGrid.filled(GridGeometry.of(70, 9, 0.05), CellState.OCCUPIED));
        return grids;
    }

    @Test
    void transform_sequentialAndInBandsOfRows_equalsBruteForce() {
        for (DistanceMetric metric : new DistanceMetric[] {DistanceMetric.EUCLIDEAN, DistanceMetric.MANHATTAN}) {
            for (UnknownCells unknown : UnknownCells.values()) {
                DistanceTransform.Options sequential = DistanceTransform.Options.of(metric).withUnknownCells(unknown);
                DistanceTransform.Options banded = sequential.withParallelism(Parallelism.of(pool));
                for (OccupancyGrid grid : tallGrids()) {
                    DistanceField a = DistanceTransform.of(sequential).apply(grid);
                    DistanceField b = DistanceTransform.of(banded).apply(grid);
                    GridGeometry g = grid.geometry();
                    for (int r = 0; r < g.rows(); r++) {
                        for (int c = 0; c < g.cols(); c++) {
                            long expected = DistanceTransformTest.bruteForceSquared(grid, metric, unknown, r, c);
                            String where = metric + " " + unknown + " " + grid + " at (" + r + ", " + c + ")";
                            assertEquals(expected, a.squaredDistanceCells(r, c), "sequential " + where);
                            assertEquals(expected, b.squaredDistanceCells(r, c), "banded " + where);
                        }
                    }
                }
            }
        }
    }

    /**
     * The CENTER SDF's one-pass kernel (both transforms row by row, one field) against brute force on both sides:
     * {@code +d} to the nearest obstacle off the obstacles, {@code -d} to the nearest non-obstacle on them,
     * sequentially and in bands, with both unknown-cell rules.
     */
    @Test
    void centerSdf_sequentialAndInBandsOfRows_equalsBruteForceOnBothSides() {
        for (UnknownCells unknown : UnknownCells.values()) {
            DistanceTransform.Options sequential = DistanceTransform.Options.DEFAULT.withUnknownCells(unknown);
            DistanceTransform.Options banded = sequential.withParallelism(Parallelism.of(pool));
            for (OccupancyGrid grid : tallGrids()) {
                SignedDistanceField a = SignedDistanceField.compute(grid, sequential);
                SignedDistanceField b = SignedDistanceField.compute(grid, banded);
                GridGeometry g = grid.geometry();
                for (int r = 0; r < g.rows(); r++) {
                    for (int c = 0; c < g.cols(); c++) {
                        double expected = bruteForceSignedCells(grid, unknown, r, c);
                        String where = unknown + " " + grid + " at (" + r + ", " + c + ")";
                        assertEquals(expected, a.signedDistanceCells(r, c), "sequential " + where);
                        assertEquals(expected, b.signedDistanceCells(r, c), "banded " + where);
                    }
                }
            }
        }
    }

    /** + the distance to the nearest obstacle centre, or − that to the nearest non-obstacle; ±infinity if none. */
    private static double bruteForceSignedCells(OccupancyGrid grid, UnknownCells unknown, int row, int col) {
        boolean inside = isObstacle(grid, unknown, row, col);
        GridGeometry g = grid.geometry();
        long best = Long.MAX_VALUE;
        for (int r = 0; r < g.rows(); r++) {
            for (int c = 0; c < g.cols(); c++) {
                if (isObstacle(grid, unknown, r, c) != inside) {
                    long dr = r - row;
                    long dc = c - col;
                    best = Math.min(best, dr * dr + dc * dc);
                }
            }
        }
        double d = best == Long.MAX_VALUE ? Double.POSITIVE_INFINITY : Math.sqrt(best);
        return inside ? -d : d;
    }

    private static boolean isObstacle(OccupancyGrid grid, UnknownCells unknown, int r, int c) {
        CellState s = grid.state(r, c);
        return s == CellState.OCCUPIED || (s == CellState.UNKNOWN && unknown == UnknownCells.OCCUPIED);
    }

    /**
     * The row pass by runs against Meijster's scan over every column (still the kernel of the feature transform),
     * on larger grids of rectangles (long runs, one-cell runs at their corners) and noise.
     */
    @Test
    void euclidean_rowPassByRuns_equalsScanOverAllColumns() {
        Random random = new Random(20261215L);
        int[][] shapes = {{300, 400}, {257, 1}, {1, 333}, {128, 513}, {411, 97}};
        for (int[] shape : shapes) {
            for (int rectangles : new int[] {0, 1, 12, 80}) {
                for (double noise : new double[] {0.0, 0.001, 0.05}) {
                    OccupancyGrid grid = rectanglesAndNoise(random, shape[0], shape[1], rectangles, noise);
                    DistanceTransform plain = DistanceTransform.of(DistanceTransform.Options.DEFAULT);
                    DistanceTransform banded = DistanceTransform.of(
                            DistanceTransform.Options.DEFAULT.withParallelism(Parallelism.of(pool)));
                    DistanceField meijster = plain.applyWithFeatures(grid);
                    DistanceField byRuns = plain.apply(grid);
                    DistanceField byRunsBanded = banded.apply(grid);
                    for (int r = 0; r < shape[0]; r++) {
                        for (int c = 0; c < shape[1]; c++) {
                            String where = shape[0] + " x " + shape[1] + ", " + rectangles + " rectangles, noise "
                                    + noise + " at (" + r + ", " + c + ")";
                            assertEquals(meijster.squaredDistanceCells(r, c), byRuns.squaredDistanceCells(r, c),
                                    where);
                            assertEquals(meijster.squaredDistanceCells(r, c),
                                    byRunsBanded.squaredDistanceCells(r, c), "banded " + where);
                        }
                    }
                }
            }
        }
    }

    /**
     * The L1 kernel on grids wider than a word of seed bits (whole words and a tail, runs of seeds crossing words,
     * rows without seed) with unknown cells counted both ways, against a breadth-first brushfire: the obstacles'
     * field, and through the L1 signed distance field the non-obstacles' too (its inside). Sequentially and on a
     * pool of four, which the kernel uses for grids of more than 2^20 cells only (the last shape: two strips of
     * columns; smaller grids split into strips are compared with the sequential kernel in
     * {@code PackedKernelsParallelTest}).
     */
    @Test
    void manhattan_onWideGridsWithUnknownCells_equalsBrushfire() {
        Random random = new Random(20261216L);
        int[][] shapes = {{300, 400}, {257, 1}, {1, 333}, {128, 513}, {411, 97}, {70, 2000}, {5, 64}, {9, 257},
            {1030, 1030}};
        for (UnknownCells unknown : UnknownCells.values()) {
            DistanceTransform.Options l1 = DistanceTransform.Options.of(DistanceMetric.MANHATTAN)
                    .withUnknownCells(unknown);
            DistanceTransform plain = DistanceTransform.of(l1);
            DistanceTransform pooled = DistanceTransform.of(l1.withParallelism(Parallelism.of(pool)));
            for (int[] shape : shapes) {
                boolean large = (long) shape[0] * shape[1] > 1 << 20;
                for (int rectangles : large ? new int[] {12} : new int[] {1, 12, 80}) {
                    for (double noise : large ? new double[] {0.001} : new double[] {0.0, 0.001, 0.05}) {
                        OccupancyGrid grid = rectanglesAndNoise(random, shape[0], shape[1], rectangles, noise);
                        boolean unknownIsObstacle = unknown == UnknownCells.OCCUPIED;
                        int[] toObstacles = brushfire(grid, s -> s == CellState.OCCUPIED
                                || (unknownIsObstacle && s == CellState.UNKNOWN));
                        int[] toFree = brushfire(grid, s -> s == CellState.FREE
                                || (!unknownIsObstacle && s == CellState.UNKNOWN));
                        DistanceField a = plain.apply(grid);
                        DistanceField b = pooled.apply(grid);
                        SignedDistanceField sdf = SignedDistanceField.compute(grid, l1);
                        for (int r = 0; r < shape[0]; r++) {
                            for (int c = 0; c < shape[1]; c++) {
                                int e = toObstacles[r * shape[1] + c];
                                double want = e < 0 ? Double.POSITIVE_INFINITY : e;
                                String where = shape[0] + " x " + shape[1] + ", " + rectangles + " rectangles, "
                                        + "noise " + noise + ", unknown " + unknown + " at (" + r + ", " + c + ")";
                                assertEquals(want, a.distanceCells(r, c), where);
                                assertEquals(want, b.distanceCells(r, c), "pooled " + where);
                                if (e == 0) {
                                    int inside = toFree[r * shape[1] + c];
                                    assertEquals(inside < 0 ? Double.NEGATIVE_INFINITY : -inside,
                                            sdf.signedDistanceCells(r, c), "inside " + where);
                                }
                            }
                        }
                    }
                }
            }
        }
    }

    /** 4-neighbour breadth-first search from every seed cell at once; -1 where unreached. */
    private static int[] brushfire(OccupancyGrid grid, java.util.function.Predicate<CellState> seed) {
        int rows = grid.geometry().rows();
        int cols = grid.geometry().cols();
        int[] d = new int[rows * cols];
        java.util.Arrays.fill(d, -1);
        java.util.ArrayDeque<Integer> queue = new java.util.ArrayDeque<>();
        for (int r = 0; r < rows; r++) {
            for (int c = 0; c < cols; c++) {
                if (seed.test(grid.state(r, c))) {
                    d[r * cols + c] = 0;
                    queue.add(r * cols + c);
                }
            }
        }
        int[][] steps = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        while (!queue.isEmpty()) {
            int i = queue.poll();
            int r = i / cols;
            int c = i % cols;
            for (int[] s : steps) {
                int nr = r + s[0];
                int nc = c + s[1];
                if (nr >= 0 && nr < rows && nc >= 0 && nc < cols && d[nr * cols + nc] < 0) {
                    d[nr * cols + nc] = d[i] + 1;
                    queue.add(nr * cols + nc);
                }
            }
        }
        return d;
    }

    private static OccupancyGrid rectanglesAndNoise(Random random, int rows, int cols, int rectangles,
            double noise) {
        OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(rows, cols, 0.05));
        for (int i = 0; i < rectangles; i++) {
            int r0 = random.nextInt(rows);
            int c0 = random.nextInt(cols);
            int r1 = Math.min(rows, r0 + 1 + random.nextInt(Math.max(1, rows / 4)));
            int c1 = Math.min(cols, c0 + 1 + random.nextInt(Math.max(1, cols / 4)));
            CellState state = random.nextInt(4) == 0 ? CellState.UNKNOWN : CellState.OCCUPIED;
            for (int r = r0; r < r1; r++) {
                for (int c = c0; c < c1; c++) {
                    b.set(r, c, state);
                }
            }
        }
        for (int r = 0; r < rows; r++) {
            for (int c = 0; c < cols; c++) {
                if (random.nextDouble() < noise) {
                    b.set(r, c, CellState.OCCUPIED);
                }
            }
        }
        return b.build();
    }
}
