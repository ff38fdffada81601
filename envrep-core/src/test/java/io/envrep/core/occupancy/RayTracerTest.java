package io.envrep.core.occupancy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.Cell;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Optional;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;

class RayTracerTest {

    /**
     * Brute force in exact integer arithmetic: coordinates are multiples of 1/8 (scaled to integers), and a cell
     * is visited iff some point of the closed segment lies in its half-open square [c, c+1) x [r, r+1).
     */
    static Set<List<Integer>> bruteForce(long x0, long y0, long x1, long y1) {
        Set<List<Integer>> cells = new HashSet<>();
        int lo = (int) Math.floorDiv(Math.min(Math.min(x0, x1), Math.min(y0, y1)), 8) - 1;
        int hi = (int) Math.floorDiv(Math.max(Math.max(x0, x1), Math.max(y0, y1)), 8) + 1;
        for (int r = lo; r <= hi; r++) {
            for (int c = lo; c <= hi; c++) {
                if (intersectsCell(x0, y0, x1, y1, c, r)) {
                    cells.add(List.of(r, c));
                }
            }
        }
        return cells;
    }

    /** Is there t in [0, 1] with 8c <= x(t) < 8c + 8 and 8r <= y(t) < 8r + 8? Interval arithmetic on rationals. */
    private static boolean intersectsCell(long x0, long y0, long x1, long y1, int c, int r) {
        // t = num / den with den = 1 for the unit interval; every bound is a fraction p / q with q > 0
        Interval t = new Interval(0, 1, false, 1, 1, false);
        t = t.intersect(axis(x0, x1 - x0, 8L * c, 8L * c + 8));
        if (t == null) {
            return false;
        }
        t = t.intersect(axis(y0, y1 - y0, 8L * r, 8L * r + 8));
        return t != null && !t.isEmpty();
    }

    /** The t with low <= p + t d < high. */
    private static Interval axis(long p, long d, long low, long high) {
        if (d == 0) {
            return p >= low && p < high ? new Interval(0, 1, false, 1, 1, false) : null;
        }
        if (d > 0) {
            return new Interval(low - p, d, false, high - p, d, true);
        }
        return new Interval(high - p, d, true, low - p, d, false).normalised();
    }

    /** [lo, hi] with optional open ends, bounds as fractions. */
    record Interval(long loNum, long loDen, boolean loOpen, long hiNum, long hiDen, boolean hiOpen) {
        Interval normalised() {
            return new Interval(-loNum, -loDen, loOpen, -hiNum, -hiDen, hiOpen);
        }

        Interval intersect(Interval o) {
            if (o == null) {
                return null;
            }
            long c = loNum * o.loDen - o.loNum * loDen; // compare lo / loDen with o.lo / o.loDen (dens > 0)
            Interval lower = c > 0 || (c == 0 && loOpen) ? this : o;
            long d = hiNum * o.hiDen - o.hiNum * hiDen;
            Interval upper = d < 0 || (d == 0 && hiOpen) ? this : o;
            return new Interval(lower.loNum, lower.loDen, lower.loOpen, upper.hiNum, upper.hiDen, upper.hiOpen);
        }

        boolean isEmpty() {
            long c = loNum * hiDen - hiNum * loDen;
            return c > 0 || (c == 0 && (loOpen || hiOpen));
        }
    }

    private static List<Cell> exact(double x0, double y0, double x1, double y1) {
        List<Cell> cells = new ArrayList<>();
        RayTracer.traverse(x0, y0, x1, y1, RayTracer.Traversal.EXACT, (row, col) -> {
            cells.add(new Cell(row, col));
            return true;
        });
        return cells;
    }

    @Test
    void exact_onSeededDyadicSegments_visitsExactlyTheBruteForceCells() {
        Random random = new Random(20261213L);
        for (int k = 0; k < 4000; k++) {
            long[] v = new long[4];
            for (int i = 0; i < 4; i++) {
                // a third of the coordinates on cell edges, to hit edges and corners
                v[i] = k % 3 == 0 ? 8L * random.nextInt(12) : random.nextInt(96);
            }
            if (k % 5 == 0) {
                v[2] = v[0]; // vertical, often along an edge
            }
            if (k % 7 == 0) {
                v[3] = v[1] + (v[2] - v[0]); // 45 degrees, through corners
            }
            if (v[3] < 0) {
                v[3] = 0;
            }
            Set<List<Integer>> expected = bruteForce(v[0], v[1], v[2], v[3]);
            List<List<Integer>> got = new ArrayList<>();
            RayTracer.traverse(v[0] / 8.0, v[1] / 8.0, v[2] / 8.0, v[3] / 8.0, RayTracer.Traversal.EXACT,
                    (row, col) -> got.add(List.of(row, col)));
            assertEquals(expected, new HashSet<>(got), "segment (" + v[0] / 8.0 + ", " + v[1] / 8.0 + ") -> ("
                    + v[2] / 8.0 + ", " + v[3] / 8.0 + ")");
            assertEquals(got.size(), new HashSet<>(got).size(), "no cell twice");
        }
    }

