package io.envrep.core.sdf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.distance.DistanceField;
import io.envrep.core.distance.DistanceMetric;
import io.envrep.core.distance.DistanceTransform;
import io.envrep.core.distance.RandomGrids;
import io.envrep.core.grid.Cell;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.Pose2D;
import io.envrep.core.grid.WorldPoint;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.Test;

class WorldQueriesTest {

    /** Exact distance from a point to the nearest occupied cell centre, in metres. */
    static double bruteForceClearance(OccupancyGrid grid, WorldPoint p) {
        GridGeometry g = grid.geometry();
        double best = Double.POSITIVE_INFINITY;
        for (int r = 0; r < g.rows(); r++) {
            for (int c = 0; c < g.cols(); c++) {
                if (grid.state(r, c) != CellState.FREE) {
                    WorldPoint o = g.cellCenter(r, c);
                    best = Math.min(best, Math.hypot(p.x() - o.x(), p.y() - o.y()));
                }
            }
        }
        return best;
    }

    private static OccupancyGrid randomMap(Random random, Pose2D origin) {
        OccupancyGrid base = RandomGrids.random(random, 30, 40, 0.04, 0.0);
        return OccupancyGrid.ofCodes(new GridGeometry(30, 40, 0.1, origin), base.copyCodes());
    }

