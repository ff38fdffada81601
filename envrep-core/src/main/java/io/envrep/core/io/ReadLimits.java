package io.envrep.core.io;

import io.envrep.core.grid.GridGeometry;

/**
 * The largest grid a reader accepts. A header or array that claims more cells is refused before anything is
 * allocated, with a message naming the size.
 *
 * @param maxCells the maximum number of cells, {@code 1..GridGeometry.MAX_CELLS}
 */
public record ReadLimits(long maxCells) {

    /**
     * Validates the limit.
     *
     * @param maxCells the maximum number of cells
     * @throws IllegalArgumentException if out of range
     */
    public ReadLimits {
        if (maxCells < 1 || maxCells > GridGeometry.MAX_CELLS) {
            throw new IllegalArgumentException("maxCells must be in 1.." + GridGeometry.MAX_CELLS + ", got "
                    + maxCells);
        }
    }

    /**
     * The default: what fits in a Java array and, at 8 bytes per cell (image plus grid), in the heap.
     *
     * @return the limits
     */
    public static ReadLimits defaults() {
        long heap = Runtime.getRuntime().maxMemory() / 8;
        return new ReadLimits(Math.max(1, Math.min(GridGeometry.MAX_CELLS, heap)));
    }

    /**
     * Checks a claimed size.
     *
     * @param source what claims it (a file name and where)
     * @param width  columns claimed
     * @param height rows claimed
     * @throws MapFormatException if the size is not positive or exceeds the limit
     */
    public void check(String source, long width, long height) {
        if (width < 1 || height < 1) {
            throw new MapFormatException(source + ": size " + width + " x " + height
                    + " is not positive; expected at least 1 x 1");
        }
        if (width > maxCells || height > maxCells || width * height > maxCells) {
            // (the product exactly, as it may not fit a long)
            throw new MapFormatException(source + ": size " + width + " x " + height + " = "
                    + java.math.BigInteger.valueOf(width).multiply(java.math.BigInteger.valueOf(height))
                    + " cells exceeds the limit of " + maxCells + " cells");
        }
    }
}
