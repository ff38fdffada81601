package io.envrep.geometry.raster;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.Pose2D;
import io.envrep.core.grid.WorldPoint;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Polygon;

class PolygonRasterizerTest {

    private static final GeometryFactory F = new GeometryFactory();

    /** Line-for-line port of the seed's {@code point_in_polygon} (Chapter1_Lesson3.py), the per-cell oracle. */
    static boolean seedPointInPolygon(double px, double py, Coordinate[] ring) {
        boolean inside = false;
        int n = ring.length;
        for (int i = 0; i < n; i++) {
            double x1 = ring[i].x;
            double y1 = ring[i].y;
            double x2 = ring[(i + 1) % n].x;
            double y2 = ring[(i + 1) % n].y;
            boolean cond = (y1 > py) != (y2 > py);
            if (cond) {
                double xInt = x1 + (py - y1) * (x2 - x1) / (y2 - y1 + 1e-15);
                if (px <= xInt) {
                    inside = !inside;
                }
            }
        }
        return inside;
    }

    /** A random star-shaped polygon around (cx, cy); vertices on a 0.05 lattice half the time (edges through centres). */
    static Polygon randomPolygon(Random random, double cx, double cy, double radius, boolean lattice) {
        int n = 3 + random.nextInt(12);
        Coordinate[] cs = new Coordinate[n + 1];
        for (int i = 0; i < n; i++) {
            double a = 2 * Math.PI * (i + random.nextDouble() * 0.8) / n;
            double r = radius * (0.2 + 0.8 * random.nextDouble());
            double x = cx + r * Math.cos(a);
            double y = cy + r * Math.sin(a);
            if (lattice) {
                x = Math.round(x / 0.025) * 0.025;
                y = Math.round(y / 0.025) * 0.025;
            }
            cs[i] = new Coordinate(x, y);
        }
        cs[n] = cs[0];
        return F.createPolygon(cs);
    }

    @Test
    void center_onSeededRandomPolygons_equalsSeedPointInPolygonPerCell() {
        Random random = new Random(20261213L);
        for (CenterArithmetic arithmetic : CenterArithmetic.values()) {
            PolygonRasterizer rasterizer = PolygonRasterizer.of(new PolygonRasterizer.Options(RasterRule.CENTER,
                    arithmetic));
            for (int k = 0; k < 60; k++) {
                GridGeometry g = new GridGeometry(20 + random.nextInt(40), 20 + random.nextInt(40), 0.05,
                        Pose2D.ofPosition(random.nextInt(3) * 0.5 - 0.5, random.nextInt(3) * 0.25));
                Polygon p = randomPolygon(random, g.origin().x() + 1.0, g.origin().y() + 1.0, 1.2, k % 2 == 0);
                OccupancyGrid grid = rasterizer.apply(p, g);
                double[] xs = centres(arithmetic, g.origin().x(), g.resolution(), g.cols());
                double[] ys = centres(arithmetic, g.origin().y(), g.resolution(), g.rows());
                for (int r = 0; r < g.rows(); r++) {
                    for (int c = 0; c < g.cols(); c++) {
                        boolean expected = seedPointInPolygon(xs[c], ys[r], p.getExteriorRing().getCoordinates());
                        assertEquals(expected, grid.isOccupied(r, c), arithmetic + " polygon " + k + " at (" + r
                                + ", " + c + "): " + p);
                    }
                }
            }
        }
    }

