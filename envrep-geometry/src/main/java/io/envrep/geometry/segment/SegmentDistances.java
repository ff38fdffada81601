package io.envrep.geometry.segment;

import java.util.Objects;
import org.locationtech.jts.geom.Coordinate;

/**
 * The seed's segment formulas (section 4) for a segment from a to b and a point p, in the plane (metres):
 * <pre>
 *   n        = (-(b_y - a_y), b_x - a_x) / |b - a|          unit normal (left of a to b)
 *   d_line   = n . (p - a)                                  signed distance to the infinite line
 *   t*       = clip((p - a) . (b - a) / |b - a|^2, 0, 1)     clamped projection parameter
 *   p*       = a + t* (b - a)                               closest point of the segment
 *   d_seg    = |p - p*|                                     distance to the segment
 * </pre>
 * A degenerate segment (a = b) has no line: {@link #unitNormal} and {@link #signedLineDistance} refuse it, while
 * {@link #projection} is 0, so the closest point is a and the segment distance is {@code |p - a|}. Only x and y
 * are used.
 */
public final class SegmentDistances {

    private SegmentDistances() {
    }

    /**
     * The unit normal {@code n = (-(b_y - a_y), b_x - a_x) / |b - a|}, pointing to the left of a to b.
     *
     * @param a the start
     * @param b the end
     * @return {n_x, n_y}
     * @throws IllegalArgumentException if a = b (a degenerate segment has no normal)
     */
    public static double[] unitNormal(Coordinate a, Coordinate b) {
        double length = length(a, b);
        if (length == 0) {
            throw new IllegalArgumentException("a degenerate segment (a = b = " + a + ") has no normal");
        }
        return new double[] {-(b.y - a.y) / length, (b.x - a.x) / length};
    }

    /**
     * The signed distance from p to the line through a and b: positive to the left of a to b.
     *
     * @param p the point
     * @param a the start
     * @param b the end
     * @return {@code n . (p - a)}, metres
     * @throws IllegalArgumentException if a = b
     */
    public static double signedLineDistance(Coordinate p, Coordinate a, Coordinate b) {
        double[] n = unitNormal(a, b);
        return n[0] * (p.x - a.x) + n[1] * (p.y - a.y);
    }

    /**
     * The clamped projection parameter {@code t* = clip((p - a) . (b - a) / |b - a|^2, 0, 1)}; 0 for a = b.
     *
     * @param p the point
     * @param a the start
     * @param b the end
     * @return t* in [0, 1]
     */
    public static double projection(Coordinate p, Coordinate a, Coordinate b) {
        Objects.requireNonNull(p, "p");
        double dx = b.x - a.x;
        double dy = b.y - a.y;
        double length2 = dx * dx + dy * dy;
        if (length2 == 0) {
            return 0;
        }
        double t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2;
        return Math.max(0, Math.min(1, t));
    }

    /**
     * The closest point of the segment, {@code a + t* (b - a)}.
     *
     * @param p the point
     * @param a the start
     * @param b the end
     * @return a new coordinate
     */
    public static Coordinate closestPoint(Coordinate p, Coordinate a, Coordinate b) {
        double t = projection(p, a, b);
        return new Coordinate(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y));
    }

    /**
     * The distance from p to the segment, {@code |p - p*|}.
     *
     * @param p the point
     * @param a the start
     * @param b the end
     * @return metres
     */
    public static double distance(Coordinate p, Coordinate a, Coordinate b) {
        Coordinate c = closestPoint(p, a, b);
        return Math.hypot(p.x - c.x, p.y - c.y);
    }

    private static double length(Coordinate a, Coordinate b) {
        Objects.requireNonNull(a, "a");
        Objects.requireNonNull(b, "b");
        return Math.hypot(b.x - a.x, b.y - a.y);
    }
}
