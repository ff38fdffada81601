package io.envrep.core.grid;

/**
 * A point in world (map frame) coordinates, in metres.
 *
 * @param x x in metres, finite
 * @param y y in metres, finite
 */
public record WorldPoint(double x, double y) {

    /**
     * Validates the coordinates.
     *
     * @param x the component of the same name
     * @param y the component of the same name
     * @throws IllegalArgumentException if x or y is NaN or infinite
     */
    public WorldPoint {
        if (!Double.isFinite(x) || !Double.isFinite(y)) {
            throw new IllegalArgumentException("point coordinates must be finite, got (" + x + ", " + y + ")");
        }
    }
}
