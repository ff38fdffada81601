package io.envrep.core.occupancy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.Pose2D;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * The index-buffer kernels and the scan insertion built on them against the straightforward paths they replace:
 * {@link RayTracer#traverse} with a visitor (itself tested against an exact rational brute force) and the insertion
 * as it was ({@link LegacyLogOddsGrid}), on seeded random inputs, bit for bit.
 */
class ScanKernelEquivalenceTest {

    private static List<Integer> viaVisitor(double x0, double y0, double x1, double y1, RayTracer.Traversal t,
            int rows, int cols) {
        List<Integer> cells = new ArrayList<>();
        RayTracer.traverse(x0, y0, x1, y1, t, (row, col) -> {
            if (row >= 0 && col >= 0 && row < rows && col < cols) {
                cells.add(row * cols + col);
            }
            return true;
        });
        return cells;
    }

    private static List<Integer> viaKernel(double x0, double y0, double x1, double y1, RayTracer.Traversal t,
            int rows, int cols) {
        int c0 = (int) Math.floor(x0);
        int r0 = (int) Math.floor(y0);
        int c1 = (int) Math.floor(x1);
        int r1 = (int) Math.floor(y1);
        int[] out = new int[RayCells.capacity(c0, r0, c1, r1, rows, cols)];
        int n = t == RayTracer.Traversal.BRESENHAM ? RayCells.bresenham(c0, r0, c1, r1, rows, cols, out)
                : RayCells.exactSequential(x0, y0, x1, y1, rows, cols, out);
        List<Integer> cells = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            cells.add(out[i]);
        }
        return cells;
    }

    /** The cells of the run kernels, expanded in order; null if the ray is not one they take. */
    private static List<Integer> viaRuns(double x0, double y0, double x1, double y1, RayTracer.Traversal t,
            int rows, int cols) {
        int c0 = (int) Math.floor(x0);
        int r0 = (int) Math.floor(y0);
        int c1 = (int) Math.floor(x1);
        int r1 = (int) Math.floor(y1);
        if (Math.min(c0, c1) < 0 || Math.max(c0, c1) >= cols || Math.min(r0, r1) < 0 || Math.max(r0, r1) >= rows) {
            return null;
        }
        int remX = Math.abs(c1 - c0);
        int remY = Math.abs(r1 - r0);
        boolean xMajor = remX >= remY;
        int[] breaks = new int[RayCells.capacity(c0, r0, c1, r1, rows, cols)];
        int q;
        int gap;
        if (t == RayTracer.Traversal.BRESENHAM) {
            q = Math.min(remX, remY);
            RayCells.bresenhamBreaks(Math.max(remX, remY), q, breaks);
            gap = 1;
        } else {
            q = RayCells.exactBreaks(x0, y0, x1, y1, breaks);
            gap = 0;
            if (q < 0) {
                return null;
            }
        }
        int sx = c1 >= c0 ? 1 : -1;
        int sy = r1 >= r0 ? 1 : -1;
        List<Integer> cells = new ArrayList<>();
        for (int j = 0; j <= q; j++) {
            for (int k = breaks[j]; k <= breaks[j + 1] - gap; k++) {
                cells.add(xMajor ? (r0 + sy * j) * cols + c0 + sx * k : (r0 + sy * k) * cols + c0 + sx * j);
            }
        }
        return cells;
    }

    private static double coordinate(Random random, int kind, int extent) {
        switch (kind) {
            case 0:
                // dyadic, a third on cell edges: edges, corners and exact ties
                return random.nextInt(3) == 0 ? random.nextInt(extent + 8) - 4
                        : (random.nextInt(8 * (extent + 8)) - 32) / 8.0;
            case 1:
                return random.nextDouble() * (extent + 8) - 4;
            default:
                // far outside as well: clipping of long rays
                return random.nextDouble() * 6 * extent - 3 * extent;
        }
    }

    @Test
    void kernels_visitTheVisitorsCellsInOrder_onSeededSegments() {
        Random random = new Random(3L);
        int runRays = 0;
        for (int k = 0; k < 60_000; k++) {
            // small grids for clipping, large ones for long rays across binades of the crossing distances
            int rows = k % 4 == 0 ? 600 + random.nextInt(1500) : 1 + random.nextInt(24);
            int cols = k % 4 == 0 ? 600 + random.nextInt(1500) : 1 + random.nextInt(24);
            int kind = k % 3;
            double x0 = coordinate(random, kind, cols);
            double y0 = coordinate(random, kind, rows);
            double x1 = coordinate(random, kind, cols);
            double y1 = coordinate(random, kind, rows);
            switch (k % 11) {
                case 0:
                    x1 = x0; // vertical
                    break;
                case 1:
                    y1 = y0; // horizontal
                    break;
                case 2:
                    y1 = y0 + (x1 - x0); // 45 degrees
                    break;
                case 3:
                    y1 = y0 - (x1 - x0);
                    break;
                default:
                    break;
            }
            for (RayTracer.Traversal t : RayTracer.Traversal.values()) {
                List<Integer> expected = viaVisitor(x0, y0, x1, y1, t, rows, cols);
                String what = t + " (" + x0 + ", " + y0 + ") -> (" + x1 + ", " + y1 + ") in " + rows + " x " + cols;
                assertEquals(expected, viaKernel(x0, y0, x1, y1, t, rows, cols), what);
                List<Integer> runs = viaRuns(x0, y0, x1, y1, t, rows, cols);
                if (runs != null) {
                    assertEquals(expected, runs, "runs, " + what);
                    runRays++;
                }
            }
        }
        // the run kernels took a fair share of the rays (the rest: clipped, or refused near a corner)
        assertTrue(runRays > 20_000, "rays through the run kernels: " + runRays);
    }

    @Test
    void exactBreaks_onLongShallowAndNearEdgeRays_giveTheRecurrencesCells() {
        // the fixed-point crossings' tolerance grows with the ray: long rays (to 14 000 cells), rays within 1e-6
        // radians of an axis (a large step per minor line), starts 1e-12 from a cell edge, dyadic ends
        Random random = new Random(11L);
        int size = 30_000;
        int[] cells = new int[2 * size];
        int[] breaks = new int[2 * size];
        int taken = 0;
        for (int k = 0; k < 4_000; k++) {
            int kind = k % 4;
            double x0 = size / 2.0 + random.nextDouble() * 20 - 10;
            double y0 = size / 2.0 + random.nextDouble() * 20 - 10;
            double angle = random.nextDouble() * 2 * Math.PI;
            double length = random.nextDouble() * 14_000;
            if (kind == 1) {
                angle = Math.round(angle / (Math.PI / 2)) * (Math.PI / 2) + (random.nextDouble() - 0.5) * 2e-6;
            } else if (kind == 2) {
                x0 = Math.floor(x0) + (random.nextBoolean() ? 1e-12 : 1 - 1e-12);
            }
            double x1 = x0 + length * Math.cos(angle);
            double y1 = y0 + length * Math.sin(angle);
            if (kind == 3) {
                x0 = Math.floor(x0) + random.nextInt(8) / 8.0;
                y0 = Math.floor(y0) + random.nextInt(8) / 8.0;
                x1 = Math.floor(x1) + random.nextInt(8) / 8.0;
                y1 = Math.floor(y1) + random.nextInt(8) / 8.0;
            }
            Boolean same = exactRunsEqualTheRecurrence(x0, y0, x1, y1, size, breaks, cells);
            if (same != null) {
                taken++;
                assertTrue(same, "cells of (" + x0 + ", " + y0 + ") -> (" + x1 + ", " + y1 + ")");
            }
        }
        // refused: the rays whose crossings fall within the tolerance of a cell edge (the dyadic ones, mostly)
        assertTrue(taken > 3_000, "rays taken: " + taken);
    }

    /**
     * Whether the runs of {@link RayCells#exactBreaks}, expanded in order, are the cells of
     * {@link RayCells#exactSequential} in a square grid of {@code size} cells; null if the run kernel refuses the
     * ray. The buffers must hold the ray's cells.
     */
    static Boolean exactRunsEqualTheRecurrence(double x0, double y0, double x1, double y1, int size, int[] breaks,
            int[] cells) {
        int q = RayCells.exactBreaks(x0, y0, x1, y1, breaks);
        if (q < 0) {
            return null;
        }
        int n = RayCells.exactSequential(x0, y0, x1, y1, size, size, cells);
        int c0 = (int) Math.floor(x0);
        int r0 = (int) Math.floor(y0);
        int c1 = (int) Math.floor(x1);
        int r1 = (int) Math.floor(y1);
        boolean xMajor = Math.abs(c1 - c0) >= Math.abs(r1 - r0);
        int sx = c1 >= c0 ? 1 : -1;
        int sy = r1 >= r0 ? 1 : -1;
        int i = 0;
        for (int j = 0; j <= q; j++) {
            for (int a = breaks[j]; a <= breaks[j + 1]; a++, i++) {
                int cell = xMajor ? (r0 + sy * j) * size + c0 + sx * a : (r0 + sy * a) * size + c0 + sx * j;
                if (i >= n || cells[i] != cell) {
                    return false;
                }
            }
        }
        return i == n;
    }

    @Test
    void bresenhamBreaks_equalTheClosedForm_inFixedPointAndBeyondIt() {
        // run j >= 1 starts at floor((2 j - 1) m / (2 q)) + 1: every (m, q) up to 200, then long lines on both sides
        // of the fixed-point limit (q^2 < 2^31) and up to m = 2^30
        Random random = new Random(17L);
        int[] breaks = new int[200_000];
        List<int[]> pairs = new ArrayList<>();
        for (int m = 1; m <= 200; m++) {
            for (int q = 1; q <= m; q++) {
                pairs.add(new int[] {m, q});
            }
        }
        int limit = (int) Math.sqrt(Integer.MAX_VALUE); // 46 340
        for (int k = 0; k < 300; k++) {
            int m = k % 2 == 0 ? (1 << 30) - random.nextInt(1000) : limit + random.nextInt(1 << 24);
            int q = k % 3 == 0 ? limit - 2 + random.nextInt(5) : 1 + random.nextInt(Math.min(m, 2 * limit));
            pairs.add(new int[] {m, q});
        }
        for (int[] p : pairs) {
            int m = p[0];
            int q = p[1];
            RayCells.bresenhamBreaks(m, q, breaks);
            assertEquals(0, breaks[0]);
            assertEquals(m + 1, breaks[q + 1]);
            for (int j = 1; j <= q; j++) {
                long start = (2L * j - 1) * m / (2L * q) + 1;
                if (breaks[j] != start) {
                    assertEquals(start, breaks[j], "run " + j + " of m = " + m + ", q = " + q);
                }
            }
        }
    }

    @Test
    void exactBreaks_refusesRaysOutsideItsFixedPointRange_andTheRecurrenceTakesThem() {
        // more major cells than the fixed point holds
        int m = RayCells.MAX_FIXED_CELLS + 3;
        assertEquals(-1, RayCells.exactBreaks(0.5, 0.5, m + 0.5, 2.5, new int[8]));
        assertEquals(3, RayCells.exactBreaks(0.5, 0.5, RayCells.MAX_FIXED_CELLS + 0.5, 3.5, new int[8]));
        // one minor step over a subnormal extent: W / w overflows, so the ray goes cell by cell
        double[][] rays = {{0.5, -Double.MIN_VALUE, 10.5, 0.0}, {-0x1p-1073, 2.0, 0x1p-1073, 7.5},
            {0.5, 0x1p-1070, 9.5, -0x1p-1070}};
        for (double[] r : rays) {
            String what = Arrays.toString(r);
            assertEquals(-1, RayCells.exactBreaks(r[0], r[1], r[2], r[3], new int[64]), what);
            assertEquals(viaVisitor(r[0], r[1], r[2], r[3], RayTracer.Traversal.EXACT, 16, 16),
                    viaKernel(r[0], r[1], r[2], r[3], RayTracer.Traversal.EXACT, 16, 16), what);
        }
    }

    private static LaserScan randomScan(Random random, double x, double y, int beams, double rangeMax) {
        float[] ranges = new float[beams];
        for (int i = 0; i < beams; i++) {
            int kind = random.nextInt(20);
            ranges[i] = kind == 0 ? Float.NaN : kind == 1 ? Float.POSITIVE_INFINITY : kind == 2 ? 0f
                    : kind == 3 ? (float) rangeMax : kind == 4 ? -1f
                    : (float) (random.nextDouble() * rangeMax * 1.1);
        }
        double increment = random.nextBoolean() ? Math.PI / 180 : (random.nextDouble() - 0.5) * 0.1;
        if (increment == 0) {
            increment = 0.01;
        }
        return new LaserScan(new Pose2D(x, y, random.nextDouble() * 2 * Math.PI - Math.PI),
                random.nextDouble() * -Math.PI, increment, ranges, rangeMax);
    }

    private static void assertSameGrid(LegacyLogOddsGrid expected, LogOddsGrid actual, String what) {
        assertEquals(expected.geometry(), actual.geometry(), what);
        GridGeometry g = actual.geometry();
        for (int r = 0; r < g.rows(); r++) {
            for (int c = 0; c < g.cols(); c++) {
                float e = expected.logOdds(r, c);
                float a = actual.logOdds(r, c);
                if (Float.floatToIntBits(e) != Float.floatToIntBits(a)) {
                    assertEquals(e, a, what + ": cell (" + r + ", " + c + ")");
                }
            }
        }
    }

    @Test
    void insert_equalsTheLegacyInsertion_onPresetGrids() {
        Random random = new Random(33L);
        for (int trial = 0; trial < 120; trial++) {
            int rows = 5 + random.nextInt(60);
            int cols = 5 + random.nextInt(60);
            double res = new double[] {0.05, 0.1, 0.25, 1.0}[random.nextInt(4)];
            double yaw = random.nextInt(3) == 0 ? random.nextDouble() - 0.5 : 0.0;
            GridGeometry g = new GridGeometry(rows, cols, res, new Pose2D(random.nextDouble() * 4 - 2,
                    random.nextDouble() * 4 - 2, yaw));
            SensorModel model = random.nextBoolean() ? SensorModel.OCTOMAP : new SensorModel(0.9, 0.2, 0.3, 0.8);
            LegacyLogOddsGrid expected = LegacyLogOddsGrid.of(g, model);
            LogOddsGrid actual = LogOddsGrid.of(g, model);
            RayTracer.Traversal t = RayTracer.Traversal.values()[trial % 2];
            // enough scans for the per-scan stamps to wrap around
            int scans = trial % 10 == 0 ? 300 : 12;
            for (int s = 0; s < scans; s++) {
                // sensors inside and outside the grid, rays leaving and entering it
                double x = g.origin().x() + (random.nextDouble() * 1.6 - 0.3) * cols * res;
                double y = g.origin().y() + (random.nextDouble() * 1.6 - 0.3) * rows * res;
                LaserScan scan = randomScan(random, x, y, 1 + random.nextInt(90), (rows + cols) * res * 0.7);
                double clear = random.nextInt(3) == 0 ? 0 : random.nextDouble() * 3;
                assertEquals(expected.insert(scan, clear, t), actual.insert(scan, clear, t), "updates, trial "
                        + trial + " scan " + s);
            }
            assertSameGrid(expected, actual, "trial " + trial + " " + t);
        }
    }

    @Test
    void insert_equalsTheLegacyInsertion_onGrowingGrids() {
        Random random = new Random(333L);
        for (int trial = 0; trial < 16; trial++) {
            double res = new double[] {0.05, 0.1, 0.3}[trial % 3];
            RayTracer.Traversal t = RayTracer.Traversal.values()[trial % 2];
            LegacyLogOddsGrid expected = LegacyLogOddsGrid.growing(res, SensorModel.OCTOMAP);
            LogOddsGrid actual = LogOddsGrid.growing(res, SensorModel.OCTOMAP);
            double x = random.nextDouble() * 10 - 5;
            double y = random.nextDouble() * 10 - 5;
            int scans = trial == 0 ? 260 : 40;
            for (int s = 0; s < scans; s++) {
                x += random.nextGaussian();
                y += random.nextGaussian();
                LaserScan scan = randomScan(random, x, y, 1 + random.nextInt(180), 8);
                double clear = random.nextBoolean() ? 0 : random.nextDouble() * 4;
                assertEquals(expected.insert(scan, clear, t), actual.insert(scan, clear, t), "updates, trial "
                        + trial + " scan " + s);
            }
            assertSameGrid(expected, actual, "trial " + trial + " " + t);
        }
    }

    @Test
    void insert_onCellCornersAndEdges_equalsTheLegacyInsertion() {
        // sensor on a cell corner, beams along the axes and diagonals: the exact traversal's ties
        for (RayTracer.Traversal t : RayTracer.Traversal.values()) {
            LegacyLogOddsGrid expected = LegacyLogOddsGrid.of(GridGeometry.of(16, 16, 0.5), SensorModel.OCTOMAP);
            LogOddsGrid actual = LogOddsGrid.of(GridGeometry.of(16, 16, 0.5), SensorModel.OCTOMAP);
            float[] ranges = new float[8];
            Arrays.fill(ranges, 3f);
            ranges[5] = 100f;
            LaserScan scan = new LaserScan(new Pose2D(4.0, 4.0, 0), 0, Math.PI / 4, ranges, 50);
            assertEquals(expected.insert(scan, 2.5, t), actual.insert(scan, 2.5, t));
            assertSameGrid(expected, actual, t.toString());
        }
    }

    /** A scan like a real one: beams in order, long ranges, some without a return. */
    private static LaserScan fanScan(Random random, double x, double y, int beams, double increment, double rangeMax) {
        float[] ranges = new float[beams];
        for (int i = 0; i < beams; i++) {
            int kind = random.nextInt(25);
            ranges[i] = kind == 0 ? Float.NaN : kind == 1 ? (float) rangeMax : kind == 2 ? 0f
                    : (float) (rangeMax * (0.2 + 0.8 * random.nextDouble()));
        }
        return new LaserScan(new Pose2D(x, y, random.nextDouble() * 2 * Math.PI - Math.PI),
                -beams * increment / 2, increment, ranges, rangeMax);
    }

    @Test
    void insert_equalsTheLegacyInsertion_withBeamsFarBeyondTheGrid() {
        // beams and clearing to 2 * 10^4 m at 0.05 m (up to 4 * 10^5 cells) across small preset grids, sensors
        // inside and near them: long rays clipped by the grid
        Random random = new Random(333_333L);
        for (int trial = 0; trial < 8; trial++) {
            RayTracer.Traversal t = RayTracer.Traversal.values()[trial % 2];
            GridGeometry g = new GridGeometry(40 + random.nextInt(40), 40 + random.nextInt(40), 0.05,
                    new Pose2D(-1, -1, trial % 4 < 2 ? 0.0 : 0.3));
            LegacyLogOddsGrid expected = LegacyLogOddsGrid.of(g, SensorModel.OCTOMAP);
            LogOddsGrid actual = LogOddsGrid.of(g, SensorModel.OCTOMAP);
            for (int s = 0; s < 4; s++) {
                float[] ranges = new float[60];
                for (int i = 0; i < ranges.length; i++) {
                    ranges[i] = (float) (i % 3 == 0 ? 1e4 * (1 + random.nextDouble()) : random.nextDouble() * 5);
                }
                LaserScan scan = new LaserScan(new Pose2D(random.nextDouble() * 3 - 1.2, random.nextDouble() * 3 - 1.2,
                        random.nextDouble() * 6), -Math.PI / 2, Math.PI / 59, ranges, s < 2 ? 1e6 : 4);
                double clear = s % 2 == 0 ? 0 : 1e4;
                assertEquals(expected.insert(scan, clear, t), actual.insert(scan, clear, t), "updates, trial "
                        + trial + " scan " + s);
            }
            assertSameGrid(expected, actual, "trial " + trial + " " + t);
        }
    }

    @Test
    void insert_refusesSensorsAndBeamEndsBeyondTheTraversalsRange_andUpdatesNothing() {
        GridGeometry g = new GridGeometry(30, 30, 0.05, new Pose2D(-1, -1, 0));
        for (RayTracer.Traversal t : RayTracer.Traversal.values()) {
            LogOddsGrid grid = LogOddsGrid.of(g, SensorModel.OCTOMAP);
            // 2^28 cells at 0.05 m are about 1.34 * 10^7 m
            LaserScan far = new LaserScan(new Pose2D(0, 0, 0), 0, 0.01, new float[] {1, 2e7f, 1}, 1e9);
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> grid.insert(far, 0, t));
            assertTrue(e.getMessage().startsWith("beam 1 of range 2.0E7 ends at ("), e.getMessage());
            assertTrue(e.getMessage().endsWith("cells, beyond the +-2^28 cells the traversals take"), e.getMessage());
            // a no-return beam cleared to 2 * 10^7 m
            LaserScan clearing = new LaserScan(new Pose2D(0, 0, 0), 0, 0.01, new float[] {1, Float.POSITIVE_INFINITY},
                    1e9);
            grid.insert(clearing, 0, t);
            e = assertThrows(IllegalArgumentException.class, () -> grid.insert(clearing, 2e7, t));
            assertTrue(e.getMessage().startsWith("beam 1 of range Infinity ends at ("), e.getMessage());
            LaserScan remote = new LaserScan(new Pose2D(2e7, 0, 0), 0, 0.01, new float[] {1}, 5);
            e = assertThrows(IllegalArgumentException.class, () -> grid.insert(remote, 0, t));
            assertTrue(e.getMessage().startsWith("the sensor at ("), e.getMessage());
            // only the first insertion of `clearing`, without clearing, updated cells: its beam of 1 m
            LogOddsGrid once = LogOddsGrid.of(g, SensorModel.OCTOMAP);
            once.insert(clearing, 0, t);
            for (int r = 0; r < g.rows(); r++) {
                for (int c = 0; c < g.cols(); c++) {
                    assertEquals(Float.floatToIntBits(once.logOdds(r, c)), Float.floatToIntBits(grid.logOdds(r, c)),
                            "cell (" + r + ", " + c + ")");
                }
            }
        }
    }

    @Test
    void insert_equalsTheLegacyInsertion_withCellsBeyondTheNearWindow() {
        // long beams at 0.05 m (up to 700 cells) at the spacings of real scanners, and spacings where beams go round
        // more than a turn or point the same way (no window bound): growing and rotated preset grids
        Random random = new Random(3333L);
        double[] increments = {Math.PI / 180, Math.PI / 360, Math.PI / 720, 0.0123, -Math.PI / 180, 2 * Math.PI / 200,
            1e-9};
        for (int trial = 0; trial < 28; trial++) {
            RayTracer.Traversal t = RayTracer.Traversal.values()[trial % 2];
            double increment = increments[trial / 2 % increments.length];
            int beams = increment == 2 * Math.PI / 200 ? 230 : 60 + random.nextInt(400);
            boolean preset = trial % 4 >= 2;
            GridGeometry g = new GridGeometry(300 + random.nextInt(300), 300 + random.nextInt(300), 0.05,
                    new Pose2D(-10, -12, random.nextDouble() - 0.5));
            LegacyLogOddsGrid expected = preset ? LegacyLogOddsGrid.of(g, SensorModel.OCTOMAP)
                    : LegacyLogOddsGrid.growing(0.05, SensorModel.OCTOMAP);
            LogOddsGrid actual = preset ? LogOddsGrid.of(g, SensorModel.OCTOMAP)
                    : LogOddsGrid.growing(0.05, SensorModel.OCTOMAP);
            double x = random.nextDouble() * 4;
            double y = random.nextDouble() * 4;
            for (int s = 0; s < 6; s++) {
                x += random.nextGaussian() * 0.5;
                y += random.nextGaussian() * 0.5;
                LaserScan scan = fanScan(random, x, y, beams, increment, 35);
                double clear = random.nextBoolean() ? 0 : random.nextDouble() * 20;
                assertEquals(expected.insert(scan, clear, t), actual.insert(scan, clear, t), "updates, trial "
                        + trial + " scan " + s);
            }
            assertSameGrid(expected, actual, "trial " + trial + " " + t + " increment " + increment);
        }
    }

    @Test
    void beamsThatShareACell_shareItInsideTheNearWindow() {
        // the bound the insertion relies on, checked by brute force with the visitor traversal
        Random random = new Random(33333L);
        for (int trial = 0; trial < 40; trial++) {
            RayTracer.Traversal t = RayTracer.Traversal.values()[trial % 2];
            double increment = new double[] {Math.PI / 180, Math.PI / 90, Math.PI / 360, 0.3}[trial / 2 % 4];
            int beams = Math.min(360, (int) (1.9 * Math.PI / increment));
            double x0 = 5000 + random.nextDouble();
            double y0 = 5000 + random.nextDouble();
            double base = random.nextDouble() * 2 * Math.PI;
            long near = LogOddsGrid.nearRadius(LogOddsGrid.separation(increment, beams, base + beams * increment),
                    t == RayTracer.Traversal.BRESENHAM);
            Map<Long, Integer> firstBeam = new HashMap<>();
            for (int i = 0; i < beams; i++) {
                double a = base + i * increment;
                double range = 50 + random.nextDouble() * 900;
                int beam = i;
                RayTracer.traverse(x0, y0, x0 + range * Math.cos(a), y0 + range * Math.sin(a), t, (row, col) -> {
                    Integer other = firstBeam.putIfAbsent(((long) row << 32) | col, beam);
                    if (other != null && other != beam) {
                        long d = Math.max(Math.abs(row - 5000), Math.abs(col - 5000));
                        assertTrue(d <= near, t + ": beams " + other + " and " + beam + " meet " + d
                                + " cells out, window " + near);
                    }
                    return true;
                });
            }
        }
    }

    @Test
    void insert_beamsEndingInOneCellOfTheWindow_hitItOnce() {
        // beams a degree apart: their window is bounded; short equal ranges end several beams in one cell, longer
        // ones pass through it
        for (RayTracer.Traversal t : RayTracer.Traversal.values()) {
            LegacyLogOddsGrid expected = LegacyLogOddsGrid.growing(0.1, SensorModel.OCTOMAP);
            LogOddsGrid actual = LogOddsGrid.growing(0.1, SensorModel.OCTOMAP);
            float[] ranges = new float[12];
            for (int i = 0; i < ranges.length; i++) {
                ranges[i] = i % 3 == 2 ? 3.7f : 0.26f;
            }
            LaserScan scan = new LaserScan(new Pose2D(0.03, 0.04, 0.2), -0.1, Math.PI / 180, ranges, 30);
            for (int s = 0; s < 3; s++) {
                assertEquals(expected.insert(scan, 0, t), actual.insert(scan, 0, t), t + " scan " + s);
            }
            assertSameGrid(expected, actual, t.toString());
        }
    }
}
