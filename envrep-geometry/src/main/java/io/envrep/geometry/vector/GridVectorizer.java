package io.envrep.geometry.vector;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.locationtech.jts.algorithm.Orientation;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.CoordinateSequence;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineSegment;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.MultiLineString;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.util.GeometryTransformer;
import org.locationtech.jts.operation.polygonize.Polygonizer;
import org.locationtech.jts.simplify.TopologyPreservingSimplifier;

/**
 * Turns the occupied cells of a grid into JTS polygons with holes: the cell edges between occupied and other
 * cells, as maximal straight lines in cell units (integers, so exact), are polygonised (JTS Polygonizer), and the
 * faces are then put into world coordinates (the origin's yaw honoured; a corner shared by two rings is the same
 * point in both, so validity survives the rounding). Without simplification the CENTER rasterisation of the result
 * reproduces the occupied cells exactly (a cell centre is never on the outline). With a tolerance the outline is
 * simplified by JTS TopologyPreservingSimplifier (no self-intersections, holes kept), trading exactness for fewer
 * vertices. O(cells) to find the lines plus the polygoniser's O(n log n) in their number.
 *
 * <p>DESIGN NOTE: this replaced the union (JTS CascadedPolygonUnion) of one world-coordinate rectangle per row run:
 * on a 100 x 100 map of random cells (732 parts) 0.43-0.87 s against 2.2-4.8 s, on 300 x 300 (11 528 parts)
 * 1.4-8.5 s against 16-34 s (three calls each in one JVM, the first ones cold), and the rotated rectangles' union
 * had produced invalid outlines at large coordinates.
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
        List<LineString> edges = boundaryLines(grid, f);
        if (edges.isEmpty()) {
            return f.createPolygon();
        }
        // the faces of the boundary linework alternate occupied and free from the outside in, and the outermost
        // are occupied (the unbounded face is free): the polygonal extraction keeps exactly the occupied ones
        Polygonizer faces = new Polygonizer(true);
        faces.add(edges);
        // the polygoniser's order of rings and of their start points varies from run to run; the simplifier's
        // result depends on them, so fix them (JTS's normal form)
        Geometry cells = faces.getGeometry();
        cells.normalize();
        double res = g.resolution();
        Geometry outline = new GeometryTransformer() {
            @Override
            protected CoordinateSequence transformCoordinates(CoordinateSequence cells, Geometry parent) {
                Coordinate[] world = new Coordinate[cells.size()];
                for (int i = 0; i < world.length; i++) {
                    world[i] = corner(g, cells.getX(i) * res, cells.getY(i) * res);
                }
                return factory.getCoordinateSequenceFactory().create(world);
            }
        }.transform(cells);
        return toleranceMeters == 0 ? outline : TopologyPreservingSimplifier.simplify(outline, toleranceMeters);
    }

    /**
     * The boundary between occupied and other cells as maximal straight lines on the cell edges, in cell units
     * (x = column, y = row), broken where four boundary edges meet (two occupied cells touching at a corner), so
     * that the lines meet only at their ends (noded, as the polygonizer needs).
     */
    private static List<LineString> boundaryLines(OccupancyGrid grid, GeometryFactory f) {
        int rows = grid.geometry().rows();
        int cols = grid.geometry().cols();
        List<LineString> lines = new ArrayList<>();
        for (int r = 0; r <= rows; r++) {
            // the edges on y = r, between rows r - 1 and r; a vertex (c, r) with boundary edges above and below
            // it as well is a pinch
            int c = 0;
            while (c < cols) {
                if (occupied(grid, r - 1, c) == occupied(grid, r, c)) {
                    c++;
                    continue;
                }
                int start = c++;
                while (c < cols && occupied(grid, r - 1, c) != occupied(grid, r, c)
                        && !(occupied(grid, r - 1, c - 1) != occupied(grid, r - 1, c)
                        && occupied(grid, r, c - 1) != occupied(grid, r, c))) {
                    c++;
                }
                lines.add(line(f, start, r, c, r));
            }
        }
        for (int c = 0; c <= cols; c++) {
            int r = 0;
            while (r < rows) {
                if (occupied(grid, r, c - 1) == occupied(grid, r, c)) {
                    r++;
                    continue;
                }
                int start = r++;
                while (r < rows && occupied(grid, r, c - 1) != occupied(grid, r, c)
                        && !(occupied(grid, r - 1, c - 1) != occupied(grid, r, c - 1)
                        && occupied(grid, r - 1, c) != occupied(grid, r, c))) {
                    r++;
                }
                lines.add(line(f, c, start, c, r));
            }
        }
        return lines;
    }

    /** Whether a cell is occupied; cells outside the grid are not. */
    private static boolean occupied(OccupancyGrid grid, int row, int col) {
        return row >= 0 && col >= 0 && row < grid.geometry().rows() && col < grid.geometry().cols()
                && grid.isOccupied(row, col);
    }

    private static LineString line(GeometryFactory f, int x0, int y0, int x1, int y1) {
        return f.createLineString(new Coordinate[] {new Coordinate(x0, y0), new Coordinate(x1, y1)});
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

    private static Coordinate corner(GridGeometry g, double gridX, double gridY) {
        WorldPoint w = g.gridToWorld(gridX, gridY);
        return new Coordinate(w.x(), w.y());
    }
}
