package io.envrep.graph.io;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.envrep.core.distance.UnknownCells;
import io.envrep.core.grid.Cell;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import io.envrep.core.inflation.CollisionRule;
import io.envrep.core.inflation.DiscInflation;
import java.io.IOException;
import java.io.Writer;
import java.util.Objects;
import java.util.Optional;

/**
 * PathPlanner's navigation grid ({@code deploy/pathplanner/navgrid.json}): {@code field_size {x, y}} in metres,
 * {@code nodeSizeMeters}, and {@code grid}, rows of booleans, {@code true} for an obstacle node. Row i covers
 * {@code y} in {@code [i, i + 1) * nodeSize} and column j covers {@code x} in {@code [j, j + 1) * nodeSize}, both
 * from the field origin, with {@code ceil(size / nodeSize)} rows and columns, as PathPlanner reads it.
 *
 * <p>PathPlanner wants a node free only where the robot's centre may be, so the robot radius is applied here (its
 * users paint that buffer by hand): a node is an obstacle unless every map cell it overlaps is free after
 * conservative disc inflation by the radius ({@code sdf >= r + √2/2·Δ}, unknown cells as obstacles: every point of
 * such a cell is at least r from every obstacle cell centre); nodes beyond the map are obstacles. Cells are found
 * by sampling each node at half-cell spacing, which finds every overlapped cell of a map without yaw.
 */
public final class PathPlannerNavGrid {

    private static final ObjectMapper JSON = new ObjectMapper();

    private final double fieldX;
    private final double fieldY;
    private final double nodeSize;
    private final boolean[][] obstacle;

    private PathPlannerNavGrid(double fieldX, double fieldY, double nodeSize, boolean[][] obstacle) {
        this.fieldX = fieldX;
        this.fieldY = fieldY;
        this.nodeSize = nodeSize;
        this.obstacle = obstacle;
    }

    /**
     * Which nodes are obstacles, for {@link #of(double, double, double, NodeTest)}. A node covers a half-open square
     * as PathPlanner reads it; a test may measure the closed square, to be conservative (as {@code envrep navgrid}
     * does for obstacle geometry).
     */
    @FunctionalInterface
    public interface NodeTest {
        /**
         * Whether a node is an obstacle.
         *
         * @param row the node's row: it covers {@code y} in {@code [row, row + 1) * nodeSize}
         * @param col the node's column: it covers {@code x} in {@code [col, col + 1) * nodeSize}
         * @return true for an obstacle node
         */
        boolean isObstacle(int row, int col);
    }

    /**
     * Makes the navigation grid of a map, the map's world frame being PathPlanner's field frame.
     *
     * @param grid         the map
     * @param radiusMeters the robot radius in metres, {@code >= 0}
     * @param nodeSize     the node size in metres ({@code > 0}; PathPlanner's default is 0.2)
     * @param fieldX       the field length along x in metres ({@code > 0})
     * @param fieldY       the field width along y in metres ({@code > 0})
     * @return the navigation grid
     * @throws IllegalArgumentException if a size is not positive and finite, or the grid would have more than
     *                                  {@code 10^8} nodes
     */
    public static PathPlannerNavGrid of(OccupancyGrid grid, double radiusMeters, double nodeSize, double fieldX,
            double fieldY) {
        Objects.requireNonNull(grid, "grid");
        requireSizes(nodeSize, fieldX, fieldY);
        OccupancyGrid free = DiscInflation.inflate(grid, new DiscInflation.Options(radiusMeters, CollisionRule.OPEN,
                true), UnknownCells.OCCUPIED);
        GridGeometry geo = grid.geometry();
        // sample each node's half-open square [j, j + 1) x [i, i + 1) (in nodes) at spacing at most half a map
        // cell, edges included (the far ones a billionth of a node inside), so that every cell it overlaps is seen
        int samples = Math.max(2, (int) Math.ceil(2 * nodeSize / geo.resolution()) + 1);
        double last = 1 - 1e-9;
        return of(fieldX, fieldY, nodeSize, (i, j) -> {
            for (int a = 0; a < samples; a++) {
                double y = (i + last * a / (samples - 1)) * nodeSize;
                for (int b = 0; b < samples; b++) {
                    double x = (j + last * b / (samples - 1)) * nodeSize;
                    Optional<Cell> c = geo.worldToCell(new WorldPoint(x, y));
                    if (c.isEmpty() || free.state(c.get().row(), c.get().col()) != CellState.FREE) {
                        return true;
                    }
                }
            }
            return false;
        });
    }

