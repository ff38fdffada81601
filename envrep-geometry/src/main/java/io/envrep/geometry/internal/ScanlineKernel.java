package io.envrep.geometry.internal;

import java.util.Arrays;

/**
 * Scanline rasterisation of polygon rings by the seed's crossing rule. For each grid row the crossings
 * {@code x1 + (py - y1) * (x2 - x1) / (y2 - y1 + 1e-15)} of the edges with {@code (y1 > py) != (y2 > py)} are
 * sorted; a centre {@code px} is inside iff an odd number of crossings are {@code >= px}, i.e. iff it lies in
 * {@code (x[0], x[1]], (x[2], x[3]], ...}.
 *
 * <p>An active edge table: each edge is active on the rows whose centre y is in {@code [min y, max y)} (exactly
 * the crossing test above, found by binary search), edges are bucketed by their first row, and the active edges
 * are kept in crossing order from row to row. The edges of a valid polygon do not cross, so the survivors of the
 * previous row stay in order and only the edges that start on a row are sorted and merged in; if the order is
 * broken anyway (crossing rings of an invalid polygon) the survivors are sorted again, and a row with a NaN
 * crossing falls back to {@link Arrays#sort}. A crossing's first column is guessed from the even spacing of the
 * centres and corrected by exact comparisons (not a binary search per crossing). The crossings, and so the cells,
 * are bit for bit those of testing every edge on every row. O(edges log edges + rows + active edges summed over rows + filled cells) per polygon.
 *
 * <p>DESIGN NOTE: the first kernel tested every edge of the polygon on every row of its y range, sorted the
 * crossings with {@link Arrays#sort} and binary-searched each crossing's column: 10 star polygons of 1000 vertices
 * into 1000 x 1000 cells took a median 14.3 ms (JMH {@code GeometryBenchmark.rasterizeScanline}), 4.45x OpenCV's
 * {@code fillPoly} on the same polygons. With the active edge table and the guessed columns: 7.1 ms, 2.4x
 * {@code fillPoly} (medians of three runs each of {@code envrep-bench/peers/run.sh --geometry-only},
 * docs/benchmarks.md). A stand-alone (not JMH) timing of this kernel against the old one in one process put the
 * active edge table alone at 0.6-0.9x the old kernel's time, and with the guessed columns at 0.30-0.35x.
 */
public final class ScanlineKernel {

    /** Below this many pairs, insertion sort. */
    private static final int INSERTION_SORT_MAX = 24;

    private ScanlineKernel() {
    }

