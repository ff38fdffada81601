package io.envrep.graph.roadmap;

import java.util.Arrays;

/**
 * Distance-ordered homotopic thinning (Pudney 1998) on a byte mask: foreground cells are deleted in order of
 * increasing distance to the obstacles while they are simple (deleting them changes neither the number of
 * 8-connected foreground components nor the 4-connected background around them), except anchored end points.
 * The result is one cell thin, has the topology of the foreground (so each free component stays connected and
 * keeps a loop around every island) and keeps the branches that end in an anchor. O(n log n) for n foreground
 * cells (a sort of their squared distances, then a bucket queue on them).
 */
final class Thinning {

    // neighbours clockwise from north: N, NE, E, SE, S, SW, W, NW as (dRow, dCol) with rows growing "north"
    static final int[] DR = {1, 1, 0, -1, -1, -1, 0, 1};
    static final int[] DC = {0, 1, 1, 1, 0, -1, -1, -1};
    private static final boolean[] SIMPLE = simpleTable();

    private Thinning() {
    }

    /**
     * Thins {@code fg} in place.
     *
     * @param rows     rows
     * @param cols     columns
     * @param fg       1 for foreground, 0 for background; thinned in place
     * @param priority per cell the order key (squared distance to the obstacles, {@code >= 0}); smaller first
     * @param anchor   per cell whether it is a medial cell to keep when it is an end point
     */
    static void thin(int rows, int cols, byte[] fg, int[] priority, boolean[] anchor) {
        int n = rows * cols;
        boolean[] queued = new boolean[n];
        BucketQueue queue = new BucketQueue(priority, fg);
        for (int i = 0; i < n; i++) {
            if (fg[i] != 0 && touchesBackground(rows, cols, fg, i)) {
                queued[i] = true;
                queue.push(i);
            }
        }
        int p;
        while ((p = queue.pop()) >= 0) {
            queued[p] = false;
            if (fg[p] == 0) {
                continue;
            }
            int mask = mask(rows, cols, fg, p);
            if (!SIMPLE[mask] || (anchor[p] && Integer.bitCount(mask) == 1)) {
                continue;
            }
            fg[p] = 0;
            int r = p / cols;
            int c = p - r * cols;
            for (int k = 0; k < 8; k++) {
                int nr = r + DR[k];
                int nc = c + DC[k];
                if (nr >= 0 && nc >= 0 && nr < rows && nc < cols) {
                    int q = nr * cols + nc;
                    if (fg[q] != 0 && !queued[q]) {
                        queued[q] = true;
                        queue.push(q);
                    }
                }
            }
        }
    }

    /**
     * A bucket queue on the distinct priorities (squared distances in cells) of the foreground: one stack of cells
     * per value, a bitmap of the non-empty ones and a cursor that moves back when a cell of lower priority is
     * pushed. Memory O(n + distinct values); a push costs a binary search among the values (there are far fewer
     * of them than cells), a pop skips empty buckets 64 at a time.
     */
    private static final class BucketQueue {
        private final int[] priority;
        private final int[] values;
        private final int[][] buckets;
        private final int[] sizes;
        private final long[] nonEmpty;
        private int cursor;

        BucketQueue(int[] priority, byte[] fg) {
            // dense ranks of the distinct priorities of the foreground ("no obstacle", Integer.MAX_VALUE, is just
            // the largest), so that memory is O(distinct values), whatever the distances
            int count = 0;
            for (byte b : fg) {
                count += b;
            }
            int[] values = new int[count];
            int k = 0;
            for (int i = 0; i < fg.length; i++) {
                if (fg[i] != 0) {
                    values[k++] = priority[i];
                }
            }
            Arrays.sort(values);
            int distinct = 0;
            for (int i = 0; i < values.length; i++) {
                if (i == 0 || values[i] != values[i - 1]) {
                    values[distinct++] = values[i];
                }
            }
            this.values = Arrays.copyOf(values, distinct);
            this.priority = priority;
            buckets = new int[Math.max(1, distinct)][];
            sizes = new int[buckets.length];
            nonEmpty = new long[(buckets.length + 63) >>> 6];
        }