    /**
     * Makes a navigation grid whose obstacle nodes a test picks (for obstacles that are not a grid, such as
     * polygons measured exactly), node by node in row-major order.
     *
     * @param fieldX   the field length along x in metres ({@code > 0})
     * @param fieldY   the field width along y in metres ({@code > 0})
     * @param nodeSize the node size in metres ({@code > 0})
     * @param obstacle which nodes are obstacles
     * @return the navigation grid, {@code ceil(fieldY / nodeSize)} rows by {@code ceil(fieldX / nodeSize)} columns
     * @throws IllegalArgumentException if a size is not positive and finite, or the grid would have more than
     *                                  {@code 10^8} nodes
     */
    public static PathPlannerNavGrid of(double fieldX, double fieldY, double nodeSize, NodeTest obstacle) {
        Objects.requireNonNull(obstacle, "obstacle");
        long[] shape = requireSizes(nodeSize, fieldX, fieldY);
        boolean[][] nodes = new boolean[(int) shape[0]][(int) shape[1]];
        for (int i = 0; i < nodes.length; i++) {
            for (int j = 0; j < nodes[i].length; j++) {
                nodes[i][j] = obstacle.isObstacle(i, j);
            }
        }
        return new PathPlannerNavGrid(fieldX, fieldY, nodeSize, nodes);
    }

    /** The rows and columns of a navigation grid of these sizes, validated. */
    private static long[] requireSizes(double nodeSize, double fieldX, double fieldY) {
        for (double v : new double[] {nodeSize, fieldX, fieldY}) {
            if (!(v > 0) || !Double.isFinite(v)) {
                throw new IllegalArgumentException("node and field sizes must be finite and > 0 m, got node "
                        + nodeSize + ", field " + fieldX + " x " + fieldY);
            }
        }
        // whole nodes, with 1e-9 of a node of slack so that 0.9 m at 0.3 m is 3 nodes, not 4
        double rowsExact = Math.ceil(fieldY / nodeSize - 1e-9);
        double colsExact = Math.ceil(fieldX / nodeSize - 1e-9);
        long rows = (long) Math.max(1, rowsExact);
        long cols = (long) Math.max(1, colsExact);
        // (in doubles: the counts of a huge field overflow a long's product)
        if (rowsExact * colsExact > 100_000_000.0) {
            throw new IllegalArgumentException("a navigation grid of " + rowsExact + " x " + colsExact + " nodes is too "
                    + "large (at most 10^8); use a larger node size");
        }
        return new long[] {rows, cols};
    }

    /**
     * Whether a node is an obstacle.
     *
     * @param row the row (along y)
     * @param col the column (along x)
     * @return true for an obstacle node
     * @throws IndexOutOfBoundsException outside the grid
     */
    public boolean isObstacle(int row, int col) {
        return obstacle[row][col];
    }

    /**
     * Rows (along y).
     *
     * @return the row count
     */
    public int rows() {
        return obstacle.length;
    }

    /**
     * Columns (along x).
     *
     * @return the column count
     */
    public int cols() {
        return obstacle.length == 0 ? 0 : obstacle[0].length;
    }

    /**
     * Writes {@code navgrid.json}.
     *
     * @param out the destination; written, not closed
     * @throws IOException if writing fails
     */
    public void write(Writer out) throws IOException {
        ObjectNode root = JSON.createObjectNode();
        ObjectNode size = root.putObject("field_size");
        size.put("x", fieldX);
        size.put("y", fieldY);
        root.put("nodeSizeMeters", nodeSize);
        ArrayNode rowsNode = root.putArray("grid");
        for (boolean[] row : obstacle) {
            ArrayNode r = rowsNode.addArray();
            for (boolean b : row) {
                r.add(b);
            }
        }
        com.fasterxml.jackson.core.JsonGenerator gen = JSON.getFactory().createGenerator(out);
        gen.disable(com.fasterxml.jackson.core.JsonGenerator.Feature.AUTO_CLOSE_TARGET);
        JSON.writeValue(gen, root);
        out.flush();
    }
}
