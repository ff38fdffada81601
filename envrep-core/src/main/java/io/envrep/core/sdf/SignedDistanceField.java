package io.envrep.core.sdf;

import io.envrep.core.distance.DistanceMetric;
import io.envrep.core.distance.DistanceTransform;
import io.envrep.core.distance.UnknownCells;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.internal.DistanceKernels;
import io.envrep.core.grid.Cell;
import io.envrep.core.grid.WorldPoint;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.concurrent.ForkJoinPool;

/**
 * An immutable signed distance field in the CENTER convention of the seed lab, scipy and MATLAB {@code bwdist}:
 * in a free cell, + the distance from its centre to the nearest obstacle cell centre; in an obstacle cell, − the
 * distance from its centre to the nearest free cell centre. There is no zero level: every value is at least one
 * cell in magnitude. A grid with no obstacle gives {@code +Infinity} everywhere, a grid with no free cell
 * {@code -Infinity} everywhere.
 *
 * <p>Obstacles are {@link io.envrep.core.grid.CellState#OCCUPIED} cells, and
 * {@link io.envrep.core.grid.CellState#UNKNOWN} ones unless {@link UnknownCells#FREE} is asked for. Storage: one
 * {@code int} per cell, the signed exact squared distance in cells ({@link DistanceMetric#EUCLIDEAN}) or the signed
 * distance in cells (brushfire metrics).
 *
 * <p>Equivalent seed/scipy computation (metres):
 * {@code sdf = edt(free) * res; sdf[occ] = -(edt(occ) * res)[occ]} with
 * {@code edt = scipy.ndimage.distance_transform_edt}. O(rows * cols) time: the two transforms row by row in one
 * pass into the one field for the CENTER convention with the Euclidean metric, two transforms into two fields
 * otherwise (4 more bytes per cell while they are computed). Safe to query from many threads.
 */
public final class SignedDistanceField {

    private static final int PLUS_INFINITY = Integer.MAX_VALUE;
    private static final int MINUS_INFINITY = Integer.MIN_VALUE;

    private final GridGeometry geometry;
    private final DistanceMetric metric;
    private final SdfConvention convention;
    private final int[] signedValues;

    private SignedDistanceField(GridGeometry geometry, DistanceMetric metric, SdfConvention convention,
            int[] signedValues) {
        this.geometry = geometry;
        this.metric = metric;
        this.convention = convention;
        this.signedValues = signedValues;
    }

    /**
     * The exact Euclidean SDF of a grid, unknown cells counted as obstacles.
     *
     * @param grid the grid; not modified
     * @return the field
     */
    public static SignedDistanceField compute(OccupancyGrid grid) {
        return compute(grid, DistanceTransform.Options.DEFAULT);
    }

    /**
     * The SDF of a grid with the given metric and unknown-cell rule, in the CENTER convention.
     *
     * @param grid    the grid; not modified
     * @param options metric, unknown-cell rule and parallelism
     * @return the field
     * @throws IllegalArgumentException if the grid is too large for the metric's exact integer storage
     */
    public static SignedDistanceField compute(OccupancyGrid grid, DistanceTransform.Options options) {
        return compute(grid, options, SdfConvention.CENTER);
    }

