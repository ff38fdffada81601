package io.envrep.core.occupancy;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.OccupancyValues;
import io.envrep.core.grid.Pose2D;
import io.envrep.core.internal.GridAccess;
import java.util.Arrays;
import java.util.Objects;

/**
 * A mutable occupancy grid of log-odds {@code l = log(p / (1 - p))}, one float per cell, {@code NaN} for a cell never
 * observed (it reads as the prior p = 0.5, l = 0). Updates are the seed's additive Bayes rule (section 3):
 * {@code l += log(p(z | occ) / p(z | free))}, then clamping to the sensor model's bounds, exactly as OctoMap's
 * {@code updateNodeLogOdds}. Not thread-safe.
 *
 * <p>The grid is either preset from bounds ({@link #of(GridGeometry, SensorModel)}) or grows to fit the scans
 * inserted ({@link #growing(double, SensorModel)}: zero yaw, the origin moves in whole cells).
 */
public final class LogOddsGrid {

    /** Cells added on each side when a growing grid must grow. */
    private static final int GROWTH_MARGIN = 64;

    private final SensorModel model;
    private final boolean growable;
    private final float hit;
    private final float miss;
    private final float min;
    private final float max;
    private GridGeometry geometry;
    private float[] logOdds;
    // per-scan stamps: marks[i] == generation once cell i has its update in the current scan
    private byte[] marks;
    private byte generation;
    // a growing grid before its first scan
    private boolean empty;
    // per-scan buffers: the hit cells, the cells of one beam, the beams' end points and whether they returned
    private int[] touched = new int[0];
    private int[] cells = new int[1024];
    private final double[][] crossings = {new double[1024]};
    private double[] beamX = new double[0];
    private double[] beamY = new double[0];
    private boolean[] returned = new boolean[0];

    private LogOddsGrid(GridGeometry geometry, SensorModel model, boolean growable) {
        this.model = Objects.requireNonNull(model, "model");
        this.geometry = geometry;
        this.growable = growable;
        this.hit = model.hitLogOdds();
        this.miss = model.missLogOdds();
        this.min = model.minLogOdds();
        this.max = model.maxLogOdds();
        this.logOdds = new float[geometry.cellCount()];
        Arrays.fill(logOdds, Float.NaN);
        this.marks = new byte[logOdds.length];
    }

    /**
     * A grid preset to a frame, every cell unknown.
     *
     * @param geometry the frame
     * @param model    the sensor model
     * @return the grid
     */
    public static LogOddsGrid of(GridGeometry geometry, SensorModel model) {
        return new LogOddsGrid(Objects.requireNonNull(geometry, "geometry"), model, false);
    }

    /**
     * An empty grid that grows to fit what is inserted.
     *
     * @param resolution metres per cell, finite and {@code > 0}
     * @param model      the sensor model
     * @return the grid
     * @throws IllegalArgumentException if the resolution is invalid
     */
    public static LogOddsGrid growing(double resolution, SensorModel model) {
        LogOddsGrid g = new LogOddsGrid(GridGeometry.of(1, 1, resolution), model, true);
        g.empty = true;
        return g;
    }

    /**
     * The current frame (it changes when a growing grid grows).
     *
     * @return the geometry
     */
    public GridGeometry geometry() {
        return geometry;
    }

    /**
     * The sensor model.
     *
     * @return the model
     */
    public SensorModel model() {
        return model;
    }

    /**
     * The log-odds of a cell.
     *
     * @param row row index
     * @param col column index
     * @return the log-odds, {@code NaN} if never observed
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public float logOdds(int row, int col) {
        return logOdds[geometry.index(row, col)];
    }

    /**
     * The probability of occupancy of a cell (the probability view): {@code 1 - 1 / (1 + exp(l))}, 0.5 if never
     * observed.
     *
     * @param row row index
     * @param col column index
     * @return the probability
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public double probability(int row, int col) {
        float l = logOdds(row, col);
        return Float.isNaN(l) ? 0.5 : SensorModel.probability(l);
    }

    /**
     * Adds a log-likelihood ratio to one cell and clamps (a single Bayes update).
     *
     * @param row   row index
     * @param col   column index
     * @param delta {@code log(p(z | occ) / p(z | free))}
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public void update(int row, int col, float delta) {
        int i = geometry.index(row, col);
        logOdds[i] = clamp(value(i) + delta);
    }

    /**
     * Records a hit in one cell.
     *
     * @param row row index
     * @param col column index
     */
    public void hit(int row, int col) {
        update(row, col, hit);
    }