        private int bucket(int cell) {
            return Arrays.binarySearch(values, priority[cell]);
        }

        void push(int cell) {
            int b = bucket(cell);
            int[] stack = buckets[b];
            if (stack == null) {
                stack = buckets[b] = new int[8];
            } else if (sizes[b] == stack.length) {
                stack = buckets[b] = Arrays.copyOf(stack, stack.length * 2);
            }
            stack[sizes[b]++] = cell;
            nonEmpty[b >>> 6] |= 1L << b;
            cursor = Math.min(cursor, b);
        }

        /** The next cell of least priority, or -1 when empty (empty buckets are skipped 64 at a time). */
        int pop() {
            int w = cursor >>> 6;
            long bits = w < nonEmpty.length ? nonEmpty[w] & (-1L << cursor) : 0;
            while (bits == 0) {
                if (++w >= nonEmpty.length) {
                    cursor = sizes.length;
                    return -1;
                }
                bits = nonEmpty[w];
            }
            cursor = (w << 6) + Long.numberOfTrailingZeros(bits);
            int cell = buckets[cursor][--sizes[cursor]];
            if (sizes[cursor] == 0) {
                nonEmpty[w] &= ~(1L << cursor);
            }
            return cell;
        }
    }

    /** The 8-bit neighbourhood of cell p: bit k set when neighbour k is foreground (outside the grid: not). */
    static int mask(int rows, int cols, byte[] fg, int p) {
        int r = p / cols;
        int c = p - r * cols;
        int mask = 0;
        for (int k = 0; k < 8; k++) {
            int nr = r + DR[k];
            int nc = c + DC[k];
            if (nr >= 0 && nc >= 0 && nr < rows && nc < cols && fg[nr * cols + nc] != 0) {
                mask |= 1 << k;
            }
        }
        return mask;
    }

    private static boolean touchesBackground(int rows, int cols, byte[] fg, int p) {
        return mask(rows, cols, fg, p) != 0xFF;
    }

    private static boolean[] simpleTable() {
        boolean[] table = new boolean[256];
        for (int mask = 0; mask < 256; mask++) {
            // Bertrand's topological numbers: T8 = 8-components of the foreground in the ring around the centre,
            int t8 = components(mask, true);
            // T4 = 4-components of the background in the ring that contain a side (4-)neighbour of the centre
            int t4 = components(~mask & 0xFF, false);
            table[mask] = t8 == 1 && t4 == 1;
        }
        return table;
    }

    /** Components of the set cells of an 8-bit ring; for the background only those touching a side cell count. */
    private static int components(int set, boolean eight) {
        int[] label = new int[8];
        Arrays.fill(label, -1);
        int count = 0;
        for (int start = 0; start < 8; start++) {
            if ((set >> start & 1) == 0 || label[start] >= 0) {
                continue;
            }
            int[] stack = new int[8];
            int top = 0;
            stack[top++] = start;
            label[start] = count;
            boolean touchesSide = false;
            while (top > 0) {
                int k = stack[--top];
                touchesSide |= k % 2 == 0;
                for (int j = 0; j < 8; j++) {
                    if ((set >> j & 1) != 0 && label[j] < 0 && adjacent(k, j, eight)) {
                        label[j] = count;
                        stack[top++] = j;
                    }
                }
            }
            if (eight || touchesSide) {
                count++;
            }
        }
        return count;
    }

    /** Adjacency of ring positions k and j (0 = N, clockwise): positions in the 3x3 block minus the centre. */
    private static boolean adjacent(int k, int j, boolean eight) {
        int dr = Math.abs(DR[k] - DR[j]);
        int dc = Math.abs(DC[k] - DC[j]);
        return eight ? dr <= 1 && dc <= 1 : dr + dc == 1;
    }
}
