package io.envrep.geometry.segment;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.locationtech.jts.algorithm.RectangleLineIntersector;
import org.locationtech.jts.algorithm.locate.IndexedPointInAreaLocator;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.LineSegment;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.Location;
import org.locationtech.jts.geom.Polygonal;
import org.locationtech.jts.index.strtree.STRtree;

/**
 * An immutable geometric map (seed section 4): obstacle polygons and line segments, indexed for nearest-segment
 * queries with a JTS {@link STRtree} of the segments (polygon edges included). Distance is to the nearest obstacle
 * boundary or segment; the signed distance is negative inside a polygon. Queries are O(log n) on average; the map is
 * safe to query from many threads once built.
 */
public final class GeometricMap {

    private final List<LineSegment> segments;
    private final STRtree index;
    private final List<IndexedPointInAreaLocator> areas;

    private GeometricMap(List<LineSegment> segments, List<Geometry> polygons) {
        this.segments = List.copyOf(segments);
        this.index = new STRtree();
        for (LineSegment s : this.segments) {
            index.insert(new Envelope(s.p0, s.p1), s);
        }
        index.build();
        this.areas = new ArrayList<>();
        for (Geometry p : polygons) {
            areas.add(new IndexedPointInAreaLocator(p));
        }
    }

    /**
     * A map of the given obstacles: polygonal parts are areas (their edges are boundary segments), linear parts are
     * segments.
     *
     * @param obstacles polygons, multipolygons, line strings or a collection of them
     * @return the map
     * @throws IllegalArgumentException if there is no segment at all, a coordinate is not finite, a part is
     *                                  a point, or the polygons are too invalid for JTS to unite them
     */
    public static GeometricMap of(Geometry obstacles) {
        Objects.requireNonNull(obstacles, "obstacles");
        List<Geometry> areas = new ArrayList<>();
        List<LineString> lines = new ArrayList<>();
        collect(obstacles, areas, lines);
        List<LineSegment> segments = new ArrayList<>();
        List<Geometry> polygons = new ArrayList<>();
        if (!areas.isEmpty()) {
            // overlapping or touching polygons: their union's boundary is the obstacle boundary
            Geometry union = io.envrep.geometry.internal.Unions.union(areas, "obstacles");
            polygons.add(union);
            Geometry boundary = union.getBoundary();
            for (int k = 0; k < boundary.getNumGeometries(); k++) {
                addSegments((LineString) boundary.getGeometryN(k), segments);
            }
        }
        for (LineString line : lines) {
            addSegments(line, segments);
        }
        if (segments.isEmpty()) {
            throw new IllegalArgumentException("obstacles must have at least one segment, got "
                    + obstacles.getGeometryType() + (obstacles.isEmpty() ? " EMPTY" : ""));
        }
        return new GeometricMap(segments, polygons);
    }

    private static void collect(Geometry g, List<Geometry> areas, List<LineString> lines) {
        for (int i = 0; i < g.getNumGeometries(); i++) {
            Geometry part = g.getGeometryN(i);
            if (part.isEmpty()) {
                continue;
            }
            if (part instanceof Polygonal) {
                for (org.locationtech.jts.geom.Coordinate c : part.getCoordinates()) {
                    if (!Double.isFinite(c.x) || !Double.isFinite(c.y)) {
                        throw new IllegalArgumentException("obstacle coordinates must be finite, got " + c);
                    }
                }
                areas.add(part);
            } else if (part instanceof LineString) {
                lines.add((LineString) part);
            } else if (part instanceof org.locationtech.jts.geom.GeometryCollection) {
                collect(part, areas, lines);
            } else {
                throw new IllegalArgumentException("obstacles must be polygons or lines, got "
                        + part.getGeometryType());
            }
        }
    }

    private static void addSegments(LineString line, List<LineSegment> out) {
        Coordinate[] cs = line.getCoordinates();
        for (int i = 0; i < cs.length; i++) {
            if (!Double.isFinite(cs[i].x) || !Double.isFinite(cs[i].y)) {
                throw new IllegalArgumentException("obstacle coordinates must be finite, got " + cs[i]);
            }
        }
        for (int i = 0; i + 1 < cs.length; i++) {
            out.add(new LineSegment(cs[i], cs[i + 1]));
        }
    }

    /**
     * The number of indexed segments.
     *
     * @return the count
     */
    public int segmentCount() {
        return segments.size();
    }

