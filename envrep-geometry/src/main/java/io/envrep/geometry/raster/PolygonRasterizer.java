package io.envrep.geometry.raster;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import io.envrep.core.occupancy.RayTracer;
import io.envrep.geometry.internal.ScanlineKernel;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryCollection;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.Polygon;

/**
 * Rasterises polygonal JTS geometry (a {@link Polygon}, a {@code MultiPolygon}, or a collection of them) into an
 * occupancy grid: the cells selected by the {@link RasterRule} become {@link CellState#OCCUPIED}.
 *
 * <p>{@link RasterRule#ANY} also takes line strings (the cells they pass through). Coordinates are world
 * coordinates in metres. With a zero-yaw origin the rule is evaluated in world
 * coordinates; with a rotated origin the rings are first rotated into the grid frame. Rings are used in the order
 * given (nothing is normalised), as the seed does. Scanline: O(rows * (edges + log edges) + filled cells), no
 * per-cell point-in-polygon test.
 *
 * <p>Use the static {@link #rasterize(Geometry, GridGeometry)} for the defaults or {@link #of(Options)}.
 */
public final class PolygonRasterizer {

    /**
     * Options of a rasteriser.
     *
     * @param rule       which cells a polygon occupies
     * @param arithmetic how cell-centre coordinates are computed
     */
    public record Options(RasterRule rule, CenterArithmetic arithmetic) {

        /** The CENTER rule with standard arithmetic. */
        public static final Options DEFAULT = new Options(RasterRule.CENTER, CenterArithmetic.STANDARD);

        /** The seed lab's {@code rasterize_polygons} exactly: the CENTER rule with NumPy's arange centres. */
        public static final Options SEED = new Options(RasterRule.CENTER, CenterArithmetic.NUMPY_ARANGE);

        /**
         * Validates the options.
         *
         * @param rule       which cells a polygon occupies
         * @param arithmetic how cell-centre coordinates are computed
         * @throws NullPointerException if an option is null
         */
        public Options {
            Objects.requireNonNull(rule, "rule");
            Objects.requireNonNull(arithmetic, "arithmetic");
        }
    }

    /**
     * How far outside the grid, in cells, a point of a boundary or line still counts as on its outer edge (the
     * rounding of world coordinates to grid units, and of the bounds to whole cells).
     */
    static final double EDGE_SLACK = 1e-9;

    private final Options options;

    private PolygonRasterizer(Options options) {
        this.options = Objects.requireNonNull(options, "options");
    }

    /**
     * A rasteriser with the given options.
     *
     * @param options the options
     * @return the rasteriser
     */
    public static PolygonRasterizer of(Options options) {
        return new PolygonRasterizer(options);
    }

    /**
     * Rasterises with the default options into a new grid (cells outside the geometry are free).
     *
     * @param geometry polygonal geometry in world coordinates
     * @param grid     the frame of the result
     * @return the grid
     * @throws IllegalArgumentException if the geometry is empty, not polygonal, or has a non-finite coordinate
     */
    public static OccupancyGrid rasterize(Geometry geometry, GridGeometry grid) {
        return of(Options.DEFAULT).apply(geometry, grid);
    }

    /**
     * Rasterises into a new grid whose other cells are free.
     *
     * @param geometry polygonal geometry in world coordinates
     * @param grid     the frame of the result
     * @return the grid
     * @throws IllegalArgumentException if the geometry is empty, not polygonal, or has a non-finite coordinate
     */
    public OccupancyGrid apply(Geometry geometry, GridGeometry grid) {
        OccupancyGrid.Builder builder = OccupancyGrid.builder(Objects.requireNonNull(grid, "grid"));
        applyTo(geometry, builder);
        return builder.build();
    }

