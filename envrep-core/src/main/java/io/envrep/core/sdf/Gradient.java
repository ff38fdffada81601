package io.envrep.core.sdf;

/**
 * The gradient of a signed distance field in the world frame: metres of distance per metre, so its norm is at most
 * about 1 (the distance function is 1-Lipschitz).
 *
 * @param dx derivative along world x
 * @param dy derivative along world y
 */
public record Gradient(double dx, double dy) {

    /**
     * The Euclidean norm.
     *
     * @return {@code hypot(dx, dy)}
     */
    public double norm() {
        return Math.hypot(dx, dy);
    }
}
