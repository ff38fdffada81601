package io.envrep.core.occupancy;

import io.envrep.core.grid.Cell;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import java.util.Objects;
import java.util.Optional;

/**
 * Cells along a segment, in grid units (cell (r, c) covers {@code [c, c + 1) x [r, r + 1)}).
 *
 * <p>{@link Traversal#EXACT} (Amanatides and Woo 1987) visits exactly the cells that contain a point of the segment,
 * with the grid's half-open rule: a point on a cell's lower or left edge belongs to that cell. So a segment along a
 * cell edge visits the cells above or right of it, and a segment through a corner steps diagonally when it moves
 * up-right or down-left (the corner point belongs to one cell only), and through the cell that owns the corner
 * when it moves up-left or down-right. Crossings are compared by cross-multiplication, so these ties are exact
 * whenever the products are (for example on dyadic coordinates). {@link Traversal#BRESENHAM} is Bresenham's
 * integer line between the two end cells, the algorithm nav2's and grid_map's line iterators use (where a line
 * passes exactly between two cells, their choice of cell may differ from this one's).
 */
public final class RayTracer {

    /** How cells along a segment are chosen. */
    public enum Traversal {
        /** Every cell the segment passes through (Amanatides-Woo). */
        EXACT,
        /** Bresenham's line between the end cells (one cell per step of the longer axis). */
        BRESENHAM
    }

    /** Receives visited cells. */
    @FunctionalInterface
    public interface CellVisitor {
        /**
         * Visits one cell (possibly outside the grid: callers clip).
         *
         * @param row row index
         * @param col column index
         * @return false to stop the traversal
         */
        boolean visit(int row, int col);
    }

    /** The largest magnitude of a coordinate, in cells, that the traversals take ({@code 2^31 - 1}: int indices). */
    public static final double MAX_COORDINATE = Integer.MAX_VALUE;

    private RayTracer() {
    }

    /**
     * Visits the cells of the segment from {@code (x0, y0)} to {@code (x1, y1)} in grid units, in order from the
     * start, start and end cells included.
     *
     * @param x0        start, columns
     * @param y0        start, rows
     * @param x1        end, columns
     * @param y1        end, rows
     * @param traversal exact or Bresenham
     * @param visitor   receives the cells
     * @throws IllegalArgumentException if a coordinate is not finite or beyond {@link #MAX_COORDINATE}
     */
    public static void traverse(double x0, double y0, double x1, double y1, Traversal traversal,
            CellVisitor visitor) {
        checkSegment(x0, y0, x1, y1);
        if (traversal == Traversal.BRESENHAM) {
            bresenham((int) Math.floor(x0), (int) Math.floor(y0), (int) Math.floor(x1), (int) Math.floor(y1),
                    visitor);
        } else {
            exact(x0, y0, x1, y1, false, visitor);
        }
    }

    /**
     * Visits the cells of a segment in grid units treating cells as closed squares, for collision checks: where the
     * segment crosses a grid corner it steps diagonally whatever its direction, so the two cells that only touch
     * the corner are not visited, and every point of the segment lies in a visited closed cell. "At a corner"
     * allows a relative 1e-9 of the segment's extent in cells: a cell centre that went through world coordinates
     * is rarely exactly {@code c + 0.5} again, and without the allowance most diagonal steps between centres would
     * visit a side cell; the segment may then clip a side cell by about 1e-9 of a cell.
     *
     * @param x0      start, columns
     * @param y0      start, rows
     * @param x1      end, columns
     * @param y1      end, rows
     * @param visitor receives the cells (possibly outside the grid: callers clip)
     * @throws IllegalArgumentException if a coordinate is not finite or beyond {@link #MAX_COORDINATE}
     */
    public static void traverseClosed(double x0, double y0, double x1, double y1, CellVisitor visitor) {
        checkSegment(x0, y0, x1, y1);
        exact(x0, y0, x1, y1, true, visitor);
    }

    private static void checkSegment(double x0, double y0, double x1, double y1) {
        if (!Double.isFinite(x0) || !Double.isFinite(y0) || !Double.isFinite(x1) || !Double.isFinite(y1)) {
            throw new IllegalArgumentException("segment coordinates must be finite, got (" + x0 + ", " + y0 + ") -> ("
                    + x1 + ", " + y1 + ")");
        }
        if (Math.max(Math.max(Math.abs(x0), Math.abs(y0)), Math.max(Math.abs(x1), Math.abs(y1))) > MAX_COORDINATE) {
            throw new IllegalArgumentException("segment coordinates must be within +-(2^31 - 1) cells, got (" + x0
                    + ", " + y0 + ") -> (" + x1 + ", " + y1 + ")");
        }
    }

