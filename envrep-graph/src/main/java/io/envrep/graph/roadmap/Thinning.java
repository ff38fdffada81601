package io.envrep.graph.roadmap;

import java.util.Arrays;

/**
 * Distance-ordered homotopic thinning (Pudney 1998) on a byte mask: foreground cells are deleted in order of
 * increasing distance to the obstacles while they are simple (deleting them changes neither the number of
 * 8-connected foreground components nor the 4-connected background around them), except anchored end points.
 * The result is one cell thin, has the topology of the foreground (so each free component stays connected and
 * keeps a loop around every island) and keeps the branches that end in an anchor. O(n log n) for n foreground
 * cells.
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
     * @param priority per cell the order key (squared distance to the obstacles); smaller goes first
     * @param anchor   per cell whether it is a medial cell to keep when it is an end point
     */
    static void thin(int rows, int cols, byte[] fg, long[] priority, boolean[] anchor) {
        int n = rows * cols;
        boolean[] queued = new boolean[n];
        long[] heap = new long[1024];
        int size = 0;
        for (int i = 0; i < n; i++) {
            if (fg[i] != 0 && touchesBackground(rows, cols, fg, i)) {
                queued[i] = true;
                if (size == heap.length) {
                    heap = Arrays.copyOf(heap, size * 2);
                }
                size = push(heap, size, priority[i] << 32 | i);
            }
        }
        while (size > 0) {
            long top = heap[0];
            size = pop(heap, size);
            int p = (int) (top & 0xFFFFFFFFL);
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
                        if (size == heap.length) {
                            heap = Arrays.copyOf(heap, size * 2);
                        }
                        size = push(heap, size, priority[q] << 32 | q);
                    }
                }
            }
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

    /** Whether a neighbourhood makes its centre simple, for 8-connected foreground and 4-connected background. */
    static boolean isSimple(int mask) {
        return SIMPLE[mask];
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

    private static int push(long[] heap, int size, long key) {
        int i = size;
        while (i > 0) {
            int parent = (i - 1) >>> 1;
            if (heap[parent] <= key) {
                break;
            }
            heap[i] = heap[parent];
            i = parent;
        }
        heap[i] = key;
        return size + 1;
    }

    private static int pop(long[] heap, int size) {
        int n = size - 1;
        long last = heap[n];
        int i = 0;
        while (true) {
            int child = 2 * i + 1;
            if (child >= n) {
                break;
            }
            if (child + 1 < n && heap[child + 1] < heap[child]) {
                child++;
            }
            if (heap[child] >= last) {
                break;
            }
            heap[i] = heap[child];
            i = child;
        }
        if (n > 0) {
            heap[i] = last;
        }
        return n;
    }
}
