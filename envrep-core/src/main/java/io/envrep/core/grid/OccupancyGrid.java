package io.envrep.core.grid;

import java.util.Arrays;
import java.util.Objects;

/**
 * An immutable occupancy grid: one {@link CellState} per cell of a {@link GridGeometry}, stored as one byte per
 * cell (codes 0 free, 1 occupied, 255 unknown) in a private row-major array.
 *
 * <p>Build one with {@link #builder(GridGeometry)}, or wrap codes with {@link #ofCodes(GridGeometry, byte[])}.
 * Instances are safe to share between threads.
 */
public final class OccupancyGrid {

    static {
        io.envrep.core.internal.GridAccess.register(new io.envrep.core.internal.GridAccess.Factory() {
            @Override
            public OccupancyGrid grid(GridGeometry geometry, byte[] codes) {
                return new OccupancyGrid(geometry, codes);
            }

            @Override
            public OccupancyValues values(GridGeometry geometry, byte[] values) {
                return OccupancyValues.trusted(geometry, values);
            }
        });
    }

    private final GridGeometry geometry;
    private final byte[] codes;

    private OccupancyGrid(GridGeometry geometry, byte[] codes) {
        this.geometry = geometry;
        this.codes = codes;
    }

    /**
     * A grid whose cells are all in one state.
     *
     * @param geometry the frame
     * @param state    the state of every cell
     * @return the grid
     */
    public static OccupancyGrid filled(GridGeometry geometry, CellState state) {
        return builder(geometry).fill(state).build();
    }

    /**
     * A grid from storage codes (0 free, 1 occupied, 255 unknown), row-major, row 0 at the bottom.
     *
     * @param geometry the frame
     * @param codes    one code per cell; not modified (it is copied)
     * @return the grid
     * @throws IllegalArgumentException if the array length is not {@code geometry.cellCount()} or a code is not
     *                                  0, 1 or 255 (the message names the first bad index)
     */
    public static OccupancyGrid ofCodes(GridGeometry geometry, byte[] codes) {
        Objects.requireNonNull(geometry, "geometry");
        Objects.requireNonNull(codes, "codes");
        if (codes.length != geometry.cellCount()) {
            throw new IllegalArgumentException("codes must have rows * cols = " + geometry.cellCount()
                    + " entries, got " + codes.length);
        }
        byte[] copy = codes.clone();
        requireValidCodes(copy);
        return new OccupancyGrid(geometry, copy);
    }

    private static void requireValidCodes(byte[] codes) {
        // A branch-free OR over the array first; the per-cell search for the offending index runs only when that
        // finds a bad code.
        // Valid signed codes are -1, 0, 1, i.e. x = code + 1 in {0, 1, 2}: no bit above bit 1, and not both low bits.
        int bad = 0;
        for (byte b : codes) {
            int x = b + 1;
            bad |= (x & ~3) | (x & (x >> 1) & 1);
        }
        if (bad == 0) {
            return;
        }
        for (int i = 0; i < codes.length; i++) {
            int c = codes[i] & 0xFF;
            if (c != 0 && c != 1 && c != 255) {
                throw new IllegalArgumentException("cell code at index " + i
                        + " must be 0 (free), 1 (occupied) or 255 (unknown), got " + c);
            }
        }
    }

    /**
     * A builder for a grid of the given frame, with every cell free.
     *
     * @param geometry the frame
     * @return a new builder
     */
    public static Builder builder(GridGeometry geometry) {
        return new Builder(Objects.requireNonNull(geometry, "geometry"));
    }

    /**
     * The frame of this grid.
     *
     * @return the geometry
     */
    public GridGeometry geometry() {
        return geometry;
    }

    /**
     * The state of a cell.
     *
     * @param row row index
     * @param col column index
     * @return the state
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public CellState state(int row, int col) {
        return CellState.ofCode(codes[geometry.index(row, col)] & 0xFF);
    }

    /**
     * Whether a cell is occupied.
     *
     * @param row row index
     * @param col column index
     * @return true if the cell is {@link CellState#OCCUPIED}
     * @throws IndexOutOfBoundsException if the cell is outside the grid
     */
    public boolean isOccupied(int row, int col) {
        return codes[geometry.index(row, col)] == 1;
    }

    /**
     * The number of cells in a state. O(cells).
     *
     * @param state the state to count
     * @return how many cells are in that state
     */
    public int count(CellState state) {
        byte code = (byte) state.code();
        int n = 0;
        for (byte b : codes) {
            if (b == code) {
                n++;
            }
        }
        return n;
    }

