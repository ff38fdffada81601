package io.envrep.core.occupancy;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.Pose2D;
import io.envrep.core.grid.WorldPoint;
import java.util.Arrays;
import java.util.Objects;

/**
 * The scan insertion as it was before the index-buffer kernels (commit b8a3dd3): visitor traversal, a byte mark per
 * cell and a list of touched cells. The oracle for {@link LogOddsGrid#insert}. (Its beam end points have since
 * been computed as the insertion computes them: the sensor-relative direction rotated by the heading.)
 */
final class LegacyLogOddsGrid {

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
    // per-scan bookkeeping: 0 untouched, 1 miss, 2 hit; touched lists the cells to apply
    private byte[] marks;
    // a growing grid before its first scan
    private boolean empty;
    private int[] touched = new int[1024];
    private int touchedCount;

    private LegacyLogOddsGrid(GridGeometry geometry, SensorModel model, boolean growable) {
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
    static LegacyLogOddsGrid of(GridGeometry geometry, SensorModel model) {
        return new LegacyLogOddsGrid(Objects.requireNonNull(geometry, "geometry"), model, false);
    }

    /**
     * An empty grid that grows to fit what is inserted.
     *
     * @param resolution metres per cell, finite and {@code > 0}
     * @param model      the sensor model
     * @return the grid
     * @throws IllegalArgumentException if the resolution is invalid
     */
    static LegacyLogOddsGrid growing(double resolution, SensorModel model) {
        LegacyLogOddsGrid g = new LegacyLogOddsGrid(GridGeometry.of(1, 1, resolution), model, true);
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
     * @return the number of cell updates made
     * @throws IllegalArgumentException if clearRange is negative or not finite
     */
    public int insert(LaserScan scan, double clearRange, RayTracer.Traversal traversal) {
        Objects.requireNonNull(scan, "scan");
        if (!(clearRange >= 0) || !Double.isFinite(clearRange)) {
            throw new IllegalArgumentException("clear range must be finite and >= 0 m, got " + clearRange);
        }
        float[] r = scan.ranges();
        int n = r.length;
        double[] ex = new double[n];
        double[] ey = new double[n];
        boolean[] returned = new boolean[n];
        boolean[] traced = new boolean[n];
        Pose2D p = scan.pose();
        double minX = p.x();
        double maxX = p.x();
        double minY = p.y();
        double maxY = p.y();
        double headingCos = Math.cos(p.yaw());
        double headingSin = Math.sin(p.yaw());
        for (int i = 0; i < n; i++) {
            // the direction as LogOddsGrid computes it: the beam's direction relative to the sensor, rotated
            double a = scan.angleMin() + i * scan.angleIncrement();
            double range = r[i];
            returned[i] = range > 0 && range < scan.rangeMax();
            traced[i] = returned[i] || range > 0 && clearRange > 0;
            double length = returned[i] ? range : traced[i] ? Math.min(clearRange, scan.rangeMax()) : 0;
            ex[i] = p.x() + length * (headingCos * Math.cos(a) - headingSin * Math.sin(a));
            ey[i] = p.y() + length * (headingSin * Math.cos(a) + headingCos * Math.sin(a));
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
        double[] s = g.worldToGrid(new WorldPoint(p.x(), p.y()));
        double sx = s[0] / res;
        double sy = s[1] / res;
        int rows = g.rows();
        int cols = g.cols();
        for (int i = 0; i < n; i++) {
            double[] e = g.worldToGrid(new WorldPoint(ex[i], ey[i]));
            double tx = e[0] / res;
            double ty = e[1] / res;
            int endCol = (int) Math.floor(tx);
            int endRow = (int) Math.floor(ty);
            boolean hitEnd = returned[i];
            if (!traced[i]) {
                continue;
            }
            RayTracer.traverse(sx, sy, tx, ty, traversal, (row, col) -> {
                if (row < 0 || col < 0 || row >= rows || col >= cols) {
                    return true;
                }
                boolean end = row == endRow && col == endCol;
                mark(row * cols + col, end && hitEnd ? (byte) 2 : (byte) 1);
                return !end;
            });
        }
        int updates = touchedCount;
        for (int k = 0; k < touchedCount; k++) {
            int i = touched[k];
            logOdds[i] = clamp(value(i) + (marks[i] == 2 ? hit : miss));
            marks[i] = 0;
        }
        touchedCount = 0;
        return updates;
    }

    private void mark(int i, byte kind) {
        byte m = marks[i];
        if (m == 0) {
            if (touchedCount == touched.length) {
                touched = Arrays.copyOf(touched, touched.length * 2);
            }
            touched[touchedCount++] = i;
            marks[i] = kind;
        } else if (kind > m) {
            marks[i] = kind;
        }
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

}