    /**
     * Marks the geometry's cells as occupied in a grid under construction; other cells are left as they are.
     *
     * @param geometry polygonal geometry in world coordinates
     * @param builder  the grid under construction; modified
     * @throws IllegalArgumentException if the geometry is empty, not polygonal, or has a non-finite coordinate
     */
    public void applyTo(Geometry geometry, OccupancyGrid.Builder builder) {
        Objects.requireNonNull(geometry, "geometry");
        Objects.requireNonNull(builder, "builder");
        List<Polygon> polygons = new ArrayList<>();
        List<LineString> lines = new ArrayList<>();
        collect(geometry, polygons, lines, options.rule() == RasterRule.ANY);
        GridGeometry g = builder.geometry();
        double yaw = g.origin().yaw();
        // Zero yaw: evaluate in world coordinates (centres include the origin). Otherwise: in the grid frame.
        double ox = yaw == 0.0 ? g.origin().x() : 0.0;
        double oy = yaw == 0.0 ? g.origin().y() : 0.0;
        double[] xs = centres(ox, g.resolution(), g.cols());
        double[] ys = centres(oy, g.resolution(), g.rows());
        byte occupied = (byte) CellState.OCCUPIED.code();
        byte[] codes = builder.codesView();
        byte[] center = options.rule() == RasterRule.ALL ? new byte[codes.length] : codes;
        List<double[]> outlines = new ArrayList<>();
        for (Polygon p : polygons) {
            double[][] rings = new double[1 + p.getNumInteriorRing()][];
            rings[0] = ringCoordinates(p.getExteriorRing(), g);
            for (int h = 0; h < p.getNumInteriorRing(); h++) {
                rings[h + 1] = ringCoordinates(p.getInteriorRingN(h), g);
            }
            ScanlineKernel.fillCenters(rings, g.rows(), g.cols(), xs, ys, center, occupied);
            outlines.addAll(List.of(rings));
        }
        if (options.rule() == RasterRule.CENTER) {
            return;
        }
        // the cells the boundaries (and lines) pass through, by the exact traversal in grid units; for ANY, of a
        // polygon's boundary only the cells whose open square it enters (then polygon interior lies in it too), so
        // that an edge along a cell edge marks the cells on its inner side alone
        boolean any = options.rule() == RasterRule.ANY;
        boolean[] boundary = new boolean[codes.length];
        int ringCount = outlines.size();
        Coordinate[] cell = {new Coordinate(), new Coordinate(), new Coordinate(), new Coordinate()};
        for (LineString line : lines) {
            outlines.add(ringCoordinates(line, g));
        }
        double res = g.resolution();
        int rows = g.rows();
        int cols = g.cols();
        for (int o = 0; o < outlines.size(); o++) {
            double[] xy = outlines.get(o);
            boolean ring = o < ringCount;
            for (int i = 0; i + 3 < xy.length; i += 2) {
                double x0 = (xy[i] - ox) / res;
                double y0 = (xy[i + 1] - oy) / res;
                double x1 = (xy[i + 2] - ox) / res;
                double y1 = (xy[i + 3] - oy) / res;
                if (Math.max(x0, x1) < -1 || Math.min(x0, x1) > cols + 1 || Math.max(y0, y1) < -1
                        || Math.min(y0, y1) > rows + 1) {
                    // wholly beyond the grid (by more than a cell, so beyond the edge slabs too): no cell of it to
                    // mark, and its traversal could be long (an edge a thousand kilometres off)
                    continue;
                }
                Coordinate a = new Coordinate(x0, y0);
                Coordinate b = new Coordinate(x1, y1);
                RayTracer.traverse(x0, y0, x1, y1, RayTracer.Traversal.EXACT, (row, col) -> {
                    if (g.contains(row, col) && (!any || !ring || entersCell(x0, y0, x1, y1, row, col, a, b, cell))) {
                        boundary[row * cols + col] = true;
                    }
                    return true;
                });
                if (any && !ring) {
                    // the grid's outer edges are closed: points of a line on them (or within EDGE_SLACK outside)
                    // are in the edge cells, so that a wall along the map's right or top edge is not lost to the
                    // half-open cells
                    markEdge(x0, y0, x1, y1, -EDGE_SLACK, 0, rows, r -> boundary[r * cols] = true);
                    markEdge(x0, y0, x1, y1, cols, cols + EDGE_SLACK, rows, r -> boundary[r * cols + cols - 1] = true);
                    markEdge(y0, x0, y1, x1, -EDGE_SLACK, 0, cols, c -> boundary[c] = true);
                    markEdge(y0, x0, y1, x1, rows, rows + EDGE_SLACK, cols,
                            c -> boundary[(rows - 1) * cols + c] = true);
                }
            }
        }
        if (any) {
            for (int i = 0; i < codes.length; i++) {
                if (boundary[i]) {
                    codes[i] = occupied;
                }
            }
            return;
        }
        // ALL: CENTER cells away from the boundary are inside; next to it, test the closed square exactly
        SquareCover cover = new SquareCover(polygons, false);
        Coordinate[] square = new Coordinate[4];
        for (int r = 0; r < rows; r++) {
            for (int c = 0; c < cols; c++) {
                int i = r * cols + c;
                if (center[i] != occupied) {
                    continue;
                }
                if (!nearBoundary(boundary, rows, cols, r, c)) {
                    codes[i] = occupied;
                    continue;
                }
                WorldPoint mid = g.gridToWorld((c + 0.5) * res, (r + 0.5) * res);
                if (cover.covers(square(g, r, c, square), new Coordinate(mid.x(), mid.y()))) {
                    codes[i] = occupied;
                }
            }
        }
    }

