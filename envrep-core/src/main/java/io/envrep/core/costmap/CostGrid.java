package io.envrep.core.costmap;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.OccupancyValues;
import java.util.Arrays;
import java.util.Objects;

/**
 * An immutable grid of nav2 costs, one unsigned byte per cell: {@value #FREE} free, 1..{@value #MAX_NON_OBSTACLE}
 * decaying, {@value #INSCRIBED} inscribed, {@value #LETHAL} lethal, {@value #NO_INFORMATION} unknown
 * (nav2_costmap_2d cost_values.hpp).
 */
public final class CostGrid {

    /** Free space. */
    public static final int FREE = 0;
    /** The largest cost of a cell the robot can be in. */
    public static final int MAX_NON_OBSTACLE = 252;
    /** The robot's centre here puts its inscribed circle on an obstacle. */
    public static final int INSCRIBED = 253;
    /** An obstacle. */
    public static final int LETHAL = 254;
    /** Unknown space. */
    public static final int NO_INFORMATION = 255;

    private final GridGeometry geometry;
    private final byte[] costs;

    private CostGrid(GridGeometry geometry, byte[] costs) {
        this.geometry = geometry;
        this.costs = costs;
    }

    /**
     * Costs from an array (unsigned bytes), row-major, row 0 at the bottom.
     *
     * @param geometry the frame
     * @param costs    one cost per cell; not modified (it is copied)
     * @return the grid
     * @throws IllegalArgumentException if the length is not {@code geometry.cellCount()}
     */
    public static CostGrid of(GridGeometry geometry, byte[] costs) {
        Objects.requireNonNull(geometry, "geometry");
        Objects.requireNonNull(costs, "costs");
        if (costs.length != geometry.cellCount()) {
            throw new IllegalArgumentException("costs must have rows * cols = " + geometry.cellCount()
                    + " entries, got " + costs.length);
        }
        return new CostGrid(geometry, costs.clone());
    }

    static CostGrid wrap(GridGeometry geometry, byte[] costs) {
        return new CostGrid(geometry, costs);
    }

    /**
     * The master costmap a static layer makes from an occupancy grid: occupied cells {@value #LETHAL}, unknown
     * cells {@value #NO_INFORMATION} when {@code trackUnknownSpace} (else free), free cells {@value #FREE}.
     *
     * @param grid              the grid; not modified
     * @param trackUnknownSpace nav2's {@code track_unknown_space}
     * @return the costs
     */
    public static CostGrid fromOccupancy(OccupancyGrid grid, boolean trackUnknownSpace) {
        byte[] codes = grid.codesView();
        byte[] c = new byte[codes.length];
        for (int i = 0; i < c.length; i++) {
            int code = codes[i] & 0xFF;
            c[i] = (byte) (code == CellState.OCCUPIED.code() ? LETHAL
                    : code == CellState.UNKNOWN.code() && trackUnknownSpace ? NO_INFORMATION : FREE);
        }
        return new CostGrid(grid.geometry(), c);
    }

    /**
     * The frame.
     *
     * @return the geometry
     */
    public GridGeometry geometry() {
        return geometry;
    }

    /**
     * One cost.
     *
     * @param row row index
     * @param col column index
     * @return 0..255
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public int cost(int row, int col) {
        return costs[geometry.index(row, col)] & 0xFF;
    }

    /**
     * How many cells have a cost.
     *
     * @param cost 0..255
     * @return the count
     */
    public int count(int cost) {
        int n = 0;
        for (byte b : costs) {
            if ((b & 0xFF) == cost) {
                n++;
            }
        }
        return n;
    }

    /**
     * A copy of the costs.
     *
     * @return a new row-major array of unsigned bytes
     */
    public byte[] copyCosts() {
        return costs.clone();
    }

    /**
     * The costs without a copy, for envrep's writers. Callers must not modify it.
     *
     * @return the live array (read only by contract)
     */
    public byte[] costsView() {
        return costs;
    }

    /**
     * The {@code nav_msgs/OccupancyGrid} values nav2's costmap publisher sends: 0 to 0, 253 to 99, 254 to 100,
     * 255 to -1, and {@code 1 + 97 (c - 1) / 251} (integer division) for c in 1..252.
     *
     * @return the values
     */
    public OccupancyValues toOccupancyValues() {
        byte[] v = new byte[costs.length];
        for (int i = 0; i < v.length; i++) {
            int c = costs[i] & 0xFF;
            v[i] = (byte) (c == FREE ? 0 : c == INSCRIBED ? 99 : c == LETHAL ? 100 : c == NO_INFORMATION ? -1
                    : 1 + (97 * (c - 1)) / 251);
        }
        return OccupancyValues.of(geometry, v);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof CostGrid && ((CostGrid) o).geometry.equals(geometry)
                && Arrays.equals(((CostGrid) o).costs, costs);
    }

    @Override
    public int hashCode() {
        return 31 * geometry.hashCode() + Arrays.hashCode(costs);
    }
}