    /** CENTER ⊆ ANY and ALL ⊆ CENTER; ANY covers the geometry; ALL cells lie inside it (JTS covers). */
    @Test
    void anyAndAll_bracketCenter_onSeededRandomPolygons() {
        Random random = new Random(99L);
        for (int k = 0; k < 40; k++) {
            GridGeometry g = new GridGeometry(30, 30, 0.1, k % 3 == 0 ? new io.envrep.core.grid.Pose2D(0.2, -0.3, 0.5)
                    : Pose2D.ofPosition(0, 0));
            Polygon p = randomPolygon(random, 1.5, 1.5, 1.2, k % 2 == 0);
            OccupancyGrid center = PolygonRasterizer.rasterize(p, g);
            OccupancyGrid any = PolygonRasterizer.of(new PolygonRasterizer.Options(RasterRule.ANY,
                    CenterArithmetic.STANDARD)).apply(p, g);
            OccupancyGrid all = PolygonRasterizer.of(new PolygonRasterizer.Options(RasterRule.ALL,
                    CenterArithmetic.STANDARD)).apply(p, g);
            for (int r = 0; r < 30; r++) {
                for (int c = 0; c < 30; c++) {
                    assertTrue(!center.isOccupied(r, c) || any.isOccupied(r, c), "CENTER in ANY at " + r + "," + c);
                    assertTrue(!all.isOccupied(r, c) || center.isOccupied(r, c), "ALL in CENTER at " + r + "," + c);
                    if (all.isOccupied(r, c)) {
                        WorldPoint a = g.gridToWorld(c * 0.1, r * 0.1);
                        WorldPoint b = g.gridToWorld((c + 1) * 0.1, (r + 1) * 0.1);
                        WorldPoint d = g.gridToWorld((c + 1) * 0.1, r * 0.1);
                        WorldPoint e = g.gridToWorld(c * 0.1, (r + 1) * 0.1);
                        Polygon square = F.createPolygon(new Coordinate[] {new Coordinate(a.x(), a.y()),
                            new Coordinate(d.x(), d.y()), new Coordinate(b.x(), b.y()), new Coordinate(e.x(), e.y()),
                            new Coordinate(a.x(), a.y())});
                        assertTrue(p.covers(square), "ALL cell inside at " + r + "," + c);
                    }
                }
            }
            // the marked cells, closed, cover the geometry: each vertex lies in the closed square of a marked cell
            for (Coordinate v : p.getCoordinates()) {
                double[] gv = g.worldToGrid(new WorldPoint(v.x, v.y));
                double cx = gv[0] / 0.1;
                double cy = gv[1] / 0.1;
                boolean covered = false;
                boolean inGrid = false;
                for (int r = (int) Math.floor(cy - 1e-9); r <= (int) Math.floor(cy + 1e-9); r++) {
                    for (int c = (int) Math.floor(cx - 1e-9); c <= (int) Math.floor(cx + 1e-9); c++) {
                        if (g.contains(r, c)) {
                            inGrid = true;
                            covered |= any.isOccupied(r, c);
                        }
                    }
                }
                assertTrue(!inGrid || covered, "ANY covers vertex " + v);
            }
            assertTrue(any.count(CellState.OCCUPIED) >= center.count(CellState.OCCUPIED));
        }
    }

