package io.envrep.core.sdf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.distance.DistanceMetric;
import io.envrep.core.distance.DistanceTransform;
import io.envrep.core.distance.RandomGrids;
import io.envrep.core.distance.UnknownCells;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import java.util.Random;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.junit.jupiter.api.Test;

class SignedDistanceFieldTest {

    @Provide
    Arbitrary<OccupancyGrid> grids() {
        return Combinators.combine(Arbitraries.integers().between(1, 30), Arbitraries.integers().between(1, 30),
                Arbitraries.doubles().between(0.0, 1.0), Arbitraries.longs())
                .as((rows, cols, density, seed) -> RandomGrids.random(new Random(seed), rows, cols, density, 0.0));
    }

    @Provide
    Arbitrary<DistanceMetric> metrics() {
        return Arbitraries.of(DistanceMetric.class);
    }

    /** Inverting the occupancy swaps the roles of the two transforms: the SDF changes sign exactly. */
    @Property(tries = 200, seed = "20261214")
    void sdf_ofInvertedGrid_isNegated(@ForAll("grids") OccupancyGrid grid, @ForAll("metrics") DistanceMetric metric) {
        OccupancyGrid.Builder b = OccupancyGrid.builder(grid.geometry());
        for (int r = 0; r < grid.geometry().rows(); r++) {
            for (int c = 0; c < grid.geometry().cols(); c++) {
                b.set(r, c, grid.isOccupied(r, c) ? CellState.FREE : CellState.OCCUPIED);
            }
        }
        OccupancyGrid inverted = b.build();
        DistanceTransform.Options o = DistanceTransform.Options.of(metric);
        SignedDistanceField s = SignedDistanceField.compute(grid, o);
        SignedDistanceField t = SignedDistanceField.compute(inverted, o);
        for (int r = 0; r < grid.geometry().rows(); r++) {
            for (int c = 0; c < grid.geometry().cols(); c++) {
                assertEquals(-s.signedDistanceMeters(r, c), t.signedDistanceMeters(r, c));
            }
        }
    }

    /** The seed's definition: + distance to the nearest obstacle in free cells, − distance to free in obstacles. */
    @Property(tries = 200, seed = "20261215")
    void sdf_equalsSignedDistanceTransforms(@ForAll("grids") OccupancyGrid grid) {
        SignedDistanceField s = SignedDistanceField.compute(grid);
        var toObstacle = DistanceTransform.compute(grid);
        GridGeometry g = grid.geometry();
        for (int r = 0; r < g.rows(); r++) {
            for (int c = 0; c < g.cols(); c++) {
                double v = s.signedDistanceMeters(r, c);
                if (grid.isOccupied(r, c)) {
                    assertTrue(v < 0 || v == Double.NEGATIVE_INFINITY);
                } else {
                    assertEquals(toObstacle.distanceMeters(r, c), v);
                }
                assertTrue(Math.abs(s.signedDistanceCells(r, c)) >= 1.0, "no zero level");
            }
        }
    }

    @Test
    void sdf_allFree_isPlusInfinity_allOccupied_isMinusInfinity() {
        GridGeometry g = GridGeometry.of(3, 4, 0.05);
        SignedDistanceField free = SignedDistanceField.compute(OccupancyGrid.filled(g, CellState.FREE));
        SignedDistanceField occ = SignedDistanceField.compute(OccupancyGrid.filled(g, CellState.OCCUPIED));
        assertEquals(Double.POSITIVE_INFINITY, free.signedDistanceMeters(2, 3));
        assertEquals(Double.NEGATIVE_INFINITY, occ.signedDistanceMeters(0, 0));
        assertEquals(Long.MAX_VALUE, free.signedSquaredDistanceCells(1, 1));
        assertEquals(Long.MIN_VALUE, occ.signedSquaredDistanceCells(1, 1));
        // the same for the other metrics and the border convention, and unknown cells counted either way
        for (UnknownCells unknown : UnknownCells.values()) {
            OccupancyGrid unknownOnly = OccupancyGrid.filled(g, CellState.UNKNOWN);
            double expected = unknown == UnknownCells.OCCUPIED ? Double.NEGATIVE_INFINITY : Double.POSITIVE_INFINITY;
            for (DistanceMetric metric : DistanceMetric.values()) {
                DistanceTransform.Options options = DistanceTransform.Options.of(metric).withUnknownCells(unknown);
                assertEquals(Double.POSITIVE_INFINITY, SignedDistanceField.compute(OccupancyGrid.filled(g,
                        CellState.FREE), options).signedDistanceMeters(1, 2), metric + " all free");
                assertEquals(Double.NEGATIVE_INFINITY, SignedDistanceField.compute(OccupancyGrid.filled(g,
                        CellState.OCCUPIED), options).signedDistanceMeters(1, 2), metric + " all occupied");
                assertEquals(expected, SignedDistanceField.compute(unknownOnly, options).signedDistanceMeters(2, 0),
                        metric + " all unknown, " + unknown);
            }
            DistanceTransform.Options euclidean = DistanceTransform.Options.DEFAULT.withUnknownCells(unknown);
            assertEquals(Double.POSITIVE_INFINITY, SignedDistanceField.compute(OccupancyGrid.filled(g,
                    CellState.FREE), euclidean, SdfConvention.BOUNDARY).signedDistanceMeters(0, 3));
            assertEquals(Double.NEGATIVE_INFINITY, SignedDistanceField.compute(OccupancyGrid.filled(g,
                    CellState.OCCUPIED), euclidean, SdfConvention.BOUNDARY).signedDistanceMeters(0, 3));
            assertEquals(expected, SignedDistanceField.compute(unknownOnly, euclidean, SdfConvention.BOUNDARY)
                    .signedDistanceMeters(2, 1));
        }
    }

    @Test
    void sdf_unknownCells_followTheChosenRule() {
        OccupancyGrid grid = OccupancyGrid.builder(GridGeometry.of(1, 5, 1.0)).set(0, 0, CellState.OCCUPIED)
                .set(0, 4, CellState.UNKNOWN).build();
        SignedDistanceField safe = SignedDistanceField.compute(grid);
        SignedDistanceField open = SignedDistanceField.compute(grid,
                DistanceTransform.Options.DEFAULT.withUnknownCells(UnknownCells.FREE));
        assertEquals(-1.0, safe.signedDistanceMeters(0, 4));
        assertEquals(1.0, safe.signedDistanceMeters(0, 3));
        assertEquals(4.0, open.signedDistanceMeters(0, 4));
        assertEquals(3.0, open.signedDistanceMeters(0, 3));
    }

    /** Inside an obstacle block the magnitude is the distance to the nearest free cell centre (scipy edt(occ)). */
    @Test
    void sdf_insideBlock_isMinusDistanceToFree() {
        OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(7, 7, 0.1));
        for (int r = 1; r <= 5; r++) {
            for (int c = 1; c <= 5; c++) {
                b.set(r, c, CellState.OCCUPIED);
            }
        }
        SignedDistanceField s = SignedDistanceField.compute(b.build());
        assertEquals(-3 * 0.1, s.signedDistanceMeters(3, 3));
        assertEquals(-9, s.signedSquaredDistanceCells(3, 3));
        assertEquals(-1 * 0.1, s.signedDistanceMeters(1, 1));
        assertEquals(Math.sqrt(2) * 0.1, s.signedDistanceMeters(0, 0)); // nearest obstacle is diagonal
    }
}