    @Test
    void exact_tieRules_alongEdgesAndThroughCorners() {
        // along the edge x = 2 moving up: the cells right of it
        assertEquals(List.of(new Cell(0, 2), new Cell(1, 2), new Cell(2, 2)), exact(2.0, 0.5, 2.0, 2.5));
        // up-right through the corner (1, 1): diagonal step, the side cells are untouched
        assertEquals(List.of(new Cell(0, 0), new Cell(1, 1), new Cell(2, 2)), exact(0.5, 0.5, 2.5, 2.5));
        // up-left through the corner (1, 1): the corner point belongs to cell (1, 1), entered before moving left
        assertEquals(List.of(new Cell(0, 1), new Cell(1, 1), new Cell(1, 0)), exact(1.5, 0.5, 0.5, 1.5));
        // down-left through the corner (1, 1): it belongs to the start cell; then a diagonal step
        assertEquals(List.of(new Cell(1, 1), new Cell(0, 0)), exact(1.5, 1.5, 0.5, 0.5));
        // ending exactly on a left edge moving left stays in the cell that owns the edge
        assertEquals(List.of(new Cell(0, 2)), exact(2.5, 0.5, 2.0, 0.5));
    }

    @Test
    void bresenham_isTheIntegerLineBetweenEndCells() {
        List<Cell> cells = new ArrayList<>();
        RayTracer.traverse(0.5, 0.5, 5.5, 2.5, RayTracer.Traversal.BRESENHAM, (row, col) -> {
            cells.add(new Cell(row, col));
            return true;
        });
        assertEquals(List.of(new Cell(0, 0), new Cell(0, 1), new Cell(1, 2), new Cell(1, 3), new Cell(2, 4),
            new Cell(2, 5)), cells);
    }

    @Test
    void firstHit_findsTheFirstOccupiedCellAlongTheRay() {
        OccupancyGrid grid = OccupancyGrid.builder(GridGeometry.of(5, 10, 0.5)).set(1, 6, CellState.OCCUPIED)
                .set(1, 8, CellState.OCCUPIED).build();
        Optional<Cell> hit = RayTracer.firstHit(grid, new WorldPoint(0.1, 0.7), new WorldPoint(4.9, 0.7));
        assertEquals(Optional.of(new Cell(1, 6)), hit);
        assertTrue(RayTracer.firstHit(grid, new WorldPoint(0.1, 2.2), new WorldPoint(4.9, 2.2)).isEmpty());
    }