    /**
     * Records a miss in one cell.
     *
     * @param row row index
     * @param col column index
     */
    public void miss(int row, int col) {
        update(row, col, miss);
    }

    /**
     * Inserts a scan: misses in the cells each beam passes through before its end point, a hit in the end cell; a
     * beam with no return clears up to {@code clearRange} metres and marks no hit. A cell that is both hit and
     * missed in one scan counts as hit, and each cell is updated once per scan (OctoMap's computeUpdate). Cells
     * outside a preset grid are skipped; a growing grid grows first.
     *
     * @param scan       the scan
     * @param clearRange how far a no-return beam clears, metres ({@code >= 0}; 0 clears nothing)
     * @param traversal  exact or Bresenham ray cells
     * @return the number of cell updates made: the distinct cells updated, each once (a hit or a miss)
     * @throws IllegalArgumentException if clearRange is negative or not finite, or a beam ends at a point whose
     *                                  coordinates are not finite
     */
    public int insert(LaserScan scan, double clearRange, RayTracer.Traversal traversal) {
        Objects.requireNonNull(scan, "scan");
        if (!(clearRange >= 0) || !Double.isFinite(clearRange)) {
            throw new IllegalArgumentException("clear range must be finite and >= 0 m, got " + clearRange);
        }
        float[] r = scan.ranges();
        int n = r.length;
        if (beamX.length < n) {
            beamX = new double[n];
            beamY = new double[n];
            returned = new boolean[n];
        }
        double[] ex = beamX;
        double[] ey = beamY;
        Pose2D p = scan.pose();
        double minX = p.x();
        double maxX = p.x();
        double minY = p.y();
        double maxY = p.y();
        for (int i = 0; i < n; i++) {
            double a = p.yaw() + scan.angleMin() + i * scan.angleIncrement();
            double range = r[i];
            returned[i] = range > 0 && range < scan.rangeMax() && Double.isFinite(range);
            double length = returned[i] ? range : Math.min(clearRange, scan.rangeMax());
            ex[i] = p.x() + length * Math.cos(a);
            ey[i] = p.y() + length * Math.sin(a);
            if (!Double.isFinite(ex[i]) || !Double.isFinite(ey[i])) {
                throw new IllegalArgumentException("beam " + i + " of range " + range + " ends at a non-finite point");
            }
            minX = Math.min(minX, ex[i]);
            maxX = Math.max(maxX, ex[i]);
            minY = Math.min(minY, ey[i]);
            maxY = Math.max(maxY, ey[i]);
        }
        if (growable) {
            growToFit(minX, minY, maxX, maxY);
        }
        GridGeometry g = geometry;
        double res = g.resolution();
        double ox = g.origin().x();
        double oy = g.origin().y();
        double yaw = g.origin().yaw();
        double cos = yaw == 0.0 ? 1 : Math.cos(yaw);
        double sin = yaw == 0.0 ? 0 : Math.sin(yaw);
        int rows = g.rows();
        int cols = g.cols();
        // the end points in grid units, as GridGeometry.worldToGrid and a division by the resolution
        for (int i = 0; i < n; i++) {
            double dx = ex[i] - ox;
            double dy = ey[i] - oy;
            if (yaw == 0.0) {
                ex[i] = dx / res;
                ey[i] = dy / res;
            } else {
                ex[i] = (cos * dx + sin * dy) / res;
                ey[i] = (-sin * dx + cos * dy) / res;
            }
            if (!Double.isFinite(ex[i]) || !Double.isFinite(ey[i])) {
                throw new IllegalArgumentException("segment coordinates must be finite, got beam " + i + " ending at ("
                        + ex[i] + ", " + ey[i] + ") cells");
            }
        }
        double sx;
        double sy;
        {
            double dx = p.x() - ox;
            double dy = p.y() - oy;
            sx = (yaw == 0.0 ? dx : cos * dx + sin * dy) / res;
            sy = (yaw == 0.0 ? dy : -sin * dx + cos * dy) / res;
        }
        // DESIGN NOTE: each cell is updated once per scan, a hit winning over a miss (OctoMap's computeUpdate).
        // The end cells are stamped first and their hits applied last; the cells along the beams are updated as
        // misses the first time a beam reaches them in this scan (stamp != generation), so there is no per-scan
        // set and no second pass over the missed cells. Same updates as marking every cell and applying once.
        byte gen = nextGeneration();
        byte[] stamp = marks;
        float[] lo = logOdds;
        int hits = 0;
        if (touched.length < n) {
            touched = new int[n];
        }
        for (int i = 0; i < n; i++) {
            if (returned[i]) {
                int col = (int) Math.floor(ex[i]);
                int row = (int) Math.floor(ey[i]);
                if (row >= 0 && col >= 0 && row < rows && col < cols) {
                    int k = row * cols + col;
                    if (stamp[k] != gen) {
                        stamp[k] = gen;
                        touched[hits++] = k;
                    }
                }
            }
        }
        int startCol = (int) Math.floor(sx);
        int startRow = (int) Math.floor(sy);
        boolean bresenham = traversal == RayTracer.Traversal.BRESENHAM;
        float missDelta = miss;
        float lower = min;
        float upper = max;
        int updates = 0;
        for (int i = 0; i < n; i++) {
            boolean hitEnd = returned[i];
            if (!hitEnd && clearRange == 0) {
                continue;
            }
            int endCol = (int) Math.floor(ex[i]);
            int endRow = (int) Math.floor(ey[i]);
            int need = RayCells.capacity(startCol, startRow, endCol, endRow, rows, cols);
            if (cells.length < need) {
                cells = new int[Math.max(need, cells.length * 2)];
            }
            int[] buf = cells;
            int count = bresenham ? RayCells.bresenham(startCol, startRow, endCol, endRow, rows, cols, buf)
                    : RayCells.exact(sx, sy, ex[i], ey[i], rows, cols, buf, crossings);
            // a returned beam's last cell is its end cell (if inside the grid): the hit, already stamped; the
            // stamp test skips it
            for (int k = 0; k < count; k++) {
                int c = buf[k];
                if (stamp[c] != gen) {
                    stamp[c] = gen;
                    float l = lo[c];
                    l = (l != l ? 0f : l) + missDelta;
                    lo[c] = l < lower ? lower : l > upper ? upper : l;
                    updates++;
                }
            }
        }
        float hitDelta = hit;
        for (int k = 0; k < hits; k++) {
            int c = touched[k];
            float l = lo[c];
            l = (l != l ? 0f : l) + hitDelta;
            lo[c] = l < lower ? lower : l > upper ? upper : l;
        }
        return updates + hits;
    }