    /**
     * ALL equals its definition, cell by cell: a CENTER cell whose closed square the polygons cover, with JTS's
     * relate-based {@code covers} as the oracle. Single polygons with vertices on a lattice of a quarter cell (edges
     * along cell edges and through corners: touching squares that are covered); seeded random pairs of overlapping
     * polygons off any lattice (the union's rounded intersection vertices make corners exactly on an edge a coin
     * toss, for JTS as for ALL, so the pairs avoid them); some grids rotated.
     */
    @Test
    void all_equalsCenterCellsWhoseSquareThePolygonsCover() {
        Random random = new Random(20261224L);
        PolygonRasterizer allRule = PolygonRasterizer.of(new PolygonRasterizer.Options(RasterRule.ALL,
                CenterArithmetic.STANDARD));
        int cells = 0;
        for (int k = 0; k < 40; k++) {
            GridGeometry g = new GridGeometry(24, 24, 0.1, k % 4 == 0 ? new Pose2D(0.2, -0.3, 0.5)
                    : Pose2D.ofPosition(0, 0));
            boolean lattice = k % 2 == 0;
            org.locationtech.jts.geom.Geometry shapes = lattice ? randomPolygon(random, 1.2, 1.2, 1.1, true)
                    : F.createMultiPolygon(new Polygon[] {randomPolygon(random, 1.0, 1.2, 0.9, false),
                        randomPolygon(random, 1.5, 1.1, 0.9, false)});
            org.locationtech.jts.geom.Geometry union = shapes.union();
            OccupancyGrid center = PolygonRasterizer.rasterize(shapes, g);
            OccupancyGrid all = allRule.apply(shapes, g);
            for (int r = 0; r < 24; r++) {
                for (int c = 0; c < 24; c++) {
                    Coordinate[] q = new Coordinate[5];
                    double[][] corners = {{c, r}, {c + 1, r}, {c + 1, r + 1}, {c, r + 1}, {c, r}};
                    for (int m = 0; m < 5; m++) {
                        WorldPoint w = g.gridToWorld(corners[m][0] * 0.1, corners[m][1] * 0.1);
                        q[m] = new Coordinate(w.x(), w.y());
                    }
                    boolean expected = center.isOccupied(r, c) && union.covers(F.createPolygon(q));
                    assertEquals(expected, all.isOccupied(r, c), "shapes " + k + " at " + r + ", " + c);
                    cells += expected ? 1 : 0;
                }
            }
        }
        assertTrue(cells > 1000, "ALL cells: " + cells);
        // two boxes 0.01 m apart whose edges both cross the cells of column 1 (x in [0.1, 0.2]), the first holding
        // their centres: not covered; and a box over both, which covers column 1 again
        GridGeometry g = GridGeometry.of(10, 5, 0.1);
        Polygon left = box(0, 0, 0.16, 1);
        Polygon right = box(0.17, 0, 0.3, 1);
        OccupancyGrid apart = allRule.apply(F.createMultiPolygon(new Polygon[] {left, right}), g);
        assertTrue(apart.isOccupied(5, 0) && !apart.isOccupied(5, 1));
        OccupancyGrid over = allRule.apply(F.createMultiPolygon(new Polygon[] {left, right, box(0.05, 0.25, 0.35,
            0.75)}), g);
        assertTrue(over.isOccupied(5, 1) && over.isOccupied(5, 2) && !over.isOccupied(1, 1) && over.isOccupied(1, 0));
    }

    private static Polygon box(double x0, double y0, double x1, double y1) {
        return F.createPolygon(new Coordinate[] {new Coordinate(x0, y0), new Coordinate(x1, y0), new Coordinate(x1,
            y1), new Coordinate(x0, y1), new Coordinate(x0, y0)});
    }

    /**
     * ANY on polygons equals its definition cell by cell: the cells whose open square meets the polygon, i.e. whose
     * interior meets its interior (JTS's relate, DE-9IM {@code T********}, as the oracle), on seeded random
     * polygons with vertices on a lattice of half a cell (edges along cell edges and through corners), on grids
     * whose cell corners are exact; and a grid-aligned square gives exactly its cells, on no side more.
     */
    @Test
    void any_onPolygons_marksTheCellsWhoseOpenSquareMeetsThem() {
        Random random = new Random(5L);
        PolygonRasterizer anyRule = PolygonRasterizer.of(new PolygonRasterizer.Options(RasterRule.ANY,
                CenterArithmetic.STANDARD));
        GridGeometry g = new GridGeometry(40, 40, 0.25, Pose2D.ofPosition(-2, -1));
        int marked = 0;
        for (int k = 0; k < 40; k++) {
            Polygon p = randomPolygon(random, 3, 4, 3.5, false);
            Coordinate[] cs = p.getCoordinates();
            for (Coordinate c : cs) {
                c.x = Math.round(c.x * 8) / 8.0;
                c.y = Math.round(c.y * 8) / 8.0;
            }
            p = F.createPolygon(cs);
            if (!p.isValid()) {
                continue;
            }
            OccupancyGrid any = anyRule.apply(p, g);
            for (int r = 0; r < 40; r++) {
                for (int c = 0; c < 40; c++) {
                    double x = -2 + c * 0.25;
                    double y = -1 + r * 0.25;
                    Polygon square = F.createPolygon(new Coordinate[] {new Coordinate(x, y), new Coordinate(x + 0.25, y),
                        new Coordinate(x + 0.25, y + 0.25), new Coordinate(x, y + 0.25), new Coordinate(x, y)});
                    boolean expected = square.relate(p, "T********");
                    assertEquals(expected, any.isOccupied(r, c), "polygon " + k + " at " + r + ", " + c + ": " + p);
                    marked += expected ? 1 : 0;
                }
            }
        }
        assertTrue(marked > 5000, "marked " + marked);
        OccupancyGrid box = anyRule.apply(F.createPolygon(new Coordinate[] {new Coordinate(1, 1), new Coordinate(2, 1),
            new Coordinate(2, 2), new Coordinate(1, 2), new Coordinate(1, 1)}), GridGeometry.of(6, 6, 0.5));
        assertEquals(4, box.count(CellState.OCCUPIED));
        assertTrue(box.isOccupied(2, 2) && box.isOccupied(3, 3) && !box.isOccupied(4, 4) && !box.isOccupied(1, 1));
    }

