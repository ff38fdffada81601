package io.envrep.graph.planning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.Cell;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import io.envrep.graph.roadmap.VoronoiRoadmap;
import io.envrep.graph.topology.Place;
import io.envrep.graph.topology.TopologicalMap;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class HybridPlannerTest {

    static final double RES = 0.05;

    static OccupancyGrid randomMap(Random random, int rows, int cols) {
        OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(rows, cols, RES)).fill(CellState.OCCUPIED);
        b.fillRectangle(new Cell(1, 1), new Cell(rows - 2, cols - 2), CellState.FREE);
        for (int k = 4 + random.nextInt(10); k > 0; k--) {
            int r = 1 + random.nextInt(rows - 3);
            int c = 1 + random.nextInt(cols - 3);
            b.fillRectangle(new Cell(r, c), new Cell(Math.min(rows - 2, r + random.nextInt(15)),
                    Math.min(cols - 2, c + random.nextInt(15))), random.nextInt(5) == 0 ? CellState.UNKNOWN
                    : CellState.OCCUPIED);
        }
        return b.build();
    }

    /** The exact least distance from a polyline to the centres of the obstacle (occupied or unknown) cells. */
    static double exactClearance(OccupancyGrid grid, List<WorldPoint> path) {
        GridGeometry geo = grid.geometry();
        double least = Double.POSITIVE_INFINITY;
        for (int r = 0; r < geo.rows(); r++) {
            for (int c = 0; c < geo.cols(); c++) {
                if (grid.state(r, c) == CellState.FREE) {
                    continue;
                }
                WorldPoint o = geo.cellCenter(r, c);
                for (int i = 0; i < path.size(); i++) {
                    WorldPoint a = path.get(Math.max(0, i - 1));
                    WorldPoint b = path.get(i);
                    double dx = b.x() - a.x();
                    double dy = b.y() - a.y();
                    double len2 = dx * dx + dy * dy;
                    double t = len2 == 0 ? 0 : Math.max(0, Math.min(1, ((o.x() - a.x()) * dx + (o.y() - a.y()) * dy) / len2));
                    least = Math.min(least, Math.hypot(a.x() + t * dx - o.x(), a.y() + t * dy - o.y()));
                }
            }
        }
        return least;
    }

    /**
     * On seeded random maps and random free start/goal pairs: every mode finds a path exactly when grid A* does;
     * no path comes closer than the radius to an obstacle cell centre (exact brute force); hybrid paths are never
     * longer than the roadmap paths they shorten, and never shorter than the straight line.
     */
    @Test
    void randomMaps_pathsAreSafeAndComplete() {
        Random random = new Random(31337);
        int found = 0;
        for (int trial = 0; trial < 12; trial++) {
            OccupancyGrid grid = randomMap(random, 50 + random.nextInt(30), 50 + random.nextInt(30));
            double radius = RES * (1 + random.nextInt(3));
            VoronoiRoadmap roadmap = VoronoiRoadmap.build(grid, VoronoiRoadmap.Options.ofRadius(radius));
            HybridPlanner planner = HybridPlanner.of(grid, roadmap, 0.5);
            assertEquals(0, planner.unusableConnections(), "the planner takes every connection of its own roadmap");
            List<WorldPoint> free = new ArrayList<>();
            GridGeometry geo = grid.geometry();
            for (int r = 0; r < geo.rows(); r++) {
                for (int c = 0; c < geo.cols(); c++) {
                    if (roadmap.freeSpace().state(r, c) == CellState.FREE) {
                        free.add(geo.cellCenter(r, c));
                    }
                }
            }
            if (free.isEmpty()) {
                continue;
            }
            for (int q = 0; q < 10; q++) {
                WorldPoint s = free.get(random.nextInt(free.size()));
                WorldPoint t = free.get(random.nextInt(free.size()));
                PlannedPath g = planner.plan(s, t, HybridPlanner.Mode.GRID);
                PlannedPath m = planner.plan(s, t, HybridPlanner.Mode.ROADMAP);
                PlannedPath h = planner.plan(s, t, HybridPlanner.Mode.HYBRID);
                String where = "trial " + trial + " query " + q + " " + s + " -> " + t;
                assertEquals(g.found(), m.found(), where);
                assertEquals(g.found(), h.found(), where);
                if (!g.found()) {
                    continue;
                }
                found++;
                for (PlannedPath p : List.of(g, m, h)) {
                    assertEquals(s, p.points().get(0));
                    assertEquals(t, p.points().get(p.points().size() - 1));
                    assertEquals(0.0, p.startMovedMeters());
                    assertTrue(exactClearance(grid, p.points()) >= radius - 1e-9, where);
                    assertTrue(p.clearanceMeters() >= radius + Math.sqrt(0.5) * RES - 1e-9, where);
                }
                double straight = Math.hypot(t.x() - s.x(), t.y() - s.y());
                assertTrue(h.lengthMeters() <= m.lengthMeters() + 1e-9, where);
                assertTrue(h.lengthMeters() >= straight - 1e-9, where);
            }
        }
        assertTrue(found >= 60, "only " + found + " of 120 queries had a path");
    }

    @Test
    void startInAnObstacle_isRepairedAndReported() {
        OccupancyGrid grid = blockMap();
        HybridPlanner planner = HybridPlanner.of(grid, VoronoiRoadmap.build(grid,
                VoronoiRoadmap.Options.ofRadius(0.1)), 0.5);
        // (0.75, 0.75) is the centre of cell (15, 15), inside the block; the nearest free cell is 9 cells away
        PlannedPath p = planner.plan(new WorldPoint(0.775, 0.775), new WorldPoint(1.9, 1.9));
        assertTrue(p.found());
        assertTrue(p.startMovedMeters() > 0.3 && p.startMovedMeters() < 0.5, "moved " + p.startMovedMeters());
        WorldPoint first = p.points().get(0);
        assertEquals(p.startMovedMeters(), Math.hypot(first.x() - 0.775, first.y() - 0.775), 1e-12);
        assertEquals("start (0.775, 0.775) is not free for a robot of radius 0.1 m and no free cell is within 0.2 m",
                assertThrows(IllegalArgumentException.class, () -> HybridPlanner.of(grid,
                        VoronoiRoadmap.build(grid, VoronoiRoadmap.Options.ofRadius(0.1)), 0.2)
                        .plan(new WorldPoint(0.775, 0.775), new WorldPoint(1.9, 1.9))).getMessage());
        assertEquals("goal (5.0, 1.0) is outside the map", assertThrows(IllegalArgumentException.class,
                () -> planner.plan(new WorldPoint(1.9, 1.9), new WorldPoint(5, 1))).getMessage());
        assertThrows(IllegalArgumentException.class, () -> planner.plan(new WorldPoint(Double.NaN, 1),
                new WorldPoint(1, 1)));
        // a repair distance far beyond the map, with no free cell at all: refused after the map's own rings (it
        // scanned every ring out to the distance: 34 s for 100 m at 0.05 m)
        HybridPlanner blocked = HybridPlanner.of(grid, TopologicalMap.undirected().build(),
                new HybridPlanner.Options(10, 100_000));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> blocked.plan(
                new WorldPoint(0.775, 0.775), new WorldPoint(1.9, 1.9)));
        assertTrue(e.getMessage().contains("no free cell is within 100000.0 m"), e.getMessage());
    }

    /**
     * A wall one cell thick along a diagonal (cells that meet only at corners) separates the map: no mode finds a
     * path through a corner between two of its cells, whatever the robot's radius (0 included), as grid A*, which
     * does not cut corners.
     */
    @ParameterizedTest
    @ValueSource(doubles = {0.0, 0.01, 0.014})
    void diagonalWallOneCellThick_isNotCrossedAtACorner(double radius) {
        OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(10, 10, RES)).fill(CellState.FREE);
        for (int i = 0; i < 10; i++) {
            b.set(i, i, CellState.OCCUPIED);
        }
        OccupancyGrid grid = b.build();
        HybridPlanner planner = HybridPlanner.of(grid, VoronoiRoadmap.build(grid,
                VoronoiRoadmap.Options.ofRadius(radius)), 0.5);
        for (HybridPlanner.Mode mode : HybridPlanner.Mode.values()) {
            PlannedPath p = planner.plan(new WorldPoint(0.1, 0.4), new WorldPoint(0.4, 0.1), mode);
            assertFalse(p.found(), mode + " at radius " + radius + ": " + p.points());
        }
        // beside the wall, the straight segment between two free cells is still taken
        PlannedPath along = planner.plan(new WorldPoint(0.125, 0.325), new WorldPoint(0.325, 0.475));
        assertTrue(along.found());
        assertEquals(2, along.points().size());
    }

    /** A 2 m square map with a block of 11 x 11 cells in it. */
    private static OccupancyGrid blockMap() {
        return OccupancyGrid.builder(GridGeometry.of(40, 40, RES)).fill(CellState.FREE)
                .fillRectangle(new Cell(10, 10), new Cell(20, 20), CellState.OCCUPIED).build();
    }

    /** Start and goal at one point: a path of length 0 in every mode (the roadmap mode made a detour). */
    @Test
    void startIsGoal_givesAPathOfLengthZero_inEveryMode() {
        OccupancyGrid grid = blockMap();
        HybridPlanner planner = HybridPlanner.of(grid, VoronoiRoadmap.build(grid,
                VoronoiRoadmap.Options.ofRadius(0.1)), 0.5);
        for (HybridPlanner.Mode mode : HybridPlanner.Mode.values()) {
            PlannedPath p = planner.plan(new WorldPoint(0.3, 1.7), new WorldPoint(0.3, 1.7), mode);
            assertTrue(p.found(), mode.toString());
            assertEquals(0.0, p.lengthMeters(), mode.toString());
        }
    }

    @Test
    void separatedRegions_giveAnExplicitNoRoute() {
        OccupancyGrid grid = OccupancyGrid.builder(GridGeometry.of(30, 60, RES)).fill(CellState.FREE)
                .fillRectangle(new Cell(0, 29), new Cell(29, 31), CellState.OCCUPIED).build();
        HybridPlanner planner = HybridPlanner.of(grid, VoronoiRoadmap.build(grid,
                VoronoiRoadmap.Options.ofRadius(0.05)), 0.5);
        PlannedPath p = planner.plan(new WorldPoint(0.5, 0.7), new WorldPoint(2.5, 0.7));
        assertFalse(p.found());
        assertTrue(p.points().isEmpty());
        assertEquals(Double.POSITIVE_INFINITY, p.lengthMeters());
    }

    /** A foreign roadmap whose connection crosses a wall is not used; the planner still answers (by the grid). */
    @Test
    void foreignRoadmapThroughAWall_isNotUsed() {
        OccupancyGrid grid = OccupancyGrid.builder(GridGeometry.of(40, 40, RES)).fill(CellState.FREE)
                .fillRectangle(new Cell(0, 19), new Cell(30, 20), CellState.OCCUPIED).build();
        TopologicalMap through = TopologicalMap.directed().add(new Place(1, "", new WorldPoint(0.5, 0.5)))
                .add(new Place(2, "", new WorldPoint(1.5, 0.5))).connect(1, 2, 1.0).build();
        HybridPlanner planner = HybridPlanner.of(grid, through, HybridPlanner.Options.ofRadius(0.05));
        assertEquals(1, planner.unusableConnections());
        PlannedPath p = planner.plan(new WorldPoint(0.5, 0.5), new WorldPoint(1.5, 0.5));
        assertTrue(p.found());
        assertTrue(p.lengthMeters() > 2.0, "goes round the wall: " + p.lengthMeters());
        assertTrue(exactClearance(grid, p.points()) >= 0.05 - 1e-9);
    }

    /** A plus of corridors: its roadmap is a junction with four arms. */
    static OccupancyGrid plus() {
        OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(81, 81, RES)).fill(CellState.OCCUPIED);
        b.fillRectangle(new Cell(35, 5), new Cell(45, 75), CellState.FREE);
        b.fillRectangle(new Cell(5, 35), new Cell(75, 45), CellState.FREE);
        return b.build();
    }

    /** The ROADMAP mode follows the roadmap: through the junction between two arms, along the arm on one arm. */
    @Test
    void roadmapMode_followsTheRoadmap_undirectedAndDirected() throws Exception {
        OccupancyGrid grid = plus();
        VoronoiRoadmap roadmap = VoronoiRoadmap.build(grid, VoronoiRoadmap.Options.ofRadius(0.1));
        java.io.StringWriter geojson = new java.io.StringWriter();
        io.envrep.graph.io.Nav2RouteGeoJson.write(roadmap.map(), geojson);
        TopologicalMap directed = io.envrep.graph.io.Nav2RouteGeoJson.read(new java.io.StringReader(
                geojson.toString()), "plus.geojson");
        WorldPoint junction = roadmap.map().places().stream().filter(p -> roadmap.map().graph().degreeOf(p) == 4)
                .findFirst().orElseThrow().position();
        for (HybridPlanner planner : List.of(HybridPlanner.of(grid, roadmap, 0.5),
                HybridPlanner.of(grid, directed, HybridPlanner.Options.ofRadius(0.1)))) {
            assertEquals(0, planner.unusableConnections());
            // west arm to north arm, both points off the arms' axes (the axes are row and column 40)
            WorldPoint west = new WorldPoint(0.6, 1.9);
            WorldPoint north = new WorldPoint(2.1, 3.4);
            PlannedPath p = planner.plan(west, north, HybridPlanner.Mode.ROADMAP);
            assertTrue(p.found());
            assertTrue(p.points().contains(junction), "through the junction " + junction + ": " + p.points());
            // along the west arm only: grid joins of a few cells at both ends, the rest on its axis y = 40.5 cells
            WorldPoint a = new WorldPoint(0.6, 1.9);
            WorldPoint b = new WorldPoint(1.4, 2.15);
            PlannedPath along = planner.plan(a, b, HybridPlanner.Mode.ROADMAP);
            assertTrue(along.found());
            assertTrue(along.lengthMeters() < 1.3, "stays on the arm: " + along.lengthMeters());
            int onAxis = 0;
            for (WorldPoint q : along.points()) {
                if (Math.abs(q.y() - 40.5 * RES) < 1e-9) {
                    onAxis++;
                } else {
                    assertTrue(Math.min(Math.hypot(q.x() - a.x(), q.y() - a.y()), Math.hypot(q.x() - b.x(),
                            q.y() - b.y())) < 0.2, "off the axis away from the ends: " + q);
                }
            }
            assertTrue(onAxis >= 10, along.points().toString());
            PlannedPath back = planner.plan(new WorldPoint(1.4, 2.15), new WorldPoint(0.6, 1.9),
                    HybridPlanner.Mode.ROADMAP);
            assertEquals(along.lengthMeters(), back.lengthMeters(), 1e-9);
            PlannedPath hybrid = planner.plan(west, north, HybridPlanner.Mode.HYBRID);
            assertTrue(hybrid.lengthMeters() < p.lengthMeters());
            assertTrue(exactClearance(grid, hybrid.points()) >= 0.1 - 1e-9);
        }
    }
}
