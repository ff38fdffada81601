package io.envrep.geometry.vector;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.operation.union.CascadedPolygonUnion;
import org.locationtech.jts.simplify.TopologyPreservingSimplifier;

/**
 * Turns the occupied cells of a grid into JTS polygons with holes: each row's runs of occupied cells become
 * rectangles (in world coordinates, the origin's yaw honoured), and their union (JTS CascadedPolygonUnion) is the
 * exact outline of the occupied area. Without simplification the CENTER rasterisation of the result reproduces the
 * occupied cells exactly (a cell centre is never on the outline). With a tolerance the outline is simplified by JTS
 * TopologyPreservingSimplifier (no self-intersections, holes kept), trading exactness for fewer vertices.
 * O(cells) to find the runs plus the union's O(n log n) in the number of runs.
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
