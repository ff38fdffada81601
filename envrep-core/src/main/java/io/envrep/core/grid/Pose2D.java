package io.envrep.core.grid;

/**
 * A planar pose: position in metres and heading (yaw) in radians, counter-clockwise from +x.
 *
 * @param x   x in metres, finite
 * @param y   y in metres, finite
 * @param yaw heading in radians, finite (not normalised: the value given is kept)
 */
public record Pose2D(double x, double y, double yaw) {

    /** The identity pose (0, 0, 0). */
    public static final Pose2D ORIGIN = new Pose2D(0.0, 0.0, 0.0);

    /**
     * Validates the components.
     *
     * @param x the component of the same name
     * @param y the component of the same name
     * @param yaw the component of the same name
     * @throws IllegalArgumentException if any component is NaN or infinite
     */
    public Pose2D {
        requireFinite("x", x);
        requireFinite("y", y);
        requireFinite("yaw", yaw);
    }

    /**
     * A pose with the given position and zero yaw.
     *
     * @param x x in metres
     * @param y y in metres
     * @return the pose {@code (x, y, 0)}
     * @throws IllegalArgumentException if x or y is NaN or infinite
     */
    public static Pose2D ofPosition(double x, double y) {
        return new Pose2D(x, y, 0.0);
    }

    private static void requireFinite(String name, double value) {
        if (!Double.isFinite(value)) {
            throw new IllegalArgumentException(name + " must be finite, got " + value);
        }
    }
}
