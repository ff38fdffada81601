package io.envrep.geometry.internal;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;

import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;

/** The active-edge-table kernel against the test oracle {@link ScanlineKernelReference} (every edge on every row). */
class ScanlineKernelTest {

    /**
     * Cell for cell the same marks on random rings of every kind: star-shaped, lattice (vertices and horizontal
     * edges on centre rows, edges through centres), random point sequences (self-intersecting, so the active order
     * breaks), several rings at once (holes, overlaps), rings partly outside the grid, and both centre arithmetics.
     */
    @Property(tries = 1500, seed = "20261213")
    void fillCenters_equalsTestingEveryEdgeOnEveryRow(@ForAll long seed, @ForAll @IntRange(min = 1, max = 4) int ringCount) {
        Random random = new Random(seed);
        int rows = 1 + random.nextInt(60);
        int cols = 1 + random.nextInt(60);
        double res = random.nextBoolean() ? 0.05 : 0.1 + random.nextDouble();
        double origin = random.nextInt(3) - 1 + (random.nextBoolean() ? 0 : random.nextDouble());
        double[] xs = new double[cols];
        double[] ys = new double[rows];
        boolean arange = random.nextBoolean();
        centres(xs, origin, res, arange);
        centres(ys, origin, res, arange);
        double[][] rings = new double[ringCount][];
        for (int k = 0; k < ringCount; k++) {
            rings[k] = ring(random, origin, res, rows, cols);
        }
        byte[] expected = new byte[rows * cols];
        byte[] actual = new byte[rows * cols];
        ScanlineKernelReference.fillCenters(rings, rows, cols, xs, ys, expected, (byte) 1);
        ScanlineKernel.fillCenters(rings, rows, cols, xs, ys, actual, (byte) 1);
        assertArrayEquals(expected, actual);
    }

    private static void centres(double[] c, double origin, double res, boolean arange) {
        double start = origin + 0.5 * res;
        double step = (start + res) - start;
        for (int i = 0; i < c.length; i++) {
            c[i] = arange ? start + i * step : origin + (i + 0.5) * res;
        }
    }

    private static double[] ring(Random random, double origin, double res, int rows, int cols) {
        int kind = random.nextInt(3);
        int n = 3 + random.nextInt(kind == 0 ? 200 : 12);
        boolean closed = random.nextBoolean();
        double[] ring = new double[2 * (closed ? n + 1 : n)];
        double cx = origin + random.nextDouble() * cols * res;
        double cy = origin + random.nextDouble() * rows * res;
        double radius = (0.2 + random.nextDouble()) * Math.max(rows, cols) * res;
        for (int i = 0; i < n; i++) {
            double x;
            double y;
            if (kind == 0) {
                double a = 2 * Math.PI * (i + 0.9 * random.nextDouble()) / n;
                double r = radius * (0.3 + 0.7 * random.nextDouble());
                x = cx + r * Math.cos(a);
                y = cy + r * Math.sin(a);
            } else if (kind == 1) {
                // on the half-cell lattice: vertices on centre rows and cell edges, horizontal edges
                x = origin + random.nextInt(2 * cols + 4) * res / 2 - res;
                y = origin + random.nextInt(2 * rows + 4) * res / 2 - res;
            } else {
                x = cx + (random.nextDouble() - 0.5) * 2 * radius;
                y = cy + (random.nextDouble() - 0.5) * 2 * radius;
            }
            ring[2 * i] = x;
            ring[2 * i + 1] = y;
        }
        if (closed) {
            ring[2 * n] = ring[0];
            ring[2 * n + 1] = ring[1];
        }
        return ring;
    }
}
