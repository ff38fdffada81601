package io.envrep.core.distance;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/** Seeded random grids for oracle tests, including the degenerate shapes. */
public final class RandomGrids {

    private RandomGrids() {
    }

    /**
     * A random grid with the given obstacle and unknown probabilities.
     *
     * @param random   the random source
     * @param rows     rows
     * @param cols     columns
     * @param occupied probability of an occupied cell
     * @param unknown  probability of an unknown cell
     * @return the grid (resolution 0.05)
     */
    public static OccupancyGrid random(Random random, int rows, int cols, double occupied, double unknown) {
        OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(rows, cols, 0.05));
        for (int r = 0; r < rows; r++) {
            for (int c = 0; c < cols; c++) {
                double u = random.nextDouble();
                b.set(r, c, u < occupied ? CellState.OCCUPIED : u < occupied + unknown ? CellState.UNKNOWN
                        : CellState.FREE);
            }
        }
        return b.build();
    }

    /**
     * The oracle suite: 1 x N, N x 1, a single cell (free and occupied), all free, all occupied, a single obstacle,
     * and random grids of several densities and shapes.
     *
     * @param seed the seed
     * @return the grids
     */
    public static List<OccupancyGrid> suite(long seed) {
        Random random = new Random(seed);
        List<OccupancyGrid> grids = new ArrayList<>();
        grids.add(random(random, 1, 37, 0.1, 0));
        grids.add(random(random, 41, 1, 0.1, 0));
        grids.add(OccupancyGrid.filled(GridGeometry.of(1, 1, 0.05), CellState.FREE));
        grids.add(OccupancyGrid.filled(GridGeometry.of(1, 1, 0.05), CellState.OCCUPIED));
        grids.add(OccupancyGrid.filled(GridGeometry.of(9, 13, 0.05), CellState.FREE));
        grids.add(OccupancyGrid.filled(GridGeometry.of(9, 13, 0.05), CellState.OCCUPIED));
        grids.add(OccupancyGrid.builder(GridGeometry.of(17, 11, 0.05)).set(16, 0, CellState.OCCUPIED).build());
        double[] densities = {0.005, 0.02, 0.1, 0.3, 0.6, 0.95};
        for (double d : densities) {
            for (int k = 0; k < 3; k++) {
                grids.add(random(random, 1 + random.nextInt(40), 1 + random.nextInt(40), d, 0.05));
            }
        }
        return grids;
    }
}
