package io.envrep.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.OccupancyGrid;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class OfficeMapsTest {

    @ParameterizedTest
    @ValueSource(ints = {256, 1024})
    void generate_isOfficeLikeAndDeterministic(int size) {
        OccupancyGrid a = OfficeMaps.generate(size, 0.05, 42L);
        double occupied = (double) a.count(CellState.OCCUPIED) / ((long) size * size);
        assertTrue(occupied >= 0.10 && occupied <= 0.20, "occupied fraction " + occupied);
        assertTrue(a.isOccupied(0, 0) && a.isOccupied(size - 1, size - 1), "outer walls");
        assertEquals(a, OfficeMaps.generate(size, 0.05, 42L));
    }
}
