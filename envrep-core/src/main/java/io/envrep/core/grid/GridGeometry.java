package io.envrep.core.grid;

import java.util.Objects;
import java.util.Optional;

/**
 * The frame of a grid: its size in cells, its resolution and the world pose of its origin.
 *
 * <p>Conventions (the same as ROS {@code map.yaml} and {@code nav_msgs/OccupancyGrid}):
 * <ul>
 *   <li>{@code origin} is the world pose of the <em>outer corner</em> of cell (0, 0); its yaw rotates the whole
 *       grid about that corner (honoured here, unlike nav2 and grid_map, which ignore it).</li>
 *   <li>Cells are indexed {@code (row, col)}. Rows grow along the grid frame's +y and columns along +x, so row 0
 *       is the bottom row. Cell (r, c) covers {@code [c, c + 1) x [r, r + 1)} times {@code resolution} in the
 *       grid frame, and its centre is {@code ((c + 0.5) * resolution, (r + 0.5) * resolution)}.</li>
 *   <li>Storage order is row-major: {@code index = row * cols + col}.</li>
 *   <li>World to cell: a point on a cell's lower or left edge belongs to that cell; a point on the grid's upper
 *       or right edge, or outside, has no cell ({@link Optional#empty()}).</li>
 * </ul>
 *
 * @param rows       number of rows, {@code >= 1}
 * @param cols       number of columns, {@code >= 1}
 * @param resolution cell side in metres, finite and {@code > 0}
 * @param origin     world pose of the outer corner of cell (0, 0)
 */
public record GridGeometry(int rows, int cols, double resolution, Pose2D origin) {

    /** The largest number of cells a grid may have: the largest Java array. */
    public static final long MAX_CELLS = Integer.MAX_VALUE - 8L;

    /**
     * Validates the frame.
     *
     * @param rows the component of the same name
     * @param cols the component of the same name
     * @param resolution the component of the same name
     * @param origin the component of the same name
     * @throws IllegalArgumentException if rows or cols is {@code < 1}, if {@code rows * cols} exceeds
     *                                  {@link #MAX_CELLS}, or if the resolution is not finite and positive
     * @throws NullPointerException     if origin is null
     */
    public GridGeometry {
        if (rows < 1 || cols < 1) {
            throw new IllegalArgumentException("grid size must be at least 1 x 1 cells, got " + rows + " rows x "
                    + cols + " cols");
        }
        long cells = (long) rows * cols;
        if (cells > MAX_CELLS) {
            throw new IllegalArgumentException("grid of " + rows + " x " + cols + " = " + cells
                    + " cells exceeds the maximum of " + MAX_CELLS + " cells");
        }
        if (!(resolution > 0) || !Double.isFinite(resolution)) {
            throw new IllegalArgumentException("resolution must be finite and > 0, got " + resolution);
        }
        Objects.requireNonNull(origin, "origin");
    }

    /**
     * A grid frame whose cell (0, 0) has its outer corner at the world origin, with zero yaw.
     *
     * @param rows       number of rows
     * @param cols       number of columns
     * @param resolution metres per cell
     * @return the frame
     * @throws IllegalArgumentException as the canonical constructor
     */
    public static GridGeometry of(int rows, int cols, double resolution) {
        return new GridGeometry(rows, cols, resolution, Pose2D.ORIGIN);
    }

    /**
     * This frame moved to another origin pose.
     *
     * @param newOrigin world pose of the outer corner of cell (0, 0)
     * @return a frame with the same size and resolution
     */
    public GridGeometry withOrigin(Pose2D newOrigin) {
        return new GridGeometry(rows, cols, resolution, newOrigin);
    }

    /**
     * The number of cells, {@code rows * cols}.
     *
     * @return the cell count (it always fits in an {@code int})
     */
    public int cellCount() {
        return rows * cols;
    }

    /**
     * Whether {@code (row, col)} is a cell of this grid.
     *
     * @param row row index
     * @param col column index
     * @return true if {@code 0 <= row < rows} and {@code 0 <= col < cols}
     */
    public boolean contains(int row, int col) {
        return row >= 0 && row < rows && col >= 0 && col < cols;
    }

    /**
     * The row-major storage index of a cell.
     *
     * @param row row index
     * @param col column index
     * @return {@code row * cols + col}
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public int index(int row, int col) {
        Objects.checkIndex(row, rows);
        Objects.checkIndex(col, cols);
        return row * cols + col;
    }

    /**
     * The world position of a cell's centre, {@code origin ⊕ ((col + 0.5) * res, (row + 0.5) * res)}.
     * With zero yaw this is computed as {@code origin.x + (col + 0.5) * resolution} (one rounding per axis).
     *
     * @param row row index
     * @param col column index
     * @return the centre in world coordinates
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public WorldPoint cellCenter(int row, int col) {
        Objects.checkIndex(row, rows);
        Objects.checkIndex(col, cols);
        return gridToWorld((col + 0.5) * resolution, (row + 0.5) * resolution);
    }

    /**
     * Converts grid-frame coordinates (metres from the corner of cell (0, 0), along the grid's columns and
     * rows) to world coordinates.
     *
     * @param gridX metres along the columns
     * @param gridY metres along the rows
     * @return the world point
     */
    public WorldPoint gridToWorld(double gridX, double gridY) {
        if (origin.yaw() == 0.0) {
            return new WorldPoint(origin.x() + gridX, origin.y() + gridY);
        }
        double cos = Math.cos(origin.yaw());
        double sin = Math.sin(origin.yaw());
        return new WorldPoint(origin.x() + cos * gridX - sin * gridY, origin.y() + sin * gridX + cos * gridY);
    }

    /**
     * Converts a world point to grid-frame coordinates (the inverse of {@link #gridToWorld}).
     *
     * @param point a world point
     * @return {@code {gridX, gridY}} in metres
     */
    public double[] worldToGrid(WorldPoint point) {
        double dx = point.x() - origin.x();
        double dy = point.y() - origin.y();
        if (origin.yaw() == 0.0) {
            return new double[] {dx, dy};
        }
        double cos = Math.cos(origin.yaw());
        double sin = Math.sin(origin.yaw());
        return new double[] {cos * dx + sin * dy, -sin * dx + cos * dy};
    }

    /**
     * The cell containing a world point.
     *
     * @param point a world point
     * @return the cell, or empty if the point is outside the grid (a point on the upper or right edge is outside)
     */
    public Optional<Cell> worldToCell(WorldPoint point) {
        double[] g = worldToGrid(point);
        double fc = Math.floor(g[0] / resolution);
        double fr = Math.floor(g[1] / resolution);
        if (fc < 0 || fr < 0 || fc >= cols || fr >= rows) {
            return Optional.empty();
        }
        return Optional.of(new Cell((int) fr, (int) fc));
    }

    /**
     * The width of the grid along its columns, {@code cols * resolution} metres.
     *
     * @return width in metres
     */
    public double widthMeters() {
        return cols * resolution;
    }

    /**
     * The height of the grid along its rows, {@code rows * resolution} metres.
     *
     * @return height in metres
     */
    public double heightMeters() {
        return rows * resolution;
    }
}
