package io.envrep.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.envrep.core.costmap.CostGrid;
import io.envrep.core.costmap.InflationLayer;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** nav2's T8 assertions on the benchmark's grid (slow: 81 M cells; run with -Pslow). */
@Tag("slow")
class CostmapT8Test {

    @Test
    void t8_largeScaleInflation_costsStraightOutFromTheEdges() {
        CostmapT8Benchmark b = new CostmapT8Benchmark();
        b.setUp();
        CostGrid out = b.inflateT8();
        InflationLayer.Options o = new InflationLayer.Options(10.5, 1.0, 5.0, false, false);
        for (int k = 1; k <= 11; k++) {
            int expected = InflationLayer.computeCost(k, 1.0, o);
            assertEquals(expected, out.cost(4500, 6999 + k));
            assertEquals(expected, out.cost(4500, 2000 - k));
            assertEquals(expected, out.cost(6999 + k, 4500));
            assertEquals(expected, out.cost(2000 - k, 4500));
        }
        assertEquals(0, out.cost(100, 100));
    }
}