    /**
     * The SDF of a grid in a convention.
     *
     * @param grid       the grid; not modified
     * @param options    metric, unknown-cell rule and parallelism
     * @param convention CENTER (cell centre to cell centre) or BOUNDARY (cell centre to cell border)
     * @return the field
     * @throws IllegalArgumentException if BOUNDARY is asked with a metric other than Euclidean, or the grid is too
     *                                  large for exact integer storage
     */
    public static SignedDistanceField compute(OccupancyGrid grid, DistanceTransform.Options options,
            SdfConvention convention) {
        Objects.requireNonNull(grid, "grid");
        Objects.requireNonNull(options, "options");
        Objects.requireNonNull(convention, "convention");
        if (convention == SdfConvention.BOUNDARY && options.metric() != DistanceMetric.EUCLIDEAN) {
            throw new IllegalArgumentException("the BOUNDARY convention needs the EUCLIDEAN metric, got "
                    + options.metric());
        }
        GridGeometry g = grid.geometry();
        byte[] codes = grid.codesView();
        boolean[] obstacle = DistanceKernels.seedFlags(options.unknownCells(), true);
        boolean[] free = DistanceKernels.seedFlags(options.unknownCells(), false);
        ForkJoinPool pool = options.parallelism().pool().orElse(null);
        if (convention == SdfConvention.BOUNDARY) {
            DistanceKernels.requireBorderFits(g.rows(), g.cols());
        } else {
            DistanceKernels.requireFits(options.metric(), g.rows(), g.cols());
        }
        // Outside: distance from non-obstacle cells to the obstacles; inside: from obstacles to non-obstacles.
        int[] out = new int[g.cellCount()];
        if (convention == SdfConvention.CENTER && options.metric() == DistanceMetric.EUCLIDEAN) {
            // both transforms row by row in one pass, no second field
            int unseeded = DistanceKernels.signedSquaredEuclidean(codes, g.rows(), g.cols(), obstacle, free, out,
                    pool);
            if (unseeded >= 0) {
                java.util.Arrays.fill(out, unseeded == 0 ? PLUS_INFINITY : MINUS_INFINITY);
            }
            return new SignedDistanceField(g, options.metric(), convention, out);
        }
        int[] in = new int[g.cellCount()];
        if (convention == SdfConvention.BOUNDARY) {
            DistanceKernels.quadrupledSquaredBorder(codes, g.rows(), g.cols(), obstacle, out, pool);
            DistanceKernels.quadrupledSquaredBorder(codes, g.rows(), g.cols(), free, in, pool);
        } else {
            DistanceKernels.transform(options.metric(), codes, g.rows(), g.cols(), obstacle, out, pool);
            DistanceKernels.transform(options.metric(), codes, g.rows(), g.cols(), free, in, pool);
        }
        // Each transform is 0 exactly on its own seeds and positive elsewhere, and the two seed sets are
        // complements: so out - in is +outside on non-obstacles and -inside on obstacles (one loop, no code
        // lookups). All obstacles: the inside transform has no seed (NO_SEED everywhere); no obstacle: out is
        // NO_SEED = PLUS_INFINITY and in is 0.
        if (in[0] == DistanceKernels.NO_SEED) {
            java.util.Arrays.fill(out, MINUS_INFINITY);
        } else {
            for (int i = 0; i < out.length; i++) {
                out[i] -= in[i];
            }
        }
        return new SignedDistanceField(g, options.metric(), convention, out);
    }

    /**
     * The frame of the field.
     *
     * @return the geometry
     */
    public GridGeometry geometry() {
        return geometry;
    }

    /**
     * The metric of the field.
     *
     * @return the metric
     */
    public DistanceMetric metric() {
        return metric;
    }

    /**
     * The convention of the field.
     *
     * @return CENTER or BOUNDARY
     */
    public SdfConvention convention() {
        return convention;
    }

    /**
     * A non-negative distance in cells on the scale of {@link #storedValuesView()}: squared for the Euclidean
     * CENTER field, four times squared for BOUNDARY, unchanged for the brushfire metrics. Lets kernels compare
     * stored integers with a threshold without square roots.
     *
     * @param cells a distance in cells, {@code >= 0}
     * @return the same distance on the stored scale
     */
    public double storedScaleOf(double cells) {
        if (metric != DistanceMetric.EUCLIDEAN) {
            return cells;
        }
        return convention == SdfConvention.BOUNDARY ? 4 * cells * cells : cells * cells;
    }

