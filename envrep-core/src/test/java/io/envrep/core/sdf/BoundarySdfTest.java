package io.envrep.core.sdf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.envrep.core.distance.DistanceMetric;
import io.envrep.core.distance.DistanceTransform;
import io.envrep.core.distance.Parallelism;
import io.envrep.core.distance.RandomGrids;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import java.util.concurrent.ForkJoinPool;
import org.junit.jupiter.api.Test;

class BoundarySdfTest {

    private static OccupancyGrid grid(int[][] occupancy, double resolution) {
        OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(occupancy.length, occupancy[0].length,
                resolution));
        for (int r = 0; r < occupancy.length; r++) {
            for (int c = 0; c < occupancy[0].length; c++) {
                b.set(r, c, occupancy[r][c] == 1 ? CellState.OCCUPIED : CellState.FREE);
            }
        }
        return b.build();
    }

    private static SignedDistanceField boundary(OccupancyGrid g) {
        return SignedDistanceField.compute(g, DistanceTransform.Options.DEFAULT, SdfConvention.BOUNDARY);
    }

    /** grid_map_sdf/test/testSignedDistance2d.cpp, signedDistance2d_mixed and _debugcase (res 1). */
    @Test
    void boundary_gridMapTestVectors_match() {
        SignedDistanceField mixed = boundary(grid(new int[][] {{0, 1, 1}, {0, 0, 1}}, 1.0));
        double[][] expectedMixed = {{0.5, -0.5, -0.7071}, {0.7071, 0.5, -0.5}};
        SignedDistanceField debug = boundary(grid(new int[][] {{1, 1, 1}, {0, 1, 1}, {1, 1, 0}}, 1.0));
        double[][] expectedDebug = {{-0.5, -0.7071, -1.5}, {0.5, -0.5, -0.5}, {-0.5, -0.5, 0.5}};
        for (int r = 0; r < 2; r++) {
            for (int c = 0; c < 3; c++) {
                assertEquals(expectedMixed[r][c], mixed.signedDistanceMeters(r, c), 1e-4);
            }
        }
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                assertEquals(expectedDebug[r][c], debug.signedDistanceMeters(r, c), 1e-4);
            }
        }
    }

    /** Brute force: centre to the nearest border of a cell of the other kind, per axis max(|d| - 0.5, 0). */
    @Test
    void boundary_onSeededRandomGrids_equalsBruteForce() {
        ForkJoinPool pool = new ForkJoinPool(3);
        try {
            for (OccupancyGrid g : RandomGrids.suite(99L)) {
                OccupancyGrid grid = known(g);
                SignedDistanceField s = boundary(grid);
                SignedDistanceField p = SignedDistanceField.compute(grid,
                        DistanceTransform.Options.DEFAULT.withParallelism(Parallelism.of(pool)), SdfConvention.BOUNDARY);
                assertEquals(s, p);
                int rows = grid.geometry().rows();
                int cols = grid.geometry().cols();
                for (int r = 0; r < rows; r++) {
                    for (int c = 0; c < cols; c++) {
                        boolean occ = grid.isOccupied(r, c);
                        long best = Long.MAX_VALUE;
                        for (int rr = 0; rr < rows; rr++) {
                            for (int cc = 0; cc < cols; cc++) {
                                if (grid.isOccupied(rr, cc) != occ) {
                                    long bx = Math.max(2L * Math.abs(cc - c) - 1, 0);
                                    long by = Math.max(2L * Math.abs(rr - r) - 1, 0);
                                    best = Math.min(best, bx * bx + by * by);
                                }
                            }
                        }
                        long expected = best == Long.MAX_VALUE ? (occ ? Long.MIN_VALUE : Long.MAX_VALUE)
                                : occ ? -best : best;
                        assertEquals(expected, s.signedSquaredDistanceCells(r, c), grid + " (" + r + ", " + c + ")");
                    }
                }
            }
        } finally {
            pool.shutdown();
        }
    }

    @Test
    void boundary_withBrushfireMetric_isRefused() {
        OccupancyGrid g = grid(new int[][] {{0, 1}}, 1.0);
        assertThrows(IllegalArgumentException.class, () -> SignedDistanceField.compute(g,
                DistanceTransform.Options.of(DistanceMetric.MANHATTAN), SdfConvention.BOUNDARY));
    }

    /** The random suite has unknown cells; the brute force above treats every non-occupied cell as free. */
    private static OccupancyGrid known(OccupancyGrid g) {
        OccupancyGrid.Builder b = OccupancyGrid.builder(g.geometry());
        for (int r = 0; r < g.geometry().rows(); r++) {
            for (int c = 0; c < g.geometry().cols(); c++) {
                b.set(r, c, g.isOccupied(r, c) ? CellState.OCCUPIED : CellState.FREE);
            }
        }
        return b.build();
    }
}
