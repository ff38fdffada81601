package io.envrep.core.occupancy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * The exact run kernel against the step-by-step recurrence on millions of seeded rays (slow: a few minutes; run
 * with -Pslow). The rays: ordinary ones in grids of 2000 and 5000 cells, long ones to 14 000 cells in a grid of
 * 30 000, ones within 1e-6 radians of an axis, starts 1e-12 from a cell edge, dyadic ends.
 */
@Tag("slow")
class RunKernelStressTest {

    @Test
    void exactBreaks_onMillionsOfSeededRays_giveTheRecurrencesCellsWhereverTaken() {
        assertEquals(0, mismatches(4_000_000, 7L));
    }

    /**
     * The rays where the runs of {@link RayCells#exactBreaks} differ from the cells of
     * {@link RayCells#exactSequential}.
     */
    static long mismatches(long rays, long seed) {
        Random r = new Random(seed);
        int[] sequential = new int[1 << 16];
        int[] breaks = new int[1 << 16];
        long taken = 0;
        long bad = 0;
        for (long k = 0; k < rays; k++) {
            int kind = (int) (k % 6);
            int size = kind == 5 ? 30_000 : kind == 4 ? 5000 : 2000;
            double c = size / 2.0;
            double x0 = c + r.nextDouble() * 20 - 10;
            double y0 = c + r.nextDouble() * 20 - 10;
            double angle = r.nextDouble() * 2 * Math.PI;
            double length = kind == 5 ? r.nextDouble() * 14_000 : r.nextDouble() * (size / 2.0 - 12);
            if (kind == 1) {
                angle = Math.round(angle / (Math.PI / 2)) * (Math.PI / 2) + (r.nextDouble() - 0.5) * 1e-6;
            } else if (kind == 2) {
                x0 = Math.floor(x0) + (r.nextBoolean() ? 1e-12 : 1 - 1e-12);
                y0 = Math.floor(y0) + r.nextDouble();
            } else if (kind == 3) {
                x0 = Math.floor(x0) + r.nextInt(8) / 8.0;
                y0 = Math.floor(y0) + r.nextInt(8) / 8.0;
                length = Math.floor(length);
            }
            double x1 = x0 + length * Math.cos(angle);
            double y1 = y0 + length * Math.sin(angle);
            if (kind == 3 && r.nextBoolean()) {
                x1 = Math.floor(x1) + r.nextInt(8) / 8.0;
                y1 = Math.floor(y1) + r.nextInt(8) / 8.0;
            }
            Boolean same = ScanKernelEquivalenceTest.exactRunsEqualTheRecurrence(x0, y0, x1, y1, size, breaks,
                    sequential);
            if (same != null) {
                taken++;
                bad += same ? 0 : 1;
            }
        }
        // refused (and so taken cell by cell): about 0.5 %, nearly all of them the dyadic rays
        assertTrue(taken > rays * 0.98, "rays taken: " + taken + " of " + rays);
        return bad;
    }
}
