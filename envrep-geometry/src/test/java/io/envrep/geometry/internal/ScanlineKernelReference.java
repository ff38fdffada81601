package io.envrep.geometry.internal;

import java.util.Arrays;

/**
 * The test oracle for {@link ScanlineKernel}: the scanline kernel as it was before the active edge table (every edge
 * tested on every row, crossings sorted with Arrays.sort), kept verbatim. Scanline rasterisation of polygon rings by
 * the seed's crossing rule. For each grid row the crossings
 * {@code x1 + (py - y1) * (x2 - x1) / (y2 - y1 + 1e-15)} of the edges with {@code (y1 > py) != (y2 > py)} are
 * sorted; a centre {@code px} is inside iff an odd number of crossings are {@code >= px}, i.e. iff it lies in
 * {@code (x[0], x[1]], (x[2], x[3]], ...}. O(rows * (edges + log edges) + filled cells) per polygon.
 */
final class ScanlineKernelReference {

    private ScanlineKernelReference() {
    }

    /**
     * Marks the cells whose centres are inside one polygon (all its rings, combined by parity).
     *
     * @param rings  each ring as {@code {x0, y0, x1, y1, ...}} in the frame of the centres, closed or open; not
     *               modified
     * @param rows   number of rows
     * @param cols   number of columns
     * @param xs     x of each column's centre; not modified
     * @param ys     y of each row's centre; not modified
     * @param codes  row-major cell codes; modified: cells inside are set to {@code mark}
     * @param mark   the code to write
     */
    static void fillCenters(double[][] rings, int rows, int cols, double[] xs, double[] ys, byte[] codes,
            byte mark) {
        int edges = 0;
        for (double[] ring : rings) {
            edges += ring.length / 2;
        }
        double[] crossings = new double[edges];
        double minY = Double.POSITIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        for (double[] ring : rings) {
            for (int i = 1; i < ring.length; i += 2) {
                minY = Math.min(minY, ring[i]);
                maxY = Math.max(maxY, ring[i]);
            }
        }
        for (int r = 0; r < rows; r++) {
            double py = ys[r];
            if (py < minY || py > maxY) {
                continue;
            }
            int k = 0;
            for (double[] ring : rings) {
                int n = ring.length / 2;
                for (int i = 0; i < n; i++) {
                    int j = i + 1 == n ? 0 : i + 1;
                    double x1 = ring[2 * i];
                    double y1 = ring[2 * i + 1];
                    double x2 = ring[2 * j];
                    double y2 = ring[2 * j + 1];
                    if ((y1 > py) != (y2 > py)) {
                        crossings[k++] = x1 + (py - y1) * (x2 - x1) / (y2 - y1 + 1e-15);
                    }
                }
            }
            if (k < 2) {
                continue;
            }
            Arrays.sort(crossings, 0, k);
            int offset = r * cols;
            for (int p = 0; p + 1 < k; p += 2) {
                int from = firstAbove(xs, crossings[p]);
                int to = firstAbove(xs, crossings[p + 1]);
                for (int c = from; c < to; c++) {
                    codes[offset + c] = mark;
                }
            }
        }
    }

    /** The first index whose centre is strictly greater than x (centres ascend); xs.length if none. */
    private static int firstAbove(double[] xs, double x) {
        int lo = 0;
        int hi = xs.length;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (xs[mid] > x) {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        return lo;
    }
}
