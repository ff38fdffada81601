package io.envrep.core.distance;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

class DistanceTransformTest {

    /** O(n^2) oracle: for every cell, the minimum over all obstacle cells of the metric's distance. */
    static long bruteForceSquared(OccupancyGrid grid, DistanceMetric metric, UnknownCells unknownCells, int row,
            int col) {
        GridGeometry g = grid.geometry();
        long best = Long.MAX_VALUE;
        for (int r = 0; r < g.rows(); r++) {
            for (int c = 0; c < g.cols(); c++) {
                CellState s = grid.state(r, c);
                boolean obstacle = s == CellState.OCCUPIED
                        || (s == CellState.UNKNOWN && unknownCells == UnknownCells.OCCUPIED);
                if (!obstacle) {
                    continue;
                }
                long dr = Math.abs(r - row);
                long dc = Math.abs(c - col);
                long d;
                switch (metric) {
                    case EUCLIDEAN:
                        d = dr * dr + dc * dc;
                        break;
                    case MANHATTAN:
                        d = (dr + dc) * (dr + dc);
                        break;
                    default:
                        d = Math.max(dr, dc) * Math.max(dr, dc);
                }
                best = Math.min(best, d);
            }
        }
        return best;
    }

    @ParameterizedTest
    @EnumSource(DistanceMetric.class)
    void transform_onSeededRandomGrids_equalsBruteForce(DistanceMetric metric) {
        for (UnknownCells unknown : UnknownCells.values()) {
            List<OccupancyGrid> grids = RandomGrids.suite(20261213L + metric.ordinal());
            for (OccupancyGrid grid : grids) {
                DistanceField f = DistanceTransform.of(DistanceTransform.Options.of(metric).withUnknownCells(unknown)).apply(grid);
                GridGeometry g = grid.geometry();
                for (int r = 0; r < g.rows(); r++) {
                    for (int c = 0; c < g.cols(); c++) {
                        long expected = bruteForceSquared(grid, metric, unknown, r, c);
                        String where = metric + " " + unknown + " " + grid + " at (" + r + ", " + c + ")";
                        assertEquals(expected, f.squaredDistanceCells(r, c), where);
                    }
                }
            }
        }
    }

    @Test
    void transform_ofGridWithoutObstacles_isInfiniteEverywhere() {
        OccupancyGrid free = OccupancyGrid.filled(GridGeometry.of(4, 6, 0.1), CellState.FREE);
        for (DistanceMetric m : DistanceMetric.values()) {
            for (Parallelism where : new Parallelism[] {Parallelism.sequential(), Parallelism.commonPool()}) {
                DistanceField f = DistanceTransform.of(DistanceTransform.Options.of(m).withParallelism(where))
                        .apply(free);
                assertTrue(f.isInfinite());
                assertEquals(Double.POSITIVE_INFINITY, f.distanceMeters(3, 5));
                assertEquals(Long.MAX_VALUE, f.squaredDistanceCells(0, 0));
            }
        }
    }

    /**
     * scipy's docstring example. {@code scipy.ndimage.distance_transform_edt(a)}: scipy measures each non-zero cell
     * to the nearest zero cell, so scipy's zeros are our obstacles.
     */
    @Test
    void euclidean_docstringExample_matchesScipy() {
        int[][] a = {{0, 1, 1, 1, 1}, {0, 0, 1, 1, 1}, {0, 1, 1, 1, 1}, {0, 1, 1, 1, 0}, {0, 1, 1, 0, 0}};
        double[][] expected = {{0, 1, 1.4142, 2.2361, 3}, {0, 0, 1, 2, 2}, {0, 1, 1.4142, 1.4142, 1},
            {0, 1, 1.4142, 1, 0}, {0, 1, 1, 0, 0}};
        DistanceField f = DistanceTransform.compute(scipyZerosAreObstacles(a));
        for (int r = 0; r < 5; r++) {
            for (int c = 0; c < 5; c++) {
                assertEquals(expected[r][c], f.distanceCells(r, c), 1e-4, "(" + r + ", " + c + ")");
            }
        }
    }

    /**
     * scipy/ndimage/tests/test_morphology.py, input D, bf01 (squared Euclidean), bf02 (cityblock), bf03
     * (chessboard): {@code distance_transform_bf(D, 'euclidean')} etc.; edt01 asserts edt == bf.
     */
    @Test
    void allMetrics_scipyTestMatrixD_matchScipy() {
        int[][] d = new int[9][9];
        int[][] rows = {{0, 0, 0, 1, 1, 1, 0, 0, 0}, {0, 0, 1, 1, 1, 1, 1, 0, 0}, {0, 0, 1, 1, 1, 1, 1, 0, 0},
            {0, 0, 1, 1, 1, 1, 1, 0, 0}, {0, 0, 0, 1, 1, 1, 0, 0, 0}};
        for (int i = 0; i < 5; i++) {
            d[2 + i] = rows[i];
        }
        int[][] euclidSquared = {{0, 0, 0, 1, 1, 1, 0, 0, 0}, {0, 0, 1, 2, 4, 2, 1, 0, 0}, {0, 0, 1, 4, 8, 4, 1, 0, 0},
            {0, 0, 1, 2, 4, 2, 1, 0, 0}, {0, 0, 0, 1, 1, 1, 0, 0, 0}};
        int[][] cityblock = {{0, 0, 0, 1, 1, 1, 0, 0, 0}, {0, 0, 1, 2, 2, 2, 1, 0, 0}, {0, 0, 1, 2, 3, 2, 1, 0, 0},
            {0, 0, 1, 2, 2, 2, 1, 0, 0}, {0, 0, 0, 1, 1, 1, 0, 0, 0}};
        int[][] chessboard = {{0, 0, 0, 1, 1, 1, 0, 0, 0}, {0, 0, 1, 1, 2, 1, 1, 0, 0}, {0, 0, 1, 2, 2, 2, 1, 0, 0},
            {0, 0, 1, 1, 2, 1, 1, 0, 0}, {0, 0, 0, 1, 1, 1, 0, 0, 0}};
        OccupancyGrid grid = scipyZerosAreObstacles(d);
        DistanceField e = DistanceTransform.compute(grid);
        DistanceField l1 = DistanceTransform.of(DistanceTransform.Options.of(DistanceMetric.MANHATTAN)).apply(grid);
        DistanceField linf = DistanceTransform.of(DistanceTransform.Options.of(DistanceMetric.CHESSBOARD)).apply(grid);
        for (int r = 0; r < 9; r++) {
            for (int c = 0; c < 9; c++) {
                boolean inside = r >= 2 && r <= 6;
                assertEquals(inside ? euclidSquared[r - 2][c] : 0, e.squaredDistanceCells(r, c));
                assertEquals(inside ? cityblock[r - 2][c] : 0, l1.distanceCells(r, c));
                assertEquals(inside ? chessboard[r - 2][c] : 0, linf.distanceCells(r, c));
            }
        }
    }