    /**
     * The sphere-traced swept-disc check never calls a colliding path free: every path it accepts keeps the
     * robot radius from every obstacle centre at 200 samples per cell along it (seeded random maps, a rotated one).
     */
    @Test
    void isPathFree_neverAcceptsACollidingPath() {
        Random random = new Random(20261213L);
        int accepted = 0;
        int rejected = 0;
        for (int m = 0; m < 12; m++) {
            Pose2D origin = m % 3 == 0 ? new Pose2D(1.0, -2.0, 0.7) : Pose2D.ORIGIN;
            OccupancyGrid grid = randomMap(random, origin);
            SignedDistanceField sdf = SignedDistanceField.compute(grid);
            GridGeometry g = grid.geometry();
            for (int k = 0; k < 40; k++) {
                WorldPoint a = g.gridToWorld(random.nextDouble() * g.widthMeters(), random.nextDouble() * g.heightMeters());
                WorldPoint b = g.gridToWorld(random.nextDouble() * g.widthMeters(), random.nextDouble() * g.heightMeters());
                double radius = 0.05 + random.nextDouble() * 0.25;
                boolean free = sdf.isPathFree(List.of(a, b), radius);
                double length = Math.hypot(b.x() - a.x(), b.y() - a.y());
                int samples = (int) Math.ceil(length / g.resolution() * 200);
                double minClearance = Double.POSITIVE_INFINITY;
                for (int i = 0; i <= samples; i++) {
                    double t = (double) i / samples;
                    minClearance = Math.min(minClearance, bruteForceClearance(grid,
                            new WorldPoint(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()))));
                }
                if (free) {
                    accepted++;
                    assertTrue(minClearance >= radius, "accepted a path with clearance " + minClearance + " < "
                            + radius);
                    assertTrue(sdf.clearanceAlong(List.of(a, b)) <= minClearance + 1e-12);
                } else {
                    rejected++;
                }
            }
        }
        assertTrue(accepted > 20 && rejected > 20, accepted + " accepted, " + rejected + " rejected");
    }

    /** A polyline that leaves the grid is -Infinity at once, however long its segment (it sampled 2^31 points). */
    @Test
    void clearanceAlong_leavingTheGrid_isMinusInfinity() {
        SignedDistanceField sdf = SignedDistanceField.compute(io.envrep.core.grid.OccupancyGrid.builder(
                GridGeometry.of(20, 20, 0.05)).set(10, 10, io.envrep.core.grid.CellState.OCCUPIED).build());
        assertEquals(Double.NEGATIVE_INFINITY, sdf.clearanceAlong(List.of(new WorldPoint(0.5, 0.5),
                new WorldPoint(1e9, 0.5))));
        assertEquals(Double.NEGATIVE_INFINITY, sdf.clearanceAlong(List.of(new WorldPoint(-1e9, 0.5),
                new WorldPoint(0.5, 0.5))));
        assertTrue(Double.isFinite(sdf.clearanceAlong(List.of(new WorldPoint(0.1, 0.1), new WorldPoint(0.9, 0.9)))));
    }

    @Test
    void clearanceLowerBound_isBelowTrueClearanceAndWithinOneCellDiagonal() {
        Random random = new Random(7L);
        OccupancyGrid grid = randomMap(random, new Pose2D(0.5, 0.5, -0.3));
        SignedDistanceField sdf = SignedDistanceField.compute(grid);
        GridGeometry g = grid.geometry();
        for (int k = 0; k < 2000; k++) {
            WorldPoint p = g.gridToWorld(random.nextDouble() * g.widthMeters(), random.nextDouble() * g.heightMeters());
            double bound = sdf.clearanceLowerBoundAt(p);
            Cell c = g.worldToCell(p).orElseThrow();
            if (grid.isOccupied(c.row(), c.col())) {
                assertTrue(bound < 0);
                continue;
            }
            double truth = bruteForceClearance(grid, p);
            assertTrue(bound <= truth + 1e-12, bound + " > " + truth);
            assertTrue(truth - bound <= 2 * Math.sqrt(0.5) * g.resolution() + 1e-12);
        }
        assertEquals(Double.NEGATIVE_INFINITY, sdf.clearanceLowerBoundAt(new WorldPoint(-100, -100)));
    }

    @Test
    void interpolation_atCellCentres_isTheCellValue_andGradientPointsAway() {
        OccupancyGrid grid = OccupancyGrid.builder(new GridGeometry(40, 40, 0.1, new Pose2D(0, 0, Math.PI / 2)))
                .set(0, 20, CellState.OCCUPIED).build();
        SignedDistanceField sdf = SignedDistanceField.compute(grid);
        GridGeometry g = grid.geometry();
        WorldPoint centre = g.cellCenter(30, 20);
        assertEquals(sdf.signedDistanceMeters(30, 20), sdf.interpolatedSignedDistanceAt(centre).getAsDouble(), 1e-12);
        assertEquals(sdf.signedDistanceMeters(30, 20), sdf.signedDistanceAt(centre).getAsDouble());
        // Rows grow along the grid's +y, which the yaw of pi/2 turns into world -x: away from the obstacle is -x.
        Gradient gr = sdf.gradientAt(g.gridToWorld(2.03, 3.0)).orElseThrow();
        assertEquals(-1.0, gr.dx(), 0.02);
        assertEquals(0.0, gr.dy(), 0.02);
        assertTrue(sdf.signedDistanceAt(new WorldPoint(1, 1)).isEmpty());
    }

    @Test
    void features_nearestObstacle_isAtTheFieldsDistance() {
        Random random = new Random(3L);
        for (OccupancyGrid grid : RandomGrids.suite(5L)) {
            DistanceField f = DistanceTransform.of(DistanceTransform.Options.DEFAULT).applyWithFeatures(grid);
            GridGeometry g = grid.geometry();
            for (int r = 0; r < g.rows(); r++) {
                for (int c = 0; c < g.cols(); c++) {
                    if (f.isInfinite()) {
                        assertTrue(f.nearestObstacle(r, c).isEmpty());
                        continue;
                    }
                    Cell o = f.nearestObstacle(r, c).orElseThrow();
                    assertTrue(grid.state(o.row(), o.col()) != CellState.FREE, "feature is an obstacle");
                    long d2 = (long) (o.row() - r) * (o.row() - r) + (long) (o.col() - c) * (o.col() - c);
                    assertEquals(f.squaredDistanceCells(r, c), d2);
                }
            }
        }
        assertThrows(IllegalStateException.class, () -> DistanceTransform.compute(RandomGrids.random(random, 3, 3,
                0.5, 0)).nearestObstacle(0, 0));
    }

    /** Fields are immutable: 16 threads querying one field get exactly the serial answers. */
    @Test
    void queries_from16Threads_equalSerialAnswers() throws Exception {
        Random random = new Random(11L);
        OccupancyGrid grid = randomMap(random, new Pose2D(-1, 2, 0.4));
        SignedDistanceField sdf = SignedDistanceField.compute(grid);
        GridGeometry g = grid.geometry();
        List<WorldPoint> points = new ArrayList<>();
        for (int i = 0; i < 3000; i++) {
            points.add(g.gridToWorld(random.nextDouble() * g.widthMeters(), random.nextDouble() * g.heightMeters()));
        }
        double[] serial = answers(sdf, points);
        ExecutorService pool = Executors.newFixedThreadPool(16);
        try {
            List<Future<double[]>> futures = new ArrayList<>();
            for (int t = 0; t < 16; t++) {
                futures.add(pool.submit(() -> answers(sdf, points)));
            }
            for (Future<double[]> f : futures) {
                double[] parallel = f.get();
                for (int i = 0; i < serial.length; i++) {
                    assertEquals(Double.doubleToLongBits(serial[i]), Double.doubleToLongBits(parallel[i]));
                }
            }
        } finally {
            pool.shutdown();
        }
    }

    @Test
    void manhattanField_refusesLowerBounds() {
        OccupancyGrid grid = OccupancyGrid.builder(GridGeometry.of(3, 3, 1)).set(0, 0, CellState.OCCUPIED).build();
        SignedDistanceField l1 = SignedDistanceField.compute(grid, DistanceTransform.Options.of(DistanceMetric.MANHATTAN));
        assertThrows(IllegalStateException.class, () -> l1.isFree(new WorldPoint(2.5, 2.5), 0.1));
        SignedDistanceField e = SignedDistanceField.compute(grid);
        assertThrows(IllegalArgumentException.class, () -> e.isFree(new WorldPoint(2.5, 2.5), -1));
        assertThrows(IllegalArgumentException.class, () -> e.isPathFree(List.of(), 0.1));
        assertFalse(e.isFree(new WorldPoint(0.5, 0.5), 0));
    }

    private static double[] answers(SignedDistanceField sdf, List<WorldPoint> points) {
        double[] out = new double[points.size() * 3];
        for (int i = 0; i < points.size(); i++) {
            WorldPoint p = points.get(i);
            out[3 * i] = sdf.interpolatedSignedDistanceAt(p).orElse(Double.NaN);
            out[3 * i + 1] = sdf.clearanceLowerBoundAt(p);
            out[3 * i + 2] = sdf.isPathFree(List.of(p, points.get((i + 1) % points.size())), 0.1) ? 1 : 0;
        }
        return out;
    }
}
