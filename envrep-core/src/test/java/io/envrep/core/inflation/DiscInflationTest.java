package io.envrep.core.inflation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.distance.DistanceField;
import io.envrep.core.distance.DistanceTransform;
import io.envrep.core.distance.RandomGrids;
import io.envrep.core.distance.UnknownCells;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.sdf.SignedDistanceField;
import java.util.Random;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class DiscInflationTest {

    private static final double RES = 0.05;

    @Provide
    Arbitrary<OccupancyGrid> grids() {
        return Combinators.combine(Arbitraries.integers().between(1, 25), Arbitraries.integers().between(1, 25),
                Arbitraries.doubles().between(0.0, 0.3), Arbitraries.longs())
                .as((rows, cols, density, seed) -> RandomGrids.random(new Random(seed), rows, cols, density, 0.0));
    }

    /**
     * The seed's point-robot reduction on a grid: the inflated set is the dilation of the obstacle cells by the
     * disc of cell offsets o with |o|·Δ < r. The radius is a whole or half number of cells, so the oracle is exact.
     */
    @Property(tries = 200, seed = "20261214")
    void inflate_equalsDilationByDiscOfOffsets(@ForAll("grids") OccupancyGrid grid,
            @ForAll @IntRange(min = 0, max = 16) int halfCells) {
        double radiusCells = halfCells / 2.0;
        OccupancyGrid inflated = DiscInflation.inflate(grid, SignedDistanceField.compute(grid), radiusCells * RES);
        assertEquals(dilate(grid, radiusCells, false), inflated);
    }

    /** Seed Problem 1 with the closed rule: O ⊕ (−R) = {p : d(p, O) <= r}. */
    @Property(tries = 200, seed = "20261215")
    void inflateClosed_equalsClosedNeighbourhood(@ForAll("grids") OccupancyGrid grid,
            @ForAll @IntRange(min = 0, max = 16) int halfCells) {
        double radiusCells = halfCells / 2.0;
        OccupancyGrid inflated = DiscInflation.inflate(grid, SignedDistanceField.compute(grid),
                new DiscInflation.Options(radiusCells * RES, CollisionRule.CLOSED, false));
        assertEquals(dilate(grid, radiusCells, true), inflated);
    }

    @Property(tries = 100, seed = "20261216")
    void inflate_isMonotoneInRadius(@ForAll("grids") OccupancyGrid grid,
            @ForAll @IntRange(min = 0, max = 200) int a, @ForAll @IntRange(min = 0, max = 200) int b) {
        SignedDistanceField sdf = SignedDistanceField.compute(grid);
        double small = Math.min(a, b) * 0.003;
        double large = Math.max(a, b) * 0.003;
        OccupancyGrid s = DiscInflation.inflate(grid, sdf, small);
        OccupancyGrid l = DiscInflation.inflate(grid, sdf, large);
        for (int r = 0; r < grid.geometry().rows(); r++) {
            for (int c = 0; c < grid.geometry().cols(); c++) {
                assertTrue(!s.isOccupied(r, c) || l.isOccupied(r, c));
            }
        }
    }

    /** The distance field is 1-Lipschitz between cell centres (seed section 5, Problem 4). */
    @Property(tries = 100, seed = "20261217")
    void distance_isOneLipschitzBetweenCellCentres(@ForAll("grids") OccupancyGrid grid) {
        DistanceField f = DistanceTransform.compute(grid);
        if (f.isInfinite()) {
            return;
        }
        int rows = grid.geometry().rows();
        int cols = grid.geometry().cols();
        for (int i = 0; i < rows * cols; i++) {
            for (int j = i + 1; j < rows * cols; j++) {
                double dp = f.distanceMeters(i / cols, i % cols);
                double dq = f.distanceMeters(j / cols, j % cols);
                double dist = Math.hypot(i / cols - j / cols, i % cols - j % cols) * RES;
                assertTrue(Math.abs(dp - dq) <= dist + 1e-12);
            }
        }
    }

    /** The windowed kernel (no SDF) gives exactly the SDF rule, for every rule, margin and unknown-cell choice. */
    @Property(tries = 300, seed = "20261301")
    void inflateDirect_equalsInflateFromSdf(@ForAll("gridsWithUnknown") OccupancyGrid grid,
            @ForAll @IntRange(min = 0, max = 400) int radiusThousandths, @ForAll boolean closed,
            @ForAll boolean conservative, @ForAll boolean unknownIsObstacle) {
        UnknownCells unknown = unknownIsObstacle ? UnknownCells.OCCUPIED : UnknownCells.FREE;
        DiscInflation.Options o = new DiscInflation.Options(radiusThousandths / 1000.0,
                closed ? CollisionRule.CLOSED : CollisionRule.OPEN, conservative);
        SignedDistanceField sdf = SignedDistanceField.compute(grid,
                DistanceTransform.Options.DEFAULT.withUnknownCells(unknown));
        assertEquals(DiscInflation.inflate(grid, sdf, o), DiscInflation.inflate(grid, o, unknown));
    }

    /** Rows wider than one 64-cell word and discs wider than a word exercise the multi-word shifts. */
    @Test
    void inflateDirect_wideGridsAndWideDiscs_equalInflateFromSdf() {
        Random random = new Random(20261213L);
        int[][] shapes = {{7, 300}, {300, 7}, {40, 130}, {33, 64}, {20, 65}, {9, 1000}};
        double[] radiiCells = {0, 0.5, 1, 3, 6, 31.5, 63, 64, 65.2, 100, 200};
        for (int[] shape : shapes) {
            OccupancyGrid grid = RandomGrids.random(random, shape[0], shape[1], 0.01, 0.01);
            for (double t : radiiCells) {
                for (UnknownCells unknown : UnknownCells.values()) {
                    DiscInflation.Options o = new DiscInflation.Options(t * RES, CollisionRule.OPEN, false);
                    SignedDistanceField sdf = SignedDistanceField.compute(grid,
                            DistanceTransform.Options.DEFAULT.withUnknownCells(unknown));
                    assertEquals(DiscInflation.inflate(grid, sdf, o), DiscInflation.inflate(grid, o, unknown),
                            shape[0] + " x " + shape[1] + " radius " + t + " cells, unknown " + unknown);
                }
            }
        }
    }

    @Test
    void inflateDirect_onPool_isIdenticalToSequential() {
        java.util.concurrent.ForkJoinPool pool = new java.util.concurrent.ForkJoinPool(3);
        try {
            io.envrep.core.distance.Parallelism where = io.envrep.core.distance.Parallelism.of(pool);
            Random random = new Random(20261216L);
            // 513 x 1029 and 1025 x 1030 are over 2^19 cells: the kernel takes two and three workers for them, one
            // for the others
            int[][] shapes = {{1, 70000}, {70000, 1}, {700, 300}, {300, 700}, {513, 1029}, {1025, 1030}};
            for (int[] shape : shapes) {
                for (double density : new double[] {0.0, 0.002, 0.05, 1.0}) {
                    OccupancyGrid grid = RandomGrids.random(random, shape[0], shape[1], density, 0.02);
                    for (double radius : new double[] {0.0, 0.05, 0.30, 0.72, 4.0}) {
                        for (CollisionRule rule : CollisionRule.values()) {
                            DiscInflation.Options options = new DiscInflation.Options(radius, rule, false);
                            for (UnknownCells unknown : UnknownCells.values()) {
                                assertEquals(DiscInflation.inflate(grid, options, unknown),
                                        DiscInflation.inflate(grid, options, unknown, where),
                                        shape[0] + " x " + shape[1] + " r " + radius + " " + rule + " " + unknown);
                            }
                        }
                    }
                }
            }
        } finally {
            pool.shutdown();
        }
    }

    @Test
    void inflateDirect_hugeRadius_fallsBackToTheSdfAndAgrees() {
        OccupancyGrid grid = RandomGrids.random(new Random(5), 40, 600, 0.001, 0.0);
        DiscInflation.Options o = DiscInflation.Options.ofRadius(300 * RES);
        assertEquals(DiscInflation.inflate(grid, SignedDistanceField.compute(grid), o),
                DiscInflation.inflate(grid, o, UnknownCells.OCCUPIED));
    }

    @Provide
    Arbitrary<OccupancyGrid> gridsWithUnknown() {
        return Combinators.combine(Arbitraries.integers().between(1, 25), Arbitraries.integers().between(1, 25),
                Arbitraries.doubles().between(0.0, 0.3), Arbitraries.longs())
                .as((rows, cols, density, seed) -> RandomGrids.random(new Random(seed), rows, cols, density, 0.1));
    }

    /** Regression for the floating-point trap: 0.30 / 0.05 = 5.999999999999999 in double. */
    @Test
    void inflate_cellAtExactlyTheRadius_isSafeOpenAndBlockedClosed() {
        OccupancyGrid grid = OccupancyGrid.builder(GridGeometry.of(1, 10, RES)).set(0, 0, CellState.OCCUPIED).build();
        SignedDistanceField sdf = SignedDistanceField.compute(grid);
        OccupancyGrid open = DiscInflation.inflate(grid, sdf, 0.30);
        OccupancyGrid closed = DiscInflation.inflate(grid, sdf,
                new DiscInflation.Options(0.30, CollisionRule.CLOSED, false));
        assertTrue(open.isOccupied(0, 5));
        assertFalse(open.isOccupied(0, 6));
        assertTrue(closed.isOccupied(0, 6));
        assertFalse(closed.isOccupied(0, 7));
    }

    /** The conservative margin adds √2/2 cells: 6 + 0.7071 cells, so squared distance 44 collides and 45 not. */
    @Test
    void inflateConservative_addsHalfDiagonal() {
        OccupancyGrid grid = OccupancyGrid.builder(GridGeometry.of(10, 10, RES)).set(0, 0, CellState.OCCUPIED)
                .build();
        OccupancyGrid inflated = DiscInflation.inflate(grid, SignedDistanceField.compute(grid),
                new DiscInflation.Options(0.30, CollisionRule.OPEN, true));
        assertTrue(inflated.isOccupied(0, 6)); // d^2 = 36
        assertTrue(inflated.isOccupied(2, 6)); // d^2 = 40 < 44.98
        assertFalse(inflated.isOccupied(3, 6)); // d^2 = 45
    }

    @Test
    void inflate_gridWithoutObstacles_staysFreeForAnyRadius() {
        OccupancyGrid free = OccupancyGrid.filled(GridGeometry.of(5, 5, RES), CellState.FREE);
        OccupancyGrid inflated = DiscInflation.inflate(free, SignedDistanceField.compute(free), 1e9);
        assertEquals(free, inflated);
    }

    @ParameterizedTest
    @ValueSource(doubles = {-0.1, Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY})
    void inflate_badRadius_isRefusedNamingTheValue(double radius) {
        OccupancyGrid grid = OccupancyGrid.filled(GridGeometry.of(2, 2, RES), CellState.FREE);
        SignedDistanceField sdf = SignedDistanceField.compute(grid);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> DiscInflation.inflate(grid, sdf, radius));
        assertTrue(e.getMessage().matches("radius must be finite and >= 0 m, got .*"), e.getMessage());
    }

    @Test
    void inflate_sdfOfAnotherGrid_isRefused() {
        OccupancyGrid a = OccupancyGrid.filled(GridGeometry.of(2, 2, RES), CellState.FREE);
        OccupancyGrid b = OccupancyGrid.filled(GridGeometry.of(2, 3, RES), CellState.FREE);
        assertThrows(IllegalArgumentException.class, () -> DiscInflation.inflate(a, SignedDistanceField.compute(b),
                0.1));
    }

    private static OccupancyGrid dilate(OccupancyGrid grid, double radiusCells, boolean closed) {
        GridGeometry g = grid.geometry();
        double t2 = radiusCells * radiusCells;
        OccupancyGrid.Builder b = OccupancyGrid.builder(g);
        for (int r = 0; r < g.rows(); r++) {
            for (int c = 0; c < g.cols(); c++) {
                boolean hit = false;
                for (int rr = 0; rr < g.rows() && !hit; rr++) {
                    for (int cc = 0; cc < g.cols() && !hit; cc++) {
                        if (grid.isOccupied(rr, cc)) {
                            double d2 = (double) (rr - r) * (rr - r) + (double) (cc - c) * (cc - c);
                            hit = closed ? d2 <= t2 : d2 < t2 || (rr == r && cc == c);
                        }
                    }
                }
                b.set(r, c, hit ? CellState.OCCUPIED : CellState.FREE);
            }
        }
        return b.build();
    }
}