    /**
     * The signed distance in metres: {@code ±sqrt(squared cells) * resolution} (Euclidean) or
     * {@code ±cells * resolution} (brushfire), computed in double exactly as the seed lab computes it.
     *
     * @param row row index
     * @param col column index
     * @return the signed distance in metres, or ±Infinity (no obstacle / no free cell in the grid)
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public double signedDistanceMeters(int row, int col) {
        return metersOf(signedValues[geometry.index(row, col)]);
    }

    /**
     * The signed distance in cells.
     *
     * @param row row index
     * @param col column index
     * @return the signed distance in cells, or ±Infinity
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public double signedDistanceCells(int row, int col) {
        return cellsOf(signedValues[geometry.index(row, col)]);
    }

    /**
     * The exact squared distance in cells with the sign of the field ({@code sign(sdf) * sdf^2} in cells); for the
     * BOUNDARY convention four times that (so that it stays an integer).
     *
     * @param row row index
     * @param col column index
     * @return the signed squared distance; {@code Long.MAX_VALUE} / {@code Long.MIN_VALUE} for ±Infinity
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public long signedSquaredDistanceCells(int row, int col) {
        int v = signedValues[geometry.index(row, col)];
        if (v == PLUS_INFINITY) {
            return Long.MAX_VALUE;
        }
        if (v == MINUS_INFINITY) {
            return Long.MIN_VALUE;
        }
        if (metric == DistanceMetric.EUCLIDEAN) {
            // BOUNDARY stores 4 d^2; d^2 in cells can then be a multiple of 1/4, so report the stored integer
            return v;
        }
        return v < 0 ? -((long) v * v) : (long) v * v;
    }

    /**
     * All signed distances in metres, row-major (the seed lab's {@code sdf} array).
     *
     * @return a new array of {@code cellCount()} values
     */
    public double[] toMetersArray() {
        double[] m = new double[signedValues.length];
        for (int i = 0; i < m.length; i++) {
            m[i] = metersOf(signedValues[i]);
        }
        return m;
    }

    /**
     * The signed distance in metres of the cell that contains a world point (nearest-cell lookup).
     *
     * @param point a world point
     * @return the value, or empty if the point is outside the grid
     */
    public OptionalDouble signedDistanceAt(WorldPoint point) {
        Optional<Cell> c = geometry.worldToCell(Objects.requireNonNull(point, "point"));
        return c.isEmpty() ? OptionalDouble.empty()
                : OptionalDouble.of(signedDistanceMeters(c.get().row(), c.get().col()));
    }

    /**
     * The signed distance in metres at a world point, interpolated bilinearly between the four surrounding cell
     * centres (clamped to the outermost centres at the grid's edges). Infinite fields give their infinity.
     *
     * @param point a world point
     * @return the value, or empty if the point is outside the grid
     */
    public OptionalDouble interpolatedSignedDistanceAt(WorldPoint point) {
        double[] w = bilinear(point);
        if (w == null) {
            return OptionalDouble.empty();
        }
        return OptionalDouble.of(w[0]);
    }

    /**
     * The gradient of the bilinear interpolant at a world point, rotated into the world frame (the origin's yaw is
     * honoured). Where the interpolant is flat along an axis (at the clamped edges) that component is 0.
     *
     * @param point a world point
     * @return the gradient, or empty if the point is outside the grid or the field is infinite
     */
    public Optional<Gradient> gradientAt(WorldPoint point) {
        double[] w = bilinear(point);
        if (w == null || !Double.isFinite(w[0])) {
            return Optional.empty();
        }
        double yaw = geometry.origin().yaw();
        double cos = Math.cos(yaw);
        double sin = Math.sin(yaw);
        return Optional.of(new Gradient(cos * w[1] - sin * w[2], sin * w[1] + cos * w[2]));
    }

    /**
     * A guaranteed lower bound on the distance in metres from a world point to the obstacle cells, by the seed's
     * 1-Lipschitz proposition: {@code sdf(c) - |p - c|} for the cell c containing p. For the CENTER convention the
     * obstacles are the obstacle cell centres; for BOUNDARY, the obstacle cell squares. The bound is at most
     * {@code 2 |p - c| <= √2 · resolution} below the true distance (one cell diagonal).
     *
     * @param point a world point
     * @return the bound, {@code -Infinity} outside the grid (unknown space is not safe), a negative value in an
     *         obstacle cell, {@code +Infinity} when the grid has no obstacle
     * @throws IllegalStateException for a MANHATTAN field, whose distances over-estimate and give no bound
     */
    public double clearanceLowerBoundAt(WorldPoint point) {
        requireLowerBounds();
        Optional<Cell> c = geometry.worldToCell(Objects.requireNonNull(point, "point"));
        if (c.isEmpty()) {
            return Double.NEGATIVE_INFINITY;
        }
        int row = c.get().row();
        int col = c.get().col();
        double value = signedDistanceMeters(row, col);
        if (value <= 0 || value == Double.POSITIVE_INFINITY) {
            return value;
        }
        WorldPoint centre = geometry.cellCenter(row, col);
        return value - Math.hypot(point.x() - centre.x(), point.y() - centre.y());
    }

