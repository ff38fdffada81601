package io.envrep.core.occupancy;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.Pose2D;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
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
                : RayCells.exact(x0, y0, x1, y1, rows, cols, out, new double[][] {new double[1]});
        List<Integer> cells = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            cells.add(out[i]);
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
                assertEquals(viaVisitor(x0, y0, x1, y1, t, rows, cols), viaKernel(x0, y0, x1, y1, t, rows, cols),
                        t + " (" + x0 + ", " + y0 + ") -> (" + x1 + ", " + y1 + ") in " + rows + " x " + cols);
            }
            int[] out = new int[RayCells.capacity((int) Math.floor(x0), (int) Math.floor(y0), (int) Math.floor(x1),
                    (int) Math.floor(y1), rows, cols)];
            int n = RayCells.exactSequential(x0, y0, x1, y1, rows, cols, out);
            List<Integer> sequential = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                sequential.add(out[i]);
            }
            assertEquals(viaVisitor(x0, y0, x1, y1, RayTracer.Traversal.EXACT, rows, cols), sequential);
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
}