    /**
     * Marks the cells whose centres are inside one polygon (all its rings, combined by parity).
     *
     * @param rings  each ring as {@code {x0, y0, x1, y1, ...}} in the frame of the centres, closed or open; not
     *               modified
     * @param rows   number of rows
     * @param cols   number of columns
     * @param xs     x of each column's centre, ascending; not modified
     * @param ys     y of each row's centre, ascending; not modified
     * @param codes  row-major cell codes; modified: cells inside are set to {@code mark}
     * @param mark   the code to write
     */
    public static void fillCenters(double[][] rings, int rows, int cols, double[] xs, double[] ys, byte[] codes,
            byte mark) {
        int edges = 0;
        for (double[] ring : rings) {
            edges += ring.length / 2;
        }
        // the edges that are active on at least one row, in ring order; (x1, y1) -> (x2, y2) as in the crossing
        double[] x1s = new double[edges];
        double[] y1s = new double[edges];
        double[] dxs = new double[edges];
        double[] dys = new double[edges];
        int[] first = new int[edges];
        int[] end = new int[edges];
        int[] perRow = new int[rows + 1];
        int e = 0;
        for (double[] ring : rings) {
            int n = ring.length / 2;
            for (int i = 0; i < n; i++) {
                int j = i + 1 == n ? 0 : i + 1;
                double x1 = ring[2 * i];
                double y1 = ring[2 * i + 1];
                double x2 = ring[2 * j];
                double y2 = ring[2 * j + 1];
                int from = firstAtLeast(ys, Math.min(y1, y2));
                int to = firstAtLeast(ys, Math.max(y1, y2));
                if (from >= to) {
                    continue;
                }
                x1s[e] = x1;
                y1s[e] = y1;
                dxs[e] = x2 - x1;
                dys[e] = y2 - y1 + 1e-15;
                first[e] = from;
                end[e] = to;
                perRow[from + 1]++;
                e++;
            }
        }
        if (e == 0) {
            return;
        }
        // bucket the edges by first row (counting sort): starting[perRow[r] .. perRow[r + 1]) start on row r
        for (int r = 0; r < rows; r++) {
            perRow[r + 1] += perRow[r];
        }
        int[] starting = new int[e];
        int[] fillAt = Arrays.copyOf(perRow, rows);
        int lastRow = 0;
        for (int k = 0; k < e; k++) {
            starting[fillAt[first[k]]++] = k;
            lastRow = Math.max(lastRow, end[k]);
        }
        int[] active = new int[e];
        double[] activeX = new double[e];
        int[] fresh = new int[e];
        double[] freshX = new double[e];
        int[] merged = new int[e];
        double[] mergedX = new double[e];
        int[] scratch = new int[e];
        double[] scratchX = new double[e];
        double[] nanRow = null;
        // centres are (nearly) evenly spaced: a column index guessed from x and corrected by exact comparisons
        double inverseStep = cols > 1 && xs[cols - 1] > xs[0] ? (cols - 1) / (xs[cols - 1] - xs[0]) : 0;
        int count = 0;
        for (int r = first[starting[0]]; r < lastRow; r++) {
            double py = ys[r];
            boolean sorted = true;
            boolean nan = false;
            // survivors of the previous row, in order, with their crossings on this row
            int m = 0;
            for (int t = 0; t < count; t++) {
                int k = active[t];
                if (end[k] <= r) {
                    continue;
                }
                double x = x1s[k] + (py - y1s[k]) * dxs[k] / dys[k];
                nan |= x != x;
                if (m > 0 && x < activeX[m - 1]) {
                    sorted = false;
                }
                active[m] = k;
                activeX[m++] = x;
            }
            // the edges starting on this row
            int a = 0;
            for (int t = perRow[r]; t < perRow[r + 1]; t++) {
                int k = starting[t];
                double x = x1s[k] + (py - y1s[k]) * dxs[k] / dys[k];
                nan |= x != x;
                fresh[a] = k;
                freshX[a++] = x;
            }
            if (!sorted) {
                sortPairs(activeX, active, m, scratchX, scratch);
            }
            sortPairs(freshX, fresh, a, scratchX, scratch);
            count = merge(activeX, active, m, freshX, fresh, a, mergedX, merged);
            int[] swapIds = active;
            active = merged;
            merged = swapIds;
            double[] swapX = activeX;
            activeX = mergedX;
            mergedX = swapX;
            if (count < 2) {
                continue;
            }
            double[] crossings = activeX;
            if (nan) {
                // NaN has no place in a comparison order: sort a copy as Arrays.sort does (NaN last)
                nanRow = nanRow == null ? new double[e] : nanRow;
                System.arraycopy(activeX, 0, nanRow, 0, count);
                Arrays.sort(nanRow, 0, count);
                crossings = nanRow;
            }
            int offset = r * cols;
            for (int p = 0; p + 1 < count; p += 2) {
                int from = firstAbove(xs, crossings[p], inverseStep);
                int to = firstAbove(xs, crossings[p + 1], inverseStep);
                for (int c = from; c < to; c++) {
                    codes[offset + c] = mark;
                }
            }
        }
    }