    private static void exact(double x0, double y0, double x1, double y1, boolean closed, CellVisitor visitor) {
        int cx = (int) Math.floor(x0);
        int cy = (int) Math.floor(y0);
        int ex = (int) Math.floor(x1);
        int ey = (int) Math.floor(y1);
        double dx = x1 - x0;
        double dy = y1 - y0;
        int sx = dx > 0 ? 1 : dx < 0 ? -1 : 0;
        int sy = dy > 0 ? 1 : dy < 0 ? -1 : 0;
        double adx = Math.abs(dx);
        double ady = Math.abs(dy);
        if (!visitor.visit(cy, cx)) {
            return;
        }
        long steps = Math.abs((long) ex - cx) + Math.abs((long) ey - cy);
        // distances from the start to the next x and y boundaries (moving up: the next integer; moving down: the
        // current cell's own edge); each grows by one cell per step along its axis. An axis with no steps left
        // gets an infinite distance, so the comparison below never picks it and needs no special case.
        double nx = cx == ex ? Double.POSITIVE_INFINITY : sx > 0 ? cx + 1 - x0 : x0 - cx;
        double ny = cy == ey ? Double.POSITIVE_INFINITY : sy > 0 ? cy + 1 - y0 : y0 - cy;
        double corner = closed ? 1e-9 * (adx + ady) : 0;
        for (long i = 0; i < steps && (cx != ex || cy != ey); i++) {
            // compare the crossing times nx / adx and ny / ady without dividing (an infinite side never wins)
            double c = nx == Double.POSITIVE_INFINITY ? 1 : ny == Double.POSITIVE_INFINITY ? -1 : nx * ady - ny * adx;
            if (closed && Math.abs(c) <= corner) {
                c = 0; // both sides finite here: an infinite side gives c = +-1
            }
            boolean stepX = c < 0 || (c == 0 && (closed || sx == sy || sx > 0));
            boolean stepY = c > 0 || (c == 0 && (closed || sx == sy || sy > 0));
            if (stepX) {
                cx += sx;
                nx = cx == ex ? Double.POSITIVE_INFINITY : nx + 1;
            }
            if (stepY) {
                cy += sy;
                ny = cy == ey ? Double.POSITIVE_INFINITY : ny + 1;
            }
            if (!visitor.visit(cy, cx)) {
                return;
            }
        }
    }

    private static void bresenham(int x0, int y0, int x1, int y1, CellVisitor visitor) {
        // (the error terms in long: with ends anywhere in the int range they reach 2^33)
        long dx = Math.abs((long) x1 - x0);
        long dy = Math.abs((long) y1 - y0);
        int sx = x0 < x1 ? 1 : -1;
        int sy = y0 < y1 ? 1 : -1;
        long err = dx - dy;
        int x = x0;
        int y = y0;
        while (true) {
            if (!visitor.visit(y, x) || (x == x1 && y == y1)) {
                return;
            }
            long e2 = 2 * err;
            if (e2 > -dy) {
                err -= dy;
                x += sx;
            }
            if (e2 < dx) {
                err += dx;
                y += sy;
            }
        }
    }

    /**
     * The first occupied cell along a segment in world coordinates (the exact traversal), as a first-hit raycast.
     *
     * @param grid the grid
     * @param from the start point
     * @param to   the end point
     * @return the first occupied cell inside the grid, or empty if the segment is clear
     * @throws IllegalArgumentException if a point lies farther than {@link #MAX_COORDINATE} cells from the origin
     */
    public static Optional<Cell> firstHit(OccupancyGrid grid, WorldPoint from, WorldPoint to) {
        Objects.requireNonNull(grid, "grid");
        GridGeometry g = grid.geometry();
        double[] a = g.worldToGrid(from);
        double[] b = g.worldToGrid(to);
        double res = g.resolution();
        Cell[] hit = new Cell[1];
        traverse(a[0] / res, a[1] / res, b[0] / res, b[1] / res, Traversal.EXACT, (row, col) -> {
            if (g.contains(row, col) && grid.isOccupied(row, col)) {
                hit[0] = new Cell(row, col);
                return false;
            }
            return true;
        });
        return Optional.ofNullable(hit[0]);
    }
}
