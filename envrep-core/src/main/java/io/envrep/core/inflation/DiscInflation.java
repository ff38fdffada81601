package io.envrep.core.inflation;

import io.envrep.core.distance.DistanceTransform;
import io.envrep.core.distance.Parallelism;
import io.envrep.core.distance.UnknownCells;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.internal.DilationKernel;
import io.envrep.core.internal.GridAccess;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.sdf.SignedDistanceField;
import java.util.Objects;

/**
 * Inflates obstacles for a disc robot of radius r: the result marks every cell where the robot centred at the
 * cell centre would collide, i.e. {@code sdf < r} ({@link CollisionRule#OPEN}, the seed's rule) or
 * {@code sdf <= r} ({@link CollisionRule#CLOSED}). Other cells keep their state from the grid (free, or unknown
 * when unknown cells were counted as free in the SDF).
 *
 * <p>Exactness: the threshold is decided on the exact integer squared cell distances, not on
 * {@code sqrt(d2) * res} in floating point. The radius in cells {@code r / res} is snapped to the nearest integer
 * when it is within {@code 1e-9} relative of one, so 0.30 m at 0.05 m is exactly 6 cells (in double,
 * 0.30 / 0.05 = 5.999999999999999 and 6 * 0.05 = 0.30000000000000004, which would drop or keep every cell at
 * 6 cells by accident). For the seed lab this rule gives exactly the seed's results.
 *
 * <p>Conservative option: a cell-centre grid can move the true obstacle boundary by up to √2/2·Δ (the seed's
 * Problem 3); {@link Options#conservative()} adds that margin to r, so that every point whose true clearance is
 * below r is inside the inflated set. O(rows * cols) given the SDF.
 */
public final class DiscInflation {

    /** Relative tolerance for snapping {@code radius / resolution} to an integer number of cells. */
    static final double SNAP_TOLERANCE = 1e-9;

    /**
     * Options of an inflation.
     *
     * @param radiusMeters the robot radius in metres, finite and {@code >= 0}
     * @param rule         open ({@code sdf < r}) or closed ({@code sdf <= r})
     * @param conservative whether to add the √2/2·Δ discretisation margin to the radius
     */
    public record Options(double radiusMeters, CollisionRule rule, boolean conservative) {

        /**
         * Validates the options.
         *
         * @param radiusMeters the robot radius in metres
         * @param rule         open or closed collision rule
         * @param conservative whether to add the discretisation margin
         * @throws IllegalArgumentException if the radius is NaN, infinite or negative
         * @throws NullPointerException     if rule is null
         */
        public Options {
            if (!(radiusMeters >= 0) || !Double.isFinite(radiusMeters)) {
                throw new IllegalArgumentException("radius must be finite and >= 0 m, got " + radiusMeters);
            }
            Objects.requireNonNull(rule, "rule");
        }

        /**
         * The seed's rule for a radius: open, not conservative.
         *
         * @param radiusMeters the robot radius in metres
         * @return the options
         */
        public static Options ofRadius(double radiusMeters) {
            return new Options(radiusMeters, CollisionRule.OPEN, false);
        }
    }

    private DiscInflation() {
    }

    /**
     * Inflates a grid directly, with the seed's rule and unknown cells counted as obstacles.
     *
     * @param grid         the grid; not modified
     * @param radiusMeters the robot radius in metres
     * @return the inflated grid, identical to {@code inflate(grid, SignedDistanceField.compute(grid), radius)}
     * @throws IllegalArgumentException if the radius is invalid
     */
    public static OccupancyGrid inflate(OccupancyGrid grid, double radiusMeters) {
        return inflate(grid, Options.ofRadius(radiusMeters), UnknownCells.OCCUPIED);
    }

    /**
     * Inflates a grid directly, without a signed distance field when the disc is small. The result is identical
     * to {@code inflate(grid, SignedDistanceField.compute(grid, Options.of(EUCLIDEAN) with unknownCells), options)}.
     *
     * <p>DESIGN NOTE: for discs with at most {@link DilationKernel#MAX_DISTINCT_WIDTHS} distinct row half-widths
     * (radius up to about 60 cells; at most 8 bytes of scratch per cell) this runs the
     * bit-packed dilation kernel (64 cells per word: each row dilated horizontally per distinct half-width by
     * shift-or doubling, then OR-ed over the disc's rows), with no square roots. A first version that compared a
     * per-row byte distance against the half-width for every row offset ran 12-14x slower than OpenCV's
     * {@code cv2.dilate}; the measured comparison of this one is in {@code docs/benchmarks.md}. Larger discs go
     * through the exact EDT (8 bytes per cell).
     *
     * @param grid         the grid; not modified
     * @param options      radius, rule and margin
     * @param unknownCells whether unknown cells are obstacles
     * @return the inflated grid
     */
    public static OccupancyGrid inflate(OccupancyGrid grid, Options options, UnknownCells unknownCells) {
        return inflate(grid, options, unknownCells, Parallelism.sequential());
    }