    /** The stamp of a new scan in {@code marks}, clearing the stamps when they wrap around. */
    private byte nextGeneration() {
        if (generation == Byte.MAX_VALUE) {
            Arrays.fill(marks, (byte) 0);
            generation = 0;
        }
        return ++generation;
    }

    private float value(int i) {
        float l = logOdds[i];
        return Float.isNaN(l) ? 0f : l;
    }

    private float clamp(float l) {
        return l < min ? min : l > max ? max : l;
    }

    private void growToFit(double minX, double minY, double maxX, double maxY) {
        double res = geometry.resolution();
        long c0 = (long) Math.floor((minX - geometry.origin().x()) / res);
        long r0 = (long) Math.floor((minY - geometry.origin().y()) / res);
        long c1 = (long) Math.floor((maxX - geometry.origin().x()) / res);
        long r1 = (long) Math.floor((maxY - geometry.origin().y()) / res);
        if (!empty && c0 >= 0 && r0 >= 0 && c1 < geometry.cols() && r1 < geometry.rows()) {
            return;
        }
        // grow geometrically (by half the current size on the side that overflows), so that n scans cost
        // O(log n) reallocations, not one per scan at the frontier
        long marginC = empty ? GROWTH_MARGIN : Math.max(GROWTH_MARGIN, geometry.cols() / 2);
        long marginR = empty ? GROWTH_MARGIN : Math.max(GROWTH_MARGIN, geometry.rows() / 2);
        long newC0 = empty ? c0 - marginC : c0 < 0 ? c0 - marginC : 0;
        long newR0 = empty ? r0 - marginR : r0 < 0 ? r0 - marginR : 0;
        long newC1 = empty ? c1 + marginC : c1 >= geometry.cols() ? c1 + marginC : geometry.cols() - 1;
        long newR1 = empty ? r1 + marginR : r1 >= geometry.rows() ? r1 + marginR : geometry.rows() - 1;
        long cols = newC1 - newC0 + 1;
        long rows = newR1 - newR0 + 1;
        if (rows * cols > GridGeometry.MAX_CELLS || rows > Integer.MAX_VALUE || cols > Integer.MAX_VALUE) {
            throw new IllegalStateException("a growing grid would need " + rows + " x " + cols + " cells at "
                    + res + " m to hold the scans, more than " + GridGeometry.MAX_CELLS);
        }
        GridGeometry grown = new GridGeometry((int) rows, (int) cols, res, new Pose2D(
                geometry.origin().x() + newC0 * res, geometry.origin().y() + newR0 * res, 0.0));
        float[] values = new float[grown.cellCount()];
        Arrays.fill(values, Float.NaN);
        if (!empty) {
            for (int r = 0; r < geometry.rows(); r++) {
                System.arraycopy(logOdds, r * geometry.cols(), values,
                        (int) ((r - newR0) * cols - newC0), geometry.cols());
            }
        }
        geometry = grown;
        logOdds = values;
        marks = new byte[values.length];
        empty = false;
    }

