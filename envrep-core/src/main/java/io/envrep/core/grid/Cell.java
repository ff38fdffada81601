package io.envrep.core.grid;

/**
 * A grid cell index. Row first, always: rows grow along +y, columns along +x.
 *
 * @param row row index, {@code >= 0}
 * @param col column index, {@code >= 0}
 */
public record Cell(int row, int col) {

    /**
     * Validates the indices.
     *
     * @param row the component of the same name
     * @param col the component of the same name
     * @throws IllegalArgumentException if row or col is negative
     */
    public Cell {
        if (row < 0 || col < 0) {
            throw new IllegalArgumentException("cell indices must be >= 0, got (" + row + ", " + col + ")");
        }
    }
}
