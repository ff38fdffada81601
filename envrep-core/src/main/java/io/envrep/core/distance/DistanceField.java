package io.envrep.core.distance;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.Cell;
import io.envrep.core.grid.WorldPoint;
import java.util.Arrays;
import java.util.Objects;
import java.util.Optional;

/**
 * An immutable distance field: for every cell, the distance from its centre to the centre of the nearest obstacle
 * cell (0 on obstacle cells), under a {@link DistanceMetric}. When the grid has no obstacle at all every distance
 * is {@code +Infinity}.
 *
 * <p>Storage is one {@code int} per cell: the exact squared distance in cells for {@link DistanceMetric#EUCLIDEAN},
 * the distance in cells for the brushfire metrics. Metres are derived in double as
 * {@code sqrt(squared) * resolution}, exactly as {@code scipy.ndimage.distance_transform_edt(...) * resolution}.
 * Safe to query from many threads.
 */
public final class DistanceField {

    static final int INFINITE = Integer.MAX_VALUE;

    private final GridGeometry geometry;
    private final DistanceMetric metric;
    private final int[] values;
    private final int[] features;

    DistanceField(GridGeometry geometry, DistanceMetric metric, int[] values, int[] features) {
        this.geometry = geometry;
        this.metric = metric;
        this.values = values;
        this.features = features;
    }

    /**
     * Whether this field carries the feature transform (see {@link DistanceTransform#applyWithFeatures}).
     *
     * @return true if {@link #nearestObstacle} is available
     */
    public boolean hasFeatures() {
        return features != null;
    }

    /**
     * One nearest obstacle cell of a cell (the feature transform, like scipy's {@code return_indices}); ties are
     * broken deterministically.
     *
     * @param row row index
     * @param col column index
     * @return the nearest obstacle cell, or empty when the grid has no obstacle
     * @throws IllegalStateException     if the field was computed without features
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public Optional<Cell> nearestObstacle(int row, int col) {
        if (features == null) {
            throw new IllegalStateException("this field has no feature transform; compute it with "
                    + "DistanceTransform.applyWithFeatures");
        }
        int f = features[geometry.index(row, col)];
        return f < 0 ? Optional.empty() : Optional.of(new Cell(f / geometry.cols(), f % geometry.cols()));
    }

    /**
     * The whole feature transform as flat cell indices {@code row * cols + col} (row-major, like the field), for
     * algorithms that walk every cell; -1 everywhere when the grid has no obstacle. O(cells) copy.
     *
     * @return a new array, one nearest obstacle index per cell
     * @throws IllegalStateException if the field was computed without features
     */
    public int[] copyNearestObstacleIndices() {
        if (features == null) {
            throw new IllegalStateException("this field has no feature transform; compute it with "
                    + "DistanceTransform.applyWithFeatures");
        }
        return features.clone();
    }

    /**
     * The centre of the nearest obstacle cell of the cell containing a world point.
     *
     * @param point a world point
     * @return the obstacle cell centre in world coordinates, or empty if the point is outside the grid or the grid
     *         has no obstacle
     * @throws IllegalStateException if the field was computed without features
     */
    public Optional<WorldPoint> nearestObstacleCenter(WorldPoint point) {
        Optional<Cell> cell = geometry.worldToCell(point);
        if (cell.isEmpty()) {
            return Optional.empty();
        }
        return nearestObstacle(cell.get().row(), cell.get().col())
                .map(c -> geometry.cellCenter(c.row(), c.col()));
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
     * The metric the field was computed with.
     *
     * @return the metric
     */
    public DistanceMetric metric() {
        return metric;
    }

    /**
     * Whether the grid had no obstacle cell, so that every distance is infinite.
     *
     * @return true if every distance is {@code +Infinity}
     */
    public boolean isInfinite() {
        return values.length > 0 && values[0] == INFINITE;
    }

    /**
     * The squared distance in cells, exact: an integer for every metric.
     *
     * @param row row index
     * @param col column index
     * @return the squared distance in cells, or {@code Long.MAX_VALUE} when there is no obstacle
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public long squaredDistanceCells(int row, int col) {
        int v = values[geometry.index(row, col)];
        if (v == INFINITE) {
            return Long.MAX_VALUE;
        }
        return metric == DistanceMetric.EUCLIDEAN ? v : (long) v * v;
    }

    /**
     * The distance in cells.
     *
     * @param row row index
     * @param col column index
     * @return the distance in cells, {@code +Infinity} when there is no obstacle
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public double distanceCells(int row, int col) {
        return cellsOf(values[geometry.index(row, col)], metric);
    }

    /**
     * The distance in metres, {@code distanceCells * resolution}.
     *
     * @param row row index
     * @param col column index
     * @return the distance in metres, {@code +Infinity} when there is no obstacle
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public double distanceMeters(int row, int col) {
        return distanceCells(row, col) * geometry.resolution();
    }

    /**
     * A copy of the stored values: squared cells for {@link DistanceMetric#EUCLIDEAN}, cells otherwise;
     * {@code Integer.MAX_VALUE} for "no obstacle".
     *
     * @return a new row-major array
     */
    public int[] copyStoredValues() {
        return values.clone();
    }

    static double cellsOf(int stored, DistanceMetric metric) {
        if (stored == INFINITE) {
            return Double.POSITIVE_INFINITY;
        }
        return metric == DistanceMetric.EUCLIDEAN ? Math.sqrt(stored) : stored;
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof DistanceField)) {
            return false;
        }
        DistanceField f = (DistanceField) o;
        return f.metric == metric && f.geometry.equals(geometry) && Arrays.equals(f.values, values);
    }

    @Override
    public int hashCode() {
        return Objects.hash(geometry, metric, Arrays.hashCode(values));
    }
}
