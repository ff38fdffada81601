package io.envrep.core.costmap;

import io.envrep.core.grid.WorldPoint;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * A robot footprint: a polygon in the robot frame (metres, x forward), as nav2's {@code footprint} parameter.
 *
 * @param vertices at least 3 vertices, in order
 */
public record Footprint(List<WorldPoint> vertices) {

    /** The number of vertices of a footprint made from a radius (nav2 makeFootprintFromRadius). */
    public static final int RADIUS_VERTICES = 16;

    /**
     * Validates and copies the vertices.
     *
     * @param vertices the component of the same name
     * @throws IllegalArgumentException if there are fewer than 3 vertices, a coordinate is not finite, or the
     *                                  polygon has no signed area (all vertices on one line, or crossing edges
     *                                  whose parts cancel) or one too large to compute
     */
    public Footprint {
        vertices = List.copyOf(Objects.requireNonNull(vertices, "vertices"));
        if (vertices.size() < 3) {
            throw new IllegalArgumentException("footprint must have at least 3 vertices, got " + vertices.size());
        }
        double twiceArea = 0;
        for (int i = 0; i < vertices.size(); i++) {
            WorldPoint a = vertices.get(i);
            WorldPoint b = vertices.get((i + 1) % vertices.size());
            if (!Double.isFinite(a.x()) || !Double.isFinite(a.y())) {
                throw new IllegalArgumentException("footprint vertex " + i + " is not finite: (" + a.x() + ", " + a.y()
                        + ")");
            }
            twiceArea += a.x() * b.y() - b.x() * a.y();
        }
        if (!Double.isFinite(twiceArea)) {
            throw new IllegalArgumentException("footprint coordinates are too large for its area to be computed (got "
                    + twiceArea + "); expected metres round the robot's origin");
        }
        if (twiceArea == 0) {
            throw new IllegalArgumentException("footprint has no area (its " + vertices.size()
                    + " vertices lie on one line, or its edges cross so that its parts cancel); expected a polygon "
                    + "round the robot's origin");
        }
    }

    /**
     * nav2's footprint for {@code robot_radius}: 16 vertices {@code (r cos(2 pi i / 16), r sin(2 pi i / 16))}.
     *
     * @param radiusMeters the radius, finite and {@code > 0}
     * @return the footprint
     * @throws IllegalArgumentException if the radius is not finite and positive
     */
    public static Footprint ofRadius(double radiusMeters) {
        if (!(radiusMeters > 0) || !Double.isFinite(radiusMeters)) {
            throw new IllegalArgumentException("robot radius must be finite and > 0 m, got " + radiusMeters);
        }
        List<WorldPoint> v = new ArrayList<>();
        for (int i = 0; i < RADIUS_VERTICES; i++) {
            double angle = i * 2 * Math.PI / RADIUS_VERTICES;
            v.add(new WorldPoint(radiusMeters * Math.cos(angle), radiusMeters * Math.sin(angle)));
        }
        return new Footprint(v);
    }

    /**
     * nav2's {@code padFootprint}: every vertex moves by {@code (sign0(x) pad, sign0(y) pad)}, sign0(0) = 0.
     *
     * @param paddingMeters the padding, finite (nav2's default is 0.01); a negative one shrinks the footprint, by
     *                      less than its inscribed radius
     * @return the padded footprint
     * @throws IllegalArgumentException if the padding is not finite, or is negative and at least the inscribed
     *                                  radius in magnitude (the footprint would turn inside out)
     */
    public Footprint padded(double paddingMeters) {
        if (!Double.isFinite(paddingMeters)) {
            throw new IllegalArgumentException("footprint padding must be finite, got " + paddingMeters);
        }
        if (paddingMeters < 0) {
            double inscribed = inscribedRadius();
            if (-paddingMeters >= inscribed) {
                throw new IllegalArgumentException("footprint padding " + paddingMeters + " m would shrink the "
                        + "footprint past its inscribed radius " + inscribed + " m; expected a padding above -"
                        + inscribed + " m");
            }
        }
        List<WorldPoint> v = new ArrayList<>();
        for (WorldPoint p : vertices) {
            v.add(new WorldPoint(p.x() + Math.signum(p.x()) * paddingMeters, p.y() + Math.signum(p.y()) * paddingMeters));
        }
        return new Footprint(v);
    }

    /**
     * nav2's inscribed radius: the minimum over the vertices and edges of the distance from the robot origin
     * (calculateMinAndMaxDistances; edges by true point-to-segment distance).
     *
     * @return metres
     */
    public double inscribedRadius() {
        return extremeDistance(true);
    }

    /**
     * nav2's circumscribed radius: the maximum of the same distances.
     *
     * @return metres
     */
    public double circumscribedRadius() {
        return extremeDistance(false);
    }

    private double extremeDistance(boolean min) {
        double best = min ? Double.POSITIVE_INFINITY : 0;
        int n = vertices.size();
        for (int i = 0; i < n; i++) {
            WorldPoint a = vertices.get(i);
            WorldPoint b = vertices.get((i + 1) % n);
            double vertex = Math.hypot(a.x(), a.y());
            double edge = distanceToSegment(a, b);
            best = min ? Math.min(best, Math.min(vertex, edge)) : Math.max(best, Math.max(vertex, edge));
        }
        return best;
    }

    private static double distanceToSegment(WorldPoint a, WorldPoint b) {
        double dx = b.x() - a.x();
        double dy = b.y() - a.y();
        double len2 = dx * dx + dy * dy;
        double t = len2 == 0 ? 0 : Math.max(0, Math.min(1, -(a.x() * dx + a.y() * dy) / len2));
        return Math.hypot(a.x() + t * dx, a.y() + t * dy);
    }
}
