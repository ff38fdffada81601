package io.envrep.core.grid;

import java.util.Arrays;
import java.util.Objects;

/**
 * An immutable grid of ROS {@code nav_msgs/OccupancyGrid} values: {@code -1} unknown, {@code 0..100} the
 * probability of occupancy in percent. This is what a ROS map in {@code scale} or {@code raw} mode loads into;
 * {@link #toGrid()} turns it into a trinary {@link OccupancyGrid}.
 */
public final class OccupancyValues {

    /** map_saver's default: values up to this percentage are free. */
    public static final int FREE_AT_MOST = 25;
    /** map_saver's default: values from this percentage on are occupied. */
    public static final int OCCUPIED_AT_LEAST = 65;

    private final GridGeometry geometry;
    private final byte[] values;

    private OccupancyValues(GridGeometry geometry, byte[] values) {
        this.geometry = geometry;
        this.values = values;
    }

    /** Without copy or validation, for envrep's own readers (through {@code GridAccess}). */
    static OccupancyValues trusted(GridGeometry geometry, byte[] values) {
        return new OccupancyValues(geometry, values);
    }

    /**
     * Values from an array, row-major, row 0 at the bottom (ROS data order).
     *
     * @param geometry the frame
     * @param values   one value per cell, each -1 or 0..100; not modified (it is copied)
     * @return the grid of values
     * @throws IllegalArgumentException if the length is wrong or a value is out of range (naming its index)
     */
    public static OccupancyValues of(GridGeometry geometry, byte[] values) {
        Objects.requireNonNull(geometry, "geometry");
        Objects.requireNonNull(values, "values");
        if (values.length != geometry.cellCount()) {
            throw new IllegalArgumentException("values must have rows * cols = " + geometry.cellCount()
                    + " entries, got " + values.length);
        }
        byte[] copy = values.clone();
        for (int i = 0; i < copy.length; i++) {
            if (copy[i] < -1 || copy[i] > 100) {
                throw new IllegalArgumentException("occupancy value at index " + i + " must be -1 or 0..100, got "
                        + copy[i]);
            }
        }
        return new OccupancyValues(geometry, copy);
    }

    /**
     * The ROS values of a trinary grid: free 0, occupied 100, unknown -1.
     *
     * @param grid the grid
     * @return the values
     */
    public static OccupancyValues of(OccupancyGrid grid) {
        byte[] codes = grid.codesView();
        byte[] v = new byte[codes.length];
        for (int i = 0; i < v.length; i++) {
            int c = codes[i] & 0xFF;
            v[i] = c == CellState.OCCUPIED.code() ? 100 : c == CellState.UNKNOWN.code() ? (byte) -1 : 0;
        }
        return new OccupancyValues(grid.geometry(), v);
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
     * One value.
     *
     * @param row row index
     * @param col column index
     * @return -1 or 0..100
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public int value(int row, int col) {
        return values[geometry.index(row, col)];
    }

    /**
     * A copy of the values, row-major.
     *
     * @return a new array
     */
    public byte[] copyValues() {
        return values.clone();
    }

    /**
     * The values without a copy, for envrep's writers. Callers must not modify it.
     *
     * @return the live array (read only by contract)
     */
    public byte[] valuesView() {
        return values;
    }

    /**
     * The trinary grid by map_saver's default rule: {@code -1} unknown, {@code <= 25} free, {@code >= 65}
     * occupied, values in between unknown.
     *
     * @return the grid
     */
    public OccupancyGrid toGrid() {
        OccupancyGrid.Builder b = OccupancyGrid.builder(geometry);
        byte[] codes = b.codesView();
        for (int i = 0; i < codes.length; i++) {
            int v = values[i];
            codes[i] = (byte) (v < 0 ? CellState.UNKNOWN.code() : v <= FREE_AT_MOST ? CellState.FREE.code()
                    : v >= OCCUPIED_AT_LEAST ? CellState.OCCUPIED.code() : CellState.UNKNOWN.code());
        }
        return b.build();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof OccupancyValues && ((OccupancyValues) o).geometry.equals(geometry)
                && Arrays.equals(((OccupancyValues) o).values, values);
    }

    @Override
    public int hashCode() {
        return 31 * geometry.hashCode() + Arrays.hashCode(values);
    }
}