    /**
     * The nearest segment to a point.
     *
     * @param p a point (x, y in metres)
     * @return the nearest segment (a copy)
     */
    public LineSegment nearestSegment(Coordinate p) {
        Objects.requireNonNull(p, "p");
        if (!Double.isFinite(p.x) || !Double.isFinite(p.y)) {
            throw new IllegalArgumentException("point coordinates must be finite, got (" + p.x + ", " + p.y + ")");
        }
        LineSegment probe = new LineSegment(p, p);
        // the probe is a zero-length segment at p: segment-to-segment distance is symmetric, so it does not matter
        // which of the two boundables is the probe
        Object nearest = nearest(new Envelope(p), probe,
                (a, b) -> ((LineSegment) a.getItem()).distance((LineSegment) b.getItem()), "(" + p.x + ", " + p.y + ")");
        return new LineSegment((LineSegment) nearest);
    }

    /**
     * The distance from a point to the nearest segment or polygon boundary.
     *
     * @param p a point
     * @return metres, {@code >= 0}
     */
    public double distance(Coordinate p) {
        LineSegment s = nearestSegment(p);
        return SegmentDistances.distance(p, s.p0, s.p1);
    }

    /**
     * The distance from a closed axis-aligned box to the obstacles: 0 if the box meets a segment or polygon
     * boundary (decided by JTS's robust rectangle-segment test, corners exactly on a segment included) or lies
     * inside a polygon, else the least distance from a point of the box to a segment (in floating point: a box
     * within about 1e-16 of its coordinates' size may come out at 0). O(log n) on average, as
     * {@link #distance(Coordinate)}.
     *
     * @param box a box in metres, not null (empty: refused)
     * @return metres, {@code >= 0}
     * @throws IllegalArgumentException if the box is empty or not finite
     */
    public double distance(Envelope box) {
        Objects.requireNonNull(box, "box");
        if (box.isNull() || !Double.isFinite(box.getMinX()) || !Double.isFinite(box.getMaxX())
                || !Double.isFinite(box.getMinY()) || !Double.isFinite(box.getMaxY())) {
            throw new IllegalArgumentException("box must be finite and not empty, got " + box);
        }
        Coordinate corner = new Coordinate(box.getMinX(), box.getMinY());
        // no boundary meets the box unless the nearest one is at 0; then a box inside a polygon has every point in it
        if (isInside(corner)) {
            return 0;
        }
        Coordinate[] c = {corner, new Coordinate(box.getMaxX(), box.getMinY()),
            new Coordinate(box.getMaxX(), box.getMaxY()), new Coordinate(box.getMinX(), box.getMaxY())};
        LineSegment[] sides = {new LineSegment(c[0], c[1]), new LineSegment(c[1], c[2]),
            new LineSegment(c[2], c[3]), new LineSegment(c[3], c[0])};
        RectangleLineIntersector meets = new RectangleLineIntersector(box);
        Object nearest = nearest(box, sides, (a, b) -> boxDistance(meets, sides,
                (LineSegment) (a.getItem() instanceof LineSegment ? a.getItem() : b.getItem())), box.toString());
        return boxDistance(meets, sides, (LineSegment) nearest);
    }

    /**
     * The index's nearest item to a query, refusing a query from which every distance overflows to infinity (JTS's
     * search then fails on a null pair, a NullPointerException from inside it).
     */
    private Object nearest(Envelope env, Object item, org.locationtech.jts.index.strtree.ItemDistance distance,
            String what) {
        Object found;
        try {
            found = index.nearestNeighbour(env, item, distance);
        } catch (NullPointerException e) {
            found = null;
        }
        if (found == null) {
            throw new IllegalArgumentException("no finite distance from " + what + " to the obstacles; expected "
                    + "coordinates whose differences fit a double");
        }
        return found;
    }

    /**
     * The distance from a segment to a closed box with these sides: 0 if they meet, decided by JTS's robust
     * rectangle-segment test (a floating-point segment distance can give 1e-17 for a corner on the segment).
     */
    private static double boxDistance(RectangleLineIntersector meets, LineSegment[] sides, LineSegment s) {
        if (meets.intersects(s.p0, s.p1)) {
            return 0;
        }
        double d = Double.POSITIVE_INFINITY;
        for (LineSegment side : sides) {
            d = Math.min(d, side.distance(s));
        }
        return d;
    }

