package io.envrep.graph.roadmap;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.Cell;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import io.envrep.core.io.RosMap;
import io.envrep.graph.topology.Connection;
import io.envrep.graph.topology.Place;
import io.envrep.graph.topology.TopologicalMap;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.Random;
import org.jgrapht.alg.connectivity.ConnectivityInspector;
import org.junit.jupiter.api.Test;

class VoronoiRoadmapTest {

    static final double RES = 0.05;

    /** A box with walls one cell thick, everything else free, then the given rectangles occupied. */
    static OccupancyGrid.Builder box(int rows, int cols) {
        OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(rows, cols, RES));
        b.fill(CellState.OCCUPIED);
        b.fillRectangle(new Cell(1, 1), new Cell(rows - 2, cols - 2), CellState.FREE);
        return b;
    }

    /**
     * Small random maps all build (a loop split at a cell of its cluster cut the cluster apart, and a later loop's
     * path through it failed: 764 of 60 000 such builds threw before), and every connection runs through free cells.
     */
    @Test
    void smallRandomMaps_allBuild() {
        java.util.Random random = new java.util.Random(1L);
        int connections = 0;
        for (int t = 0; t < 2000; t++) {
            int rows = 3 + random.nextInt(12);
            int cols = 3 + random.nextInt(12);
            OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(rows, cols, 0.05));
            int k = random.nextInt(rows * cols / 3 + 1);
            for (int i = 0; i < k; i++) {
                b.set(random.nextInt(rows), random.nextInt(cols), random.nextInt(5) == 0 ? CellState.UNKNOWN
                        : CellState.OCCUPIED);
            }
            OccupancyGrid grid = b.build();
            for (double radius : new double[] {0, 0.01, 0.05}) {
                VoronoiRoadmap roadmap = VoronoiRoadmap.build(grid, VoronoiRoadmap.Options.ofRadius(radius));
                for (io.envrep.graph.topology.Connection c : roadmap.map().graph().edgeSet()) {
                    connections++;
                    for (io.envrep.core.grid.WorldPoint w : c.polyline()) {
                        var cell = grid.geometry().worldToCell(w).orElseThrow();
                        assertEquals(CellState.FREE, roadmap.freeSpace().state(cell.row(), cell.col()),
                                "map " + t + ", radius " + radius + ": " + w);
                    }
                }
            }
        }
        assertTrue(connections > 1000, "connections " + connections);
    }

    @Test
    void plusShapedCorridors_giveOneJunctionAndFourDeadEnds() {
        OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(81, 81, RES)).fill(CellState.OCCUPIED);
        b.fillRectangle(new Cell(35, 5), new Cell(45, 75), CellState.FREE);
        b.fillRectangle(new Cell(5, 35), new Cell(75, 45), CellState.FREE);
        VoronoiRoadmap roadmap = VoronoiRoadmap.build(b.build(), VoronoiRoadmap.Options.ofRadius(0.1));
        TopologicalMap map = roadmap.map();
        assertEquals(5, map.places().size(), map.places().toString());
        assertEquals(4, map.graph().edgeSet().size());
        Place centre = map.places().stream().filter(p -> map.graph().degreeOf(p) == 4).findFirst().orElseThrow();
        assertEquals(2.025, centre.position().x(), 0.051);
        assertEquals(2.025, centre.position().y(), 0.051);
        for (Connection c : map.graph().edgeSet()) {
            // each arm runs along the corridor's axis, row or column 40, 6 cells from the walls (rows 34 and 46)
            assertTrue(c.lengthMeters() > 1.4, c.toString());
            assertEquals(c.weight(), c.lengthMeters(), 1e-9);
            assertEquals(6 * RES, c.clearanceMeters(), 1e-12);
        }
    }

    @Test
    void ringCorridor_isOneLoopOfTwoConnections() {
        OccupancyGrid.Builder b = box(60, 60);
        b.fillRectangle(new Cell(15, 15), new Cell(44, 44), CellState.OCCUPIED);
        VoronoiRoadmap roadmap = VoronoiRoadmap.build(b.build(), VoronoiRoadmap.Options.ofRadius(0.1));
        TopologicalMap map = roadmap.map();
        int v = map.places().size();
        int e = map.graph().edgeSet().size();
        assertEquals(1, new ConnectivityInspector<>(map.graph()).connectedSets().size());
        assertEquals(1, e - v + 1, "independent cycles: one loop around the block");
    }

    /** A room with a pillar and one corridor out: one junction, and the loop round the pillar is kept. */
    @Test
    void pillarWithOneJunction_keepsItsLoop() {
        OccupancyGrid.Builder b = box(60, 120);
        b.fillRectangle(new Cell(22, 22), new Cell(37, 37), CellState.OCCUPIED);
        b.fillRectangle(new Cell(0, 60), new Cell(59, 119), CellState.OCCUPIED);
        b.fillRectangle(new Cell(25, 60), new Cell(34, 110), CellState.FREE);
        TopologicalMap map = VoronoiRoadmap.build(b.build(), VoronoiRoadmap.Options.ofRadius(0.1)).map();
        int v = map.places().size();
        int e = map.graph().edgeSet().size();
        assertEquals(1, new ConnectivityInspector<>(map.graph()).connectedSets().size());
        assertEquals(1, e - v + 1, "one independent cycle (round the pillar): " + v + " places, " + e
                + " connections");
    }

    /** Two rooms joined by a door: the roadmap crosses it only when the robot fits through. */
    @Test
    void door_isCrossedOnlyWhenTheRobotFits() {
        for (int doorCells : new int[] {5, 15}) {
            OccupancyGrid.Builder b = box(60, 121);
            b.fillRectangle(new Cell(0, 60), new Cell(59, 60), CellState.OCCUPIED);
            b.fillRectangle(new Cell(30 - doorCells / 2, 60), new Cell(30 + doorCells / 2, 60), CellState.FREE);
            // radius 0.2 m = 4 cells: the door's middle cell is doorCells / 2 + 1 cells from the jambs, and must be
            // at least 4 + sqrt(2)/2 cells clear (conservative free space)
            TopologicalMap map = VoronoiRoadmap.build(b.build(), VoronoiRoadmap.Options.ofRadius(0.2)).map();
            int pieces = new ConnectivityInspector<>(map.graph()).connectedSets().size();
            assertEquals(doorCells == 5 ? 2 : 1, pieces, "door of " + doorCells + " cells");
        }
    }

    /**
     * On seeded random maps: the roadmap has exactly one connected piece per 8-connected region of the free
     * configuration space, and every polyline segment lies in free closed cells.
     */
    @Test
    void randomMaps_roadmapFollowsTheTopologyOfTheFreeSpace() {
        Random random = new Random(424242);
        for (int trial = 0; trial < 25; trial++) {
            int rows = 40 + random.nextInt(40);
            int cols = 40 + random.nextInt(40);
            OccupancyGrid.Builder b = box(rows, cols);
            for (int k = random.nextInt(12); k > 0; k--) {
                int r = 1 + random.nextInt(rows - 3);
                int c = 1 + random.nextInt(cols - 3);
                b.fillRectangle(new Cell(r, c), new Cell(Math.min(rows - 2, r + random.nextInt(12)),
                        Math.min(cols - 2, c + random.nextInt(12))), CellState.OCCUPIED);
            }
            OccupancyGrid grid = b.build();
            double radius = RES * random.nextInt(4);
            VoronoiRoadmap roadmap = VoronoiRoadmap.build(grid, VoronoiRoadmap.Options.ofRadius(radius));
            OccupancyGrid free = roadmap.freeSpace();
            TopologicalMap map = roadmap.map();
            assertEquals(regions(free), new ConnectivityInspector<>(map.graph()).connectedSets().size(),
                    "trial " + trial);
            double least = radius + Math.sqrt(0.5) * RES;
            for (Place p : map.places()) {
                assertTrue(inFreeClosedCell(free, p.position()));
                assertTrue(p.clearanceMeters() >= least - 1e-12);
            }
            for (Connection c : map.graph().edgeSet()) {
                assertTrue(c.clearanceMeters() >= least - 1e-12, c.toString());
                for (int i = 1; i < c.polyline().size(); i++) {
                    WorldPoint a = c.polyline().get(i - 1);
                    WorldPoint q = c.polyline().get(i);
                    for (int k = 0; k <= 16; k++) {
                        double t = k / 16.0;
                        assertTrue(inFreeClosedCell(free, new WorldPoint(a.x() + t * (q.x() - a.x()),
                                a.y() + t * (q.y() - a.y()))), "trial " + trial + ": " + a + " -> " + q);
                    }
                }
            }
        }
    }

    @Test
    void warehouse_roadmapIsConnected() throws Exception {
        OccupancyGrid grid = RosMap.read(Path.of("../testdata/maps/warehouse/warehouse.yaml")).grid();
        VoronoiRoadmap roadmap = VoronoiRoadmap.build(grid, VoronoiRoadmap.Options.ofRadius(0.3));
        TopologicalMap map = roadmap.map();
        assertTrue(map.places().size() > 20, "places: " + map.places().size());
        assertEquals(1, new ConnectivityInspector<>(map.graph()).connectedSets().size());
        assertEquals(regions(roadmap.freeSpace()), 1);
    }

    @Test
    void degenerateMaps_andBadOptions() {
        GridGeometry g = GridGeometry.of(5, 7, RES);
        TopologicalMap none = VoronoiRoadmap.build(OccupancyGrid.filled(g, CellState.OCCUPIED),
                VoronoiRoadmap.Options.ofRadius(0)).map();
        assertEquals(0, none.places().size());
        TopologicalMap open = VoronoiRoadmap.build(OccupancyGrid.filled(g, CellState.FREE),
                VoronoiRoadmap.Options.ofRadius(0)).map();
        assertEquals(1, open.places().size(), "one free region without obstacles thins to one place");
        assertEquals(Double.POSITIVE_INFINITY, open.places().iterator().next().clearanceMeters());
        assertThrows(IllegalArgumentException.class, () -> VoronoiRoadmap.Options.ofRadius(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> new VoronoiRoadmap.Options(0.1, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> new VoronoiRoadmap.Options(0.1, 90, -1));
    }

    /** Whether a point lies in some closed FREE cell (cells whose closed square contains it). */
    static boolean inFreeClosedCell(OccupancyGrid free, WorldPoint p) {
        GridGeometry geo = free.geometry();
        double[] g = geo.worldToGrid(p);
        double x = g[0] / geo.resolution();
        double y = g[1] / geo.resolution();
        double eps = 1e-9;
        for (int r = (int) Math.floor(y - eps); r <= (int) Math.floor(y + eps); r++) {
            for (int c = (int) Math.floor(x - eps); c <= (int) Math.floor(x + eps); c++) {
                if (geo.contains(r, c) && free.state(r, c) == CellState.FREE) {
                    return true;
                }
            }
        }
        return false;
    }

    /** 8-connected regions of FREE cells. */
    static int regions(OccupancyGrid free) {
        GridGeometry geo = free.geometry();
        boolean[] seen = new boolean[geo.cellCount()];
        int count = 0;
        for (int r = 0; r < geo.rows(); r++) {
            for (int c = 0; c < geo.cols(); c++) {
                if (free.state(r, c) != CellState.FREE || seen[geo.index(r, c)]) {
                    continue;
                }
                count++;
                ArrayDeque<int[]> queue = new ArrayDeque<>();
                queue.add(new int[] {r, c});
                seen[geo.index(r, c)] = true;
                while (!queue.isEmpty()) {
                    int[] p = queue.poll();
                    for (int dr = -1; dr <= 1; dr++) {
                        for (int dc = -1; dc <= 1; dc++) {
                            int nr = p[0] + dr;
                            int nc = p[1] + dc;
                            if (geo.contains(nr, nc) && !seen[geo.index(nr, nc)] && free.state(nr, nc) == CellState.FREE) {
                                seen[geo.index(nr, nc)] = true;
                                queue.add(new int[] {nr, nc});
                            }
                        }
                    }
                }
            }
        }
        return count;
    }
}
