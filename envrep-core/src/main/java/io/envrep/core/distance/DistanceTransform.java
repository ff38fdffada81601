package io.envrep.core.distance;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.internal.DistanceKernels;
import java.util.Objects;

/**
 * Computes {@link DistanceField}s: the distance from every cell centre to the nearest obstacle cell centre.
 *
 * <p>Which cells are obstacles: {@link CellState#OCCUPIED} cells, and {@link CellState#UNKNOWN} cells when
 * {@link Options#unknownCells()} is {@link UnknownCells#OCCUPIED} (the default). This is scipy's convention with
 * the obstacles as the zero ("background") cells: {@code distance_transform_edt(grid != OCCUPIED)}.
 *
 * <p>Algorithms: {@link DistanceMetric#EUCLIDEAN} is the exact separable transform of Meijster, Roerdink and
 * Hesselink (2000) on integer squared distances; Manhattan (4-neighbour) is separable too (each row's distance to
 * its nearest obstacle, then a sweep up and one down the columns); chessboard (8-neighbour) uses a two-pass raster
 * scan (Rosenfeld and Pfaltz 1966). All are exact and O(rows * cols) time; the field takes 4 bytes per cell (while
 * it is computed, Euclidean also keeps 3 ints for every place where a run of obstacles ends along a column:
 * 0.25-1 % of the cells of the office maps, at most half of them; Manhattan a bit per cell and 4 ints per column).
 * Euclidean runs in bands of rows and Manhattan in strips of columns on a pool when {@link Options#parallelism()}
 * gives one (Manhattan on at most one worker per 2^20 cells), with results identical to the sequential ones.
 *
 * <p>Use the static {@link #compute(OccupancyGrid)} for the defaults, or {@link #of(Options)} for a configured
 * instance.
 */
public final class DistanceTransform {

    /**
     * Options of a transform.
     *
     * @param metric       the distance metric
     * @param unknownCells how unknown cells count
     * @param parallelism  where the kernel runs (the Euclidean kernel in bands of rows and the Manhattan kernel in
     *                     strips of columns on a pool; the chessboard kernel is sequential)
     */
    public record Options(DistanceMetric metric, UnknownCells unknownCells, Parallelism parallelism) {

        /** Euclidean, unknown cells are obstacles, sequential. */
        public static final Options DEFAULT = new Options(DistanceMetric.EUCLIDEAN, UnknownCells.OCCUPIED,
                Parallelism.sequential());

        /**
         * Validates the options.
         *
         * @param metric       the distance metric
         * @param unknownCells how unknown cells count
         * @param parallelism  where the kernel runs
         * @throws NullPointerException if an option is null
         */
        public Options {
            Objects.requireNonNull(metric, "metric");
            Objects.requireNonNull(unknownCells, "unknownCells");
            Objects.requireNonNull(parallelism, "parallelism");
        }

        /**
         * These options with unknown cells counted another way.
         *
         * @param rule how unknown cells count
         * @return the options
         */
        public Options withUnknownCells(UnknownCells rule) {
            return new Options(metric, rule, parallelism);
        }

        /**
         * These options run elsewhere.
         *
         * @param where where the kernel runs
         * @return the options
         */
        public Options withParallelism(Parallelism where) {
            return new Options(metric, unknownCells, where);
        }

        /**
         * The default options with another metric.
         *
         * @param metric the metric
         * @return the options
         */
        public static Options of(DistanceMetric metric) {
            return new Options(metric, UnknownCells.OCCUPIED, Parallelism.sequential());
        }
    }

    private final Options options;

    private DistanceTransform(Options options) {
        this.options = Objects.requireNonNull(options, "options");
    }

    /**
     * A transform with the given options.
     *
     * @param options the options
     * @return the transform
     */
    public static DistanceTransform of(Options options) {
        return new DistanceTransform(options);
    }

    /**
     * The exact Euclidean distance field of a grid, unknown cells counted as obstacles.
     *
     * @param grid the grid; not modified
     * @return the field
     * @throws IllegalArgumentException if the grid is too large for exact squared distances in an int
     */
    public static DistanceField compute(OccupancyGrid grid) {
        return of(Options.DEFAULT).apply(grid);
    }

    /**
     * The distance field of a grid under this transform's options.
     *
     * @param grid the grid; not modified
     * @return the field
     * @throws IllegalArgumentException if the metric is Euclidean and {@code (rows-1)^2 + (cols-1)^2} exceeds
     *                                  {@code Integer.MAX_VALUE}, or Manhattan and {@code rows + cols} exceeds
     *                                  {@code 2^29} (checked before anything is allocated)
     */
    public DistanceField apply(OccupancyGrid grid) {
        Objects.requireNonNull(grid, "grid");
        GridGeometry g = grid.geometry();
        DistanceKernels.requireFits(options.metric(), g.rows(), g.cols());
        int[] out = DistanceKernels.transform(options.metric(), grid.codesView(), g.rows(), g.cols(),
                DistanceKernels.seedFlags(options.unknownCells(), true), options.parallelism().pool().orElse(null));
        return new DistanceField(g, options.metric(), out, null);
    }

    /**
     * The Euclidean distance field with its feature transform: for every cell one nearest obstacle cell, like
     * {@code scipy.ndimage.distance_transform_edt(..., return_indices=True)}. Costs 4 more bytes per cell.
     *
     * @param grid the grid; not modified
     * @return the field, with {@link DistanceField#nearestObstacle} available
     * @throws IllegalArgumentException if the metric of these options is not Euclidean, or the grid is too large
     */
    public DistanceField applyWithFeatures(OccupancyGrid grid) {
        Objects.requireNonNull(grid, "grid");
        if (options.metric() != DistanceMetric.EUCLIDEAN) {
            throw new IllegalArgumentException("the feature transform needs the EUCLIDEAN metric, got "
                    + options.metric());
        }
        GridGeometry g = grid.geometry();
        int[] out = new int[g.cellCount()];
        int[] features = new int[g.cellCount()];
        DistanceKernels.requireEuclideanFits(g.rows(), g.cols());
        DistanceKernels.squaredEuclidean(grid.codesView(), g.rows(), g.cols(),
                DistanceKernels.seedFlags(options.unknownCells(), true), out, features,
                options.parallelism().pool().orElse(null));
        return new DistanceField(g, options.metric(), out, features);
    }

    /**
     * The options of this transform.
     *
     * @return the options
     */
    public Options options() {
        return options;
    }
}