    /**
     * The fraction of cells that are free, {@code count(FREE) / cellCount} in double (the seed's "free ratio").
     *
     * @return a value in [0, 1]
     */
    public double freeRatio() {
        return (double) count(CellState.FREE) / (double) codes.length;
    }

    /**
     * A copy of the storage codes, row-major (0 free, 1 occupied, 255 unknown as the byte -1).
     *
     * @return a new array of {@code cellCount()} codes
     */
    public byte[] copyCodes() {
        return codes.clone();
    }

    /**
     * The storage codes without a copy, for envrep's own kernels and writers. Callers must not modify it.
     *
     * @return the live storage array (read only by contract)
     */
    public byte[] codesView() {
        return codes;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof OccupancyGrid && ((OccupancyGrid) o).geometry.equals(geometry)
                && Arrays.equals(((OccupancyGrid) o).codes, codes);
    }

    @Override
    public int hashCode() {
        return 31 * geometry.hashCode() + Arrays.hashCode(codes);
    }

    @Override
    public String toString() {
        return "OccupancyGrid[" + geometry.rows() + " x " + geometry.cols() + " at " + geometry.resolution()
                + " m, free " + count(CellState.FREE) + ", occupied " + count(CellState.OCCUPIED) + ", unknown "
                + count(CellState.UNKNOWN) + "]";
    }

    /**
     * A mutable builder of an {@link OccupancyGrid}. {@link #build()} hands its array to the grid without copying,
     * after which the builder refuses further use. Not thread-safe.
     */
    public static final class Builder {
        private final GridGeometry geometry;
        private byte[] codes;

        private Builder(GridGeometry geometry) {
            this.geometry = geometry;
            this.codes = new byte[geometry.cellCount()];
        }

        /**
         * Sets one cell.
         *
         * @param row   row index
         * @param col   column index
         * @param state the new state
         * @return this builder
         * @throws IndexOutOfBoundsException if the cell is outside the grid
         * @throws IllegalStateException     if {@link #build()} was already called
         */
        public Builder set(int row, int col, CellState state) {
            live()[geometry.index(row, col)] = (byte) state.code();
            return this;
        }

        /**
         * Sets every cell to one state.
         *
         * @param state the state
         * @return this builder
         * @throws IllegalStateException if {@link #build()} was already called
         */
        public Builder fill(CellState state) {
            Arrays.fill(live(), (byte) state.code());
            return this;
        }

        /**
         * Sets the cells of an inclusive rectangle of cell indices, clipped to the grid (the seed lab's
         * {@code fillRect}: rows {@code row0..row1}, columns {@code col0..col1}, both ends included).
         *
         * @param first the first corner (lowest row and column)
         * @param last  the last corner (highest row and column), inclusive
         * @param state the state to set
         * @return this builder
         * @throws IllegalArgumentException if {@code last} is below or left of {@code first}
         * @throws IllegalStateException    if {@link #build()} was already called
         */
        public Builder fillRectangle(Cell first, Cell last, CellState state) {
            if (last.row() < first.row() || last.col() < first.col()) {
                throw new IllegalArgumentException("rectangle corners must satisfy first <= last, got " + first
                        + " and " + last);
            }
            byte[] a = live();
            int r1 = Math.min(last.row(), geometry.rows() - 1);
            int c1 = Math.min(last.col(), geometry.cols() - 1);
            byte code = (byte) state.code();
            for (int r = first.row(); r <= r1; r++) {
                int offset = r * geometry.cols();
                for (int c = first.col(); c <= c1; c++) {
                    a[offset + c] = code;
                }
            }
            return this;
        }

        /**
         * The storage codes under construction, for envrep's kernels (rasterisers) to fill in place.
         *
         * @return the live array, row-major
         * @throws IllegalStateException if {@link #build()} was already called
         */
        public byte[] codesView() {
            return live();
        }

        /**
         * The frame of the grid being built.
         *
         * @return the geometry
         */
        public GridGeometry geometry() {
            return geometry;
        }

        /**
         * Finishes the grid. The builder cannot be used afterwards.
         *
         * @return the grid
         * @throws IllegalStateException if called twice
         * @throws IllegalArgumentException if a code written through {@link #codesView()} is not 0, 1 or 255
         */
        public OccupancyGrid build() {
            byte[] a = live();
            requireValidCodes(a);
            codes = null;
            return new OccupancyGrid(geometry, a);
        }

        private byte[] live() {
            if (codes == null) {
                throw new IllegalStateException("this builder has already built its grid");
            }
            return codes;
        }
    }
}
