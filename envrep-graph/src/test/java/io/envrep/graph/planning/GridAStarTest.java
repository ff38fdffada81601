package io.envrep.graph.planning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.costmap.CostGrid;
import io.envrep.core.grid.Cell;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import java.util.Arrays;
import java.util.Random;
import org.junit.jupiter.api.Test;

class GridAStarTest {

    /** Brute force: Bellman-Ford relaxation to a fixed point on the same lattice (no heap, no heuristic). */
    static double[] bruteForceCosts(int rows, int cols, int[] cost, double w, int start) {
        double[] d = new double[rows * cols];
        Arrays.fill(d, Double.POSITIVE_INFINITY);
        if (cost[start] < 0) {
            return d;
        }
        d[start] = 0;
        boolean changed = true;
        while (changed) {
            changed = false;
            for (int r = 0; r < rows; r++) {
                for (int c = 0; c < cols; c++) {
                    int u = r * cols + c;
                    if (d[u] == Double.POSITIVE_INFINITY) {
                        continue;
                    }
                    for (int dr = -1; dr <= 1; dr++) {
                        for (int dc = -1; dc <= 1; dc++) {
                            int nr = r + dr;
                            int nc = c + dc;
                            if ((dr == 0 && dc == 0) || nr < 0 || nc < 0 || nr >= rows || nc >= cols
                                    || cost[nr * cols + nc] < 0) {
                                continue;
                            }
                            if (dr != 0 && dc != 0 && (cost[r * cols + nc] < 0 || cost[nr * cols + c] < 0)) {
                                continue;
                            }
                            double step = (dr != 0 && dc != 0 ? Math.sqrt(2) : 1) * (1 + w * cost[nr * cols + nc] / 252.0);
                            if (d[u] + step < d[nr * cols + nc] - 1e-12) {
                                d[nr * cols + nc] = d[u] + step;
                                changed = true;
                            }
                        }
                    }
                }
            }
        }
        return d;
    }

