package io.envrep.geometry.cspace;

import io.envrep.geometry.internal.ConvexMinkowskiSum;
import io.envrep.geometry.internal.Unions;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.Polygonal;
import org.locationtech.jts.triangulate.polygon.PolygonTriangulator;

/**
 * Configuration-space obstacles by the seed's point-robot reduction: a robot with footprint R (robot frame) at
 * position p collides with the obstacles O iff {@code p ∈ O ⊕ (−R)} (seed section 2's theorem).
 *
 * <ul>
 *   <li>Disc: {@code O ⊕ (−disc(r))} is O buffered by r. JTS approximates the round parts by polygon segments; here
 *       the buffer distance is enlarged so that the polygon <em>circumscribes</em> the true rounded set, so the
 *       result is conservative (it never misses a colliding position).</li>
 *   <li>Polygon at a heading θ: the footprint is rotated by θ and reflected; a convex obstacle part plus a convex
 *       footprint is summed exactly in O(n + m) by merging the two polygons' edge directions (counter-clockwise
 *       from their lowest-then-leftmost vertices, no sort; collinear vertices and parallel edges merged, a segment
 *       or point handled as such); non-convex footprints are triangulated (JTS PolygonTriangulator), non-convex
 *       obstacles contribute their edges swept by each convex footprint piece (a segment plus a convex polygon,
 *       the same merge) plus the obstacle itself, and everything is united (JTS UnaryUnionOp). The result is exact
 *       up to floating point: its vertices are the rounded sums of input vertices.</li>
 * </ul>
 *
 * <p>Cost: a convex obstacle of n vertices and a convex footprint of m cost O(n + m); a non-convex obstacle costs
 * O(n · m) for its n swept edges and a non-convex footprint O(m) pieces, followed by the union.</p>
 */
public final class ConfigurationSpace {

    private static final int QUADRANT_SEGMENTS = 16;

    private ConfigurationSpace() {
    }

    /**
     * The C-space obstacles of a disc robot: O buffered by r, circumscribing the true set.
     *
     * @param obstacles    the obstacles
     * @param radiusMeters the disc radius, finite and {@code >= 0}
     * @return the C-space obstacles
     * @throws IllegalArgumentException if the radius is invalid
     */
    public static Geometry disc(Geometry obstacles, double radiusMeters) {
        Objects.requireNonNull(obstacles, "obstacles");
        if (!(radiusMeters >= 0) || !Double.isFinite(radiusMeters)) {
            throw new IllegalArgumentException("radius must be finite and >= 0 m, got " + radiusMeters);
        }
        if (radiusMeters == 0) {
            return obstacles.copy();
        }
        // JTS approximates each arc by chords of at most 1.5 quanta (it rounds the segment count per corner), a
        // quantum being pi / (2 q); a chord of angle a has its midpoint at r cos(a / 2) from the centre, so dividing
        // by cos(3 pi / (8 q)) makes every chord lie outside the true arc. Input simplification is switched off.
        double circumscribed = radiusMeters / Math.cos(3 * Math.PI / (8.0 * QUADRANT_SEGMENTS));
        org.locationtech.jts.operation.buffer.BufferParameters params =
                new org.locationtech.jts.operation.buffer.BufferParameters(QUADRANT_SEGMENTS);
        params.setSimplifyFactor(0);
        return org.locationtech.jts.operation.buffer.BufferOp.bufferOp(obstacles, circumscribed, params);
    }

