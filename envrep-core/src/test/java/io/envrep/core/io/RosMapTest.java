package io.envrep.core.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.OccupancyValues;
import io.envrep.core.grid.Pose2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import java.util.stream.Stream;

class RosMapTest {

    /** The six real maps, copied with their attribution into testdata/maps (tests never read ../shared). */
    static final Path MAPS = Path.of("../testdata/maps");

    @TempDir
    Path dir;

    /** Counts from testdata/maps/SOURCES.md (map_server's trinary rule with each map's own thresholds). */
    @ParameterizedTest
    @CsvSource({
        "warehouse/warehouse.yaml, 1674, 1006, 1422292, 30951, 230801",
        "depot/depot.yaml, 307, 604, 179481, 5947, 0",
        "tb3_sandbox/tb3_sandbox.yaml, 384, 384, 7903, 870, 138683",
        "willow_full/willow-full-0.05.yaml, 945, 1165, 549308, 13459, 538158",
        "lse_arena/lse_arena.yaml, 60, 80, 4455, 345, 0",
        "ten_by_ten/TenByTen.yaml, 10, 10, 78, 20, 2"})
    void read_realMaps_giveTheRecordedCounts_underBothRules(String yaml, int rows, int cols, int free, int occupied,
            int unknown) throws IOException {
        for (RosMap.ThresholdRule rule : RosMap.ThresholdRule.values()) {
            OccupancyGrid g = RosMap.read(MAPS.resolve(yaml), new RosMap.ReadOptions(rule, ReadLimits.defaults()))
                    .grid();
            assertEquals(rows, g.geometry().rows());
            assertEquals(cols, g.geometry().cols());
            assertEquals(free, g.count(CellState.FREE), rule.name());
            assertEquals(occupied, g.count(CellState.OCCUPIED), rule.name());
            assertEquals(unknown, g.count(CellState.UNKNOWN), rule.name());
        }
    }

    @ParameterizedTest
    @CsvSource({"warehouse/warehouse.yaml", "depot/depot.yaml", "tb3_sandbox/tb3_sandbox.yaml",
        "willow_full/willow-full-0.05.yaml", "lse_arena/lse_arena.yaml", "ten_by_ten/TenByTen.yaml"})
    void writeThenRead_isIdentityOnCells(String yaml) throws IOException {
        RosMap.Loaded loaded = RosMap.read(MAPS.resolve(yaml));
        Path out = dir.resolve("saved.yaml");
        RosMap.write(loaded.grid(), out);
        RosMap.Loaded back = RosMap.read(out);
        assertEquals(loaded.grid(), back.grid());
        assertEquals(0.65, back.metadata().occupiedThresh());
        assertEquals(0.196, back.metadata().freeThresh());
        assertEquals(loaded.metadata().origin(), back.metadata().origin());
    }

    @Test
    void read_warehouse_hasItsOriginAndResolution() throws IOException {
        GridGeometry g = RosMap.read(MAPS.resolve("warehouse/warehouse.yaml")).grid().geometry();
        assertEquals(new Pose2D(-15.1, -25, 0), g.origin());
        assertEquals(0.03, g.resolution());
    }