    /**
     * Inflates a grid directly, like {@link #inflate(OccupancyGrid, Options, UnknownCells)}, with the kernel in
     * bands of rows on a pool when {@code parallelism} gives one (the dilation kernel, or the EDT for large discs).
     * The result is identical to the sequential one.
     *
     * @param grid         the grid; not modified
     * @param options      radius, rule and margin
     * @param unknownCells whether unknown cells are obstacles
     * @param parallelism  where the kernel runs
     * @return the inflated grid
     */
    public static OccupancyGrid inflate(OccupancyGrid grid, Options options, UnknownCells unknownCells,
            Parallelism parallelism) {
        Objects.requireNonNull(grid, "grid");
        Objects.requireNonNull(options, "options");
        Objects.requireNonNull(unknownCells, "unknownCells");
        Objects.requireNonNull(parallelism, "parallelism");
        double radiusCells = radiusCells(options.radiusMeters(), grid.geometry().resolution());
        if (options.conservative()) {
            radiusCells += Math.sqrt(0.5);
        }
        boolean closed = options.rule() == CollisionRule.CLOSED;
        int[] halfWidths = DilationKernel.halfWidths(radiusCells * radiusCells, closed);
        if (!DilationKernel.suits(halfWidths)) {
            SignedDistanceField sdf = SignedDistanceField.compute(grid,
                    DistanceTransform.Options.DEFAULT.withUnknownCells(unknownCells).withParallelism(parallelism));
            return inflate(grid, sdf, options);
        }
        GridGeometry g = grid.geometry();
        byte[] out = new byte[g.cellCount()];
        DilationKernel.dilate(grid.codesView(), g.rows(), g.cols(), unknownCells == UnknownCells.OCCUPIED, halfWidths,
                out, parallelism.pool().orElse(null));
        // the kernel writes only input codes and OCCUPIED: valid by construction
        return GridAccess.factory().grid(g, out);
    }

    /**
     * Inflates by a radius with the seed's rule ({@code sdf < r}).
     *
     * @param grid         the grid the SDF was computed from; not modified
     * @param sdf          its signed distance field
     * @param radiusMeters the robot radius in metres
     * @return the inflated grid
     * @throws IllegalArgumentException if the radius is invalid or the SDF's frame differs from the grid's
     */
    public static OccupancyGrid inflate(OccupancyGrid grid, SignedDistanceField sdf, double radiusMeters) {
        return inflate(grid, sdf, Options.ofRadius(radiusMeters));
    }

    /**
     * Inflates with the given options.
     *
     * @param grid    the grid the SDF was computed from; not modified
     * @param sdf     its signed distance field
     * @param options radius, rule and margin
     * @return the inflated grid: OCCUPIED where the disc collides, the grid's state elsewhere
     * @throws IllegalArgumentException if the SDF's frame differs from the grid's
     */
    public static OccupancyGrid inflate(OccupancyGrid grid, SignedDistanceField sdf, Options options) {
        Objects.requireNonNull(grid, "grid");
        Objects.requireNonNull(sdf, "sdf");
        Objects.requireNonNull(options, "options");
        if (!grid.geometry().equals(sdf.geometry())) {
            throw new IllegalArgumentException("sdf must have the grid's geometry " + grid.geometry() + ", got "
                    + sdf.geometry());
        }
        double radiusCells = radiusCells(options.radiusMeters(), grid.geometry().resolution());
        if (options.conservative()) {
            radiusCells += Math.sqrt(0.5);
        }
        boolean closed = options.rule() == CollisionRule.CLOSED;
        // Compare the stored integers with the radius on their own scale (squared, or linear for brushfire).
        double threshold = sdf.storedScaleOf(radiusCells);
        int[] values = sdf.storedValuesView();
        byte[] src = grid.codesView();
        byte[] dst = new byte[src.length];
        byte occupied = (byte) CellState.OCCUPIED.code();
        for (int i = 0; i < dst.length; i++) {
            int v = values[i];
            // Integer.MAX_VALUE is +Infinity (no obstacle anywhere): never a collision, whatever the radius.
            boolean collides = v != Integer.MAX_VALUE && (closed ? v <= threshold : v < threshold);
            dst[i] = collides ? occupied : src[i];
        }
        // input codes or OCCUPIED: valid by construction
        return GridAccess.factory().grid(grid.geometry(), dst);
    }

    /**
     * The radius in cells, snapped to an integer when {@code r / res} is within {@link #SNAP_TOLERANCE} relative
     * of one.
     *
     * @param radiusMeters radius in metres
     * @param resolution   metres per cell
     * @return the radius in cells
     */
    static double radiusCells(double radiusMeters, double resolution) {
        double cells = radiusMeters / resolution;
        double nearest = Math.rint(cells);
        if (Math.abs(cells - nearest) <= SNAP_TOLERANCE * Math.max(1.0, nearest)) {
            return nearest;
        }
        return cells;
    }
}
