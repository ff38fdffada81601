package io.envrep.core.costmap;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import io.envrep.core.io.RosMap;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * nav2_costmap_2d/test/integration/inflation_tests.cpp (ANCHORS 1.6): resolution 1, cost_scaling_factor 1, an
 * observation at (x, y) marks cell (row y, col x). Expected grids are the exact formula's (ROS 1 / legacy layer).
 */
class InflationLayerTest {

    private static CostGrid master(int size, int[]... lethalXy) {
        byte[] c = new byte[size * size];
        for (int[] xy : lethalXy) {
            c[xy[1] * size + xy[0]] = (byte) CostGrid.LETHAL;
        }
        return CostGrid.of(GridGeometry.of(size, size, 1.0), c);
    }

    private static InflationLayer.Options options(double inflation, double inscribed) {
        return new InflationLayer.Options(inflation, 1.0, inscribed, false, false);
    }

    @Test
    void t1_adjacentToObstacleCanStillMove_isBitExact() {
        CostGrid out = InflationLayer.inflate(master(10, new int[] {0, 0}), options(4.1, 2.1));
        int[][] expected = {{254, 253, 253, 102, 37, 13}, {253, 253, 219, 87, 33, 0}, {253, 219, 121, 55, 23, 0},
            {102, 87, 55, 29, 13, 0}, {37, 33, 23, 13, 0, 0}, {13, 0, 0, 0, 0, 0}};
        for (int y = 0; y < 6; y++) {
            for (int x = 0; x < 6; x++) {
                assertEquals(expected[y][x], out.cost(y, x), "(x=" + x + ", y=" + y + ")");
            }
        }
        assertEquals(0, out.count(CostGrid.NO_INFORMATION));
    }

    @Test
    void t2_inflation3_isBitExact() {
        CostGrid out = InflationLayer.inflate(master(10, new int[] {5, 5}), options(3, 1));
        int[][] rows2to5 = {{0, 0, 0, 0, 0, 34, 0, 0, 0, 0}, {0, 0, 0, 40, 73, 92, 73, 40, 0, 0},
            {0, 0, 0, 73, 166, 253, 166, 73, 0, 0}, {0, 0, 34, 92, 253, 254, 253, 92, 34, 0}};
        for (int y = 0; y < 10; y++) {
            for (int x = 0; x < 10; x++) {
                int mirrored = y <= 5 ? y : 10 - y;
                int expected = mirrored >= 2 ? rows2to5[mirrored - 2][x] : 0;
                assertEquals(expected, out.cost(y, x), "(x=" + x + ", y=" + y + ")");
            }
        }
        assertEquals(29, 100 - out.count(CostGrid.FREE));
        assertEquals(1, out.count(CostGrid.LETHAL));
        assertEquals(4, out.count(CostGrid.INSCRIBED));
        assertEquals(out, InflationLayer.inflate(out, options(3, 1)), "unchanged after a second update");
    }

    @Test
    void t3_costFunctionCorrectness_onTheAxes() {
        CostGrid out = InflationLayer.inflate(master(100, new int[] {50, 50}), options(10.5, 5.0));
        for (int i = 0; i <= 5; i++) {
            assertTrue(out.cost(50, 50 + i) >= 253 && out.cost(50, 50 - i) >= 253 && out.cost(50 + i, 50) >= 253
                    && out.cost(50 - i, 50) >= 253);
        }
        int[] expected = {92, 34, 12, 4, 1, 0};
        for (int i = 6; i <= 11; i++) {
            assertEquals(expected[i - 6], out.cost(50, 50 + i), "i=" + i);
            assertEquals(InflationLayer.computeCost(i, 1.0, options(10.5, 5.0)), out.cost(50 + i, 50));
        }
    }