    /**
     * Whether a disc robot of a radius centred at a world point is certainly clear of the obstacles:
     * {@code clearanceLowerBoundAt(point) >= radius} (touching counts as clear, as the seed's {@code sdf >= r}).
     * Conservative: it may call a barely clear point blocked, never a colliding one clear.
     *
     * @param point        a world point
     * @param radiusMeters the robot radius in metres, finite and {@code >= 0}
     * @return true if clear
     * @throws IllegalArgumentException if the radius is invalid
     * @throws IllegalStateException    for a MANHATTAN field
     */
    public boolean isFree(WorldPoint point, double radiusMeters) {
        requireRadius(radiusMeters);
        return clearanceLowerBoundAt(point) >= radiusMeters;
    }

    /**
     * A lower bound on the clearance (metres) along a polyline: the minimum of {@link #clearanceLowerBoundAt} at
     * points spaced at most half a cell apart, minus a quarter cell (the most the bound can drop between two
     * samples). So it is never above the true minimum clearance and at most {@code (√2 + 1/4) · resolution} below.
     *
     * @param polyline at least one world point
     * @return the bound, {@code -Infinity} if any part leaves the grid
     * @throws IllegalArgumentException if the polyline is empty
     * @throws IllegalStateException    for a MANHATTAN field
     */
    public double clearanceAlong(List<WorldPoint> polyline) {
        requirePolyline(polyline);
        double h = geometry.resolution() / 2;
        double min = clearanceLowerBoundAt(polyline.get(0));
        for (int i = 1; i < polyline.size(); i++) {
            WorldPoint a = polyline.get(i - 1);
            WorldPoint b = polyline.get(i);
            if (min == Double.NEGATIVE_INFINITY || geometry.worldToCell(b).isEmpty()) {
                // a part leaves the grid (the grid is convex, so a segment inside it has both ends inside): no need
                // to sample a segment that may be far longer than the grid
                return Double.NEGATIVE_INFINITY;
            }
            double length = Math.hypot(b.x() - a.x(), b.y() - a.y());
            int steps = (int) Math.ceil(length / h);
            for (int k = 1; k <= steps; k++) {
                double t = (double) k / steps;
                min = Math.min(min, clearanceLowerBoundAt(
                        new WorldPoint(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()))));
            }
        }
        return polyline.size() > 1 ? min - h / 2 : min;
    }

    /**
     * Whether a disc of a radius swept along a polyline is certainly clear, by sphere tracing: at a point p with
     * lower bound L(p) >= r every point within {@code L(p) - r} of p is clear too (1-Lipschitz), so the trace jumps
     * that far. Where the jump would be shorter than a thousandth of a cell the path is reported blocked. So the
     * check is conservative: it never calls a path that collides free; a path whose clearance bound comes within
     * {@code 0.001 * resolution} of the radius is called blocked, and since the bound is up to {@code √2 ·
     * resolution} below the true clearance, so may be a path that clears the radius by less than about a cell.
     *
     * @param polyline     at least one world point
     * @param radiusMeters the robot radius in metres, finite and {@code >= 0}
     * @return true if the whole swept disc is clear
     * @throws IllegalArgumentException if the polyline is empty or the radius invalid
     * @throws IllegalStateException    for a MANHATTAN field
     */
    public boolean isPathFree(List<WorldPoint> polyline, double radiusMeters) {
        requirePolyline(polyline);
        requireRadius(radiusMeters);
        double minStep = 1e-3 * geometry.resolution();
        if (clearanceLowerBoundAt(polyline.get(0)) < radiusMeters) {
            return false;
        }
        for (int i = 1; i < polyline.size(); i++) {
            WorldPoint a = polyline.get(i - 1);
            WorldPoint b = polyline.get(i);
            double length = Math.hypot(b.x() - a.x(), b.y() - a.y());
            double s = 0;
            while (s < length) {
                double t = s / length;
                double slack = clearanceLowerBoundAt(
                        new WorldPoint(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()))) - radiusMeters;
                if (slack < minStep) {
                    return false;
                }
                s += slack;
            }
            if (clearanceLowerBoundAt(b) < radiusMeters) {
                return false;
            }
        }
        return true;
    }

    /** {value, d/dgridX, d/dgridY} of the bilinear interpolant, or null outside the grid. */
    private double[] bilinear(WorldPoint point) {
        double[] g = geometry.worldToGrid(Objects.requireNonNull(point, "point"));
        double res = geometry.resolution();
        double fx = g[0] / res - 0.5;
        double fy = g[1] / res - 0.5;
        if (g[0] < 0 || g[1] < 0 || g[0] >= geometry.widthMeters() || g[1] >= geometry.heightMeters()) {
            return null;
        }
        int cols = geometry.cols();
        int rows = geometry.rows();
        double cx = Math.max(0, Math.min(cols - 1, fx));
        double cy = Math.max(0, Math.min(rows - 1, fy));
        int c0 = Math.min((int) Math.floor(cx), Math.max(0, cols - 2));
        int r0 = Math.min((int) Math.floor(cy), Math.max(0, rows - 2));
        int c1 = Math.min(c0 + 1, cols - 1);
        int r1 = Math.min(r0 + 1, rows - 1);
        double tx = c1 == c0 ? 0 : cx - c0;
        double ty = r1 == r0 ? 0 : cy - r0;
        double v00 = signedDistanceMeters(r0, c0);
        double v01 = signedDistanceMeters(r0, c1);
        double v10 = signedDistanceMeters(r1, c0);
        double v11 = signedDistanceMeters(r1, c1);
        if (!Double.isFinite(v00 + v01 + v10 + v11)) {
            return new double[] {isInfinitePositive() ? Double.POSITIVE_INFINITY : Double.NEGATIVE_INFINITY, 0, 0};
        }
        double bottom = v00 + tx * (v01 - v00);
        double top = v10 + tx * (v11 - v10);
        double value = bottom + ty * (top - bottom);
        boolean flatX = c1 == c0 || fx <= 0 || fx >= cols - 1;
        boolean flatY = r1 == r0 || fy <= 0 || fy >= rows - 1;
        double dgx = flatX ? 0 : ((v01 - v00) * (1 - ty) + (v11 - v10) * ty) / res;
        double dgy = flatY ? 0 : ((v10 - v00) * (1 - tx) + (v11 - v01) * tx) / res;
        return new double[] {value, dgx, dgy};
    }

    private boolean isInfinitePositive() {
        return signedValues[0] == PLUS_INFINITY;
    }

    private void requireLowerBounds() {
        if (metric == DistanceMetric.MANHATTAN) {
            throw new IllegalStateException("a MANHATTAN field over-estimates clearance and gives no safe bound; "
                    + "use EUCLIDEAN (or CHESSBOARD, which under-estimates)");
        }
    }

    private static void requireRadius(double radiusMeters) {
        if (!(radiusMeters >= 0) || !Double.isFinite(radiusMeters)) {
            throw new IllegalArgumentException("radius must be finite and >= 0 m, got " + radiusMeters);
        }
    }

    private static void requirePolyline(List<WorldPoint> polyline) {
        Objects.requireNonNull(polyline, "polyline");
        if (polyline.isEmpty()) {
            throw new IllegalArgumentException("polyline must have at least one point, got none");
        }
    }

    /**
     * The stored values for envrep's own kernels (inflation): signed squared cells (Euclidean) or signed cells;
     * {@code Integer.MAX_VALUE} / {@code Integer.MIN_VALUE} for ±Infinity. Callers must not modify it.
     *
     * @return the live storage array (read only by contract)
     */
    public int[] storedValuesView() {
        return signedValues;
    }

    private double cellsOf(int v) {
        if (v == PLUS_INFINITY) {
            return Double.POSITIVE_INFINITY;
        }
        if (v == MINUS_INFINITY) {
            return Double.NEGATIVE_INFINITY;
        }
        if (metric == DistanceMetric.EUCLIDEAN) {
            double d = v < 0 ? -Math.sqrt(-(double) v) : Math.sqrt(v);
            return convention == SdfConvention.BOUNDARY ? d / 2 : d;
        }
        return v;
    }

    private double metersOf(int v) {
        // Equal to the seed's -(edt * res) on obstacle cells: IEEE multiplication is symmetric in sign.
        return cellsOf(v) * geometry.resolution();
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof SignedDistanceField)) {
            return false;
        }
        SignedDistanceField f = (SignedDistanceField) o;
        return f.metric == metric && f.convention == convention && f.geometry.equals(geometry)
                && Arrays.equals(f.signedValues, signedValues);
    }

    @Override
    public int hashCode() {
        return Objects.hash(geometry, metric, convention, Arrays.hashCode(signedValues));
    }
}
