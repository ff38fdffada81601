package io.envrep.core.grid;

/**
 * The state of one occupancy-grid cell. Each state has the byte code used in grid storage and in envrep's
 * {@code .npy} grids: free 0, occupied 1, unknown 255.
 */
public enum CellState {
    /** Traversable: known to be empty. Code 0. */
    FREE(0),
    /** An obstacle. Code 1. */
    OCCUPIED(1),
    /** Never observed. Code 255. */
    UNKNOWN(255);

    private final int code;

    CellState(int code) {
        this.code = code;
    }

    /**
     * The storage code of this state: 0, 1 or 255.
     *
     * @return the code as an unsigned value
     */
    public int code() {
        return code;
    }

    /**
     * The state with the given storage code.
     *
     * @param code 0, 1 or 255
     * @return the state
     * @throws IllegalArgumentException for any other code
     */
    public static CellState ofCode(int code) {
        switch (code) {
            case 0:
                return FREE;
            case 1:
                return OCCUPIED;
            case 255:
                return UNKNOWN;
            default:
                throw new IllegalArgumentException("cell code must be 0 (free), 1 (occupied) or 255 (unknown), got "
                        + code);
        }
    }
}