    /** T5 testInflation: TenByTen.pgm, inflation 1, inscribed 1, track_unknown_space false. */
    @Test
    void t5_tenByTenMap_isBitExact() throws IOException {
        OccupancyGrid grid = RosMap.read(Path.of("../testdata/maps/ten_by_ten/TenByTen.yaml")).grid();
        CostGrid out = InflationLayer.inflate(CostGrid.fromOccupancy(grid, false), options(1, 1));
        String[] expected = {"......ILLL", "...IIIILLL", "..ILLLIIII", "...III....", "....I..III", "...ILIILLL",
            "...ILIILLL", "....I.ILLL", ".......III", ".........."};
        for (int y = 0; y < 10; y++) {
            for (int x = 0; x < 10; x++) {
                char e = expected[y].charAt(x);
                int cost = e == 'L' ? 254 : e == 'I' ? 253 : 0;
                assertEquals(cost, out.cost(y, x), "(x=" + x + ", y=" + y + ")");
            }
        }
        assertEquals(20, out.count(CostGrid.LETHAL));
        assertEquals(28, out.count(CostGrid.INSCRIBED));
        // then an obstacle at (0, 0): lethal + inscribed = 51; then (2, 0): 54
        byte[] c = CostGrid.fromOccupancy(grid, false).copyCosts();
        c[0] = (byte) 254;
        CostGrid withOrigin = InflationLayer.inflate(CostGrid.of(grid.geometry(), c), options(1, 1));
        assertEquals(51, withOrigin.count(254) + withOrigin.count(253));
        c[2] = (byte) 254;
        CostGrid withTwo = InflationLayer.inflate(CostGrid.of(grid.geometry(), c), options(1, 1));
        assertEquals(54, withTwo.count(254) + withTwo.count(253));
    }

    /** T7 testInflationInUnknown: 9 x 9 unknown, inflate_unknown, obstacle (4, 4): only the 4 corners stay 255. */
    @Test
    void t7_inflateUnknown_leavesOnlyTheCorners() {
        byte[] c = new byte[81];
        java.util.Arrays.fill(c, (byte) 255);
        c[4 * 9 + 4] = (byte) 254;
        CostGrid out = InflationLayer.inflate(CostGrid.of(GridGeometry.of(9, 9, 1.0), c),
                new InflationLayer.Options(4.1, 1.0, 2.1, true, false));
        assertEquals(4, out.count(CostGrid.NO_INFORMATION));
        assertEquals(255, out.cost(0, 0));
        assertEquals(255, out.cost(8, 8));
    }

    /** T9 testInflationOrderCorrectness: obstacles (4, 4) and (5, 5); every cell near each gets at least its cost. */
    @Test
    void t9_twoObstacles_everyCellGetsAtLeastItsCostFromEach() {
        CostGrid out = InflationLayer.inflate(master(10, new int[] {4, 4}, new int[] {5, 5}), options(4.1, 2.1));
        InflationLayer.Options o = options(4.1, 2.1);
        for (int[] obstacle : new int[][] {{4, 4}, {5, 5}}) {
            for (int y = 0; y < 10; y++) {
                for (int x = 0; x < 10; x++) {
                    double d = Math.hypot(x - obstacle[0], y - obstacle[1]);
                    if (d <= 5) {
                        assertTrue(out.cost(y, x) >= InflationLayer.computeCost(d, 1.0, o), "(x=" + x + ", y=" + y + ")");
                    }
                }
            }
        }
    }

    @Test
    void unknownCells_keep255UnlessInscribedByDefault() {
        byte[] c = new byte[25];
        java.util.Arrays.fill(c, (byte) 255);
        c[12] = (byte) 254;
        CostGrid out = InflationLayer.inflate(CostGrid.of(GridGeometry.of(5, 5, 1.0), c), options(3, 1));
        assertEquals(253, out.cost(2, 3));
        assertEquals(255, out.cost(2, 4)); // cost 92 < 253: stays unknown
    }

    /**
     * inflate_around_unknown: unknown cells are sources too (nav2 seeds NO_INFORMATION with distance 0), so they and
     * their neighbours get nav2's costs 254, 253, 252 e^-(d - R_in) (truncated); without it a lone unknown cell in
     * free space inflates nothing and stays 255.
     */
    @Test
    void inflateAroundUnknown_inflatesFromUnknownCells() {
        byte[] c = new byte[7];
        c[3] = (byte) 255;
        CostGrid master = CostGrid.of(GridGeometry.of(1, 7, 1.0), c);
        CostGrid around = InflationLayer.inflate(master, new InflationLayer.Options(3, 1.0, 1, false, true));
        int far2 = (int) (252 * Math.exp(-1.0));
        int far3 = (int) (252 * Math.exp(-2.0));
        int[] expected = {far3, far2, 253, 254, 253, far2, far3};
        for (int x = 0; x < 7; x++) {
            assertEquals(expected[x], around.cost(0, x), "x=" + x);
        }
        assertEquals(92, far2);
        CostGrid plain = InflationLayer.inflate(master, new InflationLayer.Options(3, 1.0, 1, false, false));
        for (int x = 0; x < 7; x++) {
            assertEquals(x == 3 ? 255 : 0, plain.cost(0, x), "x=" + x);
        }
    }

