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
 * A mutable occupancy grid of log-odds {@code l = log(p / (1 - p))}, one float per cell; a cell never observed reads
 * as {@code NaN} ({@link #logOdds}) and counts as the prior p = 0.5, l = 0. Updates are the seed's additive Bayes
 * rule (section 3): {@code l += log(p(z | occ) / p(z | free))}, then clamping to the sensor model's bounds, exactly
 * as OctoMap's {@code updateNodeLogOdds}. Not thread-safe.
 *
 * <p>The grid is either preset from bounds ({@link #of(GridGeometry, SensorModel)}) or grows to fit the scans
 * inserted ({@link #growing(double, SensorModel)}: zero yaw, the origin moves in whole cells).
 */
public final class LogOddsGrid {

    /** Cells added on each side when a growing grid must grow. */
    private static final int GROWTH_MARGIN = 64;

    /** Fewer bits than this in a 64 x 64 block of the column-major window are folded one by one, not transposed. */
    private static final int SPARSE_BLOCK = 96;
    /**
     * The largest magnitude of a grid coordinate, cells, of a sensor or beam end that {@link #insert} takes: its
     * kernels' int step counts and Bresenham's error terms then hold ({@code 2^28}, 13 400 km at 0.05 m).
     */
    static final double MAX_COORDINATE = 0x1p28;
    /** The octant bit of a beam whose major axis is x. */
    private static final int X_MAJOR = 4;
    private static final int OCTANT_FIELDS = 8;

    /**
     * What a cell never observed holds inside: -0.0, which adds like the log-odds 0 of p = 0.5, so an update needs
     * no test for it, and which no update makes ({@code x + d} is -0.0 only if x and d both are: the sensor model's
     * deltas and bounds are never -0.0, and {@link #update} adds a caller's delta to +0.0 for an unknown cell). The
     * public view ({@link #logOdds}) shows it as NaN.
     *
     * <p>DESIGN NOTE: this replaced NaN and a test {@code l != l} before every update, a branch on the value just
     * loaded (for a cell outside the near window, often from far in memory): 103.6 against 108.6 ms a log (exact)
     * and 97.2 against 103.2 ms (Bresenham) on the benchmark, both in one JVM with the logs interleaved (medians of
     * 40), the same cells.
     */
    private static final float UNKNOWN = -0.0f;
    private static final int UNKNOWN_BITS = Float.floatToRawIntBits(UNKNOWN);

    private final SensorModel model;
    private final boolean growable;
    private final float hit;
    private final float miss;
    private final float min;
    private final float max;
    private GridGeometry geometry;
    private float[] logOdds;
    // a growing grid before its first scan
    private boolean empty;
    // per-scan buffers: the hit cells (grid index, and bit in the window or -1), the cells or runs of one beam, the
    // beams' end points and whether they returned
    private int[] touched = new int[0];
    private long[] touchedBits = new long[0];
    private int[] cells = new int[1024];
    private double[] beamX = new double[0];
    private double[] beamY = new double[0];
    private boolean[] returned = new boolean[0];
    /** The beams' end cells, {@code (int) floor} of their grid coordinates (saturated). */
    private int[] endCols = new int[0];
    private int[] endRows = new int[0];
    // the beams' directions relative to the sensor, cos and sin of angleMin + i * increment, for the last scan shape
    private double[] beamCos = new double[0];
    private double[] beamSin = new double[0];
    private double directionsAngleMin = Double.NaN;
    private double directionsIncrement = Double.NaN;
    // the near window of a scan: cells [wr0, wr1] x [wc0, wc1], wpr words a row; a bit per cell a beam reached
    private long[] missBits = new long[0];
    // the same window column-major (wpc words a column), for the runs along y; folded into missBits at the end
    private long[] columnBits = new long[0];
    private final long[] block = new long[64];
    private int wpc;
    private int wr0;
    private int wr1;
    private int wc0;
    private int wc1;
    private int wpr;
    // the misses made outside the window in the current scan, the hits
    private int far;
    private int hits;
    /** The scan's start cell, {@code row * cols + col}. */
    private int startIndex;
    /**
     * Per octant of a beam (bit {@link #X_MAJOR}: x is the major axis; bit 1: the column grows; bit 0: the row
     * grows), the constants of {@link #runs} in the scan's window: the start's major offset in it, the last major
     * offset and minor line inside it from the start, the start's line (words) and the step between lines, the
     * major and minor strides in the grid, and the major step's sign.
     */
    private final int[] octants = new int[8 * OCTANT_FIELDS];

    private LogOddsGrid(GridGeometry geometry, SensorModel model, boolean growable) {
        this.model = Objects.requireNonNull(model, "model");
        this.geometry = geometry;
        this.growable = growable;
        // (+ 0f turns a -0.0 into +0.0: SensorModel's validation and log(1) = +0.0 already exclude it; kept because an
        // unknown cell plus -0.0 would stay unknown)
        this.hit = model.hitLogOdds() + 0f;
        this.miss = model.missLogOdds() + 0f;
        this.min = model.minLogOdds() + 0f;
        this.max = model.maxLogOdds() + 0f;
        this.logOdds = new float[geometry.cellCount()];
        Arrays.fill(logOdds, UNKNOWN);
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
        float l = logOdds[geometry.index(row, col)];
        return unknown(l) ? Float.NaN : l;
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
     * @param delta {@code log(p(z | occ) / p(z | free))}, finite
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     * @throws IllegalArgumentException  if delta is not finite
     */
    public void update(int row, int col, float delta) {
        int i = geometry.index(row, col);
        if (!Float.isFinite(delta)) {
            throw new IllegalArgumentException("a log-odds update must be finite, got " + delta);
        }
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
     * beam with no return (a range at or above {@code rangeMax}, +Inf included) clears up to {@code clearRange}
     * metres and marks no hit; an invalid reading (NaN, 0 or below) is ignored (REP 117). A cell that is both hit and
     * missed in one scan counts as hit, and each cell is updated once per scan (OctoMap's computeUpdate). Cells
     * outside a preset grid are skipped; a growing grid grows first. O(cells visited + window), where the window is
     * the box of cells round the sensor within {@code nearRadius} (about {@code 1.45 / s} cells for beams s
     * radians apart with the exact traversal, {@code 3.9 / s} with Bresenham), cut to the grid and to the scan.
     * A beam's direction is its direction relative to the sensor, {@code (cos, sin)(angleMin + i * increment)}
     * (computed once for scans of one shape), rotated by the pose's yaw: within about {@code 2^-52} (absolute) of
     * {@code (cos, sin)(yaw + angleMin + i * increment)}, without the rounding of that sum for large yaws.
     *
     * <p>DESIGN NOTE: each cell is updated once per scan, a hit winning over a miss, so the insertion must find the
     * distinct cells. Two beams from one point whose directions differ by s cannot meet in a cell outside that
     * window, so only the window needs a set of cells: a bitmap (a bit per cell: row-major for the runs along x,
     * column-major for the runs along y, folded into the first at the end), applied in raster order after the hits
     * (a list: a hit in the window takes its cell's bit, so a second hit there finds it gone); outside the window a
     * beam's cells are its own and take their miss at once, its end cell its hit. The traversals hand over their
     * cells as runs along the major axis ({@code RayCells.exactBreaks}, {@code RayCells.bresenhamBreaks}), so a run
     * sets its bits with a mask or two; rays that leave a preset grid, or that the exact run kernel refuses, go
     * cell by cell. This replaced a byte stamp per grid cell tested at every visit (its branch mispredicted where
     * neighbouring beams share cells, about half the time went there). On the benchmark (910 scans of 180 beams at
     * 1 degree, up to 25 m at 0.05 m; 12.4 M exact visits, 1.9 M of them outside the window) the first version of
     * this, in a stand-alone loop (medians of 40 logs, old and new in alternation on the shared machine), took exact
     * 101-128 ms against 122-145 ms, Bresenham 89-92 ms against 97 ms; the final numbers are in the benchmark
     * notes. Tried and dropped: a window twice or three times the bound for the exact traversal (fewer scattered
     * updates outside it, more sparse words in it): no measurable change. For Bresenham, a reach per beam from the
     * angles between the exact integer lines of neighbouring beams (within 2 indices; the others by the bound),
     * which shrank the mean window from 35 700 to 15 800 cells and moved 1.5 M of the 5.7 M updates out of it:
     * no measurable change either (minimum 92-96 against 90-95 ms a log on the loaded machine), so the per-cell
     * cost is the update itself, in or out of the window.
     *
     * @param scan       the scan
     * @param clearRange how far a no-return beam clears, metres ({@code >= 0}; 0 clears nothing)
     * @param traversal  exact or Bresenham ray cells
     * @return the number of cell updates made: the distinct cells updated, each once (a hit or a miss)
     * @throws IllegalArgumentException if clearRange is negative or not finite, or the sensor or a beam's end lies
     *                                  beyond {@link #MAX_COORDINATE} cells of the grid's origin (nothing
     *                                  is updated; a growing grid may have grown)
     * @throws IllegalStateException    if a growing grid would need more cells than an array or the heap left
     *                                  holds (nothing is updated)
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
            endCols = new int[n];
            endRows = new int[n];
        }
        double[] ex = beamX;
        double[] ey = beamY;
        Pose2D p = scan.pose();
        double minX = p.x();
        double maxX = p.x();
        double minY = p.y();
        double maxY = p.y();
        beamDirections(scan.angleMin(), scan.angleIncrement(), n);
        double[] beamCos = this.beamCos;
        double[] beamSin = this.beamSin;
        double headingCos = Math.cos(p.yaw());
        double headingSin = Math.sin(p.yaw());
        for (int i = 0; i < n; i++) {
            double range = r[i];
            returned[i] = range > 0 && range < scan.rangeMax();
            double length = returned[i] ? range : traced(false, r[i], clearRange) ? Math.min(clearRange,
                    scan.rangeMax()) : 0;
            ex[i] = p.x() + length * (headingCos * beamCos[i] - headingSin * beamSin[i]);
            ey[i] = p.y() + length * (headingSin * beamCos[i] + headingCos * beamSin[i]);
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
        double sx;
        double sy;
        {
            double dx = p.x() - ox;
            double dy = p.y() - oy;
            sx = (yaw == 0.0 ? dx : cos * dx + sin * dy) / res;
            sy = (yaw == 0.0 ? dy : -sin * dx + cos * dy) / res;
        }
        if (!withinKernels(sx, sy)) {
            throw new IllegalArgumentException("the sensor at (" + sx + ", " + sy
                    + ") cells is beyond the +-2^28 cells the traversals take");
        }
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
            if (!withinKernels(ex[i], ey[i])) {
                throw new IllegalArgumentException("beam " + i + " of range " + r[i] + " ends at (" + ex[i] + ", "
                        + ey[i] + ") cells, beyond the +-2^28 cells the traversals take");
            }
        }
        int startCol = (int) Math.floor(sx);
        int startRow = (int) Math.floor(sy);
        boolean bresenham = traversal == RayTracer.Traversal.BRESENHAM;
        // the near window: the cells within `near` of the start cell (Chebyshev), inside the grid and the box of
        // the beams' cells; only there can two beams meet
        int c0 = startCol;
        int c1 = startCol;
        int r0 = startRow;
        int r1 = startRow;
        for (int i = 0; i < n; i++) {
            if (traced(returned[i], r[i], clearRange)) {
                int col = (int) Math.floor(ex[i]);
                int row = (int) Math.floor(ey[i]);
                endCols[i] = col;
                endRows[i] = row;
                c0 = Math.min(c0, col);
                c1 = Math.max(c1, col);
                r0 = Math.min(r0, row);
                r1 = Math.max(r1, row);
            }
        }
        double angles = Math.abs(p.yaw()) + Math.abs(scan.angleMin()) + n * Math.abs(scan.angleIncrement());
        long near = nearRadius(separation(scan.angleIncrement(), n, angles), bresenham);
        // (clamped to [0, cols] and [-1, cols - 1] so that they fit an int; empty if wc1 < wc0)
        wc0 = (int) Math.min(Math.max(Math.max(c0, startCol - near), 0), cols);
        wc1 = (int) Math.max(Math.min(Math.min(c1, startCol + near), cols - 1L), -1);
        wr0 = (int) Math.min(Math.max(Math.max(r0, startRow - near), 0), rows);
        wr1 = (int) Math.max(Math.min(Math.min(r1, startRow + near), rows - 1L), -1);
        wpr = wc1 < wc0 ? 0 : ((wc1 - wc0) >>> 6) + 1;
        wpc = wr1 < wr0 ? 0 : ((wr1 - wr0) >>> 6) + 1;
        int words = wr1 < wr0 ? 0 : (wr1 - wr0 + 1) * wpr;
        if (missBits.length < words) {
            missBits = new long[words];
        }
        if (columnBits.length < (wc1 - wc0 + 1) * wpc) {
            columnBits = new long[(wc1 - wc0 + 1) * wpc];
        }
        if (touched.length < n) {
            touched = new int[n];
            touchedBits = new long[n];
        }
        octants(startCol, startRow);
        // every beam's cells fit: its start and end cells lie in the box
        int need = RayCells.capacity(c0, r0, c1, r1, rows, cols);
        if (cells.length < need) {
            cells = new int[Math.max(need, Math.min(2 * cells.length, rows + cols + 1))];
        }
        int[] buf = cells;
        boolean startInside = startRow >= 0 && startCol >= 0 && startRow < rows && startCol < cols;
        far = 0;
        hits = 0;
        for (int i = 0; i < n; i++) {
            if (!traced(returned[i], r[i], clearRange)) {
                continue;
            }
            boolean returns = returned[i];
            int endCol = endCols[i];
            int endRow = endRows[i];
            boolean endInside = endRow >= 0 && endCol >= 0 && endRow < rows && endCol < cols;
            boolean hitEnd = returns && endInside;
            // the end cell's bit is set with the beam's misses; outside the window the beam is the only one in its
            // cells, and the end cell is left out of them
            boolean farHit = hitEnd && !inWindow(endRow, endCol);
            if (hitEnd) {
                touched[hits] = endRow * cols + endCol;
                touchedBits[hits++] = farHit ? -1 : ((long) (endRow - wr0) * wpr << 6) + endCol - wc0;
            }
            boolean inside = endInside && startInside;
            int remX = Math.abs(endCol - startCol);
            int remY = Math.abs(endRow - startRow);
            int q = !inside ? -1 : bresenham ? Math.min(remX, remY)
                    : RayCells.exactBreaks(sx, sy, startCol, startRow, ex[i], ey[i], endCol, endRow, buf);
            if (q >= 0) {
                boolean xMajor = remX >= remY;
                if (bresenham) {
                    RayCells.bresenhamBreaks(xMajor ? remX : remY, q, buf);
                }
                far += runs(buf, q, bresenham ? 1 : 0, farHit, (xMajor ? X_MAJOR : 0) | (endCol >= startCol ? 2 : 0)
                        | (endRow >= startRow ? 1 : 0));
            } else {
                int count = bresenham ? RayCells.bresenham(startCol, startRow, endCol, endRow, rows, cols, buf)
                        : RayCells.exactSequential(sx, sy, ex[i], ey[i], rows, cols, buf);
                int end = farHit ? endRow * cols + endCol : -1;
                for (int k = 0; k < count; k++) {
                    int c = buf[k];
                    if (c != end) {
                        int row = c / cols;
                        missCell(row, c - row * cols);
                    }
                }
            }
        }
        return far + applyWindow();
    }

    /**
     * Whether a beam is traced: it returned, or it returned nothing (a range at or above range_max, +Inf included)
     * and clears; NaN, 0 or below (-Inf too) is an invalid reading, never traced.
     */
    private static boolean traced(boolean returned, float range, double clearRange) {
        return returned || range > 0 && clearRange > 0;
    }

    /** Whether grid coordinates, cells, lie within {@link #MAX_COORDINATE} (false for NaN). */
    private static boolean withinKernels(double x, double y) {
        return Math.abs(x) <= MAX_COORDINATE && Math.abs(y) <= MAX_COORDINATE;
    }

    /**
     * Fills {@link #beamCos} and {@link #beamSin} with the directions of beams {@code angleMin + i * increment},
     * {@code i < beams}, relative to the sensor's heading, unless they hold them already (a log's scans share one
     * shape, so the trigonometry is paid once, not twice a beam: 5.6 ms of the benchmark's 100 ms a log).
     */
    private void beamDirections(double angleMin, double increment, int beams) {
        if (beamCos.length == beams && angleMin == directionsAngleMin && increment == directionsIncrement) {
            return;
        }
        double[] c = new double[beams];
        double[] s = new double[beams];
        for (int i = 0; i < beams; i++) {
            double a = angleMin + i * increment;
            c[i] = Math.cos(a);
            s[i] = Math.sin(a);
        }
        beamCos = c;
        beamSin = s;
        directionsAngleMin = angleMin;
        directionsIncrement = increment;
    }

    /** Fills {@link #octants} and {@link #startIndex} for a scan from this start cell and the current window. */
    private void octants(int startCol, int startRow) {
        int cols = geometry.cols();
        startIndex = startRow * cols + startCol;
        for (int octant = 0; octant < 8; octant++) {
            boolean xMajor = (octant & X_MAJOR) != 0;
            int stepX = (octant & 2) != 0 ? 1 : -1;
            int stepY = (octant & 1) != 0 ? 1 : -1;
            int lineWords = xMajor ? wpr : wpc;
            int majorStart = xMajor ? startCol - wc0 : startRow - wr0;
            int minorStart = xMajor ? startRow - wr0 : startCol - wc0;
            int stepMajor = xMajor ? stepX : stepY;
            int stepMinor = xMajor ? stepY : stepX;
            int o = octant * OCTANT_FIELDS;
            octants[o] = majorStart;
            octants[o + 1] = stepMajor > 0 ? (xMajor ? wc1 - wc0 : wr1 - wr0) - majorStart : majorStart;
            octants[o + 2] = minorStart * lineWords;
            octants[o + 3] = stepMinor * lineWords;
            octants[o + 4] = stepMinor > 0 ? (xMajor ? wr1 - wr0 : wc1 - wc0) - minorStart : minorStart;
            octants[o + 5] = xMajor ? stepX : stepY * cols;
            octants[o + 6] = xMajor ? stepY * cols : stepX;
            octants[o + 7] = stepMajor;
        }
    }

    /**
     * The misses of one beam given as runs ({@link RayCells#exactBreaks}): bits in the window for the cells inside
     * it, updates for the others. The cells are monotone in both axes, so the cells inside form a prefix of the
     * runs and of each run. Runs along x set bits of the row-major window, runs along y of the column-major one.
     *
     * @param breaks the run bounds: run j covers major offsets {@code breaks[j] .. breaks[j + 1] - gap}
     * @param q      the last run
     * @param farHit whether the end cell (the last of the last run) is a hit outside the window, to be left out
     * @return the misses applied outside the window
     */
    private int runs(int[] breaks, int q, int gap, boolean farHit, int octant) {
        int[] c = octants;
        int o = octant * OCTANT_FIELDS;
        int majorStart = c[o];
        int majorLast = c[o + 1];
        int lineAt = c[o + 2];
        int lineStep = c[o + 3];
        int lastNear = Math.min(q, c[o + 4]);
        int majorStride = c[o + 5];
        int minorStride = c[o + 6];
        long[] bits = (octant & X_MAJOR) != 0 ? missBits : columnBits;
        int j = c[o + 7] > 0 ? nearRuns(breaks, lastNear, gap, majorStart, majorLast, bits, lineAt, lineStep, true)
                : nearRuns(breaks, lastNear, gap, majorStart, majorLast, bits, lineAt, lineStep, false);
        int start = startIndex;
        int farCells = 0;
        if (j <= q) {
            // the rest is outside the window: run j from where it leaves the window (or its start), runs after it
            // whole, the last without its end cell if that is a hit
            int from = j <= lastNear ? Math.max(breaks[j], majorLast + 1) : breaks[j];
            int line = start + j * minorStride;
            for (; j < q; j++, line += minorStride) {
                int next = breaks[j + 1];
                int count = next - gap - from + 1;
                if (count > 0) {
                    missRun(line + from * majorStride, count, majorStride);
                    farCells += count;
                }
                from = next;
            }
            int count = breaks[q + 1] - gap - (farHit ? 1 : 0) - from + 1;
            if (count > 0) {
                missRun(line + from * majorStride, count, majorStride);
                farCells += count;
            }
        }
        return farCells;
    }

    /**
     * Sets the window bits of the runs {@code 0 .. lastNear} while they lie in the window's major range; returns
     * the first run that leaves it, or {@code lastNear + 1}. {@code up}, whether the major offsets grow along the
     * beam, is a constant at each call, so C2 compiles the loop once for each direction, without the products and
     * the ordering of the two ends per run (DESIGN NOTE: 93.5-95.8 against 100.9-103.5 ms a log exact, 87.1-87.7
     * against 96.1-97.2 ms Bresenham, the jars in alternation, medians of 40; interleaved in one JVM, one loop
     * that tests the direction per run gained a third of that). Testing first whether the run leaves the window
     * (no minimum, no emptiness test): 71.9-73.0 against 76.3-78.3 ms exact, 71.8-72.8 against 74.2-75.1 ms
     * Bresenham. Then the run's start carried from the previous run, the partial run handled where it is found,
     * and, in {@code runs} and {@code applyWindow}, the far runs' addresses kept incrementally with the end cell's
     * test out of the loop and the bit loop counted: rounds of 30 logs interleaved in one JVM (2026-12-14), exact
     * 82.3, 66.6, 54.1, 66.3, 65.0, 65.8, 67.3 against 83.7, 69.1, 55.4, 68.7, 67.8, 68.2, 70.2 ms a log (the
     * machine's speed changed between rounds), Bresenham 63.3, 63.5, 62.1 against 65.9, 65.9, 66.0 ms. At 4.5-6.5
     * ns a run (timed by capping the near runs per beam) this loop is still the largest single cost; C2 keeps
     * several of its values in memory or in vector registers even when it is compiled alone. Keep it small: C2
     * does not inline a callee whose own compiled code exceeds InlineSmallCode (2500 bytes); a build whose loop it
     * compiled out of line (the direction no longer a constant) took 93 ms a log in one JVM, 80 in another.
     */
    private static int nearRuns(int[] breaks, int lastNear, int gap, int majorStart, int majorLast, long[] bits,
            int lineAt, int lineStep, boolean up) {
        // (every run has a cell: breaks[j] <= breaks[j + 1] - gap)
        int j = 0;
        int lo = 0;
        int line = lineAt;
        for (; j <= lastNear; j++) {
            int next = breaks[j + 1];
            int hi = next - gap;
            if (hi > majorLast) {
                // run j leaves the window: its part inside, if any
                if (lo <= majorLast) {
                    setRun(bits, line, majorStart, lo, majorLast, up);
                }
                break;
            }
            setRun(bits, line, majorStart, lo, hi, up);
            lo = next;
            line += lineStep;
        }
        return j;
    }

    /** Sets the bits of major offsets {@code [lo, hi]} from {@code majorStart}, growing or not, in one line. */
    private static void setRun(long[] bits, int line, int majorStart, int lo, int hi, boolean up) {
        if (up) {
            setBits(bits, line, majorStart + lo, majorStart + hi);
        } else {
            setBits(bits, line, majorStart - hi, majorStart - lo);
        }
    }

    /**
     * A miss in {@code count} cells from {@code from}, {@code stride} apart (cells outside the window). A miss only
     * lowers a value within the bounds (fl is monotone), so only the lower bound is tested; likewise only the upper
     * one for a hit.
     */
    private void missRun(int from, int count, int stride) {
        float[] lo = logOdds;
        float d = miss;
        float lower = min;
        for (int i = 0, k = from; i < count; i++, k += stride) {
            float l = lo[k] + d;
            lo[k] = l < lower ? lower : l;
        }
    }

    /**
     * A miss in the cell {@code (row, col)} inside the grid: a bit in the window, else an update.
     */
    private void missCell(int row, int col) {
        if (inWindow(row, col)) {
            setBits(missBits, (row - wr0) * wpr, col - wc0, col - wc0);
        } else {
            missRun(row * geometry.cols() + col, 1, 1);
            far++;
        }
    }

    private boolean inWindow(int row, int col) {
        return row >= wr0 && row <= wr1 && col >= wc0 && col <= wc1;
    }

    /**
     * Transposes a 64 x 64 bit matrix in place: bit j of {@code a[i]} goes to bit i of {@code a[j]} (six rounds of
     * swapping blocks, Hacker's Delight 7-3).
     */
    private static void transpose(long[] a) {
        long m = 0x00000000FFFFFFFFL;
        for (int j = 32; j != 0; j >>>= 1, m ^= m << j) {
            for (int k = 0; k < 64; k = ((k | j) + 1) & ~j) {
                long t = ((a[k] >>> j) ^ a[k | j]) & m;
                a[k | j] ^= t;
                a[k] ^= t << j;
            }
        }
    }

    /** Sets the bits {@code [from, to]} of the window row that starts at word {@code at}. */
    private static void setBits(long[] bits, int at, int from, int to) {
        int w0 = at + (from >>> 6);
        int w1 = at + (to >>> 6);
        // (shift counts are taken mod 64: ~to is 63 - to mod 64)
        long first = -1L << from;
        long last = -1L >>> ~to;
        if (w0 == w1) {
            bits[w0] |= first & last;
            return;
        }
        bits[w0] |= first;
        for (int w = w0 + 1; w < w1; w++) {
            bits[w] = -1L;
        }
        bits[w1] |= last;
    }

    /**
     * Applies the hits, each cell once, and the window's misses in raster order (where a beam passed and none
     * ended); clears the window's bits.
     *
     * <p>DESIGN NOTE: the column-major bits are folded in by transposing 64 x 64 blocks: Bresenham 78-85 ms a log
     * against 86-95 ms with a scattered OR per bit, exact unchanged (85-91 against 84-88 ms); blocks with fewer
     * than {@link #SPARSE_BLOCK} bits (about the cost of a transpose) still take an OR per bit: Bresenham medians
     * 119-123 against 124-127 ms on a busier machine, three pairs (400 bits: 121-124 ms). A word of 64 misses
     * takes one loop over consecutive values, others one bit at a time (the loop's exit mispredicts once a word).
     * Runs of ones across a whole row, one loop each, were slower for
     * Bresenham, whose 8-connected lines leave holes that cut the rows into short runs: 106-126 ms against 106 ms
     * a log (exact 102-110 against 113-116 ms; medians of 40 in alternation on the loaded machine).
     *
     * @return the updates made in the window and by the hits
     */
    private int applyWindow() {
        float[] lo = logOdds;
        long[] misses = missBits;
        int cols = geometry.cols();
        float lower = min;
        float upper = max;
        int updates = 0;
        // the column-major bits into the row-major ones, by 64 x 64 blocks
        long[] columns = columnBits;
        long[] t = block;
        int width = wc1 - wc0 + 1;
        int height = wr1 - wr0 + 1;
        for (int v = 0; v < wpr; v++) {
            int blockCols = Math.min(64, width - (v << 6));
            for (int w = 0; w < wpc; w++) {
                int bits = 0;
                for (int i = 0, k = (v << 6) * wpc + w; i < blockCols; i++, k += wpc) {
                    long x = columns[k];
                    columns[k] = 0;
                    t[i] = x;
                    bits += Long.bitCount(x);
                }
                if (bits < SPARSE_BLOCK) {
                    // few bits: one OR each
                    for (int i = 0; i < blockCols; i++) {
                        long bit = 1L << i;
                        for (long x = t[i]; x != 0; x &= x - 1) {
                            misses[((w << 6) + Long.numberOfTrailingZeros(x)) * wpr + v] |= bit;
                        }
                    }
                    continue;
                }
                Arrays.fill(t, blockCols, 64, 0L);
                transpose(t);
                int blockRows = Math.min(64, height - (w << 6));
                for (int i = 0, k = (w << 6) * wpr + v; i < blockRows; i++, k += wpr) {
                    misses[k] |= t[i];
                }
            }
        }
        // the hits first, each cell once: a hit in the window takes its bit
        for (int k = 0; k < hits; k++) {
            long b = touchedBits[k];
            if (b >= 0) {
                long mask = 1L << b;
                int word = (int) (b >>> 6);
                if ((misses[word] & mask) == 0) {
                    continue;
                }
                misses[word] &= ~mask;
            }
            int c = touched[k];
            float l = lo[c] + hit;
            lo[c] = l > upper ? upper : l;
            updates++;
        }
        for (int r = wr0, k = 0; r <= wr1; r++) {
            int base = r * cols + wc0;
            for (int w = 0; w < wpr; w++, k++) {
                long m = misses[k];
                if (m == 0) {
                    continue;
                }
                misses[k] = 0;
                int count = Long.bitCount(m);
                updates += count;
                int at = base + (w << 6);
                if (m == -1L) {
                    // a word of misses (most words near the sensor): one loop over 64 consecutive values
                    missRun(at, 64, 1);
                } else {
                    for (int b = 0; b < count; b++, m &= m - 1) {
                        int c = at + Long.numberOfTrailingZeros(m);
                        float l = lo[c] + miss;
                        lo[c] = l < lower ? lower : l;
                    }
                }
            }
        }
        return updates;
    }

    /**
     * The least angle between two beams' directions, radians: {@code |increment|} or, if the beams go round more
     * than half a turn, the gap between the last and the first, less the rounding of the angles; 0 if two beams may
     * point the same way; {@code pi} for a single beam.
     *
     * @param increment the angle between consecutive beams
     * @param beams     the number of beams
     * @param angles    a bound on the magnitude of every beam angle computed
     * @return the separation
     */
    static double separation(double increment, int beams, double angles) {
        if (beams <= 1) {
            return Math.PI;
        }
        double inc = Math.abs(increment);
        double gap = 2 * Math.PI - (beams - 1) * inc;
        return Math.max(0, Math.min(Math.min(inc, gap), Math.PI) - 16 * Math.ulp(angles) - 1e-12);
    }

    /**
     * The radius around the start cell outside which two beams of a scan that are {@code separation} apart share
     * no cell, in cells (Chebyshev): a cell outside it has its nearest point (exact) or its centre beyond that of
     * the start cell (Bresenham) farther than H from the start. Exact: a visited cell contains a point of the beam,
     * so the beam crosses the disc of radius {@code sqrt(2) / 2} round its centre, at distance {@code D >= H}: two
     * beams through it differ by at most {@code 2 asin(r / D)}, {@code r} the radius plus a slack of 0.02 cells for
     * the rounding of end points and crossings (coordinates within {@link #MAX_COORDINATE}). Bresenham: a cell's
     * centre lies within 0.5 of the line between the start and end cells' centres, whose direction is off the beam's
     * by at most {@code asin(sqrt(2) / (D - 0.5))} at centre distance D along it: no sharing if
     * {@code separation > 2 asin((sqrt(2) + e) / (D - 0.5)) + 2 asin((0.5 + e) / D)}.
     *
     * @param separation the least angle between beams, radians
     * @param bresenham  the traversal
     * @return the radius, or a huge value if there is none below 2^30
     */
    static long nearRadius(double separation, boolean bresenham) {
        long none = Long.MAX_VALUE / 4;
        double e = 0.02;
        if (!(separation > 1e-7)) {
            return none;
        }
        if (!bresenham) {
            double h = (Math.sqrt(0.5) + e) / Math.sin(separation / 2);
            return h < 0x1p30 ? (long) h + 2 : none;
        }
        double h = Math.ceil((2 * Math.sqrt(2) + 1 + 4 * e) / separation);
        for (int k = 0; k < 64 && h < 0x1p30; k++, h++) {
            double d = h + 1;
            if (d - 0.5 > Math.sqrt(2) + e && 2 * Math.asin((Math.sqrt(2) + e) / (d - 0.5))
                    + 2 * Math.asin((0.5 + e) / d) < separation) {
                return (long) h + 1;
            }
        }
        return none;
    }

    private float value(int i) {
        float l = logOdds[i];
        return unknown(l) ? 0f : l;
    }

    private static boolean unknown(float l) {
        return Float.floatToRawIntBits(l) == UNKNOWN_BITS;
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
        // the new floats beside the old ones must fit the heap, or the allocation fails (the heap's maximum less
        // the old grid: what else is in use may be garbage, so is not counted)
        long room = Runtime.getRuntime().maxMemory() - 4L * logOdds.length;
        if (4 * rows * cols > room) {
            throw new IllegalStateException("a growing grid would need " + rows + " x " + cols + " cells at "
                    + res + " m to hold the scans, " + 4 * rows * cols / (1 << 20) + " MiB, more than the "
                    + room / (1 << 20) + " MiB of heap left beside it; use a coarser resolution, a preset grid, or "
                    + "more heap");
        }
        GridGeometry grown = new GridGeometry((int) rows, (int) cols, res, new Pose2D(
                geometry.origin().x() + newC0 * res, geometry.origin().y() + newR0 * res, 0.0));
        float[] values = new float[grown.cellCount()];
        if (empty) {
            Arrays.fill(values, UNKNOWN);
        } else {
            // the old cells at (top, left), each new cell written once: unknown round them
            int top = (int) -newR0;
            int left = (int) -newC0;
            int width = (int) cols;
            int oldCols = geometry.cols();
            Arrays.fill(values, 0, top * width, UNKNOWN);
            for (int r = 0; r < geometry.rows(); r++) {
                int at = (top + r) * width;
                Arrays.fill(values, at, at + left, UNKNOWN);
                System.arraycopy(logOdds, r * oldCols, values, at + left, oldCols);
                Arrays.fill(values, at + left + oldCols, at + width, UNKNOWN);
            }
            Arrays.fill(values, (top + geometry.rows()) * width, values.length, UNKNOWN);
        }
        geometry = grown;
        logOdds = values;
        empty = false;
    }

    /**
     * A preset copy cut to the box of the observed cells plus {@code marginCells} unobserved cells on every side
     * (beyond this grid's edges too), with the same cells at the same world positions (the origin moves by whole
     * cells, along the yaw). A growing grid keeps up to half its size as unobserved margin (it grows geometrically);
     * this drops it. A grid with no observed cell gives a 1 x 1 copy of its cell (0, 0), with the margin round it.
     * O(cells).
     *
     * @param marginCells unobserved cells to keep round the box, {@code >= 0}
     * @return the copy
     * @throws IllegalArgumentException if marginCells is negative, or the copy would have more than
     *                                  {@link GridGeometry#MAX_CELLS} cells
     */
    public LogOddsGrid trimmed(int marginCells) {
        if (marginCells < 0) {
            throw new IllegalArgumentException("margin must be >= 0 cells, got " + marginCells);
        }
        int rows = geometry.rows();
        int cols = geometry.cols();
        int r0 = rows;
        int r1 = -1;
        int c0 = cols;
        int c1 = -1;
        for (int r = 0; r < rows; r++) {
            int offset = r * cols;
            for (int c = 0; c < cols; c++) {
                if (!unknown(logOdds[offset + c])) {
                    c0 = Math.min(c0, c);
                    c1 = Math.max(c1, c);
                    r0 = Math.min(r0, r);
                    r1 = r;
                }
            }
        }
        if (r1 < 0) {
            r0 = 0;
            r1 = 0;
            c0 = 0;
            c1 = 0;
        }
        long top = (long) r0 - marginCells;
        long left = (long) c0 - marginCells;
        long height = (long) r1 + marginCells - top + 1;
        long width = (long) c1 + marginCells - left + 1;
        if (height > Integer.MAX_VALUE || width > Integer.MAX_VALUE || height * width > GridGeometry.MAX_CELLS) {
            throw new IllegalArgumentException("a margin of " + marginCells + " cells makes " + height + " x " + width
                    + " cells, more than " + GridGeometry.MAX_CELLS);
        }
        double res = geometry.resolution();
        Pose2D o = geometry.origin();
        double cos = Math.cos(o.yaw());
        double sin = Math.sin(o.yaw());
        double dx = left * res;
        double dy = top * res;
        GridGeometry cut = new GridGeometry((int) height, (int) width, res, new Pose2D(
                o.x() + (o.yaw() == 0.0 ? dx : cos * dx - sin * dy),
                o.y() + (o.yaw() == 0.0 ? dy : sin * dx + cos * dy), o.yaw()));
        LogOddsGrid copy = new LogOddsGrid(cut, model, false);
        // the rows and columns of this grid inside the copy
        int fromRow = (int) Math.max(0, top);
        int toRow = (int) Math.min(rows - 1L, top + height - 1);
        int fromCol = (int) Math.max(0, left);
        int toCol = (int) Math.min(cols - 1L, left + width - 1);
        for (int r = fromRow; r <= toRow; r++) {
            System.arraycopy(logOdds, r * cols + fromCol, copy.logOdds, (int) ((r - top) * width + (fromCol - left)),
                    toCol - fromCol + 1);
        }
        return copy;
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
            if (unknown(l)) {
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
            codes[i] = (byte) (unknown(l) ? CellState.UNKNOWN.code() : l >= 0 ? CellState.OCCUPIED.code()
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
            v[i] = unknown(l) ? (byte) -1 : (byte) Math.round(100 * SensorModel.probability(l));
        }
        return OccupancyValues.of(geometry, v);
    }
}
