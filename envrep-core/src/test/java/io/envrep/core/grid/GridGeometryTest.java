package io.envrep.core.grid;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Optional;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.function.Executable;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

class GridGeometryTest {

    @Test
    void cellCenter_zeroYaw_isOriginPlusHalfCell() {
        GridGeometry g = new GridGeometry(4, 5, 0.1, Pose2D.ofPosition(-1.0, 2.0));
        WorldPoint p = g.cellCenter(0, 0);
        assertEquals(-1.0 + 0.05, p.x());
        assertEquals(2.0 + 0.05, p.y());
        // rows grow along +y, columns along +x
        assertEquals(-1.0 + 4.5 * 0.1, g.cellCenter(3, 4).x());
        assertEquals(2.0 + 3.5 * 0.1, g.cellCenter(3, 4).y());
    }

    /** The map_server test map's frame: resolution 0.1, origin (2, 3) with yaw 1.0 rad (ANCHORS 2.4). */
    @Test
    void worldToCell_rotatedOrigin_invertsCellCenter() {
        GridGeometry g = new GridGeometry(10, 10, 0.1, new Pose2D(2.0, 3.0, 1.0));
        for (int r = 0; r < 10; r++) {
            for (int c = 0; c < 10; c++) {
                assertEquals(Optional.of(new Cell(r, c)), g.worldToCell(g.cellCenter(r, c)));
            }
        }
        // cell (0, 1)'s centre is 0.15 m along the rotated x axis and 0.05 m along the rotated y axis
        WorldPoint p = g.cellCenter(0, 1);
        assertEquals(2.0 + Math.cos(1.0) * 0.15 - Math.sin(1.0) * 0.05, p.x(), 1e-15);
        assertEquals(3.0 + Math.sin(1.0) * 0.15 + Math.cos(1.0) * 0.05, p.y(), 1e-15);
        // the unrotated position of that centre is outside the rotated grid
        assertEquals(Optional.empty(), g.worldToCell(new WorldPoint(2.0 + 0.15, 3.0 - 0.5)));
    }

    @Test
    void worldToCell_edges_lowerLeftInsideUpperRightOutside() {
        GridGeometry g = GridGeometry.of(2, 3, 1.0);
        assertEquals(Optional.of(new Cell(0, 0)), g.worldToCell(new WorldPoint(0.0, 0.0)));
        assertEquals(Optional.of(new Cell(1, 2)), g.worldToCell(new WorldPoint(2.999, 1.999)));
        assertEquals(Optional.empty(), g.worldToCell(new WorldPoint(3.0, 0.5)));
        assertEquals(Optional.empty(), g.worldToCell(new WorldPoint(0.5, 2.0)));
        assertEquals(Optional.empty(), g.worldToCell(new WorldPoint(-1e-9, 0.5)));
    }

    @Test
    void index_isRowMajor_andChecked() {
        GridGeometry g = GridGeometry.of(3, 7, 1.0);
        assertEquals(2 * 7 + 5, g.index(2, 5));
        assertThrows(IndexOutOfBoundsException.class, () -> g.index(3, 0));
        assertThrows(IndexOutOfBoundsException.class, () -> g.index(0, -1));
    }

    static Stream<Arguments> badInputs() {
        return Stream.of(
                Arguments.of((Executable) () -> GridGeometry.of(0, 5, 1.0), "grid size must be at least 1 x 1 .*got 0 rows.*"),
                Arguments.of((Executable) () -> GridGeometry.of(5, -2, 1.0), "grid size must be at least 1 x 1 .*-2 cols"),
                Arguments.of((Executable) () -> GridGeometry.of(100000, 100000, 1.0),
                        "grid of 100000 x 100000 = 10000000000 cells exceeds the maximum of \\d+ cells"),
                Arguments.of((Executable) () -> GridGeometry.of(5, 5, -0.05), "resolution must be finite and > 0, got -0.05"),
                Arguments.of((Executable) () -> GridGeometry.of(5, 5, Double.NaN), "resolution must be finite and > 0, got NaN"),
                Arguments.of((Executable) () -> GridGeometry.of(5, 5, 0.0), "resolution must be finite and > 0, got 0.0"),
                Arguments.of((Executable) () -> new Pose2D(0, Double.POSITIVE_INFINITY, 0), "y must be finite, got Infinity"),
                Arguments.of((Executable) () -> new Pose2D(0, 0, Double.NaN), "yaw must be finite, got NaN"),
                Arguments.of((Executable) () -> new Cell(-1, 0), "cell indices must be >= 0, got \\(-1, 0\\)"),
                Arguments.of((Executable) () -> CellState.ofCode(7), "cell code must be 0 .*got 7"),
                Arguments.of((Executable) () -> OccupancyGrid.ofCodes(GridGeometry.of(2, 2, 1.0), new byte[3]),
                        "codes must have rows \\* cols = 4 entries, got 3"),
                Arguments.of((Executable) () -> OccupancyGrid.ofCodes(GridGeometry.of(1, 2, 1.0), new byte[] {0, 5}),
                        "cell code at index 1 must be .*got 5"));
    }

    @ParameterizedTest
    @MethodSource("badInputs")
    void badInput_isRefusedNamingRuleAndValue(Executable call, String messageRegex) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, call);
        assertTrue(Pattern.matches(messageRegex, e.getMessage()), e.getMessage());
    }

    @Test
    void builder_afterBuild_refusesUse() {
        OccupancyGrid.Builder b = OccupancyGrid.builder(GridGeometry.of(2, 2, 1.0));
        b.build();
        assertThrows(IllegalStateException.class, () -> b.set(0, 0, CellState.OCCUPIED));
    }

    @Test
    void fillRectangle_isInclusiveAndClipped() {
        OccupancyGrid g = OccupancyGrid.builder(GridGeometry.of(5, 5, 1.0))
                .fillRectangle(new Cell(3, 3), new Cell(9, 9), CellState.OCCUPIED).build();
        assertEquals(4, g.count(CellState.OCCUPIED));
        assertTrue(g.isOccupied(4, 4));
        assertEquals(21.0 / 25.0, g.freeRatio());
    }
}
