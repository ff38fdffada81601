package io.envrep.core.internal;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.OccupancyValues;

/**
 * Lets envrep's own kernels hand a freshly computed array to a grid without the copy and the validation pass that
 * the public factories make (the JDK's "shared secrets" pattern). The grid classes register a factory when they
 * initialise; only code in this module reaches this unexported package. Callers promise that the array is valid
 * (codes 0, 1, 255; values -1..100) and that nothing else holds it.
 */
public final class GridAccess {

    /** Wraps arrays without copying or validating. */
    public interface Factory {
        /**
         * A grid over the given codes.
         *
         * @param geometry the frame
         * @param codes    valid codes, owned by the grid from now on
         * @return the grid
         */
        OccupancyGrid grid(GridGeometry geometry, byte[] codes);

        /**
         * Values over the given array.
         *
         * @param geometry the frame
         * @param values   valid values, owned by the result from now on
         * @return the values
         */
        OccupancyValues values(GridGeometry geometry, byte[] values);
    }

    private static volatile Factory factory;

    private GridAccess() {
    }

    /**
     * Registers the factory (called once by the grid package).
     *
     * @param f the factory
     * @throws IllegalStateException on a second registration
     */
    public static synchronized void register(Factory f) {
        if (factory != null) {
            throw new IllegalStateException("the grid factory is registered once, by the grid classes");
        }
        factory = f;
    }

    /**
     * The factory, initialising the grid classes if needed.
     *
     * @return the factory
     */
    public static Factory factory() {
        Factory f = factory;
        if (f == null) {
            try {
                Class.forName(OccupancyGrid.class.getName(), true, GridAccess.class.getClassLoader());
            } catch (ClassNotFoundException e) {
                throw new IllegalStateException("envrep's grid classes are missing", e);
            }
            f = factory;
            if (f == null) {
                throw new IllegalStateException("envrep's grid classes did not register their factory");
            }
        }
        return f;
    }
}
