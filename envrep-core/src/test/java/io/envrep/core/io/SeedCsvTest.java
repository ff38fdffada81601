package io.envrep.core.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.Pose2D;
import java.io.IOException;
import java.io.StringReader;
import java.io.StringWriter;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class SeedCsvTest {

    /** Expected strings from Python 3.11: {@code '%.6f' % v}. */
    @ParameterizedTest
    @CsvSource(delimiter = ';', value = {
        "5e-07;0.000000", "1.5e-06;0.000002", "1.0000005;1.000001", "-1e-07;-0.000000", "-0.0;-0.000000",
        "0.07071067811865477;0.070711", "1e20;100000000000000000000.000000", "0.125;0.125000",
        "2.0000025;2.000002", "0.30000000000000004;0.300000", "Infinity;inf", "-Infinity;-inf"})
    void formatFixed6_matchesPythonPercentFormat(double value, String expected) {
        assertEquals(expected, SeedCsv.formatFixed6(value));
    }

    @Test
    void writeGrid_thenReadGrid_roundTrips() throws IOException {
        OccupancyGrid grid = OccupancyGrid.builder(GridGeometry.of(2, 3, 0.05)).set(0, 1, CellState.OCCUPIED)
                .set(1, 2, CellState.UNKNOWN).build();
        StringWriter w = new StringWriter();
        SeedCsv.writeGrid(grid, w);
        assertEquals("0,1,0\n0,0,-1\n", w.toString());
        OccupancyGrid back = SeedCsv.readGrid(new StringReader(w.toString()), "t.csv", 0.05, Pose2D.ORIGIN);
        assertEquals(grid, back);
    }

    @Test
    void readGrid_raggedRow_namesFileAndLine() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> SeedCsv.readGrid(new StringReader("0,1\n0,1,1\n"), "map.csv", 0.05, Pose2D.ORIGIN));
        assertEquals("map.csv: line 2: 3 values, expected 2 as on line 1", e.getMessage());
    }

    @Test
    void readGrid_badValue_namesFileLineAndValue() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> SeedCsv.readGrid(new StringReader("0,1\n0,x\n"), "map.csv", 0.05, Pose2D.ORIGIN));
        assertTrue(e.getMessage().startsWith("map.csv: line 2, value 2: 'x' is not a cell value"), e.getMessage());
    }

    @Test
    void readGrid_badResolution_isRefusedBeforeReading() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> SeedCsv.readGrid(new StringReader("0\n"), "map.csv", -1, Pose2D.ORIGIN));
        assertEquals("resolution must be finite and > 0, got -1.0", e.getMessage());
    }
}
