package io.envrep.geometry.vector;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.Pose2D;
import io.envrep.geometry.raster.PolygonRasterizer;
import io.envrep.geometry.segment.GeometricMap;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.algorithm.Orientation;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineSegment;
import org.locationtech.jts.geom.MultiLineString;
import org.locationtech.jts.geom.Polygon;

class GridVectorizerTest {

    private static final GeometryFactory F = new GeometryFactory();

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

    /**
     * The segment output is the polygons' boundary, point for point: exact (tolerance 0) or simplified, with no two
     * consecutive segments of a ring on one straight line; a GeometricMap of the segments measures the same unsigned
     * distances as one of the polygons; every vertex of the exact outline is within the tolerance of the simplified
     * segments.
     */
    /**
     * Far from the origin and rotated (1e9 m, yaw 0.7), on seeded random maps: the outline is valid and its CENTER
     * rasterisation gives the occupied cells back (the union of rotated rectangles it replaced was invalid in 11
     * of these 43 maps and lost cells in one).
     */
    @Test
    void vectorize_farAndRotated_isValid_andRasterisesBackExactly() {
        Random random = new Random(11);
        for (int k = 0; k < 43; k++) {
            int rows = 5 + random.nextInt(30);
            int cols = 5 + random.nextInt(30);
            GridGeometry g = new GridGeometry(rows, cols, 0.05, new Pose2D(1e9, 1e9, 0.7));
            OccupancyGrid.Builder b = OccupancyGrid.builder(g).fill(CellState.FREE);
            for (int r = 0; r < rows; r++) {
                for (int c = 0; c < cols; c++) {
                    if (random.nextDouble() < 0.45) {
                        b.set(r, c, CellState.OCCUPIED);
                    }
                }
            }
            OccupancyGrid grid = b.build();
            Geometry outline = GridVectorizer.vectorize(grid);
            assertTrue(outline.isValid(), "map " + k);
            assertEquals(grid, PolygonRasterizer.rasterize(outline, g), "map " + k);
        }
    }

    @Test
    void boundaries_areThePolygonsBoundary_mergedIntoStraightPieces() {
        Random random = new Random(5L);
        for (int k = 0; k < 30; k++) {
            int rows = 1 + random.nextInt(25);
            int cols = 1 + random.nextInt(25);
            Pose2D origin = k % 3 == 0 ? new Pose2D(0.3, -1.1, 0.4) : Pose2D.ofPosition(random.nextInt(3), -0.5);
            GridGeometry g = new GridGeometry(rows, cols, 0.1, origin);
            OccupancyGrid.Builder b = OccupancyGrid.builder(g);
            double density = 0.2 + 0.6 * random.nextDouble();
            for (int r = 0; r < rows; r++) {
                for (int c = 0; c < cols; c++) {
                    b.set(r, c, random.nextDouble() < density ? CellState.OCCUPIED : CellState.FREE);
                }
            }
            OccupancyGrid grid = b.build();
            Geometry exact = GridVectorizer.vectorize(grid);
            if (exact.isEmpty()) {
                assertTrue(GridVectorizer.boundaries(grid, 0).isEmpty());
                assertTrue(GridVectorizer.boundarySegments(grid, 0).isEmpty());
                continue;
            }
            for (double tol : new double[] {0, 0.05, 0.25}) {
                MultiLineString rings = GridVectorizer.boundaries(grid, tol);
                Geometry polygons = GridVectorizer.vectorize(grid, tol);
                assertTrue(rings.equalsTopo(polygons.getBoundary()), "grid " + k + " tol " + tol);
                List<LineSegment> segments = GridVectorizer.boundarySegments(grid, tol);
                assertEquals(rings.getNumPoints() - rings.getNumGeometries(), segments.size());
                for (int i = 0; i < rings.getNumGeometries(); i++) {
                    Coordinate[] cs = rings.getGeometryN(i).getCoordinates();
                    int n = cs.length - 1;
                    for (int v = 0; v < n; v++) {
                        assertNotEquals(Orientation.COLLINEAR, Orientation.index(cs[(v + n - 1) % n], cs[v],
                                cs[v + 1]), "grid " + k + " ring " + i + " vertex " + v + " is mid-line");
                    }
                }
                GeometricMap fromSegments = GeometricMap.of(rings);
                GeometricMap fromPolygons = GeometricMap.of(polygons);
                for (int q = 0; q < 50; q++) {
                    Coordinate p = new Coordinate(origin.x() - 1 + random.nextDouble() * 5,
                            origin.y() - 1 + random.nextDouble() * 5);
                    assertEquals(fromPolygons.distance(p), fromSegments.distance(p), 1e-12, "grid " + k);
                }
                for (Coordinate v : exact.getBoundary().getCoordinates()) {
                    assertTrue(rings.distance(F.createPoint(v)) <= tol + 1e-9, "grid " + k + " tol " + tol);
                }
            }
        }
    }

    /** The 5 x 5 block with a hole: two rings of four straight sides each (the union's cell corners merged). */
    @Test
    void boundarySegments_blockWithHole_isEightSides() {
        OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(5, 5, 1.0));
        for (int r = 0; r < 5; r++) {
            for (int c = 0; c < 5; c++) {
                if (!(r == 2 && c == 2)) {
                    b.set(r, c, CellState.OCCUPIED);
                }
            }
        }
        OccupancyGrid grid = b.build();
        List<LineSegment> segments = GridVectorizer.boundarySegments(grid, 0);
        assertEquals(8, segments.size());
        double length = 0;
        for (LineSegment s : segments) {
            length += s.getLength();
        }
        assertEquals(4 * 5 + 4 * 1, length, 1e-12);
        assertThrows(IllegalArgumentException.class, () -> GridVectorizer.boundaries(grid, Double.NaN));
    }
}
