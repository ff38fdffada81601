package io.envrep.core.distance;

/**
 * How distance computations treat {@link io.envrep.core.grid.CellState#UNKNOWN} cells.
 */
public enum UnknownCells {
    /** Unknown cells are obstacles (the safe default: the robot never plans through unseen space). */
    OCCUPIED,
    /** Unknown cells are free space. */
    FREE
}
