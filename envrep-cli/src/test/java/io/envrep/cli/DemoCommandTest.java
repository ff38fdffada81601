package io.envrep.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.zip.GZIPInputStream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * {@code envrep demo} against the seed lab's own output. Golden files: src/test/resources/golden/demo, made by
 * generate.py there from the seed's Chapter1_Lesson3.py (numpy 2.4.6, scipy 1.17.1:
 * {@code scipy.ndimage.distance_transform_edt}) and checked against the seed's Chapter1_Lesson3.java output.
 */
class DemoCommandTest {

    private static final Path GOLDEN = Path.of("src/test/resources/golden/demo");
    private static final String[] CSVS = {"occupancy_grid.csv", "inflated_occupancy_grid.csv",
        "signed_distance_field.csv"};

    @TempDir
    Path dir;

    record Result(int code, String out, String err) {
    }

    static Result run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.run(args, new PrintWriter(out), new PrintWriter(err));
        return new Result(code, out.toString(), err.toString());
    }

    @ParameterizedTest
    @CsvSource({
        "polygons, euclidean, 0.8964, 0.83085",
        "polygons, manhattan, 0.8964, 0.84165",
        "rectangles, manhattan, 0.84709375, 0.76646875",
        "rectangles, euclidean, 0.84709375, 0.76196875"})
    void demo_writesSeedFilesByteForByte(String scenario, String metric, String freeOriginal, String freeInflated)
            throws IOException {
        Path out = dir.resolve("out");
        Result r = run("demo", "--scenario", scenario, "--metric", metric, "--out", out.toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("Free ratio (original): " + freeOriginal + "\n"), r.out());
        assertTrue(r.out().contains("Free ratio (inflated): " + freeInflated + "\n"), r.out());
        for (String csv : CSVS) {
            assertArrayEquals(gunzip(GOLDEN.resolve(scenario + "-" + metric).resolve(csv + ".gz")),
                    Files.readAllBytes(out.resolve(csv)), scenario + "-" + metric + " " + csv);
        }
        for (String png : new String[] {"occupancy.png", "signed_distance.png", "inflated.png"}) {
            BufferedImage img = ImageIO.read(out.resolve(png).toFile());
            assertTrue(img.getWidth() >= 600 && img.getHeight() >= 480, png);
        }
    }

    @Test
    void demo_twiceIntoOneFolder_replacesTheFilesAndLeavesNoTemporaries() throws IOException {
        Path out = dir.resolve("again");
        assertEquals(0, run("demo", "--out", out.toString()).code());
        assertEquals(0, run("demo", "--metric", "manhattan", "--out", out.toString()).code());
        assertArrayEquals(gunzip(GOLDEN.resolve("polygons-manhattan").resolve("inflated_occupancy_grid.csv.gz")),
                Files.readAllBytes(out.resolve("inflated_occupancy_grid.csv")));
        try (java.util.stream.Stream<Path> files = Files.list(out)) {
            assertEquals(6, files.count(), "the six outputs and nothing else");
        }
    }

    @Test
    void demo_default_printsTheSeedSummary() {
        Result r = run("demo", "--out", dir.resolve("d").toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("Grid size (H,W): (200, 200)\n"), r.out());
        assertTrue(r.out().contains("Free ratio (original): 0.8964\nFree ratio (inflated): 0.83085\n"), r.out());
        assertFalse(r.out().contains("Note:"));
        assertEquals("", r.err());
    }

    @Test
    void demo_manhattan_notesThatItIsNotConservative() {
        Result r = run("demo", "--metric", "manhattan", "--out", dir.resolve("d").toString());
        assertTrue(r.out().contains("Note: Manhattan distance over-estimates clearance, so this inflation is not "
                + "conservative (free ratio 0.84165 against 0.83085 with the exact Euclidean metric).\n"), r.out());
    }

    @Test
    void demo_chessboard_isConservative() throws IOException {
        Result r = run("demo", "--metric", "chessboard", "--json", "--out", dir.resolve("d").toString());
        assertEquals(0, r.code(), r.err());
        JsonNode j = new ObjectMapper().readTree(r.out());
        assertEquals("chessboard", j.get("metric").asText());
        // L-infinity under-estimates distance, so it blocks at least what the exact metric blocks.
        assertTrue(j.get("free_ratio_inflated").asDouble() <= 0.83085);
        assertEquals(6, j.get("files").size());
    }

    @Test
    void demo_json_isOneObject() throws IOException {
        Result r = run("demo", "--json", "--out", dir.resolve("d").toString());
        JsonNode j = new ObjectMapper().readTree(r.out());
        assertEquals(200, j.get("rows").asInt());
        assertEquals(0.83085, j.get("free_ratio_inflated").asDouble());
        assertEquals(1, r.out().strip().lines().count());
    }

    @ParameterizedTest
    @CsvSource(delimiter = ';', value = {
        "--scenario;mars;2;Invalid value for option '--scenario'",
        "--metric;warp;2;Invalid value for option '--metric'",
        "--radius;-0.1;2;--radius: must be a finite number of metres >= 0, got -0.1",
        "--radius;NaN;2;--radius: must be a finite number of metres >= 0, got NaN",
        "--radius;Infinity;2;--radius: must be a finite number of metres >= 0, got Infinity",
        "--radius;abc;2;Invalid value for option '--radius'"})
    void demo_badOption_exitsWithOneLineAndWritesNothing(String option, String value, int code, String message)
            throws IOException {
        Path out = dir.resolve("never");
        Result r = run("demo", option, value, "--out", out.toString());
        assertEquals(code, r.code());
        assertEquals(1, r.err().lines().count(), r.err());
        assertTrue(r.err().startsWith("envrep: " + message), r.err());
        assertFalse(Files.exists(out));
        assertEquals("", r.out());
    }

    @Test
    void demo_outIsAFile_exitsUsageAndLeavesItAlone() throws IOException {
        Path file = dir.resolve("taken");
        Files.writeString(file, "keep me");
        Result r = run("demo", "--out", file.toString());
        assertEquals(2, r.code());
        assertEquals("envrep: --out: " + file + " exists and is not a folder\n", r.err());
        assertEquals("keep me", Files.readString(file));
        Result below = run("demo", "--out", file.resolve("sub").toString());
        assertEquals(2, below.code());
        assertEquals(1, below.err().lines().count(), below.err());
    }

    @Test
    void unknownCommand_isUsageError() {
        Result r = run("teleport");
        assertEquals(2, r.code());
        assertEquals(1, r.err().lines().count(), r.err());
    }

    @ParameterizedTest
    @org.junit.jupiter.params.provider.ValueSource(strings = {"demo", "info", "convert", "sdf", "inflate", "costmap",
        "scans", "rasterize", "vectorize", "route"})
    void help_ofEveryCommand_rendersWithoutWarnings(String command) {
        Result r = run(command, "--help");
        assertEquals(0, r.code());
        assertTrue(r.out().startsWith("Usage: envrep " + command), r.out());
        assertEquals("", r.err());
        // picocli formats descriptions with String.format: a literal % must come out as written (sdf's "%.6f")
        assertTrue(!command.equals("sdf") || r.out().replaceAll("\\s+", " ").contains(".csv (%.6f"), r.out());
    }

    @Test
    void version_printsVersion_forTheToolAndEveryCommand() {
        Result r = run("--version");
        assertEquals(0, r.code());
        assertTrue(r.out().startsWith("envrep "), r.out());
        for (String command : List.of("demo", "info", "convert", "sdf", "inflate", "costmap", "scans", "rasterize",
                "vectorize", "roadmap", "route", "navgrid")) {
            Result c = run(command, "--version");
            assertEquals(0, c.code(), command);
            assertEquals(r.out(), c.out(), command);
        }
    }

    private static byte[] gunzip(Path gz) throws IOException {
        try (InputStream in = new GZIPInputStream(Files.newInputStream(gz))) {
            return in.readAllBytes();
        }
    }
}
