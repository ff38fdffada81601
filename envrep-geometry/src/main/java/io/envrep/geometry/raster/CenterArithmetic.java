package io.envrep.geometry.raster;

/**
 * How the world coordinates of cell centres are computed in floating point. The results differ only in the last
 * bits, but a centre that lies exactly on a polygon edge (common with 45° edges through cell centres) can switch
 * sides, so reproducing another tool byte for byte needs its arithmetic.
 */
public enum CenterArithmetic {
    /**
     * {@code origin + (i + 0.5) * resolution}: one rounding per coordinate, the same as
     * {@link io.envrep.core.grid.GridGeometry#cellCenter}. The default.
     */
    STANDARD,
    /**
     * As NumPy's {@code np.arange(origin + 0.5 * res, max, res)} computes the seed lab's {@code xs} and {@code ys}:
     * {@code start = origin + 0.5 * res}, {@code step = (start + res) - start}, centre {@code i = start + i * step}.
     * Use it to reproduce the seed's {@code rasterize_polygons} exactly.
     */
    NUMPY_ARANGE
}
