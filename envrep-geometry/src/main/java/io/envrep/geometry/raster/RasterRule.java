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
    CENTER,
    /**
     * Every cell that meets a polygon's interior (its open square does) or that a line passes through: the CENTER
     * cells, plus the cells whose open square a polygon boundary enters (tested with JTS's robust orientation
     * predicate in grid units), plus, for line strings, every cell of the grid's half-open cells
     * ({@code [c, c + 1) x [r, r + 1)}) that contains a point of the line, by the exact ray traversal, with the
     * grid's outer edges closed (a point on the grid's right or top edge, or within 1e-9 cells outside any edge, is
     * in the edge cell, so a wall along the map's edge stays in it). Conservative: the marked cells, closed, cover
     * the whole geometry within the grid; a polygon edge along a cell edge marks only the cells on its inner side,
     * so a grid-aligned polygon gives exactly its cells. Lines are allowed.
     */
    ANY,
    /**
     * Cells whose closed square lies entirely inside the polygons' union: the CENTER cells, minus those next to
     * the boundary whose square the union does not cover (no boundary edge meets the open square, by JTS's robust
     * orientation predicate, and its centre is interior; where overlapping polygons' edges meet a square, against
     * their union as JTS computes it, with its intersection vertices rounded). A subset of CENTER.
     */
    ALL
}