    /**
     * Whether segment (x0, y0)-(x1, y1), grid units, meets the open square of cell (row, col): at once when the
     * middle of its part in the closed square, computed in floating point, lies 1e-9 inside (the rounding is far
     * below that), else by JTS's robust orientation predicate on a and b (the same points), the square's corners
     * written into q.
     */
    private static boolean entersCell(double x0, double y0, double x1, double y1, int row, int col, Coordinate a,
            Coordinate b, Coordinate[] q) {
        double dx = x1 - x0;
        double dy = y1 - y0;
        double t0 = 0;
        double t1 = 1;
        double[] p = {-dx, dx, -dy, dy};
        double[] d = {x0 - col, col + 1 - x0, y0 - row, row + 1 - y0};
        for (int k = 0; k < 4 && t0 <= t1; k++) {
            if (p[k] == 0) {
                if (d[k] < 0) {
                    t1 = -1;
                }
            } else if (p[k] < 0) {
                t0 = Math.max(t0, d[k] / p[k]);
            } else {
                t1 = Math.min(t1, d[k] / p[k]);
            }
        }
        if (t0 <= t1) {
            double t = (t0 + t1) / 2;
            double mx = x0 + t * dx;
            double my = y0 + t * dy;
            if (mx > col + 1e-9 && mx < col + 1 - 1e-9 && my > row + 1e-9 && my < row + 1 - 1e-9) {
                return true;
            }
        }
        return SquareCover.meetsOpen(cellSquare(q, row, col), a, b);
    }

    /** The corners of cell (row, col) in grid units, counterclockwise, into {@code q}. */
    private static Coordinate[] cellSquare(Coordinate[] q, int row, int col) {
        q[0].x = col;
        q[0].y = row;
        q[1].x = col + 1;
        q[1].y = row;
        q[2].x = col + 1;
        q[2].y = row + 1;
        q[3].x = col;
        q[3].y = row + 1;
        return q;
    }

    /**
     * Marks, for the part of segment (a0, b0)-(a1, b1) with {@code a} in the slab {@code [lo, hi]} (a band along one
     * outer edge of the grid, a being the coordinate across it), the cells {@code floor(b)} it spans, clamped to
     * {@code [0, cells)}; nothing if the part misses the grid's extent {@code [-EDGE_SLACK, cells + EDGE_SLACK]}.
     */
    private static void markEdge(double a0, double b0, double a1, double b1, double lo, double hi, int cells,
            java.util.function.IntConsumer mark) {
        double t0 = 0;
        double t1 = 1;
        double da = a1 - a0;
        if (da == 0) {
            if (a0 < lo || a0 > hi) {
                return;
            }
        } else {
            double ta = (lo - a0) / da;
            double tb = (hi - a0) / da;
            t0 = Math.max(0, Math.min(ta, tb));
            t1 = Math.min(1, Math.max(ta, tb));
            if (t0 > t1) {
                return;
            }
        }
        double from = b0 + t0 * (b1 - b0);
        double to = b0 + t1 * (b1 - b0);
        double low = Math.min(from, to);
        double high = Math.max(from, to);
        if (high < -EDGE_SLACK || low > cells + EDGE_SLACK) {
            return;
        }
        int first = (int) Math.max(0, Math.min(cells - 1, Math.floor(low)));
        int last = (int) Math.max(0, Math.min(cells - 1, Math.floor(high)));
        for (int k = first; k <= last; k++) {
            mark.accept(k);
        }
    }