    /**
     * scipy's bf05 / edt03: {@code distance_transform_edt(D, sampling=[2, 2])} squares to 4x the cell values. Square
     * cells of 2 m are that sampling; scipy's anisotropic sampling (for example [2, 1], bf06) has no counterpart in
     * envrep's square-cell grids.
     */
    @Test
    void euclidean_scipyMatrixDWithSampling2_matchesScipyInMetres() {
        int[][] rows = {{0, 0, 0, 1, 1, 1, 0, 0, 0}, {0, 0, 1, 1, 1, 1, 1, 0, 0}, {0, 0, 1, 1, 1, 1, 1, 0, 0},
            {0, 0, 1, 1, 1, 1, 1, 0, 0}, {0, 0, 0, 1, 1, 1, 0, 0, 0}};
        int[][] bf05 = {{0, 0, 0, 4, 4, 4, 0, 0, 0}, {0, 0, 4, 8, 16, 8, 4, 0, 0}, {0, 0, 4, 16, 32, 16, 4, 0, 0},
            {0, 0, 4, 8, 16, 8, 4, 0, 0}, {0, 0, 0, 4, 4, 4, 0, 0, 0}};
        OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(9, 9, 2.0));
        for (int r = 0; r < 9; r++) {
            for (int c = 0; c < 9; c++) {
                boolean inside = r >= 2 && r <= 6 && rows[r - 2][c] == 1;
                b.set(r, c, inside ? CellState.FREE : CellState.OCCUPIED);
            }
        }
        DistanceField f = DistanceTransform.compute(b.build());
        for (int r = 2; r <= 6; r++) {
            for (int c = 0; c < 9; c++) {
                double m = f.distanceMeters(r, c);
                assertEquals(bf05[r - 2][c], m * m, 1e-9, "(" + r + ", " + c + ")");
            }
        }
    }

    /** The seed exercise's 5 x 7 toy grid: one obstacle at (2, 3); Manhattan distance in grid steps. */
    @Test
    void manhattan_seedExerciseToyGrid_givesGridSteps() {
        OccupancyGrid grid = OccupancyGrid.builder(GridGeometry.of(5, 7, 1.0)).set(2, 3, CellState.OCCUPIED).build();
        DistanceField f = DistanceTransform.of(DistanceTransform.Options.of(DistanceMetric.MANHATTAN)).apply(grid);
        int[][] expected = {{5, 4, 3, 2, 3, 4, 5}, {4, 3, 2, 1, 2, 3, 4}, {3, 2, 1, 0, 1, 2, 3}, {4, 3, 2, 1, 2, 3, 4},
            {5, 4, 3, 2, 3, 4, 5}};
        for (int r = 0; r < 5; r++) {
            for (int c = 0; c < 7; c++) {
                assertEquals(expected[r][c], f.distanceCells(r, c));
            }
        }
    }

    @Test
    void distanceMeters_isSqrtOfSquaredCellsTimesResolution() {
        OccupancyGrid grid = OccupancyGrid.builder(GridGeometry.of(10, 10, 0.05)).set(0, 0, CellState.OCCUPIED)
                .build();
        DistanceField f = DistanceTransform.compute(grid);
        assertEquals(25, f.squaredDistanceCells(3, 4));
        assertEquals(5.0 * 0.05, f.distanceMeters(3, 4));
        assertEquals(Math.sqrt(2) * 0.05, f.distanceMeters(1, 1));
    }

    @Test
    void euclidean_gridTooLargeForIntSquares_isRefusedWithSize() {
        // 1 x 50000 fits in an array but (cols - 1)^2 = 2.5e9 does not fit in an int.
        OccupancyGrid corridor = OccupancyGrid.filled(GridGeometry.of(1, 50000, 0.05), CellState.FREE);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> DistanceTransform.compute(corridor));
        assertTrue(e.getMessage().matches(".*1 x 50000 cells is too large.*"), e.getMessage());
    }

    private static OccupancyGrid scipyZerosAreObstacles(int[][] a) {
        OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(a.length, a[0].length, 1.0));
        for (int r = 0; r < a.length; r++) {
            for (int c = 0; c < a[0].length; c++) {
                b.set(r, c, a[r][c] == 0 ? CellState.OCCUPIED : CellState.FREE);
            }
        }
        return b.build();
    }
}