    @Test
    void plan_equalsBruteForceOnSeededRandomGrids() {
        Random random = new Random(6061);
        int[][] shapes = {{1, 1}, {1, 9}, {9, 1}, {2, 2}, {7, 11}, {16, 16}, {23, 5}};
        for (int trial = 0; trial < 60; trial++) {
            int[] shape = shapes[trial % shapes.length];
            int rows = shape[0];
            int cols = shape[1];
            double density = random.nextDouble() * 0.4;
            OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(rows, cols, 0.05));
            int[] cost = new int[rows * cols];
            for (int r = 0; r < rows; r++) {
                for (int c = 0; c < cols; c++) {
                    boolean occupied = random.nextDouble() < density;
                    b.set(r, c, occupied ? CellState.OCCUPIED : CellState.FREE);
                    cost[r * cols + c] = occupied ? -1 : 0;
                }
            }
            GridAStar planner = GridAStar.of(b.build());
            for (int q = 0; q < 8; q++) {
                int s = random.nextInt(rows * cols);
                int t = random.nextInt(rows * cols);
                double expected = bruteForceCosts(rows, cols, cost, 0, s)[t];
                GridPath p = planner.plan(new Cell(s / cols, s % cols), new Cell(t / cols, t % cols));
                assertEquals(expected < Double.POSITIVE_INFINITY, p.found(), "trial " + trial);
                if (p.found()) {
                    assertEquals(expected * 0.05, p.cost(), 1e-9);
                    assertEquals(p.cost(), p.lengthMeters(), 1e-9);
                    assertValidPath(p, cost, cols);
                }
            }
        }
    }

    @Test
    void plan_onCostGrid_weightsCostsAndBlocksInscribedAndLethal() {
        Random random = new Random(77);
        int rows = 13;
        int cols = 17;
        for (int trial = 0; trial < 20; trial++) {
            byte[] costs = new byte[rows * cols];
            int[] cost = new int[rows * cols];
            for (int i = 0; i < costs.length; i++) {
                int c = random.nextDouble() < 0.15 ? 253 + random.nextInt(3) : random.nextInt(253);
                costs[i] = (byte) c;
                cost[i] = c >= 253 ? -1 : c;
            }
            double w = trial % 2 == 0 ? 0 : 3;
            GridAStar planner = GridAStar.of(CostGrid.of(GridGeometry.of(rows, cols, 0.1), costs),
                    new GridAStar.Options(w, false));
            int s = random.nextInt(rows * cols);
            int t = random.nextInt(rows * cols);
            double expected = bruteForceCosts(rows, cols, cost, w, s)[t];
            GridPath p = planner.plan(new Cell(s / cols, s % cols), new Cell(t / cols, t % cols));
            assertEquals(expected < Double.POSITIVE_INFINITY, p.found());
            if (p.found()) {
                assertEquals(expected * 0.1, p.cost(), 1e-9);
                assertTrue(p.lengthMeters() <= p.cost() + 1e-12);
                assertValidPath(p, cost, cols);
            }
        }
    }

    @Test
    void plan_neverCutsACorner() {
        // free cells (0,0) and (1,1) touch only at a corner: no path
        OccupancyGrid grid = OccupancyGrid.builder(GridGeometry.of(2, 2, 1)).set(0, 1, CellState.OCCUPIED)
                .set(1, 0, CellState.OCCUPIED).build();
        GridPath p = GridAStar.of(grid).plan(new Cell(0, 0), new Cell(1, 1));
        assertFalse(p.found());
        assertTrue(p.cells().isEmpty());
        assertEquals(Double.POSITIVE_INFINITY, p.cost());
    }

    @Test
    void badInput_isRefusedOrExplicit() {
        OccupancyGrid grid = OccupancyGrid.filled(GridGeometry.of(3, 3, 1), CellState.FREE);
        GridAStar planner = GridAStar.of(grid);
        assertEquals("goal cell Cell[row=3, col=0] is outside the 3 x 3 grid",
                assertThrows(IllegalArgumentException.class, () -> planner.plan(new Cell(0, 0), new Cell(3, 0)))
                        .getMessage());
        assertEquals("start (-1.0, 0.5) is outside the map", assertThrows(IllegalArgumentException.class,
                () -> planner.plan(new WorldPoint(-1, 0.5), new WorldPoint(1, 1))).getMessage());
        assertThrows(IllegalArgumentException.class, () -> new GridAStar.Options(-1, false));
        GridPath blocked = GridAStar.of(OccupancyGrid.builder(GridGeometry.of(3, 3, 1)).set(1, 1, CellState.UNKNOWN)
                .build()).plan(new Cell(0, 0), new Cell(1, 1));
        assertFalse(blocked.found());
        GridPath same = planner.plan(new Cell(2, 2), new Cell(2, 2));
        assertTrue(same.found());
        assertEquals(0.0, same.lengthMeters());
    }

    /**
     * A 10^7-cell map: the planner's state is primitive arrays made once, so a query allocates only its result
     * (an object per path cell), never an object per map cell.
     */
    @Test
    void tenMillionCells_queryAllocatesOnlyItsPath() {
        int side = 3200;
        OccupancyGrid grid = OccupancyGrid.builder(GridGeometry.of(side, side, 0.05)).fill(CellState.FREE)
                .fillRectangle(new Cell(100, 100), new Cell(side - 101, side / 2), CellState.OCCUPIED).build();
        GridAStar planner = GridAStar.of(grid);
        planner.plan(new Cell(0, 0), new Cell(1, 1));
        com.sun.management.ThreadMXBean threads =
                (com.sun.management.ThreadMXBean) java.lang.management.ManagementFactory.getThreadMXBean();
        long before = threads.getCurrentThreadAllocatedBytes();
        GridPath p = planner.plan(new Cell(side / 2, 0), new Cell(side / 2, side - 1));
        long allocated = threads.getCurrentThreadAllocatedBytes() - before;
        assertTrue(p.found());
        assertTrue(p.expandedCells() > 100_000, "the search goes round the block: " + p.expandedCells());
        // about 100 bytes per path cell (Cell, WorldPoint, list slots) and the heap's growth; 16 bytes per map
        // cell would be 164 MB
        assertTrue(allocated < 50L * p.cells().size() * 10 + 32_000_000L, "allocated " + allocated + " bytes for "
                + p.cells().size() + " path cells");
    }

    private static void assertValidPath(GridPath p, int[] cost, int cols) {
        for (int i = 0; i < p.cells().size(); i++) {
            Cell c = p.cells().get(i);
            assertTrue(cost[c.row() * cols + c.col()] >= 0, "path enters a blocked cell " + c);
            if (i > 0) {
                Cell a = p.cells().get(i - 1);
                int dr = c.row() - a.row();
                int dc = c.col() - a.col();
                assertTrue(Math.abs(dr) <= 1 && Math.abs(dc) <= 1 && (dr != 0 || dc != 0));
                if (dr != 0 && dc != 0) {
                    assertTrue(cost[a.row() * cols + c.col()] >= 0 && cost[c.row() * cols + a.col()] >= 0);
                }
            }
        }
    }
}
