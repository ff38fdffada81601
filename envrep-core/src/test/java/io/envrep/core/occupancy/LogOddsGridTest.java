package io.envrep.core.occupancy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.Pose2D;
import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.Size;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class LogOddsGridTest {

    private static final SensorModel WIDE = new SensorModel(0.7, 0.4, 1e-4, 1 - 1e-4);

    /**
     * Seed section 3's proposition: k sequential Bayes updates equal one update by the summed log-likelihood
     * ratios (before clamping), and both equal Bayes' rule applied k times to the probability.
     */
    @Property(tries = 300, seed = "20261213")
    void sequentialUpdates_equalOneSummedUpdate(@ForAll @Size(min = 1, max = 6) List<@DoubleRange(min = 0.2, max = 0.8) Double> likelihoods) {
        // at most 6 x logit(0.8) = 8.3 < logit(1 - 1e-4) = 9.2: no partial sum reaches the clamps
        LogOddsGrid sequential = LogOddsGrid.of(GridGeometry.of(1, 2, 1.0), WIDE);
        double sum = 0;
        double p = 0.5;
        for (double q : likelihoods) {
            // an observation with p(z | occ) = q, p(z | free) = 1 - q
            double ratio = Math.log(q / (1 - q));
            sequential.update(0, 0, (float) ratio);
            sum += ratio;
            p = q * p / (q * p + (1 - q) * (1 - p));
        }
        sequential.update(0, 1, (float) sum);
        assertEquals(sequential.logOdds(0, 1), sequential.logOdds(0, 0), 1e-4);
        assertEquals(p, sequential.probability(0, 0), 1e-4);
    }

    /** OctoMap (ANCHORS 5.1): hits from unknown 0.7, 0.8448, 0.9270, 0.9674, 0.971; misses 0.4 ... 0.1192. */
    @Test
    void octomapSequences_hitsAndMissesFromUnknown() {
        LogOddsGrid g = LogOddsGrid.of(GridGeometry.of(1, 2, 1.0), SensorModel.OCTOMAP);
        double[] hits = {0.7, 0.8448, 0.9270, 0.9674, 0.971, 0.971};
        double[] misses = {0.4, 0.3077, 0.2286, 0.1649, 0.1192, 0.1192};
        assertEquals(0.5, g.probability(0, 0));
        for (int k = 0; k < hits.length; k++) {
            g.hit(0, 0);
            g.miss(0, 1);
            assertEquals(hits[k], g.probability(0, 0), 1e-4, "hit " + (k + 1));
            assertEquals(misses[k], g.probability(0, 1), 1e-4, "miss " + (k + 1));
        }
        assertEquals(0.847298, SensorModel.OCTOMAP.hitLogOdds(), 1e-6);
        assertEquals(-0.405465, SensorModel.OCTOMAP.missLogOdds(), 1e-6);
        assertEquals(-2.000028, SensorModel.OCTOMAP.minLogOdds(), 1e-5);
        assertEquals(3.511031, SensorModel.OCTOMAP.maxLogOdds(), 1e-5);
    }

    @Test
    void insert_marksMissesAlongTheBeamAndAHitAtItsEnd() {
        LogOddsGrid g = LogOddsGrid.of(GridGeometry.of(10, 10, 1.0), SensorModel.OCTOMAP);
        // one beam along +x from (0.5, 0.5) to (5.5, 0.5)
        LaserScan scan = new LaserScan(new Pose2D(0.5, 0.5, 0), 0, 1, new float[] {5f}, 30);
        assertEquals(6, g.insert(scan, 0, RayTracer.Traversal.EXACT));
        for (int c = 0; c < 5; c++) {
            assertEquals(0.4, g.probability(0, c), 1e-6, "miss at col " + c);
        }
        assertEquals(0.7, g.probability(0, 5), 1e-6);
        assertTrue(Float.isNaN(g.logOdds(0, 6)));
        OccupancyGrid trinary = g.toGrid();
        assertEquals(CellState.OCCUPIED, trinary.state(0, 5));
        assertEquals(CellState.FREE, trinary.state(0, 4));
        assertEquals(CellState.UNKNOWN, trinary.state(3, 3));
        assertEquals(70, g.toRosValues().value(0, 5));
        assertEquals(-1, g.toRosValues().value(3, 3));
    }

    @Test
    void insert_cellBothHitAndMissedInOneScan_countsAsHitOnce() {
        LogOddsGrid g = LogOddsGrid.of(GridGeometry.of(10, 10, 1.0), SensorModel.OCTOMAP);
        // beam 0 ends in cell (0, 3); beam 1 (same direction, longer) passes through it
        LaserScan scan = new LaserScan(new Pose2D(0.5, 0.5, 0), 0, 1e-9, new float[] {3f, 6f}, 30);
        g.insert(scan, 0, RayTracer.Traversal.EXACT);
        assertEquals(0.7, g.probability(0, 3), 1e-6);
        assertEquals(0.4, g.probability(0, 2), 1e-6, "missed by both beams, updated once");
        assertEquals(0.7, g.probability(0, 6), 1e-6);
    }

    @Test
    void insert_noReturnBeam_clearsToTheClearRangeAndMarksNoHit() {
        LogOddsGrid g = LogOddsGrid.of(GridGeometry.of(10, 10, 1.0), SensorModel.OCTOMAP);
        LaserScan scan = new LaserScan(new Pose2D(0.5, 0.5, Math.PI / 2), 0, 1, new float[] {81.83f}, 50);
        g.insert(scan, 3.0, RayTracer.Traversal.EXACT);
        for (int r = 0; r <= 3; r++) {
            assertEquals(0.4, g.probability(r, 0), 1e-6);
        }
        assertTrue(Float.isNaN(g.logOdds(4, 0)));
        LogOddsGrid none = LogOddsGrid.of(GridGeometry.of(10, 10, 1.0), SensorModel.OCTOMAP);
        assertEquals(0, none.insert(scan, 0, RayTracer.Traversal.EXACT));
    }

    /**
     * REP 117's readings: +Inf and anything at or above range_max return nothing (they clear with a clear range),
     * NaN, 0 and negative ranges (-Inf too) are invalid and change nothing, whatever the clear range.
     */
    @ParameterizedTest
    @ValueSource(floats = {Float.NaN, 0f, -0f, -2f, Float.NEGATIVE_INFINITY})
    void insert_invalidReading_isIgnored_evenWithAClearRange(float range) {
        LogOddsGrid g = LogOddsGrid.of(GridGeometry.of(10, 10, 1.0), SensorModel.OCTOMAP);
        LaserScan scan = new LaserScan(new Pose2D(0.5, 0.5, Math.PI / 2), 0, 1, new float[] {range}, 50);
        for (RayTracer.Traversal t : RayTracer.Traversal.values()) {
            assertEquals(0, g.insert(scan, 3.0, t), t + " " + range);
        }
        for (int r = 0; r < 10; r++) {
            assertTrue(Float.isNaN(g.logOdds(r, 0)));
        }
        LaserScan inf = new LaserScan(new Pose2D(0.5, 0.5, Math.PI / 2), 0, 1, new float[] {Float.POSITIVE_INFINITY},
                50);
        assertEquals(4, g.insert(inf, 3.0, RayTracer.Traversal.EXACT));
        assertEquals(0.4, g.probability(3, 0), 1e-6);
    }

    @Test
    void insert_beamsEndWhereYawPlusAnglePoints_forLargeYawsAndChangingScanShapes() {
        // end points at least 0.05 cells from every cell border, so the few ulps by which the insertion's rotated
        // directions may differ from cos/sin of the summed angle cannot move them; the shapes alternate, so the
        // cached directions must follow the scan shape (one grid, each scan in a block of 100 columns of its own)
        java.util.Random random = new java.util.Random(20261213L);
        LogOddsGrid g = LogOddsGrid.of(GridGeometry.of(101, 2401, 1.0), SensorModel.OCTOMAP);
        double[] yaws = {0, 1.0, -2.5, Math.PI, 1e4 + 0.3, -3e5};
        for (int k = 0; k < 24; k++) {
            double yaw = yaws[k % yaws.length];
            // four shapes: the third differs from the first only in angleMin, the fourth only in the increment
            double angleMin = new double[] {-Math.PI / 2, -2.0, -Math.PI / 4, -Math.PI / 2}[k % 4];
            double increment = new double[] {Math.PI / 180, 0.05, Math.PI / 180, Math.PI / 360}[k % 4];
            int beams = k % 4 == 1 ? 61 : 180;
            double x = 50.5 + 100 * k;
            double y = 50.5;
            float[] ranges = new float[beams];
            java.util.Set<Long> expected = new java.util.HashSet<>();
            for (int i = 0; i < beams; i++) {
                double a = yaw + angleMin + i * increment;
                float r;
                double ex;
                double ey;
                do {
                    r = (float) (5 + 40 * random.nextDouble());
                    ex = x + r * Math.cos(a);
                    ey = y + r * Math.sin(a);
                } while (Math.abs(ex - Math.rint(ex)) < 0.05 || Math.abs(ey - Math.rint(ey)) < 0.05);
                ranges[i] = r;
                expected.add(((long) Math.floor(ey) << 32) | (long) Math.floor(ex));
            }
            g.insert(new LaserScan(new Pose2D(x, y, yaw), angleMin, increment, ranges, 60), 0,
                    RayTracer.Traversal.EXACT);
            java.util.Set<Long> hitCells = new java.util.HashSet<>();
            for (int row = 0; row < 101; row++) {
                for (int col = 100 * k; col < 100 * k + 101; col++) {
                    if (g.logOdds(row, col) > 0) {
                        hitCells.add(((long) row << 32) | col);
                    }
                }
            }
            java.util.Set<Long> wrong = new java.util.HashSet<>(hitCells);
            wrong.removeAll(expected);
            assertEquals(expected.size(), hitCells.size(), "hit cells of scan " + k + ", yaw " + yaw);
            assertTrue(wrong.isEmpty(), "scan " + k + ", yaw " + yaw + ": " + wrong.size() + " unexpected hit cells");
        }
    }

    @Test
    void growingGrid_growsToHoldEveryScan_andKeepsWhatItHad() {
        LogOddsGrid g = LogOddsGrid.growing(0.1, SensorModel.OCTOMAP);
        g.insert(new LaserScan(new Pose2D(0, 0, 0), 0, 1, new float[] {2.05f}, 30), 0, RayTracer.Traversal.EXACT);
        GridGeometry first = g.geometry();
        int hitRow = first.worldToCell(new io.envrep.core.grid.WorldPoint(2.05, 0.01)).orElseThrow().row();
        int hitCol = first.worldToCell(new io.envrep.core.grid.WorldPoint(2.05, 0.01)).orElseThrow().col();
        assertEquals(0.7, g.probability(hitRow, hitCol), 1e-6);
        g.insert(new LaserScan(new Pose2D(0, 0, Math.PI), 0, 1, new float[] {20.05f}, 30), 0, RayTracer.Traversal.EXACT);
        GridGeometry second = g.geometry();
        assertTrue(second.cols() > first.cols());
        var again = second.worldToCell(new io.envrep.core.grid.WorldPoint(2.05, 0.01)).orElseThrow();
        assertEquals(0.7, g.probability(again.row(), again.col()), 1e-6, "the first hit moved with the origin");
        var far = second.worldToCell(new io.envrep.core.grid.WorldPoint(-20.05, 0.01)).orElseThrow();
        assertEquals(0.7, g.probability(far.row(), far.col()), 1e-6);
    }

    @Test
    void trimmed_keepsEveryObservedCellAtItsWorldPosition_andCutsTheRest() {
        java.util.Random random = new java.util.Random(20261217L);
        LogOddsGrid growing = LogOddsGrid.growing(0.05, SensorModel.OCTOMAP);
        LogOddsGrid rotated = LogOddsGrid.of(new GridGeometry(300, 260, 0.05, new Pose2D(-6.0, -7.5, 0.7)),
                SensorModel.OCTOMAP);
        for (int k = 0; k < 12; k++) {
            float[] ranges = new float[90];
            for (int i = 0; i < ranges.length; i++) {
                ranges[i] = (float) (0.5 + 4 * random.nextDouble());
            }
            LaserScan scan = new LaserScan(new Pose2D(random.nextDouble() * 2, random.nextDouble(), random.nextDouble()),
                    -Math.PI / 2, Math.PI / 90, ranges, 30);
            growing.insert(scan, 0, RayTracer.Traversal.EXACT);
            rotated.insert(scan, 0, RayTracer.Traversal.BRESENHAM);
        }
        for (LogOddsGrid g : List.of(growing, rotated)) {
            // (150: beyond the growing grid's own unobserved margin and beyond the preset grid's edges)
            for (int margin : new int[] {0, 3, 150}) {
                LogOddsGrid t = g.trimmed(margin);
                GridGeometry a = g.geometry();
                GridGeometry b = t.geometry();
                int observed = 0;
                int r0 = Integer.MAX_VALUE;
                int c0 = Integer.MAX_VALUE;
                int r1 = -1;
                int c1 = -1;
                for (int r = 0; r < a.rows(); r++) {
                    for (int c = 0; c < a.cols(); c++) {
                        float l = g.logOdds(r, c);
                        if (Float.isNaN(l)) {
                            continue;
                        }
                        observed++;
                        r0 = Math.min(r0, r);
                        c0 = Math.min(c0, c);
                        r1 = Math.max(r1, r);
                        c1 = Math.max(c1, c);
                        io.envrep.core.grid.WorldPoint w = a.cellCenter(r, c);
                        var cell = b.worldToCell(w).orElseThrow(() -> new AssertionError("observed cell cut off"));
                        assertEquals(l, t.logOdds(cell.row(), cell.col()), "at " + w);
                    }
                }
                assertTrue(observed > 1000, "scans observed cells");
                // the box of the observed cells plus the margin on every side (beyond the grid's edges too: those
                // cells are unknown), at the same world position
                int top = r0 - margin;
                int left = c0 - margin;
                assertEquals(r1 - r0 + 1 + 2 * margin, b.rows());
                assertEquals(c1 - c0 + 1 + 2 * margin, b.cols());
                double res = a.resolution();
                for (int[] rc : new int[][] {{0, 0}, {b.rows() - 1, b.cols() - 1}, {b.rows() / 2, 0},
                    {margin, margin}}) {
                    io.envrep.core.grid.WorldPoint here = b.cellCenter(rc[0], rc[1]);
                    io.envrep.core.grid.WorldPoint there = a.gridToWorld((rc[1] + left + 0.5) * res,
                            (rc[0] + top + 0.5) * res);
                    assertEquals(there.x(), here.x(), 1e-9);
                    assertEquals(there.y(), here.y(), 1e-9);
                    boolean inside = a.contains(rc[0] + top, rc[1] + left);
                    assertEquals(inside ? Float.floatToIntBits(g.logOdds(rc[0] + top, rc[1] + left))
                            : Float.floatToIntBits(Float.NaN), Float.floatToIntBits(t.logOdds(rc[0], rc[1])));
                }
            }
        }
        assertTrue(growing.trimmed(0).geometry().cellCount() < growing.geometry().cellCount() / 2,
                "the growing grid's unobserved margin is cut");
        LogOddsGrid empty = LogOddsGrid.of(GridGeometry.of(5, 7, 0.1), SensorModel.OCTOMAP).trimmed(2);
        assertEquals(25, empty.geometry().cellCount(), "cell (0, 0) and the margin round it");
        assertThrows(IllegalArgumentException.class, () -> growing.trimmed(-1));
        IllegalArgumentException huge = assertThrows(IllegalArgumentException.class,
                () -> growing.trimmed(2_000_000_000));
        assertTrue(huge.getMessage().startsWith("a margin of 2000000000 cells makes "), huge.getMessage());
    }

    /** A growing grid that would need more heap than is left says so, instead of running out of memory. */
    @Test
    void growing_beyondTheHeap_isRefused() {
        LogOddsGrid g = LogOddsGrid.growing(0.05, SensorModel.OCTOMAP);
        long cells = (long) Math.pow(Runtime.getRuntime().maxMemory() / 4.0, 0.5) + 2000;
        float range = (float) (cells * 0.05);
        // two beams at right angles, ending range m along x and y: a square of about cells^2 cells, > the heap
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> g.insert(new LaserScan(Pose2D.ORIGIN,
                0, Math.PI / 2, new float[] {range, range}, 2 * range), 0, RayTracer.Traversal.EXACT));
        assertTrue(e.getMessage().contains("of heap left") || e.getMessage().contains("more than 2"), e.getMessage());
    }

    @Test
    void badInput_isRefused() {
        assertThrows(IllegalArgumentException.class, () -> new SensorModel(0.4, 0.4, 0.1, 0.9));
        assertThrows(IllegalArgumentException.class, () -> new LaserScan(Pose2D.ORIGIN, 0, 0, new float[1], 10));
        assertThrows(IllegalArgumentException.class, () -> new LaserScan(Pose2D.ORIGIN, 0, 1, new float[1], -1));
        LogOddsGrid g = LogOddsGrid.of(GridGeometry.of(2, 2, 1.0), SensorModel.OCTOMAP);
        assertThrows(IllegalArgumentException.class, () -> g.insert(new LaserScan(Pose2D.ORIGIN, 0, 1, new float[1],
                10), -1, RayTracer.Traversal.EXACT));
        assertThrows(IllegalArgumentException.class, () -> g.toGrid(0.4, 0.6));
        assertThrows(IllegalArgumentException.class, () -> LogOddsGrid.growing(0, SensorModel.OCTOMAP));
        assertThrows(IllegalArgumentException.class, () -> g.update(0, 0, Float.NaN));
        assertThrows(IllegalArgumentException.class, () -> g.update(0, 0, Float.NEGATIVE_INFINITY));
        assertTrue(Float.isNaN(g.logOdds(0, 0)), "a refused update leaves the cell unobserved");
    }

    @Test
    void update_byZero_observesTheCellAtThePrior_andNeverObservedCellsReadAsNaN() {
        LogOddsGrid g = LogOddsGrid.of(GridGeometry.of(1, 3, 1.0), SensorModel.OCTOMAP);
        g.update(0, 0, -0.0f);
        g.update(0, 1, 0.0f);
        for (int c = 0; c < 2; c++) {
            assertEquals(0, Float.floatToRawIntBits(g.logOdds(0, c)), "observed at +0.0, col " + c);
            assertEquals(0.5, g.probability(0, c));
            assertEquals(CellState.OCCUPIED, g.toGrid().state(0, c), "OctoMap's rule: l >= 0 is occupied");
            assertEquals(50, g.toRosValues().value(0, c));
        }
        assertTrue(Float.isNaN(g.logOdds(0, 2)));
        assertEquals(0.5, g.probability(0, 2));
        assertEquals(CellState.UNKNOWN, g.toGrid().state(0, 2));
        // thresholds that put p = 0.5 in a class, so that an unknown cell read as l = 0 would show
        assertEquals(CellState.UNKNOWN, g.toGrid(0.5, 0.1).state(0, 2));
        assertEquals(CellState.OCCUPIED, g.toGrid(0.5, 0.1).state(0, 0));
        assertEquals(-1, g.toRosValues().value(0, 2));
        assertEquals(GridGeometry.of(1, 2, 1.0), g.trimmed(0).geometry(), "the unobserved cell is cut");
    }
}
