package io.envrep.core.inflation;

/**
 * Whether touching an obstacle at exactly the robot radius counts as a collision.
 */
public enum CollisionRule {
    /**
     * The seed's rule (section 5): a cell is in collision iff {@code sdf < r}; a robot whose disc just touches an
     * obstacle cell centre is safe. The default.
     */
    OPEN,
    /**
     * The closed neighbourhood of the seed's Problem 1: a cell is in collision iff {@code sdf <= r}.
     */
    CLOSED
}
