package io.envrep.core.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** The eight-cell seed test against a test of each cell, for every seed set of the three grid codes. */
class SeedWordsTest {

    @Test
    void anySeed_everySeedSet_equalsTestOfEachCell() {
        int[] codes = {0, 1, 255};
        Random random = new Random(20261216L);
        byte[] words = new byte[8 * 4000];
        for (int i = 0; i < words.length; i++) {
            // long runs of one code and words with a single other code, as well as noise
            int word = i / 8;
            words[i] = (byte) (word % 4 == 0 ? codes[random.nextInt(3)]
                    : random.nextInt(8) == 0 ? codes[random.nextInt(3)] : codes[word % 3]);
        }
        for (int set = 0; set < 8; set++) {
            boolean[] seed = new boolean[256];
            for (int k = 0; k < 3; k++) {
                seed[codes[k]] = (set >> k & 1) == 1;
            }
            SeedWords test = SeedWords.of(seed);
            for (int at = 0; at + 8 <= words.length; at += 8) {
                boolean expected = false;
                for (int k = at; k < at + 8; k++) {
                    expected |= seed[words[k] & 0xFF];
                }
                assertEquals(expected, test.anySeed(words, at), "seed set " + set + " at byte " + at);
            }
        }
    }
}