    /**
     * The closed-cell walk: every point of the segment lies in a visited closed cell, it visits only cells the
     * exact (half-open) walk visits too, and at corners it steps diagonally, also for centres that went through
     * world coordinates with an offset origin.
     */
    @Test
    void traverseClosed_coversTheSegmentWithClosedCellsAndStepsDiagonallyAtCorners() {
        Random random = new Random(8128);
        for (int k = 0; k < 3000; k++) {
            boolean dyadic = k % 2 == 0;
            double x0 = dyadic ? random.nextInt(64) / 4.0 : random.nextDouble() * 16;
            double y0 = dyadic ? random.nextInt(64) / 4.0 : random.nextDouble() * 16;
            double x1 = dyadic ? random.nextInt(64) / 4.0 : random.nextDouble() * 16;
            double y1 = dyadic ? random.nextInt(64) / 4.0 : random.nextDouble() * 16;
            Set<Cell> closed = new HashSet<>();
            RayTracer.traverseClosed(x0, y0, x1, y1, (r, c) -> closed.add(new Cell(r, c)));
            Set<Cell> exact = new HashSet<>();
            RayTracer.traverse(x0, y0, x1, y1, RayTracer.Traversal.EXACT, (r, c) -> exact.add(new Cell(r, c)));
            assertTrue(exact.containsAll(closed), "closed visits a cell the exact walk does not");
            for (int i = 0; i <= 200; i++) {
                double t = i / 200.0;
                double x = x0 + t * (x1 - x0);
                double y = y0 + t * (y1 - y0);
                boolean covered = false;
                for (Cell c : closed) {
                    covered |= x >= c.col() - 1e-9 && x <= c.col() + 1 + 1e-9 && y >= c.row() - 1e-9
                            && y <= c.row() + 1 + 1e-9;
                }
                assertTrue(covered, "(" + x + ", " + y + ") of " + x0 + "," + y0 + " -> " + x1 + "," + y1);
            }
        }
        GridGeometry geo = new GridGeometry(100, 100, 0.03, io.envrep.core.grid.Pose2D.ofPosition(-51.225, -21.125));
        int sideCells = 0;
        for (int r = 0; r < 99; r++) {
            for (int c = 1; c < 99; c++) {
                for (int dc : new int[] {-1, 1}) {
                    double[] a = geo.worldToGrid(geo.cellCenter(r, c));
                    double[] b = geo.worldToGrid(geo.cellCenter(r + 1, c + dc));
                    List<Cell> visited = new ArrayList<>();
                    RayTracer.traverseClosed(a[0] / 0.03, a[1] / 0.03, b[0] / 0.03, b[1] / 0.03,
                            (row, col) -> visited.add(new Cell(row, col)));
                    sideCells += visited.size() - 2;
                }
            }
        }
        assertEquals(0, sideCells, "diagonal steps between cell centres visit only the two cells");
    }

    @Test
    void traversals_refuseCoordinatesBeyondTheIntRange_andTakeThemAtIt() {
        double m = RayTracer.MAX_COORDINATE;
        double[][] beyond = {{0, 0, 3e9, 1}, {0, 0, 1, -m - 1}, {-2.5e9, 0, 0, 0}, {0, Double.NaN, 0, 0}};
        for (double[] s : beyond) {
            for (RayTracer.Traversal t : RayTracer.Traversal.values()) {
                IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                        () -> RayTracer.traverse(s[0], s[1], s[2], s[3], t, (row, col) -> true));
                assertTrue(e.getMessage().startsWith("segment coordinates must be"), e.getMessage());
            }
            assertThrows(IllegalArgumentException.class,
                    () -> RayTracer.traverseClosed(s[0], s[1], s[2], s[3], (row, col) -> true));
        }
        for (RayTracer.Traversal t : RayTracer.Traversal.values()) {
            List<Cell> seen = new ArrayList<>();
            RayTracer.traverse(0.5, 0.5, m, -m, t, (row, col) -> seen.add(new Cell(row, col)) && false);
            assertEquals(List.of(new Cell(0, 0)), seen, t.toString());
        }
    }

    @Test
    void traversals_acrossTheIntRange_followTheirClosedForms() {
        // ends 2^31 apart in x: Bresenham's error terms and the exact traversal's step count exceed an int (the
        // traversal used to run on without end, or stop at the start cell); the first 10^4 cells follow the closed
        // forms: Bresenham's row after k columns is floor((2 k dy + dx - 1) / (2 dx)); the exact traversal steps
        // one cell at a time, right or up, with each cell's centre within a cell of the line
        long x0 = -(1L << 30) - 7;
        long x1 = (1L << 31) - 9;
        long y1 = 1L << 29;
        long dx = x1 - x0;
        for (RayTracer.Traversal t : RayTracer.Traversal.values()) {
            List<int[]> seen = new ArrayList<>();
            RayTracer.traverse(x0 + 0.5, 0.5, x1 + 0.5, y1 + 0.5, t,
                    (row, col) -> seen.add(new int[] {row, col}) && seen.size() < 10_000);
            assertEquals(10_000, seen.size(), t.toString());
            for (int k = 1; k < seen.size(); k++) {
                int[] a = seen.get(k - 1);
                int[] c = seen.get(k);
                if (t == RayTracer.Traversal.BRESENHAM) {
                    assertEquals(x0 + k, c[1], "column " + k);
                    assertEquals((2 * k * y1 + dx - 1) / (2 * dx), c[0], "row " + k);
                } else {
                    assertEquals(1, (c[1] - a[1]) + (c[0] - a[0]), "step " + k);
                    double y = 0.5 + (c[1] - x0) * (double) y1 / dx;
                    assertTrue(Math.abs(c[0] + 0.5 - y) < 1, "cell " + k + ": " + c[0] + ", " + c[1]);
                }
            }
        }
    }
}