    /**
     * The C-space obstacles of a polygon footprint at a heading: {@code O ⊕ (−R_θ)}.
     *
     * @param obstacles    polygonal obstacles
     * @param footprint    the footprint in the robot frame (a valid polygon, metres)
     * @param headingRadians the robot's heading θ
     * @return the C-space obstacles
     * @throws IllegalArgumentException if the obstacles are not polygonal, the footprint is invalid or a value is
     *                                  not finite
     */
    public static Geometry footprint(Geometry obstacles, Polygon footprint, double headingRadians) {
        Objects.requireNonNull(obstacles, "obstacles");
        Objects.requireNonNull(footprint, "footprint");
        if (!Double.isFinite(headingRadians)) {
            throw new IllegalArgumentException("heading must be finite, got " + headingRadians);
        }
        if (!footprint.isValid() || footprint.isEmpty() || footprint.getNumInteriorRing() > 0) {
            throw new IllegalArgumentException("footprint must be a valid, non-empty polygon without holes, got "
                    + footprint);
        }
        for (Coordinate c : obstacles.getCoordinates()) {
            if (!Double.isFinite(c.x) || !Double.isFinite(c.y)) {
                throw new IllegalArgumentException("obstacle coordinates must be finite, got " + c);
            }
        }
        GeometryFactory f = obstacles.getFactory();
        double cos = Math.cos(headingRadians);
        double sin = Math.sin(headingRadians);
        // -R_theta: rotate by the heading, then reflect through the origin
        Coordinate[] fc = footprint.getExteriorRing().getCoordinates();
        Coordinate[] reflected = new Coordinate[fc.length];
        for (int i = 0; i < fc.length; i++) {
            reflected[i] = new Coordinate(-(cos * fc[i].x - sin * fc[i].y), -(sin * fc[i].x + cos * fc[i].y));
        }
        Polygon minusR = f.createPolygon(reflected);
        List<Polygon> pieces = isConvex(minusR) ? List.of(minusR) : triangles(minusR);
        List<Geometry> parts = new ArrayList<>();
        for (int i = 0; i < obstacles.getNumGeometries(); i++) {
            Geometry o = obstacles.getGeometryN(i);
            if (!(o instanceof Polygonal)) {
                throw new IllegalArgumentException("obstacles must be polygonal, got " + o.getGeometryType());
            }
            if (o.isEmpty()) {
                continue;
            }
            boolean convex = o instanceof Polygon && isConvex((Polygon) o);
            for (Polygon piece : pieces) {
                if (convex) {
                    parts.add(convexSum(o.getCoordinates(), piece.getCoordinates(), f));
                } else {
                    // the obstacle, shifted by one point of the piece (to cover its interior), and every edge of
                    // its boundary swept by the piece
                    parts.add(shifted(o, piece.getCoordinate()));
                    Geometry boundary = o.getBoundary();
                    for (int k = 0; k < boundary.getNumGeometries(); k++) {
                        Coordinate[] ring = ((LineString) boundary.getGeometryN(k)).getCoordinates();
                        for (int e = 0; e + 1 < ring.length; e++) {
                            parts.add(convexSum(new Coordinate[] {ring[e], ring[e + 1]}, piece.getCoordinates(), f));
                        }
                    }
                }
            }
        }
        return parts.isEmpty() ? f.createPolygon() : Unions.union(parts, "obstacles and footprint pieces");
    }

    /** The exact sum of two convex vertex cycles (ConvexMinkowskiSum): a polygon, or a segment or point if flat. */
    private static Geometry convexSum(Coordinate[] a, Coordinate[] b, GeometryFactory f) {
        Coordinate[] v = ConvexMinkowskiSum.sum(a, b);
        if (v.length == 1) {
            return f.createPoint(v[0]);
        }
        if (v.length == 2) {
            return f.createLineString(v);
        }
        Coordinate[] ring = Arrays.copyOf(v, v.length + 1);
        ring[v.length] = v[0].copy();
        return f.createPolygon(ring);
    }

    private static Geometry shifted(Geometry g, Coordinate by) {
        Geometry copy = g.copy();
        copy.apply((org.locationtech.jts.geom.CoordinateFilter) c -> {
            c.x += by.x;
            c.y += by.y;
        });
        copy.geometryChanged();
        return copy;
    }

    /** Convex without holes, tested in O(n) (ConvexMinkowskiSum.isConvexRing) so that the convex case stays O(n + m). */
    private static boolean isConvex(Polygon p) {
        return p.getNumInteriorRing() == 0 && ConvexMinkowskiSum.isConvexRing(p.getExteriorRing().getCoordinates());
    }

    private static List<Polygon> triangles(Polygon p) {
        Geometry t = PolygonTriangulator.triangulate(p);
        List<Polygon> out = new ArrayList<>();
        for (int i = 0; i < t.getNumGeometries(); i++) {
            out.add((Polygon) t.getGeometryN(i));
        }
        return out;
    }
}
