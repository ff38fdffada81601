package io.envrep.core.internal;

import java.util.Arrays;
import java.util.Random;

/** Random occupancy codes for the kernel tests. */
final class TestCodes {

    private TestCodes() {
    }

    /** Random codes; density -1 is all free, 2 all occupied; otherwise 2% unknown cells too. */
    static byte[] random(Random random, int n, double density) {
        byte[] codes = new byte[n];
        if (density < 0 || density > 1) {
            Arrays.fill(codes, (byte) (density < 0 ? 0 : 1));
            return codes;
        }
        for (int i = 0; i < n; i++) {
            double u = random.nextDouble();
            codes[i] = (byte) (u < density ? 1 : u < density + 0.02 ? 255 : 0);
        }
        return codes;
    }
}
