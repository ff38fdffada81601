package io.envrep.geometry.raster;

/**
 * Which cells a polygon occupies when it is rasterised.
 */
public enum RasterRule {
    /**
     * A cell is occupied iff its centre is inside the polygon, decided by the seed lab's ray-casting test
     * {@code point_in_polygon} with the same arithmetic: an edge (x1, y1)→(x2, y2) taken in ring order counts when
     * {@code (y1 > py) != (y2 > py)}, and toggles "inside" when
     * {@code px <= x1 + (py - y1) * (x2 - x1) / (y2 - y1 + 1e-15)}. Points on a left edge or a lower edge count as
     * inside, points on a right or upper edge depend on that arithmetic, exactly as in the seed. Holes and the
     * rings of one polygon combine by parity; several polygons combine by union.
     */
    CENTER
}