    private static boolean nearBoundary(boolean[] boundary, int rows, int cols, int r, int c) {
        for (int dr = -1; dr <= 1; dr++) {
            for (int dc = -1; dc <= 1; dc++) {
                int rr = r + dr;
                int cc = c + dc;
                if (rr >= 0 && cc >= 0 && rr < rows && cc < cols && boundary[rr * cols + cc]) {
                    return true;
                }
            }
        }
        return false;
    }

    /** The corners of cell (r, c) in world coordinates, counterclockwise from (c, r), into {@code out}. */
    private static Coordinate[] square(GridGeometry g, int r, int c, Coordinate[] out) {
        double res = g.resolution();
        double[][] corners = {{c * res, r * res}, {(c + 1) * res, r * res}, {(c + 1) * res, (r + 1) * res},
            {c * res, (r + 1) * res}};
        for (int k = 0; k < 4; k++) {
            WorldPoint w = g.gridToWorld(corners[k][0], corners[k][1]);
            out[k] = new Coordinate(w.x(), w.y());
        }
        return out;
    }

    /**
     * The options of this rasteriser.
     *
     * @return the options
     */
    public Options options() {
        return options;
    }

    private double[] centres(double origin, double resolution, int n) {
        double[] c = new double[n];
        if (options.arithmetic() == CenterArithmetic.NUMPY_ARANGE) {
            double start = origin + 0.5 * resolution;
            double step = (start + resolution) - start;
            for (int i = 0; i < n; i++) {
                c[i] = start + i * step;
            }
        } else {
            for (int i = 0; i < n; i++) {
                c[i] = origin + (i + 0.5) * resolution;
            }
        }
        return c;
    }

    private static double[] ringCoordinates(LineString ring, GridGeometry g) {
        Coordinate[] cs = ring.getCoordinates();
        double[] xy = new double[2 * cs.length];
        double yaw = g.origin().yaw();
        double cos = Math.cos(yaw);
        double sin = Math.sin(yaw);
        for (int i = 0; i < cs.length; i++) {
            double x = cs[i].x;
            double y = cs[i].y;
            if (!Double.isFinite(x) || !Double.isFinite(y)) {
                throw new IllegalArgumentException("geometry coordinates must be finite, got (" + x + ", " + y
                        + ") at vertex " + i + " of a ring");
            }
            if (yaw == 0.0) {
                xy[2 * i] = x;
                xy[2 * i + 1] = y;
            } else {
                double dx = x - g.origin().x();
                double dy = y - g.origin().y();
                xy[2 * i] = cos * dx + sin * dy;
                xy[2 * i + 1] = -sin * dx + cos * dy;
            }
        }
        return xy;
    }

    private static void collect(Geometry geometry, List<Polygon> polygons, List<LineString> lines,
            boolean linesAllowed) {
        if (geometry.isEmpty()) {
            throw new IllegalArgumentException("geometry must not be empty, got " + geometry.getGeometryType()
                    + " EMPTY");
        }
        for (int i = 0; i < geometry.getNumGeometries(); i++) {
            Geometry part = geometry.getGeometryN(i);
            if (part instanceof Polygon) {
                polygons.add((Polygon) part);
            } else if (part instanceof LineString && linesAllowed) {
                lines.add((LineString) part);
            } else if (part instanceof GeometryCollection) {
                collect(part, polygons, lines, linesAllowed);
            } else {
                throw new IllegalArgumentException("geometry must be polygonal (Polygon or MultiPolygon)"
                        + (linesAllowed ? " or linear" : "") + ", got " + part.getGeometryType());
            }
        }
    }
}