    /** Sorts the first n (key, id) pairs by key; scratch arrays of at least n. */
    private static void sortPairs(double[] keys, int[] ids, int n, double[] scratchKeys, int[] scratchIds) {
        if (n <= INSERTION_SORT_MAX) {
            for (int i = 1; i < n; i++) {
                double key = keys[i];
                int id = ids[i];
                int j = i - 1;
                while (j >= 0 && keys[j] > key) {
                    keys[j + 1] = keys[j];
                    ids[j + 1] = ids[j];
                    j--;
                }
                keys[j + 1] = key;
                ids[j + 1] = id;
            }
            return;
        }
        // bottom-up merge sort, runs of INSERTION_SORT_MAX sorted first
        for (int lo = 0; lo < n; lo += INSERTION_SORT_MAX) {
            int hi = Math.min(n, lo + INSERTION_SORT_MAX);
            for (int i = lo + 1; i < hi; i++) {
                double key = keys[i];
                int id = ids[i];
                int j = i - 1;
                while (j >= lo && keys[j] > key) {
                    keys[j + 1] = keys[j];
                    ids[j + 1] = ids[j];
                    j--;
                }
                keys[j + 1] = key;
                ids[j + 1] = id;
            }
        }
        double[] fromKeys = keys;
        int[] fromIds = ids;
        double[] toKeys = scratchKeys;
        int[] toIds = scratchIds;
        for (int width = INSERTION_SORT_MAX; width < n; width *= 2) {
            for (int lo = 0; lo < n; lo += 2 * width) {
                int mid = Math.min(n, lo + width);
                int hi = Math.min(n, lo + 2 * width);
                int i = lo;
                int j = mid;
                for (int k = lo; k < hi; k++) {
                    if (i < mid && (j >= hi || fromKeys[i] <= fromKeys[j])) {
                        toKeys[k] = fromKeys[i];
                        toIds[k] = fromIds[i++];
                    } else {
                        toKeys[k] = fromKeys[j];
                        toIds[k] = fromIds[j++];
                    }
                }
            }
            double[] tk = fromKeys;
            fromKeys = toKeys;
            toKeys = tk;
            int[] ti = fromIds;
            fromIds = toIds;
            toIds = ti;
        }
        if (fromKeys != keys) {
            System.arraycopy(fromKeys, 0, keys, 0, n);
            System.arraycopy(fromIds, 0, ids, 0, n);
        }
    }

    /** Merges two key-sorted runs of (key, id) pairs into out; returns the merged length. */
    private static int merge(double[] aKeys, int[] aIds, int an, double[] bKeys, int[] bIds, int bn,
            double[] outKeys, int[] outIds) {
        int i = 0;
        int j = 0;
        int k = 0;
        while (i < an && j < bn) {
            if (aKeys[i] <= bKeys[j]) {
                outKeys[k] = aKeys[i];
                outIds[k++] = aIds[i++];
            } else {
                outKeys[k] = bKeys[j];
                outIds[k++] = bIds[j++];
            }
        }
        while (i < an) {
            outKeys[k] = aKeys[i];
            outIds[k++] = aIds[i++];
        }
        while (j < bn) {
            outKeys[k] = bKeys[j];
            outIds[k++] = bIds[j++];
        }
        return k;
    }

    /** The first index whose centre is at least y (centres ascend); ys.length if none. */
    private static int firstAtLeast(double[] ys, double y) {
        int lo = 0;
        int hi = ys.length;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (ys[mid] >= y) {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        return lo;
    }

    /**
     * The first index whose centre is strictly greater than x (centres ascend); xs.length if none or if x is NaN.
     * The index is guessed from x on the evenly spaced centres and then moved by exact comparisons to the answer
     * of a binary search, in O(1) when the guess is off by at most a few cells.
     */
    private static int firstAbove(double[] xs, double x, double inverseStep) {
        int n = xs.length;
        if (x != x) {
            return n;
        }
        double guess = (x - xs[0]) * inverseStep;
        int i = !(guess > -1) ? 0 : guess >= n ? n : (int) guess + 1;
        while (i > 0 && xs[i - 1] > x) {
            i--;
        }
        while (i < n && xs[i] <= x) {
            i++;
        }
        return i;
    }
}
