package io.envrep.core.internal;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.envrep.core.distance.DistanceMetric;
import org.junit.jupiter.api.Test;

/** The size limits of the kernels, checked without allocating a grid of that size. */
class DistanceKernelsLimitsTest {

    @Test
    void manhattan_rowsPlusColsAbove2To29_isRefusedWithSize() {
        assertDoesNotThrow(() -> DistanceKernels.requireFits(DistanceMetric.MANHATTAN, 1, (1 << 29) - 1));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> DistanceKernels.requireFits(DistanceMetric.MANHATTAN, 2, 1 << 29));
        assertEquals("grid of 2 x 536870912 cells is too large for the Manhattan kernel: rows + cols must be <= "
                + "536870912, got 536870914", e.getMessage());
    }

    @Test
    void chessboard_takesEveryGrid_euclideanChecksItsSquares() {
        assertDoesNotThrow(() -> DistanceKernels.requireFits(DistanceMetric.CHESSBOARD, 1, Integer.MAX_VALUE - 8));
        assertThrows(IllegalArgumentException.class,
                () -> DistanceKernels.requireFits(DistanceMetric.EUCLIDEAN, 1, 50000));
    }
}
