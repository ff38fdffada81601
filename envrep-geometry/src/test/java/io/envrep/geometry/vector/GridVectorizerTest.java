package io.envrep.geometry.vector;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.Pose2D;
import io.envrep.geometry.raster.PolygonRasterizer;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;

class GridVectorizerTest {

    /** rasterize(vectorize(grid), CENTER) reproduces the occupied cells exactly (unknown cells read as free). */
    @Test
    void vectorizeThenRasterize_reproducesTheOccupiedCells() {
        Random random = new Random(20261213L);
        for (int k = 0; k < 40; k++) {
            int rows = 1 + random.nextInt(30);
            int cols = 1 + random.nextInt(30);
            Pose2D origin = k % 4 == 0 ? new Pose2D(1.5, -2.0, 0.6) : Pose2D.ofPosition(random.nextInt(5) - 2, 0.25);
            GridGeometry g = new GridGeometry(rows, cols, 0.05 + random.nextInt(3) * 0.05, origin);
            OccupancyGrid.Builder b = OccupancyGrid.builder(g);
            OccupancyGrid.Builder expected = OccupancyGrid.builder(g);
            double density = random.nextDouble();
            for (int r = 0; r < rows; r++) {
                for (int c = 0; c < cols; c++) {
                    double u = random.nextDouble();
                    CellState s = u < density ? CellState.OCCUPIED : u < density + 0.1 ? CellState.UNKNOWN
                            : CellState.FREE;
                    b.set(r, c, s);
                    expected.set(r, c, s == CellState.OCCUPIED ? CellState.OCCUPIED : CellState.FREE);
                }
            }
            OccupancyGrid grid = b.build();
            Geometry outline = GridVectorizer.vectorize(grid);
            OccupancyGrid back = outline.isEmpty() ? OccupancyGrid.filled(g, CellState.FREE)
                    : PolygonRasterizer.rasterize(outline, g);
            assertEquals(expected.build(), back, "grid " + k);
        }
    }

    @Test
    void vectorize_blockWithHole_isOnePolygonWithOneHole_andSimplifies() {
        OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(5, 5, 1.0));
        for (int r = 0; r < 5; r++) {
            for (int c = 0; c < 5; c++) {
                if (!(r == 2 && c == 2)) {
                    b.set(r, c, CellState.OCCUPIED);
                }
            }
        }
        OccupancyGrid grid = b.build();
        Geometry g = GridVectorizer.vectorize(grid);
        assertTrue(g instanceof Polygon, g.getGeometryType());
        assertEquals(1, ((Polygon) g).getNumInteriorRing());
        assertEquals(24.0, g.getArea(), 1e-12);
        assertTrue(GridVectorizer.vectorize(grid, 0.5).getNumPoints() <= g.getNumPoints());
        assertThrows(IllegalArgumentException.class, () -> GridVectorizer.vectorize(grid, -1));
    }
}
