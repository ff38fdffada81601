package io.envrep.geometry.vector;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.locationtech.jts.algorithm.Orientation;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineSegment;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.MultiLineString;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.union.CascadedPolygonUnion;
import org.locationtech.jts.simplify.TopologyPreservingSimplifier;

/**
 * Turns the occupied cells of a grid into JTS polygons with holes: each row's runs of occupied cells become
 * rectangles (in world coordinates, the origin's yaw honoured), and their union (JTS CascadedPolygonUnion) is the
 * exact outline of the occupied area. Without simplification the CENTER rasterisation of the result reproduces the
 * occupied cells exactly (a cell centre is never on the outline). With a tolerance the outline is simplified by JTS
 * TopologyPreservingSimplifier (no self-intersections, holes kept), trading exactness for fewer vertices.
 * O(cells) to find the runs plus the union's O(n log n) in the number of runs.
 *
 * <p>The same outline is also offered as a segment set, for a {@link io.envrep.geometry.segment.GeometricMap} (seed
 * section 4: a map of line segments): {@link #boundaries} gives every ring of the (simplified) polygons, shells and
 * holes, as a closed line string; {@link #boundarySegments} gives their edges as {@link LineSegment}s. In both,
 * consecutive edges on one straight line are merged (an exact orientation test), so each segment is a maximal
 * straight piece of the outline; the point set is unchanged. Because the rings come from the topology-preserving
 * simplification of the polygons, the simplified rings do not cross each other or themselves.</p>
 */
public final class GridVectorizer {

    private GridVectorizer() {
    }

    /**
     * The exact outline of the occupied cells.
     *
     * @param grid the grid; not modified
     * @return a Polygon or MultiPolygon, or an empty geometry when no cell is occupied
     */
    public static Geometry vectorize(OccupancyGrid grid) {
        return vectorize(grid, 0);
    }

    /**
     * The outline of the occupied cells, simplified within a tolerance.
     *
     * @param grid            the grid; not modified
     * @param toleranceMeters the simplification tolerance in metres, finite and {@code >= 0} (0: exact)
     * @return a Polygon or MultiPolygon, or an empty geometry when no cell is occupied
     * @throws IllegalArgumentException if the tolerance is negative or not finite
     */
    public static Geometry vectorize(OccupancyGrid grid, double toleranceMeters) {
        Objects.requireNonNull(grid, "grid");
        if (!(toleranceMeters >= 0) || !Double.isFinite(toleranceMeters)) {
            throw new IllegalArgumentException("simplification tolerance must be finite and >= 0 m, got "
                    + toleranceMeters);
        }
        GeometryFactory f = new GeometryFactory();
        GridGeometry g = grid.geometry();
        double res = g.resolution();
        byte[] codes = grid.codesView();
        byte occupied = (byte) CellState.OCCUPIED.code();
        List<Geometry> runs = new ArrayList<>();
        for (int r = 0; r < g.rows(); r++) {
            int offset = r * g.cols();
            int c = 0;
            while (c < g.cols()) {
                if (codes[offset + c] != occupied) {
                    c++;
                    continue;
                }
                int start = c;
                while (c < g.cols() && codes[offset + c] == occupied) {
                    c++;
                }
                runs.add(rectangle(f, g, start * res, r * res, c * res, (r + 1) * res));
            }
        }
        if (runs.isEmpty()) {
            return f.createPolygon();
        }
        Geometry union = CascadedPolygonUnion.union(runs);
        return toleranceMeters == 0 ? union : TopologyPreservingSimplifier.simplify(union, toleranceMeters);
    }

    /**
     * The boundary rings of {@link #vectorize(OccupancyGrid, double)}'s polygons (shells and holes) as closed line
     * strings, with collinear runs of edges merged: the outline as a segment map. {@code GeometricMap.of} accepts
     * the result directly.
     *
     * @param grid            the grid; not modified
     * @param toleranceMeters the simplification tolerance in metres, finite and {@code >= 0} (0: the exact outline)
     * @return the rings, empty when no cell is occupied
     * @throws IllegalArgumentException if the tolerance is negative or not finite
     */
    public static MultiLineString boundaries(OccupancyGrid grid, double toleranceMeters) {
        Geometry outline = vectorize(grid, toleranceMeters);
        GeometryFactory f = outline.getFactory();
        List<LineString> rings = new ArrayList<>();
        for (int i = 0; i < outline.getNumGeometries(); i++) {
            Polygon p = (Polygon) outline.getGeometryN(i);
            if (p.isEmpty()) {
                continue;
            }
            rings.add(f.createLineString(mergeCollinear(p.getExteriorRing().getCoordinates())));
            for (int h = 0; h < p.getNumInteriorRing(); h++) {
                rings.add(f.createLineString(mergeCollinear(p.getInteriorRingN(h).getCoordinates())));
            }
        }
        return f.createMultiLineString(rings.toArray(new LineString[0]));
    }

    /**
     * The edges of {@link #boundaries}, one {@link LineSegment} per maximal straight piece of the outline, ring by
     * ring in ring order.
     *
     * @param grid            the grid; not modified
     * @param toleranceMeters the simplification tolerance in metres, finite and {@code >= 0} (0: the exact outline)
     * @return the segments (a new, modifiable list), empty when no cell is occupied
     * @throws IllegalArgumentException if the tolerance is negative or not finite
     */
    public static List<LineSegment> boundarySegments(OccupancyGrid grid, double toleranceMeters) {
        MultiLineString rings = boundaries(grid, toleranceMeters);
        List<LineSegment> out = new ArrayList<>();
        for (int i = 0; i < rings.getNumGeometries(); i++) {
            Coordinate[] cs = rings.getGeometryN(i).getCoordinates();
            for (int k = 0; k + 1 < cs.length; k++) {
                out.add(new LineSegment(cs[k], cs[k + 1]));
            }
        }
        return out;
    }

    /**
     * A closed ring without the vertices in the middle of a straight run (exact orientation test, and both edges
     * pointing the same way, so a spike would be kept), still closed. A ring that would fall below a triangle is
     * kept as it is.
     */
    private static Coordinate[] mergeCollinear(Coordinate[] ring) {
        int n = ring.length - 1; // distinct vertices; ring[n] == ring[0]
        List<Coordinate> kept = new ArrayList<>(n + 1);
        for (int i = 0; i < n; i++) {
            Coordinate prev = ring[(i + n - 1) % n];
            Coordinate next = ring[(i + 1) % n];
            Coordinate v = ring[i];
            boolean straight = Orientation.index(prev, v, next) == Orientation.COLLINEAR
                    && (v.x - prev.x) * (next.x - v.x) + (v.y - prev.y) * (next.y - v.y) > 0;
            if (!straight) {
                kept.add(ring[i].copy());
            }
        }
        if (kept.size() < 3) {
            return ring;
        }
        kept.add(kept.get(0).copy());
        return kept.toArray(new Coordinate[0]);
    }

    private static Geometry rectangle(GeometryFactory f, GridGeometry g, double x0, double y0, double x1, double y1) {
        Coordinate[] cs = {corner(g, x0, y0), corner(g, x1, y0), corner(g, x1, y1), corner(g, x0, y1), null};
        cs[4] = cs[0];
        return f.createPolygon(cs);
    }

    private static Coordinate corner(GridGeometry g, double gridX, double gridY) {
        WorldPoint w = g.gridToWorld(gridX, gridY);
        return new Coordinate(w.x(), w.y());
    }
}
