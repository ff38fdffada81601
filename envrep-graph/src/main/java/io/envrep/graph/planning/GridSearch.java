package io.envrep.graph.planning;

import java.util.Arrays;

/**
 * The search engine under {@link GridAStar} and {@link HybridPlanner}: A* and multi-source Dijkstra on an 8-connected
 * grid without corner cutting, on primitive arrays only (a double, an int and a byte per cell, allocated once and
 * reused by generation stamps; a binary heap of cell indices). Not thread-safe: its owners serialise queries.
 */
final class GridSearch {

    /** Cost code of a cell that cannot be entered. */
    static final int BLOCKED = 255;

    private static final double SQRT2 = Math.sqrt(2);
    // four straight moves first, then the diagonals; direction d moves by (DR[d], DC[d])
    private static final int[] DR = {0, 0, 1, -1, 1, 1, -1, -1};
    private static final int[] DC = {1, -1, 0, 0, 1, -1, 1, -1};

    private final int rows;
    private final int cols;
    private final byte[] cost;
    private final double costScale;
    private final double[] g;
    private final int[] mark;
    private final byte[] dir;
    private int gen;
    private int[] heapCell = new int[1024];
    private double[] heapKey = new double[1024];
    private double[] heapG = new double[1024];
    private int heapSize;
    private int expanded;

    /**
     * @param rows      grid rows
     * @param cols      grid columns
     * @param cost      per cell 0..252 (the step cost factor) or {@link #BLOCKED}; read, not copied
     * @param costWeight w: entering a cell of cost c costs {@code step length * (1 + w * c / 252)}
     */
    GridSearch(int rows, int cols, byte[] cost, double costWeight) {
        this.rows = rows;
        this.cols = cols;
        this.cost = cost;
        this.costScale = costWeight / 252.0;
        int n = rows * cols;
        this.g = new double[n];
        this.mark = new int[n];
        this.dir = new byte[n];
    }

    boolean passable(int cell) {
        return (cost[cell] & 0xFF) != BLOCKED;
    }

    /** Cells settled by the last search. */
    int expanded() {
        return expanded;
    }

    /** The path cost (cells) of a cell reached by the last search, or +Infinity. */
    double cost(int cell) {
        return mark[cell] >= gen && mark[cell] <= gen + 1 ? g[cell] : Double.POSITIVE_INFINITY;
    }

    /**
     * A* from s to t with the octile heuristic (admissible and consistent: every step costs at least its length).
     *
     * @return the path cost in cells, or +Infinity when t cannot be reached
     */
    double aStar(int s, int t) {
        begin();
        if (!passable(s) || !passable(t)) {
            return Double.POSITIVE_INFINITY;
        }
        int tr = t / cols;
        int tc = t % cols;
        open(s, 0, octile(s, tr, tc), (byte) -1);
        while (heapSize > 0) {
            int u = pop();
            if (u < 0) {
                continue;
            }
            if (u == t) {
                return g[t];
            }
            relax(u, tr, tc, true);
        }
        return Double.POSITIVE_INFINITY;
    }

    /**
     * Dijkstra from many sources at once over every reachable cell: afterwards {@link #cost} is each cell's
     * distance to the nearest source and {@link #path} leads from that source to the cell.
     */
    void flood(int[] sources) {
        begin();
        for (int s : sources) {
            if (passable(s)) {
                open(s, 0, 0, (byte) -1);
            }
        }
        while (heapSize > 0) {
            int u = pop();
            if (u >= 0) {
                relax(u, 0, 0, false);
            }
        }
    }

    /** The cells of the path to t found by the last search, from its start to t. */
    int[] path(int t) {
        int n = 1;
        for (int v = t; dir[v] >= 0; v = previous(v)) {
            n++;
        }
        int[] cells = new int[n];
        int v = t;
        for (int i = n - 1; i >= 0; i--) {
            cells[i] = v;
            if (i > 0) {
                v = previous(v);
            }
        }
        return cells;
    }

    private int previous(int v) {
        int d = dir[v];
        return v - DR[d] * cols - DC[d];
    }

    private void relax(int u, int tr, int tc, boolean heuristic) {
        int r = u / cols;
        int c = u - r * cols;
        double gu = g[u];
        for (int d = 0; d < 8; d++) {
            int nr = r + DR[d];
            int nc = c + DC[d];
            if (nr < 0 || nc < 0 || nr >= rows || nc >= cols) {
                continue;
            }
            int v = nr * cols + nc;
            if (!passable(v) || mark[v] == gen + 1) {
                continue;
            }
            double step = 1;
            if (d >= 4) {
                // no corner cutting: both cells beside the diagonal must be passable
                if (!passable(r * cols + nc) || !passable(nr * cols + c)) {
                    continue;
                }
                step = SQRT2;
            }
            double ng = gu + step * (1 + costScale * (cost[v] & 0xFF));
            if (mark[v] != gen || ng < g[v]) {
                open(v, ng, heuristic ? ng + octile(v, tr, tc) : ng, (byte) d);
            }
        }
    }

    private double octile(int cell, int tr, int tc) {
        int r = cell / cols;
        int dr = Math.abs(r - tr);
        int dc = Math.abs(cell - r * cols - tc);
        int lo = Math.min(dr, dc);
        return Math.max(dr, dc) - lo + SQRT2 * lo;
    }

    private void begin() {
        if (gen > Integer.MAX_VALUE - 4) {
            Arrays.fill(mark, 0);
            gen = 0;
        }
        gen += 2;
        heapSize = 0;
        expanded = 0;
    }

    private void open(int v, double gv, double key, byte d) {
        g[v] = gv;
        mark[v] = gen;
        dir[v] = d;
        if (heapSize == heapCell.length) {
            int size = heapSize * 2;
            heapCell = Arrays.copyOf(heapCell, size);
            heapKey = Arrays.copyOf(heapKey, size);
            heapG = Arrays.copyOf(heapG, size);
        }
        int i = heapSize++;
        while (i > 0) {
            int parent = (i - 1) >>> 1;
            if (!before(key, gv, heapKey[parent], heapG[parent])) {
                break;
            }
            heapCell[i] = heapCell[parent];
            heapKey[i] = heapKey[parent];
            heapG[i] = heapG[parent];
            i = parent;
        }
        heapCell[i] = v;
        heapKey[i] = key;
        heapG[i] = gv;
    }

    /** Pops the best entry and closes its cell; -1 for a stale entry (the cell was closed or improved). */
    private int pop() {
        int v = heapCell[0];
        double gv = heapG[0];
        int n = --heapSize;
        if (n > 0) {
            int cell = heapCell[n];
            double key = heapKey[n];
            double gl = heapG[n];
            int i = 0;
            while (true) {
                int child = 2 * i + 1;
                if (child >= n) {
                    break;
                }
                if (child + 1 < n && before(heapKey[child + 1], heapG[child + 1], heapKey[child], heapG[child])) {
                    child++;
                }
                if (!before(heapKey[child], heapG[child], key, gl)) {
                    break;
                }
                heapCell[i] = heapCell[child];
                heapKey[i] = heapKey[child];
                heapG[i] = heapG[child];
                i = child;
            }
            heapCell[i] = cell;
            heapKey[i] = key;
            heapG[i] = gl;
        }
        if (mark[v] != gen || gv != g[v]) {
            return -1;
        }
        mark[v] = gen + 1;
        expanded++;
        return v;
    }

    /** Heap order: smaller key first; on equal keys the larger path cost (deeper in the search) first. */
    private static boolean before(double key, double gv, double otherKey, double otherG) {
        return key < otherKey || (key == otherKey && gv > otherG);
    }
}
