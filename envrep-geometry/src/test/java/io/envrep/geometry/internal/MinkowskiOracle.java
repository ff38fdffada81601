package io.envrep.geometry.internal;

import org.locationtech.jts.algorithm.ConvexHull;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;

/**
 * The test oracle for convex Minkowski sums: the convex hull of all n·m vertex sums (exact, O(nm log nm)). It was
 * the product code before the O(n + m) merge of {@link ConvexMinkowskiSum}; it stays here as the reference.
 */
public final class MinkowskiOracle {

    private static final GeometryFactory F = new GeometryFactory();

    private MinkowskiOracle() {
    }

    /**
     * The convex hull of every vertex sum.
     *
     * @param a the vertices of the first convex set
     * @param b the vertices of the second
     * @return a point, a segment or a polygon
     */
    public static Geometry hullOfSums(Coordinate[] a, Coordinate[] b) {
        Coordinate[] sums = new Coordinate[a.length * b.length];
        int k = 0;
        for (Coordinate p : a) {
            for (Coordinate q : b) {
                sums[k++] = new Coordinate(p.x + q.x, p.y + q.y);
            }
        }
        return new ConvexHull(sums, F).getConvexHull();
    }
}