    /**
     * The signed distance: {@link #distance} outside every polygon, its negation inside one (on a boundary, 0).
     *
     * @param p a point
     * @return metres
     */
    public double signedDistance(Coordinate p) {
        double d = distance(p);
        return isInside(p) ? -d : d;
    }

    /**
     * Whether a point is in the interior of an obstacle polygon.
     *
     * @param p a point
     * @return true inside
     */
    public boolean isInside(Coordinate p) {
        for (IndexedPointInAreaLocator a : areas) {
            if (a.locate(p) == Location.INTERIOR) {
                return true;
            }
        }
        return false;
    }

    /**
     * Residuals for scan matching: the distance from each scan end point to the map, as {@link #distance}.
     *
     * @param points end points in the map frame; not modified
     * @return one distance per point
     */
    public double[] residuals(List<Coordinate> points) {
        Objects.requireNonNull(points, "points");
        double[] r = new double[points.size()];
        for (int i = 0; i < r.length; i++) {
            r[i] = distance(points.get(i));
        }
        return r;
    }

    /**
     * The exact signed distance field of the map sampled at every cell centre of a grid (metres, row-major, row 0
     * at the bottom; negative inside polygons): {@link #signedDistance} at
     * {@link io.envrep.core.grid.GridGeometry#cellCenter}. O(cells log segments).
     *
     * <p>How far the grid SDF is from it (the seed's Problem 3, made precise), for a map of polygons only. Let the
     * grid be the CENTER rasterisation of the polygons (cell Δ) and its SDF the seed's convention (a free cell: + distance to the
     * nearest occupied centre; an occupied cell: − distance to the nearest free centre). Let h_in be the largest
     * distance from a point of the polygons' boundary to the nearest occupied centre, h_out the same to the nearest
     * free centre. Then at every cell, corners included: a free cell has {@code 0 ≤ grid − exact ≤ h_in}, an occupied
     * cell {@code 0 ≤ exact − grid ≤ h_out} (occupied centres lie in the obstacles, free ones outside, and from the
     * boundary point nearest the cell a centre of the right kind is at most h away). Bounds on h:</p>
     * <ul>
     *   <li>where every boundary point lies on a disc of radius √2/2·Δ inside the obstacle (for h_in) and one
     *       outside (for h_out), as along an edge away from corners and thin parts: h ≤ √2·Δ (every such disc
     *       holds a cell centre);</li>
     *   <li>near a corner of angle α (the interior angle for h_in, 2π minus it for h_out) whose sides are long
     *       enough to hold the disc of radius √2/2·Δ tangent to both: h ≤ (√2/2)·Δ·(1 + 1/sin(α/2)), i.e. 1.707·Δ at
     *       a right angle and 4.78·Δ at 20°. The seed's √2/2·Δ Hausdorff argument does not reach corners: the tests
     *       measure 1.455·Δ next to a right angle and 3.41·Δ next to a 20° corner;</li>
     *   <li>no bound in Δ alone exists: a part thinner than a cell may hold no cell centre at all and vanish from
     *       the grid (the seed's section 3 caveat).</li>
     * </ul>
     *
     * @param grid the frame to sample
     * @return one value per cell
     */
    public double[] sampleSignedDistance(io.envrep.core.grid.GridGeometry grid) {
        Objects.requireNonNull(grid, "grid");
        double[] out = new double[grid.cellCount()];
        for (int r = 0; r < grid.rows(); r++) {
            for (int c = 0; c < grid.cols(); c++) {
                io.envrep.core.grid.WorldPoint w = grid.cellCenter(r, c);
                out[r * grid.cols() + c] = signedDistance(new Coordinate(w.x(), w.y()));
            }
        }
        return out;
    }

    /**
     * The nearest segment, if the map has any within a distance.
     *
     * @param p          a point
     * @param maxDistance metres
     * @return the segment, or empty when all are farther
     */
    public Optional<LineSegment> nearestSegmentWithin(Coordinate p, double maxDistance) {
        if (!(maxDistance >= 0)) {
            throw new IllegalArgumentException("maxDistance must be >= 0 m, got " + maxDistance);
        }
        LineSegment s = nearestSegment(p);
        return SegmentDistances.distance(p, s.p0, s.p1) <= maxDistance ? Optional.of(s) : Optional.empty();
    }
}
