package io.envrep.graph.planning;

import io.envrep.core.costmap.CostGrid;
import io.envrep.core.grid.Cell;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * A* on a grid: 8-connected, no corner cutting (a diagonal step needs both cells beside it passable), the octile
 * heuristic, and optional cost weighting on a nav2 cost grid. Entering a cell of cost c costs {@code step length *
 * (1 + w * c / 252)} (w = 0: shortest paths through cell centres), so the heuristic stays admissible and the paths
 * are optimal on the 8-connected lattice.
 *
 * <p>Memory: primitive arrays only, about 14 bytes per cell (a double, an int and a byte of search state plus the
 * cost code), allocated once per planner and reused; no object per cell. Each query is O(n log n) in the cells it
 * settles. Queries on one planner are serialised (the method is synchronized); use one planner per thread for
 * parallel queries.
 */
public final class GridAStar {

    /**
     * How a nav2 cost grid is searched.
     *
     * @param costWeight         w {@code >= 0}: how much cell costs lengthen a step (0: costs are ignored)
     * @param unknownTraversable whether cells of cost 255 (no information) may be entered, as nav2's
     *                           {@code allow_unknown}; they then count as cost 252
     */
    public record Options(double costWeight, boolean unknownTraversable) {

        /** Shortest paths, unknown cells blocked. */
        public static final Options DEFAULT = new Options(0, false);

        /**
         * Validates the options.
         *
         * @param costWeight the component of the same name
         * @param unknownTraversable the component of the same name
         * @throws IllegalArgumentException if the weight is negative or not finite
         */
        public Options {
            if (!(costWeight >= 0) || !Double.isFinite(costWeight)) {
                throw new IllegalArgumentException("cost weight must be finite and >= 0, got " + costWeight);
            }
        }
    }

    private final GridGeometry geometry;
    private final GridSearch search;

    private GridAStar(GridGeometry geometry, byte[] cost, double costWeight) {
        this.geometry = geometry;
        this.search = new GridSearch(geometry.rows(), geometry.cols(), cost, costWeight);
    }

    /**
     * A planner over the FREE cells of an occupancy grid (occupied and unknown cells are blocked). For a disc
     * robot, plan on the inflated grid ({@code DiscInflation}).
     *
     * @param grid the grid
     * @return the planner
     */
    public static GridAStar of(OccupancyGrid grid) {
        byte[] codes = grid.codesView();
        byte[] cost = new byte[codes.length];
        byte free = (byte) CellState.FREE.code();
        for (int i = 0; i < codes.length; i++) {
            cost[i] = codes[i] == free ? 0 : (byte) GridSearch.BLOCKED;
        }
        return new GridAStar(grid.geometry(), cost, 0);
    }

    /**
     * A planner over a nav2 cost grid: LETHAL (254) and INSCRIBED (253) cells are blocked (the robot's centre
     * there collides), NO_INFORMATION (255) as the options say.
     *
     * @param costs   the cost grid
     * @param options cost weight and the unknown rule
     * @return the planner
     */
    public static GridAStar of(CostGrid costs, Options options) {
        Objects.requireNonNull(options, "options");
        byte[] in = costs.costsView();
        byte[] cost = new byte[in.length];
        for (int i = 0; i < in.length; i++) {
            int c = in[i] & 0xFF;
            if (c == CostGrid.NO_INFORMATION) {
                c = options.unknownTraversable() ? CostGrid.MAX_NON_OBSTACLE : GridSearch.BLOCKED;
            } else if (c >= CostGrid.INSCRIBED) {
                c = GridSearch.BLOCKED;
            }
            cost[i] = (byte) c;
        }
        return new GridAStar(costs.geometry(), cost, options.costWeight());
    }

    /**
     * The geometry of the grid searched.
     *
     * @return the geometry
     */
    public GridGeometry geometry() {
        return geometry;
    }

    /**
     * The optimal 8-connected path between two cells.
     *
     * @param start the start cell
     * @param goal  the goal cell
     * @return the path, or {@link GridPath#none} when the goal cannot be reached or either cell is blocked
     * @throws IllegalArgumentException if a cell is outside the grid
     */
    public synchronized GridPath plan(Cell start, Cell goal) {
        int s = index(start, "start");
        int t = index(goal, "goal");
        double cost = search.aStar(s, t);
        if (cost == Double.POSITIVE_INFINITY) {
            return GridPath.none(search.expanded());
        }
        return toPath(search.path(t), cost);
    }

    /**
     * The optimal 8-connected path between the cells of two world points.
     *
     * @param start the start point
     * @param goal  the goal point
     * @return the path through cell centres, or {@link GridPath#none}
     * @throws IllegalArgumentException if a point is outside the grid
     */
    public GridPath plan(WorldPoint start, WorldPoint goal) {
        return plan(cellOf(start, "start"), cellOf(goal, "goal"));
    }

    private GridPath toPath(int[] path, double cost) {
        List<Cell> cells = new ArrayList<>(path.length);
        List<WorldPoint> points = new ArrayList<>(path.length);
        int cols = geometry.cols();
        int diagonal = 0;
        for (int i = 0; i < path.length; i++) {
            int row = path[i] / cols;
            int col = path[i] % cols;
            cells.add(new Cell(row, col));
            points.add(geometry.cellCenter(row, col));
            if (i > 0 && row != path[i - 1] / cols && col != path[i - 1] % cols) {
                diagonal++;
            }
        }
        int straight = path.length - 1 - diagonal;
        double res = geometry.resolution();
        return new GridPath(true, cells, points, (straight + Math.sqrt(2) * diagonal) * res, cost * res,
                search.expanded());
    }

    private int index(Cell cell, String what) {
        Objects.requireNonNull(cell, what);
        if (!geometry.contains(cell.row(), cell.col())) {
            throw new IllegalArgumentException(what + " cell " + cell + " is outside the " + geometry.rows() + " x "
                    + geometry.cols() + " grid");
        }
        return geometry.index(cell.row(), cell.col());
    }

    private Cell cellOf(WorldPoint p, String what) {
        Objects.requireNonNull(p, what);
        return geometry.worldToCell(p).orElseThrow(() -> new IllegalArgumentException(what + " (" + p.x() + ", "
                + p.y() + ") is outside the map"));
    }
}