    @Test
    void cellRadius_roundsUpInDouble() {
        assertEquals(14, InflationLayer.cellRadius(0.7, 0.05));
        assertEquals(11, InflationLayer.cellRadius(0.55, 0.05));
        assertEquals(5, InflationLayer.cellRadius(4.1, 1.0));
        assertEquals(6, InflationLayer.cellRadius(0.55, 0.1));
    }

    /** ANCHORS 1.6 derived tables: nav2_bringup (res 0.05, R_in 0.225498, csf 3, 0.70 m) at 0..14 cells. */
    @Test
    void computeCost_nav2BringupTable() {
        Footprint f = Footprint.ofRadius(0.22).padded(0.01);
        InflationLayer.Options o = InflationLayer.Options.of(0.70, 3.0, f);
        int[] expected = {254, 253, 253, 253, 253, 234, 201, 173, 149, 128, 110, 95, 81, 70, 60};
        for (int d = 0; d <= 14; d++) {
            assertEquals(expected[d], InflationLayer.computeCost(d, 0.05, o), "d=" + d);
        }
        Footprint small = Footprint.ofRadius(0.1).padded(0.01);
        int[] defaults = {254, 253, 253, 165, 100, 60, 36, 22, 13, 8, 4, 3};
        InflationLayer.Options od = InflationLayer.Options.of(0.55, 10.0, small);
        for (int d = 0; d <= 11; d++) {
            assertEquals(defaults[d], InflationLayer.computeCost(d, 0.05, od), "d=" + d);
        }
    }

    @Test
    void footprint_radii_followNav2() {
        assertEquals(0.1 * Math.cos(Math.PI / 16), Footprint.ofRadius(0.1).inscribedRadius(), 1e-12);
        assertEquals(0.107778, Footprint.ofRadius(0.1).padded(0.01).inscribedRadius(), 1e-6);
        assertEquals(0.114142, Footprint.ofRadius(0.1).padded(0.01).circumscribedRadius(), 1e-6);
        assertEquals(0.225498, Footprint.ofRadius(0.22).padded(0.01).inscribedRadius(), 1e-6);
        // setRadii(length, width): the rectangle (+-width, +-length); R_in = min(length, width)
        Footprint rect = new Footprint(List.of(new WorldPoint(2.3, 2.1), new WorldPoint(-2.3, 2.1),
            new WorldPoint(-2.3, -2.1), new WorldPoint(2.3, -2.1)));
        assertEquals(2.1, rect.inscribedRadius(), 1e-12);
    }

    @Test
    void badOptions_areRefusedNamingTheRule() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new InflationLayer.Options(0.1, 3.0, 0.2, false, false));
        assertEquals("inflation radius must be >= the inscribed radius 0.2 m, got 0.1 m", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new InflationLayer.Options(Double.NaN, 3.0, 0.2, false,
                false));
        assertThrows(IllegalArgumentException.class, () -> new InflationLayer.Options(1, -1, 0.2, false, false));
        assertThrows(IllegalArgumentException.class, () -> Footprint.ofRadius(-0.2));
        assertThrows(IllegalArgumentException.class, () -> new Footprint(List.of(new WorldPoint(0, 0))));
    }

    /** A footprint must enclose an area, and a negative padding may shrink it but not turn it inside out. */
    @Test
    void footprint_degenerateOrFlipped_isRefused() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new Footprint(List.of(
                new WorldPoint(1, 1), new WorldPoint(1, 1), new WorldPoint(1, 1))));
        assertTrue(e.getMessage().startsWith("footprint has no area"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new Footprint(List.of(new WorldPoint(0, 0),
                new WorldPoint(1, 1), new WorldPoint(2, 2), new WorldPoint(-1, -1))));
        assertThrows(IllegalArgumentException.class, () -> new Footprint(List.of(new WorldPoint(0, 0),
                new WorldPoint(1, Double.NaN), new WorldPoint(0, 1))));
        e = assertThrows(IllegalArgumentException.class, () -> Footprint.ofRadius(0.5).padded(-1));
        assertTrue(e.getMessage().contains("past its inscribed radius 0.49"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> Footprint.ofRadius(0.5).padded(-0.5));
        assertEquals(0.3 * Math.cos(Math.PI / 16), Footprint.ofRadius(0.3).padded(0).inscribedRadius(), 1e-12);
        assertTrue(Footprint.ofRadius(0.5).padded(-0.1).inscribedRadius() < 0.5 * Math.cos(Math.PI / 16));
    }
}
