package io.envrep.core.costmap;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.internal.DistanceKernels;
import java.util.Objects;

/**
 * nav2's inflation layer (nav2_costmap_2d InflationLayer, and ROS 1 costmap_2d), bit-exact with its cost formula:
 * for a cell at Euclidean distance d (cells, between cell centres) from the nearest lethal cell,
 * <pre>
 *   d == 0                 : 254 (lethal)
 *   d * resolution &lt;= R_in : 253 (inscribed)
 *   d &lt;= cellRadius        : (int) (252 * exp(-k * (d * resolution - R_in)))   (truncated)
 *   otherwise              : no cost
 * </pre>
 * with {@code cellRadius = ceil(inflation_radius / resolution)} computed in IEEE double (so 0.7 / 0.05 gives 14
 * cells). The cost is written into the master grid as nav2 does: an unknown (255) cell takes it only if it is
 * {@code >= 253} ({@code > 0} with {@code inflateUnknown}); any other cell takes {@code max(old, cost)}.
 *
 * <p>Distances are exact (envrep's Euclidean transform), so every cell gets the cost of its true nearest lethal
 * cell, which nav2's old brushfire did not always find (its test T9). nav2's newest layer reads costs from a
 * 100-samples-per-cell table, which can differ by ±1 from the formula at non-integer distances; this class follows
 * the formula. O(cells).
 */
public final class InflationLayer {

    /**
     * Options of the layer, with nav2's names.
     *
     * @param inflationRadiusMeters  {@code inflation_radius}, finite and {@code >= inscribedRadiusMeters}
     * @param costScalingFactor      {@code cost_scaling_factor}, finite and {@code >= 0}
     * @param inscribedRadiusMeters  the footprint's inscribed radius, finite and {@code >= 0}
     * @param inflateUnknown         {@code inflate_unknown}: unknown cells take any positive cost
     * @param inflateAroundUnknown   {@code inflate_around_unknown}: unknown cells are sources too
     */
    public record Options(double inflationRadiusMeters, double costScalingFactor, double inscribedRadiusMeters,
            boolean inflateUnknown, boolean inflateAroundUnknown) {

        /**
         * Validates the options.
         *
         * @param inflationRadiusMeters the component of the same name
         * @param costScalingFactor     the component of the same name
         * @param inscribedRadiusMeters the component of the same name
         * @param inflateUnknown        the component of the same name
         * @param inflateAroundUnknown  the component of the same name
         * @throws IllegalArgumentException if a value is not finite, negative, or the inflation radius is smaller
         *                                  than the inscribed radius
         */
        public Options {
            if (!(inscribedRadiusMeters >= 0) || !Double.isFinite(inscribedRadiusMeters)) {
                throw new IllegalArgumentException("inscribed radius must be finite and >= 0 m, got "
                        + inscribedRadiusMeters);
            }
            if (!(inflationRadiusMeters >= 0) || !Double.isFinite(inflationRadiusMeters)) {
                throw new IllegalArgumentException("inflation radius must be finite and >= 0 m, got "
                        + inflationRadiusMeters);
            }
            if (inflationRadiusMeters < inscribedRadiusMeters) {
                throw new IllegalArgumentException("inflation radius must be >= the inscribed radius "
                        + inscribedRadiusMeters + " m, got " + inflationRadiusMeters + " m");
            }
            if (!(costScalingFactor >= 0) || !Double.isFinite(costScalingFactor)) {
                throw new IllegalArgumentException("cost scaling factor must be finite and >= 0, got "
                        + costScalingFactor);
            }
        }

        /**
         * The options for a footprint's inscribed radius, unknown cells neither inflated nor sources.
         *
         * @param inflationRadiusMeters {@code inflation_radius}
         * @param costScalingFactor     {@code cost_scaling_factor}
         * @param footprint             the footprint (already padded, if padding is wanted)
         * @return the options
         */
        public static Options of(double inflationRadiusMeters, double costScalingFactor, Footprint footprint) {
            return new Options(inflationRadiusMeters, costScalingFactor, footprint.inscribedRadius(), false, false);
        }
    }

    private InflationLayer() {
    }

    /**
     * nav2's {@code cellDistance(inflation_radius)}: {@code max(0, ceil(radius / resolution))} in double.
     *
     * @param radiusMeters a radius
     * @param resolution   metres per cell
     * @return the radius in whole cells
     */
    public static int cellRadius(double radiusMeters, double resolution) {
        return (int) Math.max(0, Math.ceil(radiusMeters / resolution));
    }

    /**
     * nav2's {@code computeCost(distance)}.
     *
     * @param distanceCells distance in cells to the nearest lethal cell
     * @param resolution    metres per cell
     * @param options       the layer options
     * @return the cost 0..254
     */
    public static int computeCost(double distanceCells, double resolution, Options options) {
        if (distanceCells == 0) {
            return CostGrid.LETHAL;
        }
        if (distanceCells * resolution <= options.inscribedRadiusMeters()) {
            return CostGrid.INSCRIBED;
        }
        double factor = Math.exp(-1.0 * options.costScalingFactor()
                * (distanceCells * resolution - options.inscribedRadiusMeters()));
        return (int) ((CostGrid.INSCRIBED - 1) * factor);
    }

    /**
     * Inflates a master cost grid.
     *
     * @param master  the master costs (254 lethal, 255 unknown, others kept as the floor); not modified
     * @param options the layer options
     * @return the inflated costs
     * @throws IllegalArgumentException if the grid is too large for exact squared distances in an int
     */
    public static CostGrid inflate(CostGrid master, Options options) {
        Objects.requireNonNull(master, "master");
        Objects.requireNonNull(options, "options");
        GridGeometry g = master.geometry();
        DistanceKernels.requireEuclideanFits(g.rows(), g.cols());
        double res = g.resolution();
        long cellRadius = cellRadius(options.inflationRadiusMeters(), res);
        long maxSquared = Math.min(cellRadius * cellRadius, (long) (g.rows() - 1) * (g.rows() - 1)
                + (long) (g.cols() - 1) * (g.cols() - 1));
        // cost by exact squared distance; a radius beyond 2048 cells computes costs per cell instead of a table
        int[] costBySquared = maxSquared <= (1 << 22) ? new int[(int) maxSquared + 1] : null;
        if (costBySquared != null) {
            for (int d2 = 0; d2 <= maxSquared; d2++) {
                costBySquared[d2] = computeCost(Math.sqrt(d2), res, options);
            }
        }
        boolean[] sources = new boolean[256];
        sources[CostGrid.LETHAL] = true;
        sources[CostGrid.NO_INFORMATION] = options.inflateAroundUnknown();
        byte[] costs = master.costsView();
        int[] squared = new int[costs.length];
        DistanceKernels.transform(io.envrep.core.distance.DistanceMetric.EUCLIDEAN, costs, g.rows(), g.cols(), sources,
                squared, null);
        byte[] out = new byte[costs.length];
        for (int i = 0; i < out.length; i++) {
            int old = costs[i] & 0xFF;
            int d2 = squared[i];
            int cost = d2 > maxSquared ? 0 : costBySquared != null ? costBySquared[d2]
                    : computeCost(Math.sqrt(d2), res, options);
            int merged;
            if (old == CostGrid.NO_INFORMATION) {
                merged = (options.inflateUnknown() ? cost > 0 : cost >= CostGrid.INSCRIBED) ? cost : old;
            } else {
                merged = Math.max(old, cost);
            }
            out[i] = (byte) merged;
        }
        return CostGrid.wrap(g, out);
    }
}