    /**
     * nav2_map_server's testmap (ANCHORS 2.4): resolution 0.1, origin [2.0, 3.0, 1.0]. The image is rebuilt from
     * the expected grid (100 as black, 0 as white, top image row = top grid row), so this checks the flip, the
     * thresholds and that the yaw reaches the frame.
     */
    @Test
    void read_testmap_matchesNav2Grid_andKeepsTheYaw() throws IOException {
        int[][] expectedFromBottom = {
            {0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
            {100, 100, 100, 100, 0, 0, 100, 100, 100, 0}, {100, 100, 100, 100, 0, 0, 100, 100, 100, 0},
            {100, 0, 0, 0, 0, 0, 0, 0, 0, 0}, {100, 0, 0, 0, 0, 0, 0, 0, 0, 0},
            {100, 0, 0, 0, 0, 0, 100, 100, 0, 0}, {100, 0, 0, 0, 0, 0, 100, 100, 0, 0},
            {100, 0, 0, 0, 0, 0, 100, 100, 0, 0}, {100, 0, 0, 0, 0, 0, 100, 100, 0, 0},
            {100, 0, 0, 0, 0, 0, 0, 0, 0, 0}};
        byte[] pixels = new byte[100];
        for (int r = 0; r < 10; r++) {
            for (int c = 0; c < 10; c++) {
                pixels[(9 - r) * 10 + c] = (byte) (expectedFromBottom[r][c] == 100 ? 0 : 255);
            }
        }
        writePgm(dir.resolve("testmap.pgm"), pixels, 10, 10);
        Files.writeString(dir.resolve("testmap.yaml"), "image: testmap.pgm\nresolution: 0.1\norigin: [2.0, 3.0, 1.0]\n"
                + "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
        RosMap.Loaded m = RosMap.read(dir.resolve("testmap.yaml"));
        for (int r = 0; r < 10; r++) {
            for (int c = 0; c < 10; c++) {
                assertEquals(expectedFromBottom[r][c], m.values().value(r, c), "(" + r + ", " + c + ")");
            }
        }
        assertEquals(new Pose2D(2.0, 3.0, 1.0), m.values().geometry().origin());
    }

    /** ROS 1 utest with spectrum.png: 16 x 16, every grey value once, occupied 0.65, free 0.1. */
    @ParameterizedTest
    @EnumSource(RosMap.Mode.class)
    void read_spectrum_givesMapServerCounts(RosMap.Mode mode) throws IOException {
        byte[] pixels = new byte[256];
        for (int v = 0; v < 256; v++) {
            pixels[v] = (byte) v;
        }
        writePgm(dir.resolve("spectrum.pgm"), pixels, 16, 16);
        Files.writeString(dir.resolve("spectrum.yaml"), "image: spectrum.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"
                + "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.1\nmode: " + mode.name().toLowerCase() + "\n");
        byte[] v = RosMap.read(dir.resolve("spectrum.yaml")).values().copyValues();
        int hundred = 0;
        int zero = 0;
        int unknown = 0;
        int between = 0;
        for (byte b : v) {
            if (b == 100) {
                hundred++;
            } else if (b == 0) {
                zero++;
            } else if (b == -1) {
                unknown++;
            } else {
                between++;
            }
        }
        if (mode == RosMap.Mode.TRINARY) {
            assertEquals(90, hundred);
            assertEquals(26, zero);
            assertEquals(140, unknown);
        } else if (mode == RosMap.Mode.SCALE) {
            // nav2: round((p - free) / (occ - free) * 100) turns p = 26/255 (just above free) into 0
            assertEquals(90, hundred);
            assertEquals(27, zero);
            assertEquals(139, between);
            // ROS 1 (the utest's numbers): 1 + 98 (p - free) / (occ - free) keeps all 140 in 1..99
            byte[] ros1 = RosMap.read(dir.resolve("spectrum.yaml"), new RosMap.ReadOptions(RosMap.ThresholdRule.ROS1,
                    ReadLimits.defaults())).values().copyValues();
            int inside = 0;
            for (byte b : ros1) {
                inside += b >= 1 && b <= 99 ? 1 : 0;
            }
            assertEquals(140, inside);
        } else {
            // nav2 raw: v if 0 <= v <= 100, else -1
            assertEquals(155, unknown);
            assertEquals(101, hundred + zero + between);
        }
    }

    /**
     * The spectrum (every grey value once) as a PNG of each kind javax.imageio writes: grey 8- and 16-bit, grey
     * with alpha (all opaque), RGB and RGBA with R = G = B. Each gives the utest's trinary counts, the grey samples
     * as stored (a grey image's colour model would turn them into sRGB values first), and the PNG header's colour
     * type shows which kind the file is.
     */
    @ParameterizedTest
    @CsvSource({"GREY8, 0", "GREY16, 0", "GREY_ALPHA8, 4", "GREY_ALPHA16, 4", "RGB, 2", "RGBA, 6"})
    void read_spectrumPng_ofEveryKind_givesMapServerCounts(String kind, int colourType) throws IOException {
        BufferedImage img = spectrumPng(kind);
        ImageIO.write(img, "png", dir.resolve("spectrum.png").toFile());
        assertEquals(colourType, Files.readAllBytes(dir.resolve("spectrum.png"))[25]);
        Files.writeString(dir.resolve("spectrum.yaml"), "image: spectrum.png\nresolution: 0.1\norigin: [0, 0, 0]\n"
                + "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.1\n");
        byte[] v = RosMap.read(dir.resolve("spectrum.yaml")).values().copyValues();
        int[] counts = new int[3];
        for (byte b : v) {
            counts[b == 100 ? 0 : b == 0 ? 1 : 2]++;
        }
        assertEquals(90, counts[0], kind);
        assertEquals(26, counts[1], kind);
        assertEquals(140, counts[2], kind);
        // raw mode reads the grey value on the 8-bit scale (16-bit: v * 257 * 255 / 65535 = v)
        Files.writeString(dir.resolve("spectrum.yaml"), "image: spectrum.png\nresolution: 0.1\norigin: [0, 0, 0]\n"
                + "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.1\nmode: raw\n");
        OccupancyValues raw = RosMap.read(dir.resolve("spectrum.yaml")).values();
        // image row 0 is the map's top row (15); grey v sits at image (v / 16, v % 16)
        assertEquals(37, raw.value(15 - 37 / 16, 37 % 16), kind);
        assertEquals(-1, raw.value(15 - 101 / 16, 101 % 16), kind);
        assertEquals(0, raw.value(15, 0), kind);
    }

    private static BufferedImage spectrumPng(String kind) {
        boolean wide = kind.endsWith("16");
        if (kind.startsWith("GREY")) {
            boolean alpha = kind.contains("ALPHA");
            java.awt.image.ColorModel cm = new java.awt.image.ComponentColorModel(
                    java.awt.color.ColorSpace.getInstance(java.awt.color.ColorSpace.CS_GRAY), alpha, false,
                    alpha ? java.awt.Transparency.TRANSLUCENT : java.awt.Transparency.OPAQUE,
                    wide ? java.awt.image.DataBuffer.TYPE_USHORT : java.awt.image.DataBuffer.TYPE_BYTE);
            java.awt.image.WritableRaster r = cm.createCompatibleWritableRaster(16, 16);
            for (int v = 0; v < 256; v++) {
                r.setSample(v % 16, v / 16, 0, wide ? v * 257 : v);
                if (alpha) {
                    r.setSample(v % 16, v / 16, 1, wide ? 65535 : 255);
                }
            }
            return new BufferedImage(cm, r, false, null);
        }
        BufferedImage img = new BufferedImage(16, 16, kind.equals("RGBA") ? BufferedImage.TYPE_INT_ARGB
                : BufferedImage.TYPE_INT_RGB);
        for (int v = 0; v < 256; v++) {
            img.setRGB(v % 16, v / 16, 0xFF000000 | v << 16 | v << 8 | v);
        }
        return img;
    }

    /**
     * Scale mode keeps unknown cells only as transparent PNG pixels: a PNG round trip keeps every value, a PGM
     * with an unknown cell is refused before anything is written, and one without unknown cells is written.
     */
    @Test
    void writeImage_scale_keepsUnknownInPng_andRefusesItInPgm() throws IOException {
        byte[] v = new byte[103];
        for (int i = 0; i <= 100; i++) {
            v[i] = (byte) i;
        }
        v[101] = -1;
        v[102] = -1;
        OccupancyValues values = OccupancyValues.of(GridGeometry.of(1, 103, 0.05), v);
        Path png = dir.resolve("s.png");
        try (OutputStream o = Files.newOutputStream(png)) {
            RosMap.writeImage(values, RosMap.Mode.SCALE, RosMap.ImageFormat.PNG, o);
        }
        Files.writeString(dir.resolve("s.yaml"), "image: s.png\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                + "occupied_thresh: 1.0\nfree_thresh: 0.0\nmode: scale\n");
        assertEquals(values, RosMap.read(dir.resolve("s.yaml")).values());
        java.io.ByteArrayOutputStream pgm = new java.io.ByteArrayOutputStream();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> RosMap.writeImage(values, RosMap.Mode.SCALE, RosMap.ImageFormat.PGM, pgm));
        assertTrue(e.getMessage().contains("2 unknown cells"), e.getMessage());
        assertEquals(0, pgm.size());
        OccupancyValues known = OccupancyValues.of(GridGeometry.of(1, 101, 0.05), java.util.Arrays.copyOf(v, 101));
        try (OutputStream o = Files.newOutputStream(dir.resolve("s.pgm"))) {
            RosMap.writeImage(known, RosMap.Mode.SCALE, RosMap.ImageFormat.PGM, o);
        }
        Files.writeString(dir.resolve("s.yaml"), "image: s.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                + "occupied_thresh: 1.0\nfree_thresh: 0.0\nmode: scale\n");
        assertEquals(known, RosMap.read(dir.resolve("s.yaml")).values());
    }

    /**
     * Large and small origins are written as YAML 1.1 floats (PyYAML and SnakeYAML read {@code 1.0E9} as a string,
     * {@code 1.0e+9} as a float) and read back exactly.
     */
    @Test
    void writeMetadata_writesFloatsThatYaml11ReadsBackExactly() throws IOException {
        RosMap.Metadata m = new RosMap.Metadata("m.pgm", 0.05, new Pose2D(1e9, -2.5e-7, 0.3), false, 0.65, 0.196,
                RosMap.Mode.TRINARY);
        java.io.StringWriter text = new java.io.StringWriter();
        RosMap.writeMetadata(m, text);
        assertTrue(text.toString().contains("origin: [1.0e+9, -2.5e-7, 0.3]"), text.toString());
        java.util.Map<String, Object> parsed = new org.yaml.snakeyaml.Yaml().load(text.toString());
        for (Object o : (java.util.List<?>) parsed.get("origin")) {
            assertTrue(o instanceof Double, o + " is a " + o.getClass());
        }
        Files.writeString(dir.resolve("m.yaml"), text.toString());
        writePgm(dir.resolve("m.pgm"), new byte[] {0}, 1, 1);
        assertEquals(m, RosMap.read(dir.resolve("m.yaml")).metadata());
        assertEquals("5.0e+20", RosMap.yamlFloat(5e20));
        assertEquals("1.0e-300", RosMap.yamlFloat(1e-300));
        assertEquals("0.05", RosMap.yamlFloat(0.05));
        assertEquals("-0.0", RosMap.yamlFloat(-0.0));
    }

    /** At exactly p == occupied_thresh nav2 (>=) says occupied and ROS 1 (>) says unknown. */
    @Test
    void read_pixelExactlyOnThreshold_differsBetweenRules() throws IOException {
        writePgm(dir.resolve("t.pgm"), new byte[] {102}, 1, 1); // p = 153 / 255 = 0.6
        Files.writeString(dir.resolve("t.yaml"), "image: t.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                + "occupied_thresh: 0.6\nfree_thresh: 0.1\n");
        assertEquals(100, RosMap.read(dir.resolve("t.yaml")).values().value(0, 0));
        assertEquals(-1, RosMap.read(dir.resolve("t.yaml"), new RosMap.ReadOptions(RosMap.ThresholdRule.ROS1,
                ReadLimits.defaults())).values().value(0, 0));
    }

    @Test
    void read_pngWithAlpha_isUnknownWhereNotOpaque_andNegateInverts() throws IOException {
        BufferedImage img = new BufferedImage(3, 1, BufferedImage.TYPE_INT_ARGB);
        img.setRGB(0, 0, 0xFF000000); // opaque black
        img.setRGB(1, 0, 0x80000000); // half transparent black
        img.setRGB(2, 0, 0xFFFFFFFF); // opaque white
        ImageIO.write(img, "png", dir.resolve("a.png").toFile());
        Files.writeString(dir.resolve("a.yaml"), "image: a.png\nresolution: 1\norigin: [0, 0, 0]\nnegate: false\n"
                + "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
        OccupancyValues v = RosMap.read(dir.resolve("a.yaml")).values();
        assertEquals(100, v.value(0, 0));
        assertEquals(-1, v.value(0, 1));
        assertEquals(0, v.value(0, 2));
        Files.writeString(dir.resolve("a.yaml"), "image: a.png\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1\n"
                + "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
        assertEquals(0, RosMap.read(dir.resolve("a.yaml")).values().value(0, 0));
    }

    @Test
    void read_plainAnd16BitPgm_decode() throws IOException {
        Files.writeString(dir.resolve("p2.pgm"), "P2\n# plain\n2 1\n65535\n0 65535\n");
        Files.writeString(dir.resolve("p2.yaml"), "image: p2.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                + "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
        OccupancyValues v = RosMap.read(dir.resolve("p2.yaml")).values();
        assertEquals(100, v.value(0, 0));
        assertEquals(0, v.value(0, 1));
        byte[] p5 = concat("P5 2 1 65535\n".getBytes(StandardCharsets.US_ASCII), new byte[] {(byte) 0xFF,
            (byte) 0xFF, 0, 0});
        Files.write(dir.resolve("p2.pgm"), p5);
        v = RosMap.read(dir.resolve("p2.yaml")).values();
        assertEquals(0, v.value(0, 0));
        assertEquals(100, v.value(0, 1));
    }

    static Stream<Arguments> badPgms() {
        return Stream.of(
            Arguments.of("P5 4 4 255\n", "truncated raster: 4 x 4 at 1 byte(s) per sample needs 16 bytes after the header (byte 11), got 0"),
            Arguments.of("P5 4 4 0\nxxxxxxxxxxxxxxxx", "byte 7: maxval 0 out of range; expected 1..65535"),
            Arguments.of("P5 4 4 70000\nxxxxxxxxxxxxxxxx", "byte 7: maxval 70000 out of range; expected 1..65535"),
            Arguments.of("P5 -4 4 255\n", "byte 3: expected width as a non-negative decimal number, got a negative number"),
            Arguments.of("P5 0 4 255\n", "byte 3: header: size 0 x 4 is not positive"),
            Arguments.of("P5 99999 99999 255\n", "byte 3: header: size 99999 x 99999 = 9999800001 cells exceeds the limit of 1000000 cells"),
            // a product beyond a long is written exactly, not wrapped round
            Arguments.of("P5 4000000000 4000000000 255\n", "size 4000000000 x 4000000000 = 16000000000000000000 cells"),
            Arguments.of("P5 4", "truncated header; expected height"),
            Arguments.of("P7 4 4 255\n", "byte 0: not a PGM file; expected the magic number P5 or P2"),
            Arguments.of("P2 2 1 10\n3 11\n", "byte 12: sample 11 exceeds maxval 10"),
            Arguments.of("P2 2 1 10\n3 \n", "byte 13: truncated raster: got 1 of 2 samples"),
            Arguments.of("P2 2 1 10\n3\n", "truncated raster: 2 x 1 plain samples need at least 4 bytes after maxval (byte 9), got 3"),
            // a plain header claiming a million samples over a few bytes is refused before the samples are allocated
            Arguments.of("P2 1000 1000 255\n1 2 3\n", "truncated raster: 1000 x 1000 plain samples need at least 2000000 bytes"));
    }

    @ParameterizedTest
    @MethodSource("badPgms")
    void read_badPgm_isRefusedWithFileAndOffset(String pgm, String message) throws IOException {
        Files.writeString(dir.resolve("bad.pgm"), pgm, StandardCharsets.ISO_8859_1);
        Files.writeString(dir.resolve("bad.yaml"), "image: bad.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                + "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
        MapFormatException e = assertThrows(MapFormatException.class, () -> RosMap.read(dir.resolve("bad.yaml"),
                new RosMap.ReadOptions(RosMap.ThresholdRule.NAV2, new ReadLimits(1_000_000))));
        assertTrue(e.getMessage().startsWith(dir.resolve("bad.pgm").toString()), e.getMessage());
        assertTrue(e.getMessage().contains(message), e.getMessage());
    }

    static Stream<Arguments> badYamls() {
        return Stream.of(
            Arguments.of("resolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196", "missing key 'image'"),
            Arguments.of("image: m.pgm\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196", "missing key 'resolution'"),
            Arguments.of("image: m.pgm\nresolution: fine\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196", "key 'resolution': expected a number, got 'fine'"),
            Arguments.of("image: m.pgm\nresolution: .nan\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196", "key 'resolution': expected a finite number, got NaN"),
            Arguments.of("image: m.pgm\nresolution: -0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196", "resolution must be finite and > 0, got -0.05"),
            Arguments.of("image: m.pgm\nresolution: 1\norigin: [0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196", "key 'origin': expected a list of 3 numbers"),
            Arguments.of("image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 2\noccupied_thresh: 0.65\nfree_thresh: 0.196", "key 'negate': expected 0, 1, true or false, got 2"),
            Arguments.of("image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 1.5\nfree_thresh: 0.196", "occupied_thresh must be in [0, 1], got 1.5"),
            Arguments.of("image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.5\nfree_thresh: 0.5", "free_thresh must be below occupied_thresh"),
            Arguments.of("image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: fuzzy", "key 'mode': expected trinary, scale or raw, got fuzzy"),
            Arguments.of("image: [m.pgm", "not valid YAML"),
            Arguments.of("image: m.pgm\nresolution: 1\nresolution: 2\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196", "found duplicate key resolution"),
            Arguments.of("image: gone.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196", "image 'gone.pgm' not found"));
    }

    @ParameterizedTest
    @MethodSource("badYamls")
    void read_badYaml_isRefusedNamingTheKey(String yaml, String message) throws IOException {
        writePgm(dir.resolve("m.pgm"), new byte[] {0}, 1, 1);
        Files.writeString(dir.resolve("m.yaml"), yaml);
        MapFormatException e = assertThrows(MapFormatException.class, () -> RosMap.read(dir.resolve("m.yaml")));
        assertTrue(e.getMessage().startsWith(dir.resolve("m.yaml").toString() + ": "), e.getMessage());
        assertTrue(e.getMessage().contains(message), e.getMessage());
    }

    /** A 1 x 1 image of a type, encoded by ImageIO. */
    private static byte[] onePixel(int imageType, String format) throws IOException {
        java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream();
        ImageIO.write(new BufferedImage(1, 1, imageType), format, bytes);
        return bytes.toByteArray();
    }

    /**
     * A PNG whose header claims 28000 x 28000 pixels over a few bytes of data is refused before the decoder
     * allocates 784 MB; the same header over data that could hold it would pass this check.
     */
    @Test
    void read_pngClaimingMorePixelsThanItsDataHold_isRefusedBeforeDecoding() throws IOException {
        byte[] png = onePixel(BufferedImage.TYPE_BYTE_GRAY, "png");
        // IHDR: length at 8, type at 12, width and height at 16 and 20, CRC of type and data at 29
        java.nio.ByteBuffer b = java.nio.ByteBuffer.wrap(png);
        b.putInt(16, 28000);
        b.putInt(20, 28000);
        java.util.zip.CRC32 crc = new java.util.zip.CRC32();
        crc.update(png, 12, 17);
        b.putInt(29, (int) crc.getValue());
        Files.write(dir.resolve("claim.png"), png);
        Files.writeString(dir.resolve("claim.yaml"), "image: claim.png\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                + "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
        MapFormatException e = assertThrows(MapFormatException.class, () -> RosMap.read(dir.resolve("claim.yaml"),
                new RosMap.ReadOptions(RosMap.ThresholdRule.NAV2, new ReadLimits(1_000_000_000))));
        assertEquals(dir.resolve("claim.png") + ": header: 28000 x 28000 pixels need 784028000 bytes of image data, "
                + "more than the " + png.length + " bytes of the file can hold compressed", e.getMessage());
    }

    /**
     * Malformed images on which the JDK's decoders throw index, negative-size, null-pointer or end-of-file
     * exceptions are refused as one MapFormatException naming the file; a tiny GIF claiming 20000 x 20000 pixels
     * is refused before decoding.
     */
    @ParameterizedTest
    @CsvSource({"crash-1.png", "crash-2.bmp", "crash-3.bmp", "crash-4.bmp", "crash-5.bmp", "crash-6.tiff",
        "crash-7.tiff", "crash-8.tiff", "crash-9.tiff", "crash-10.tiff"})
    void read_malformedImage_isOneMapFormatException(String name) throws IOException {
        Path image = dir.resolve(name);
        Files.copy(Path.of("src/test/resources/malformed-images").resolve(name), image);
        Files.writeString(dir.resolve("m.yaml"), "image: " + name + "\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                + "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
        MapFormatException e = assertThrows(MapFormatException.class, () -> RosMap.read(dir.resolve("m.yaml")));
        assertTrue(e.getMessage().startsWith(image + ": "), e.getMessage());
    }

    @Test
    void read_gifClaimingMorePixelsThanItsData_isRefusedBeforeDecoding() throws IOException {
        byte[] gif = onePixel(BufferedImage.TYPE_BYTE_INDEXED, "gif");
        // the logical screen (bytes 6-9) and the image descriptor's size (after the 0x2C separator), little-endian
        java.nio.ByteBuffer b = java.nio.ByteBuffer.wrap(gif).order(java.nio.ByteOrder.LITTLE_ENDIAN);
        b.putShort(6, (short) 20000);
        b.putShort(8, (short) 20000);
        for (int i = 13; i < gif.length - 9; i++) {
            if (gif[i] == 0x2C) {
                b.putShort(i + 5, (short) 20000);
                b.putShort(i + 7, (short) 20000);
                break;
            }
        }
        Files.write(dir.resolve("claim.gif"), gif);
        Files.writeString(dir.resolve("g.yaml"), "image: claim.gif\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                + "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
        MapFormatException e = assertThrows(MapFormatException.class, () -> RosMap.read(dir.resolve("g.yaml"),
                new RosMap.ReadOptions(RosMap.ThresholdRule.NAV2, new ReadLimits(1_000_000_000))));
        assertTrue(e.getMessage().startsWith(dir.resolve("claim.gif") + ": header: 20000 x 20000 pixels are more than "
                + "the "), e.getMessage());
    }

    @Test
    void read_yamlNotUtf8_isRefusedInOneLine() throws IOException {
        writePgm(dir.resolve("m.pgm"), new byte[] {0}, 1, 1);
        Files.write(dir.resolve("m.yaml"), "image: m\u00e9.pgm\n".getBytes(StandardCharsets.ISO_8859_1));
        MapFormatException e = assertThrows(MapFormatException.class, () -> RosMap.read(dir.resolve("m.yaml")));
        assertEquals(dir.resolve("m.yaml") + ": not UTF-8 text; expected a map_server YAML file", e.getMessage());
    }

    @Test
    void writeImage_scaleAndRaw_followMapSaver() throws IOException {
        OccupancyValues v = OccupancyValues.of(GridGeometry.of(1, 3, 1.0), new byte[] {0, 50, -1});
        Path raw = dir.resolve("r.pgm");
        try (OutputStream o = Files.newOutputStream(raw)) {
            RosMap.writeImage(v, RosMap.Mode.RAW, RosMap.ImageFormat.PGM, o);
        }
        byte[] b = Files.readAllBytes(raw);
        assertEquals(0, b[b.length - 3]);
        assertEquals(50, b[b.length - 2]);
        assertEquals(-1, b[b.length - 1]); // 255
        Path scale = dir.resolve("s.png");
        try (OutputStream o = Files.newOutputStream(scale)) {
            RosMap.writeImage(v, RosMap.Mode.SCALE, RosMap.ImageFormat.PNG, o);
        }
        BufferedImage img = ImageIO.read(scale.toFile());
        assertEquals(0xFFFFFFFF, img.getRGB(0, 0));
        assertEquals(0xFF808080, img.getRGB(1, 0)); // round(255 * 0.5) = 128
        assertEquals(0, img.getRGB(2, 0) >>> 24); // transparent
    }

    /**
     * The loader (whose 8-bit trinary path maps eight pixels at a time) against the rules of the class comment
     * evaluated pixel by pixel, on seeded random 8-bit PGMs with random thresholds, maxvals, negate, modes and both
     * rules; widths that are not multiples of 8 exercise the row tails and the row flip.
     */
    @Test
    void read_seededRandom8BitMaps_followThePerPixelRules() throws IOException {
        java.util.Random random = new java.util.Random(2026L);
        for (int k = 0; k < 120; k++) {
            int w = 1 + random.nextInt(40);
            int h = 1 + random.nextInt(12);
            int maxval = k % 4 == 0 ? 1 + random.nextInt(254) : 255;
            byte[] pixels = new byte[w * h];
            for (int i = 0; i < pixels.length; i++) {
                pixels[i] = (byte) random.nextInt(maxval + 1);
            }
            Files.write(dir.resolve("r.pgm"), concat(("P5\n" + w + " " + h + "\n" + maxval + "\n")
                    .getBytes(StandardCharsets.US_ASCII), pixels));
            double free = Math.round(random.nextDouble() * 60) / 100.0;
            double occ = Math.min(1, free + 0.01 + Math.round(random.nextDouble() * 60) / 100.0);
            boolean negate = random.nextBoolean();
            RosMap.Mode mode = k % 3 == 0 ? RosMap.Mode.SCALE : RosMap.Mode.TRINARY;
            Files.writeString(dir.resolve("r.yaml"), "image: r.pgm\nmode: " + mode.name().toLowerCase()
                    + "\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: " + (negate ? 1 : 0) + "\noccupied_thresh: "
                    + occ + "\nfree_thresh: " + free + "\n");
            for (RosMap.ThresholdRule rule : RosMap.ThresholdRule.values()) {
                OccupancyValues v = RosMap.read(dir.resolve("r.yaml"), new RosMap.ReadOptions(rule,
                        ReadLimits.defaults())).values();
                for (int y = 0; y < h; y++) {
                    for (int x = 0; x < w; x++) {
                        int grey = pixels[y * w + x] & 0xFF;
                        double p = negate ? grey / (double) maxval : (maxval - grey) / (double) maxval;
                        boolean nav2 = rule == RosMap.ThresholdRule.NAV2;
                        int expected = (nav2 ? p >= occ : p > occ) ? 100 : (nav2 ? p <= free : p < free) ? 0
                                : mode == RosMap.Mode.TRINARY ? -1 : nav2 ? (int) Math.round((p - free) / (occ - free)
                                * 100.0) : (int) (1 + 98 * (p - free) / (occ - free));
                        assertEquals(expected, v.value(h - 1 - y, x), "map " + k + " " + rule + " pixel (" + x + ", "
                                + y + ") grey " + grey);
                    }
                }
            }
        }
    }

    static void writePgm(Path path, byte[] pixels, int w, int h) throws IOException {
        Files.write(path, concat(("P5\n" + w + " " + h + "\n255\n").getBytes(StandardCharsets.US_ASCII), pixels));
    }

    private static byte[] concat(byte[] a, byte[] b) {
        byte[] c = new byte[a.length + b.length];
        System.arraycopy(a, 0, c, 0, a.length);
        System.arraycopy(b, 0, c, a.length, b.length);
        return c;
    }
}