    /**
     * The trinary grid: unknown where never observed, occupied where {@code p >= occupiedAtLeast}, free where
     * {@code p <= freeAtMost}, unknown in between.
     *
     * @param occupiedAtLeast the occupied threshold (OctoMap: 0.5)
     * @param freeAtMost      the free threshold, {@code < occupiedAtLeast}
     * @return the grid
     * @throws IllegalArgumentException if the thresholds are not in [0, 1] with free below occupied
     */
    public OccupancyGrid toGrid(double occupiedAtLeast, double freeAtMost) {
        if (!(freeAtMost >= 0 && freeAtMost < occupiedAtLeast && occupiedAtLeast <= 1)) {
            throw new IllegalArgumentException("thresholds must satisfy 0 <= free < occupied <= 1, got free "
                    + freeAtMost + ", occupied " + occupiedAtLeast);
        }
        OccupancyGrid.Builder b = OccupancyGrid.builder(geometry);
        byte[] codes = b.codesView();
        for (int i = 0; i < codes.length; i++) {
            float l = logOdds[i];
            CellState s;
            if (Float.isNaN(l)) {
                s = CellState.UNKNOWN;
            } else {
                double p = SensorModel.probability(l);
                s = p >= occupiedAtLeast ? CellState.OCCUPIED : p <= freeAtMost ? CellState.FREE : CellState.UNKNOWN;
            }
            codes[i] = (byte) s.code();
        }
        return b.build();
    }

    /**
     * The trinary grid with OctoMap's rule: occupied iff {@code l >= 0} (p >= 0.5), else free; unknown where never
     * observed.
     *
     * @return the grid
     */
    public OccupancyGrid toGrid() {
        byte[] codes = new byte[logOdds.length];
        for (int i = 0; i < codes.length; i++) {
            float l = logOdds[i];
            codes[i] = (byte) (Float.isNaN(l) ? CellState.UNKNOWN.code() : l >= 0 ? CellState.OCCUPIED.code()
                    : CellState.FREE.code());
        }
        return GridAccess.factory().grid(geometry, codes);
    }

    /**
     * The ROS {@code nav_msgs/OccupancyGrid} values: -1 never observed, else {@code round(100 p)}.
     *
     * @return the values
     */
    public OccupancyValues toRosValues() {
        byte[] v = new byte[logOdds.length];
        for (int i = 0; i < v.length; i++) {
            float l = logOdds[i];
            v[i] = Float.isNaN(l) ? (byte) -1 : (byte) Math.round(100 * SensorModel.probability(l));
        }
        return OccupancyValues.of(geometry, v);
    }
}
