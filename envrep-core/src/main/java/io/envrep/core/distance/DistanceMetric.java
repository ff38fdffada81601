package io.envrep.core.distance;

/**
 * How distance between cell centres is measured.
 */
public enum DistanceMetric {
    /**
     * Exact Euclidean distance between cell centres (the default). Kept as exact integer squared distances in
     * cells; metres are derived in double.
     */
    EUCLIDEAN,
    /**
     * Manhattan (L1) distance: a 4-neighbour brushfire, the seed lab's fallback. It <em>over-estimates</em> the
     * Euclidean clearance (up to √2 times on diagonals), so inflation computed from it is <em>not conservative</em>:
     * it frees cells a disc robot would collide in.
     */
    MANHATTAN,
    /**
     * Chessboard (L-infinity) distance: an 8-neighbour brushfire. It <em>under-estimates</em> the Euclidean
     * clearance (by up to a factor √2), so inflation from it is conservative but blocks more space than needed.
     */
    CHESSBOARD
}
