package io.envrep.core.sdf;

/**
 * Where a signed distance field measures distance to.
 */
public enum SdfConvention {
    /**
     * The seed's, scipy's and MATLAB {@code bwdist}'s convention (the default): from a cell centre to the nearest
     * centre of a cell of the other kind. A free 4-neighbour of an obstacle is +1 cell, an obstacle 4-neighbour of
     * free space -1 cell; there is no zero level.
     */
    CENTER,
    /**
     * grid_map_sdf's convention: from a cell centre to the nearest <em>border</em> of a cell of the other kind
     * (per axis {@code max(|d| - 0.5, 0)} cells). The zero level lies on the cell boundaries: a free 4-neighbour of
     * an obstacle is +0.5 cells, a diagonal one +√0.5. Euclidean metric only.
     */
    BOUNDARY
}
