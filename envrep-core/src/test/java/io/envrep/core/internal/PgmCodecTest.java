package io.envrep.core.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.envrep.core.io.MapFormatException;
import io.envrep.core.io.ReadLimits;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Reading a PGM from its path against decoding the whole file's bytes: the same image or the same message. */
class PgmCodecTest {

    @TempDir
    Path dir;

    private static String describe(GreyImage img) {
        StringBuilder sb = new StringBuilder(img.width() + "x" + img.height() + " max " + img.maxValue() + ":");
        for (int i = 0; i < img.width() * img.height(); i++) {
            sb.append(' ').append(img.sample(i));
        }
        return sb.toString();
    }

    private static String outcome(ThrowingSupplier s) {
        try {
            return describe(s.get());
        } catch (MapFormatException e) {
            return "refused: " + e.getMessage();
        } catch (IOException e) {
            return "io: " + e;
        }
    }

    @FunctionalInterface
    private interface ThrowingSupplier {
        GreyImage get() throws IOException;
    }

    private void assertReadEqualsDecode(byte[] file, String what) throws IOException {
        Path p = dir.resolve("m.pgm");
        Files.write(p, file);
        ReadLimits limits = ReadLimits.defaults();
        String decoded = outcome(() -> PgmCodec.decode(Files.readAllBytes(p), p.toString(), limits));
        assertEquals(decoded, outcome(() -> PgmCodec.read(p, limits)), what);
        assertEquals(decoded, outcome(() -> streamed(p, limits)), what + ", streamed");
    }

    /**
     * The image as streamed rows put together (chunks of up to 65536 bytes of whole rows, handed over in order), or
     * as read whole when the file is not streamed.
     */
    private static GreyImage streamed(Path p, ReadLimits limits) throws IOException {
        GreyImage[] built = new GreyImage[1];
        int[] next = new int[1];
        GreyImage whole = PgmCodec.read(p, limits, (w, h, maxValue) -> {
            byte[] raster = new byte[w * h];
            built[0] = new GreyImage(w, h, maxValue, null, raster, 0, null);
            return (chunk, first, count) -> {
                assertEquals(next[0], first, "rows in order");
                assertEquals(Math.min(Math.max(1, 65536 / w), h - first), count, "whole chunks, the last short");
                System.arraycopy(chunk, 0, raster, first * w, count * w);
                next[0] = first + count;
            };
        });
        if (whole != null) {
            return whole;
        }
        assertEquals(built[0].height(), next[0], "every row");
        return built[0];
    }

    private static byte[] pgm(String header, byte[] raster) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.writeBytes(header.getBytes(StandardCharsets.US_ASCII));
        out.writeBytes(raster);
        return out.toByteArray();
    }

    @Test
    void seededFiles_readAsTheyDecode() throws IOException {
        Random random = new Random(4096L);
        for (int k = 0; k < 150; k++) {
            int w = 1 + random.nextInt(90);
            int h = 1 + random.nextInt(90);
            int maxval = k % 5 == 0 ? 1 + random.nextInt(254) : k % 7 == 0 ? 1000 : 255;
            // comments of every length: headers that end before, across and after the first 4096 bytes read
            String comment = "#" + "c".repeat(k % 3 == 0 ? 4000 + random.nextInt(200) : random.nextInt(30)) + "\n";
            String header = "P5\n" + comment + w + " " + h + "\n" + maxval + "\n";
            byte[] raster = new byte[w * h * (maxval > 255 ? 2 : 1)];
            for (int i = 0; i < raster.length; i++) {
                // now and then a sample above maxval, to compare the messages
                raster[i] = (byte) (random.nextInt(400) == 0 ? 255 : random.nextInt(Math.min(256, maxval + 1)));
            }
            if (maxval > 255) {
                for (int i = 0; i < raster.length; i += 2) {
                    raster[i] = (byte) random.nextInt(3);
                }
            }
            byte[] file = pgm(header, raster);
            if (k % 11 == 0) {
                file = java.util.Arrays.copyOf(file, file.length - 1 - random.nextInt(5)); // truncated
            }
            assertReadEqualsDecode(file, "file " + k);
        }
    }

    @Test
    void oddFiles_readAsTheyDecode() throws IOException {
        assertReadEqualsDecode(pgm("P2\n2 1\n255\n", "0 255\n".getBytes(StandardCharsets.US_ASCII)), "plain");
        assertReadEqualsDecode(new byte[] {'P'}, "one byte");
        assertReadEqualsDecode(pgm("P5 3 1 255", new byte[0]), "no whitespace after maxval");
        assertReadEqualsDecode(pgm("P5 3 1 0\n", new byte[3]), "maxval 0");
        assertReadEqualsDecode(pgm("P6 1 1 255\n", new byte[3]), "colour");
        assertReadEqualsDecode(pgm("P5 2 1 255\n", new byte[] {7, 9}), "tiny");
        // the header's last token ends exactly at the first bytes read
        for (int shift = -4; shift <= 4; shift++) {
            // 4 + (4081 + shift) + 11 bytes: the raster starts at byte 4096 + shift
            String header = "P5\n#" + "x".repeat(4081 + shift) + "\n40 50\n255\n";
            byte[] raster = new byte[2000];
            new Random(shift + 10L).nextBytes(raster);
            assertReadEqualsDecode(pgm(header, raster), "shift " + shift);
        }
        // rasters of several chunks: 65536 / 300 = 218 rows each, the last one short; a bad sample in the third
        Random random = new Random(65536L);
        byte[] big = new byte[300 * 700];
        random.nextBytes(big);
        assertReadEqualsDecode(pgm("P5 300 700 255\n", big), "several chunks");
        for (int i = 0; i < big.length; i++) {
            big[i] = (byte) random.nextInt(101);
        }
        big[300 * 500 + 17] = (byte) 101;
        assertReadEqualsDecode(pgm("P5 300 700 100\n", big), "a bad sample in the third chunk");
        assertReadEqualsDecode(pgm("P5 70000 1 255\n", new byte[70000]), "a row longer than a chunk");
    }
}