    /** A polygon far larger than the grid fills it at once: its edges, wholly outside, are not traversed. */
    @Test
    void any_polygonFarLargerThanTheGrid_fillsIt() {
        OccupancyGrid huge = PolygonRasterizer.of(new PolygonRasterizer.Options(RasterRule.ANY,
                CenterArithmetic.STANDARD)).apply(F.createPolygon(new Coordinate[] {new Coordinate(-1e8, -1e8),
                    new Coordinate(1e8, -1e8), new Coordinate(1e8, 1e8), new Coordinate(-1e8, 1e8),
                    new Coordinate(-1e8, -1e8)}), GridGeometry.of(20, 20, 0.05));
        assertEquals(400, huge.count(CellState.OCCUPIED));
    }

    @Test
    void any_marksTheCellsALinePassesThrough() {
        GridGeometry g = GridGeometry.of(10, 10, 1.0);
        OccupancyGrid grid = PolygonRasterizer.of(new PolygonRasterizer.Options(RasterRule.ANY,
                CenterArithmetic.STANDARD)).apply(F.createLineString(new Coordinate[] {new Coordinate(0.5, 0.5),
                    new Coordinate(5.5, 0.5)}), g);
        assertEquals(6, grid.count(CellState.OCCUPIED));
        assertTrue(grid.isOccupied(0, 0) && grid.isOccupied(0, 5) && !grid.isOccupied(0, 6));
    }

    /**
     * The grid's outer edges are closed for ANY: walls along all four edges of a 10 x 10 m map (as with the default
     * bounds, the geometry's envelope) mark all 36 border cells, not only the left and bottom ones; a wall within
     * 1e-9 cells outside the top edge still counts, one half a cell outside does not.
     */
    @Test
    void any_wallsOnTheGridsOuterEdges_markTheEdgeCells() {
        GridGeometry g = GridGeometry.of(10, 10, 1.0);
        PolygonRasterizer any = PolygonRasterizer.of(new PolygonRasterizer.Options(RasterRule.ANY,
                CenterArithmetic.STANDARD));
        OccupancyGrid walls = any.apply(F.createLineString(new Coordinate[] {new Coordinate(0, 0),
            new Coordinate(10, 0), new Coordinate(10, 10), new Coordinate(0, 10), new Coordinate(0, 0)}), g);
        assertEquals(36, walls.count(CellState.OCCUPIED));
        for (int k = 0; k < 10; k++) {
            assertTrue(walls.isOccupied(k, 0) && walls.isOccupied(k, 9) && walls.isOccupied(0, k)
                    && walls.isOccupied(9, k), "border cell " + k);
        }
        OccupancyGrid justAbove = any.apply(F.createLineString(new Coordinate[] {new Coordinate(2.5, 10 + 1e-12),
            new Coordinate(4.5, 10 + 1e-12)}), g);
        assertEquals(3, justAbove.count(CellState.OCCUPIED));
        assertTrue(justAbove.isOccupied(9, 2) && justAbove.isOccupied(9, 4));
        OccupancyGrid outside = any.apply(F.createLineString(new Coordinate[] {new Coordinate(2.5, 10.5),
            new Coordinate(4.5, 10.5)}), g);
        assertEquals(0, outside.count(CellState.OCCUPIED));
        // a diagonal to the far corner ends in the corner cell; a wall crossing the right edge marks what is inside
        OccupancyGrid diagonal = any.apply(F.createLineString(new Coordinate[] {new Coordinate(7.5, 7.5),
            new Coordinate(10, 10)}), g);
        assertEquals(3, diagonal.count(CellState.OCCUPIED));
        assertTrue(diagonal.isOccupied(9, 9));
        OccupancyGrid crossing = any.apply(F.createLineString(new Coordinate[] {new Coordinate(8.5, 3.5),
            new Coordinate(12, 3.5)}), g);
        assertEquals(2, crossing.count(CellState.OCCUPIED));
        assertTrue(crossing.isOccupied(3, 8) && crossing.isOccupied(3, 9));
    }

