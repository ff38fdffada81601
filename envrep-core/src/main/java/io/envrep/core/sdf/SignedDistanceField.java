package io.envrep.core.sdf;

import io.envrep.core.distance.DistanceMetric;
import io.envrep.core.distance.DistanceTransform;
import io.envrep.core.distance.UnknownCells;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.internal.DistanceKernels;
import java.util.Arrays;
import java.util.Objects;
import java.util.concurrent.ForkJoinPool;

/**
 * An immutable signed distance field in the CENTER convention of the seed lab, scipy and MATLAB {@code bwdist}:
 * in a free cell, + the distance from its centre to the nearest obstacle cell centre; in an obstacle cell, − the
 * distance from its centre to the nearest free cell centre. There is no zero level: every value is at least one
 * cell in magnitude. A grid with no obstacle gives {@code +Infinity} everywhere, a grid with no free cell
 * {@code -Infinity} everywhere.
 *
 * <p>Obstacles are {@link io.envrep.core.grid.CellState#OCCUPIED} cells, and {@link io.envrep.core.grid.CellState#UNKNOWN} ones unless
 * {@link UnknownCells#FREE} is asked for. Storage: one {@code int} per cell, the signed exact squared distance in
 * cells ({@link DistanceMetric#EUCLIDEAN}) or the signed distance in cells (brushfire metrics).
 *
 * <p>Equivalent seed/scipy computation (metres):
 * {@code sdf = edt(free) * res; sdf[occ] = -(edt(occ) * res)[occ]} with
 * {@code edt = scipy.ndimage.distance_transform_edt}. O(rows * cols) time (two transforms). Safe to query from many
 * threads.
 */
public final class SignedDistanceField {

    private static final int PLUS_INFINITY = Integer.MAX_VALUE;
    private static final int MINUS_INFINITY = Integer.MIN_VALUE;

    private final GridGeometry geometry;
    private final DistanceMetric metric;
    private final int[] signedValues;

    private SignedDistanceField(GridGeometry geometry, DistanceMetric metric, int[] signedValues) {
        this.geometry = geometry;
        this.metric = metric;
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
     * The SDF of a grid with the given metric and unknown-cell rule.
     *
     * @param grid    the grid; not modified
     * @param options metric and unknown-cell rule
     * @return the field
     * @throws IllegalArgumentException if the grid is too large for the metric's exact integer storage
     */
    public static SignedDistanceField compute(OccupancyGrid grid, DistanceTransform.Options options) {
        Objects.requireNonNull(grid, "grid");
        Objects.requireNonNull(options, "options");
        GridGeometry g = grid.geometry();
        byte[] codes = grid.codesView();
        boolean[] obstacle = DistanceKernels.seedFlags(options.unknownCells(), true);
        // Outside: distance from non-obstacle cells to the obstacles; inside: from obstacles to non-obstacles.
        int[] out = new int[g.cellCount()];
        int[] in = new int[g.cellCount()];
        ForkJoinPool pool = options.parallelism().pool().orElse(null);
        DistanceKernels.transform(options.metric(), codes, g.rows(), g.cols(), obstacle, out, pool);
        DistanceKernels.transform(options.metric(), codes, g.rows(), g.cols(),
                DistanceKernels.seedFlags(options.unknownCells(), false), in, pool);
        for (int i = 0; i < out.length; i++) {
            if (obstacle[codes[i] & 0xFF]) {
                out[i] = in[i] == DistanceKernels.NO_SEED ? MINUS_INFINITY : -in[i];
            }
        }
        return new SignedDistanceField(g, options.metric(), out);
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
     * The exact squared distance in cells with the sign of the field ({@code sign(sdf) * sdf^2} in cells).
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
            return v < 0 ? -Math.sqrt(-(double) v) : Math.sqrt(v);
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
        return f.metric == metric && f.geometry.equals(geometry) && Arrays.equals(f.signedValues, signedValues);
    }

    @Override
    public int hashCode() {
        return Objects.hash(geometry, metric, Arrays.hashCode(signedValues));
    }
}