    @Test
    void center_polygonWithHole_leavesTheHoleFree() {
        LinearRing shell = F.createLinearRing(new Coordinate[] {new Coordinate(0, 0), new Coordinate(1, 0),
            new Coordinate(1, 1), new Coordinate(0, 1), new Coordinate(0, 0)});
        LinearRing hole = F.createLinearRing(new Coordinate[] {new Coordinate(0.3, 0.3), new Coordinate(0.7, 0.3),
            new Coordinate(0.7, 0.7), new Coordinate(0.3, 0.7), new Coordinate(0.3, 0.3)});
        OccupancyGrid grid = PolygonRasterizer.rasterize(F.createPolygon(shell, new LinearRing[] {hole}),
                GridGeometry.of(10, 10, 0.1));
        // centres 0.05..0.95: the hole (0.3, 0.7) contains centres 0.35..0.65, i.e. 4 x 4 cells
        assertEquals(100 - 16, grid.count(CellState.OCCUPIED));
        assertTrue(!grid.isOccupied(4, 4) && grid.isOccupied(2, 2));
    }

    /** A rotated grid: each cell is occupied iff its world centre is inside the polygon (away from the boundary). */
    @Test
    void center_rotatedOrigin_testsWorldCentres() {
        GridGeometry g = new GridGeometry(30, 30, 0.1, new Pose2D(2.0, 3.0, 1.0));
        Polygon p = randomPolygon(new Random(7), 1.0, 4.5, 1.0, false);
        OccupancyGrid grid = PolygonRasterizer.rasterize(p, g);
        int checked = 0;
        for (int r = 0; r < 30; r++) {
            for (int c = 0; c < 30; c++) {
                WorldPoint w = g.cellCenter(r, c);
                org.locationtech.jts.geom.Point pt = F.createPoint(new Coordinate(w.x(), w.y()));
                if (p.getBoundary().distance(pt) < 1e-9) {
                    continue;
                }
                assertEquals(p.contains(pt), grid.isOccupied(r, c), "(" + r + ", " + c + ")");
                checked++;
            }
        }
        assertTrue(grid.count(CellState.OCCUPIED) > 20 && checked > 800);
    }

    @Test
    void rasterize_emptyOrNonPolygonalOrNonFinite_isRefused() {
        GridGeometry g = GridGeometry.of(5, 5, 0.1);
        IllegalArgumentException empty = assertThrows(IllegalArgumentException.class,
                () -> PolygonRasterizer.rasterize(F.createPolygon(), g));
        assertEquals("geometry must not be empty, got Polygon EMPTY", empty.getMessage());
        IllegalArgumentException line = assertThrows(IllegalArgumentException.class,
                () -> PolygonRasterizer.rasterize(F.createLineString(new Coordinate[] {new Coordinate(0, 0),
                    new Coordinate(1, 1)}), g));
        assertTrue(line.getMessage().startsWith("geometry must be polygonal"), line.getMessage());
        Coordinate[] nan = {new Coordinate(0, 0), new Coordinate(Double.NaN, 1), new Coordinate(1, 1),
            new Coordinate(0, 0)};
        IllegalArgumentException bad = assertThrows(IllegalArgumentException.class,
                () -> PolygonRasterizer.rasterize(F.createPolygon(nan), g));
        assertTrue(bad.getMessage().startsWith("geometry coordinates must be finite"), bad.getMessage());
    }

    private static double[] centres(CenterArithmetic arithmetic, double origin, double res, int n) {
        double[] c = new double[n];
        double start = origin + 0.5 * res;
        double step = (start + res) - start;
        for (int i = 0; i < n; i++) {
            c[i] = arithmetic == CenterArithmetic.NUMPY_ARANGE ? start + i * step : origin + (i + 0.5) * res;
        }
        return c;
    }
}
