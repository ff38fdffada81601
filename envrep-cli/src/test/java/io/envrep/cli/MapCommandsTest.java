package io.envrep.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.envrep.core.costmap.CostGrid;
import io.envrep.core.costmap.InflationLayer;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.inflation.DiscInflation;
import io.envrep.core.io.Npy;
import io.envrep.core.io.ReadLimits;
import io.envrep.core.io.RosMap;
import io.envrep.core.sdf.SignedDistanceField;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class MapCommandsTest {

    private static final Path MAPS = Path.of("../testdata/maps");
    private static final Path TEN = MAPS.resolve("ten_by_ten/TenByTen.yaml");

    @TempDir
    Path dir;

    private static DemoCommandTest.Result run(String... args) {
        return DemoCommandTest.run(args);
    }

    /** SOURCES.md counts, through the command line. */
    @ParameterizedTest
    @CsvSource({
        "warehouse/warehouse.yaml, 1674, 1006, 0.03, -15.1, -25.0, 1422292, 30951, 230801",
        "depot/depot.yaml, 307, 604, 0.05, 0.0, 0.0, 179481, 5947, 0",
        "tb3_sandbox/tb3_sandbox.yaml, 384, 384, 0.05, -10.0, -10.0, 7903, 870, 138683",
        "willow_full/willow-full-0.05.yaml, 945, 1165, 0.05, 0.0, 0.0, 549308, 13459, 538158",
        "lse_arena/lse_arena.yaml, 60, 80, 0.05, 0.0, 0.0, 4455, 345, 0",
        "ten_by_ten/TenByTen.yaml, 10, 10, 1.0, 0.0, 0.0, 78, 20, 2"})
    void infoJson_realMaps_reportsTheRecordedCounts(String map, int rows, int cols, double res, double x, double y,
            int free, int occupied, int unknown) throws IOException {
        DemoCommandTest.Result r = run("info", MAPS.resolve(map).toString(), "--json");
        assertEquals(0, r.code(), r.err());
        JsonNode j = new ObjectMapper().readTree(r.out());
        assertEquals(rows, j.get("rows").asInt());
        assertEquals(cols, j.get("cols").asInt());
        assertEquals(res, j.get("resolution").asDouble());
        assertEquals(x, j.get("origin").get("x").asDouble());
        assertEquals(y, j.get("origin").get("y").asDouble());
        assertEquals(0.0, j.get("origin").get("yaw").asDouble());
        assertEquals(free, j.get("free").asInt());
        assertEquals(occupied, j.get("occupied").asInt());
        assertEquals(unknown, j.get("unknown").asInt());
    }

    @Test
    void convert_throughEveryFormat_keepsTheCells() throws IOException {
        Path src = MAPS.resolve("tb3_sandbox/tb3_sandbox.yaml");
        OccupancyGrid original = RosMap.read(src).grid();
        String[] chain = {"a.npy", "b.json", "c.yaml", "d.csv", "e.yaml"};
        Path previous = src;
        for (String name : chain) {
            Path next = dir.resolve(name);
            DemoCommandTest.Result r = run("convert", previous.toString(), next.toString(), "--resolution", "0.05",
                    "--origin", "-10,-10,0");
            assertEquals(0, r.code(), previous + " -> " + next + ": " + r.err());
            previous = next;
        }
        OccupancyGrid back = RosMap.read(dir.resolve("e.yaml")).grid();
        assertEquals(original, back);
        assertTrue(Files.exists(dir.resolve("c.pgm")));
    }

    @Test
    void convert_jsonKeepsTheYaw() throws IOException {
        Path csv = dir.resolve("m.csv");
        Files.writeString(csv, "0,1\n0,0\n");
        assertEquals(0, run("convert", csv.toString(), dir.resolve("m.json").toString(), "--resolution", "0.1",
                "--origin", "2,3,1.0").code());
        JsonNode j = new ObjectMapper().readTree(dir.resolve("m.json").toFile());
        assertEquals(Math.sin(0.5), j.get("info").get("origin").get("orientation").get("z").asDouble(), 1e-15);
        DemoCommandTest.Result info = run("info", dir.resolve("m.json").toString(), "--json");
        assertEquals(1.0, new ObjectMapper().readTree(info.out()).get("origin").get("yaw").asDouble(), 1e-12);
    }

    @Test
    void sdf_npy_isTheLibrarysFieldInMetres() throws IOException {
        Path out = dir.resolve("sdf.npy");
        DemoCommandTest.Result r = run("sdf", TEN.toString(), "--out", out.toString(), "--threads", "2");
        assertEquals(0, r.code(), r.err());
        Npy.Array a = Npy.read(Files.readAllBytes(out), "sdf.npy", ReadLimits.defaults());
        assertArrayEquals(SignedDistanceField.compute(RosMap.read(TEN).grid()).toMetersArray(), a.doubles());
        assertEquals(0, run("sdf", TEN.toString(), "--out", dir.resolve("b.csv").toString(), "--convention",
                "boundary").code());
        assertTrue(Files.readString(dir.resolve("b.csv")).contains("0.500000"));
        assertEquals(0, run("sdf", TEN.toString(), "--out", dir.resolve("s.png").toString()).code());
    }

    @Test
    void inflate_yaml_equalsTheLibrary() throws IOException {
        Path out = dir.resolve("inflated.yaml");
        DemoCommandTest.Result r = run("inflate", MAPS.resolve("depot/depot.yaml").toString(), "--radius", "0.3",
                "--out", out.toString());
        assertEquals(0, r.code(), r.err());
        OccupancyGrid expected = DiscInflation.inflate(RosMap.read(MAPS.resolve("depot/depot.yaml")).grid(), 0.3);
        assertEquals(expected, RosMap.read(out).grid());
    }

    /** nav2's T5 through the command line: TenByTen, inflation 1, inscribed 1. */
    @Test
    void costmap_tenByTen_isNav2sT5() throws IOException {
        Path out = dir.resolve("costs.npy");
        DemoCommandTest.Result r = run("costmap", TEN.toString(), "--inflation-radius", "1", "--cost-scaling", "1",
                "--inscribed-radius", "1", "--out", out.toString(), "--json");
        assertEquals(0, r.code(), r.err());
        JsonNode j = new ObjectMapper().readTree(r.out());
        assertEquals(20, j.get("lethal").asInt());
        assertEquals(28, j.get("inscribed").asInt());
        Npy.Array a = Npy.read(Files.readAllBytes(out), "costs.npy", ReadLimits.defaults());
        CostGrid expected = InflationLayer.inflate(CostGrid.fromOccupancy(RosMap.read(TEN).grid(), false),
                new InflationLayer.Options(1, 1, 1, false, false));
        assertArrayEquals(expected.costsView(), a.bytes());
        assertEquals(0, run("costmap", TEN.toString(), "--inflation-radius", "0.55", "--cost-scaling", "10",
                "--robot-radius", "0.22", "--out", dir.resolve("c.png").toString()).code());
        assertEquals(0, run("costmap", TEN.toString(), "--inflation-radius", "3", "--cost-scaling", "1",
                "--footprint", "1,1;-1,1;-1,-1;1,-1", "--out", dir.resolve("c.yaml").toString()).code());
        // .yaml holds nav2's published OccupancyGrid values of the costs (raw mode)
        double inscribed = new io.envrep.core.costmap.Footprint(List.of(new io.envrep.core.grid.WorldPoint(1, 1),
            new io.envrep.core.grid.WorldPoint(-1, 1), new io.envrep.core.grid.WorldPoint(-1, -1),
            new io.envrep.core.grid.WorldPoint(1, -1))).padded(0.01).inscribedRadius();
        CostGrid square = InflationLayer.inflate(CostGrid.fromOccupancy(RosMap.read(TEN).grid(), false),
                new InflationLayer.Options(3, 1, inscribed, false, false));
        assertEquals(square.toOccupancyValues(), RosMap.read(dir.resolve("c.yaml")).values());
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "info|missing.yaml|1|missing.yaml: no such file",
        "info|BAD_PGM|3|bad.pgm: truncated raster",
        "info|BAD_YAML|3|missing key 'resolution'",
        "info|NPY|2|--resolution is required to read .npy maps",
        "info|BAD_JSON|3|malformed JSON",
        "sdf|TEN|2|a signed distance field is written as .npy, .csv or .png, not .yaml",
        "inflate|TEN|2|--radius: must be a finite number of metres >= 0, got -1.0",
        "costmap|TEN|2|envrep: --inflation-radius: inflation radius must be >= the inscribed radius 2.0 m, got 1.0 m",
        "convert|TEN|2|refusing to write over an input file",
        "convert-to|BAD_PGM|3|bad.pgm: truncated raster",
        "convert-to|NPY|3|m.npy: byte 0: not a .npy file",
        "convert-to|BAD_JSON|3|malformed JSON",
        "convert-scale-pgm|TEN|3|keeps its 2 unknown cells as transparent pixels, which a PGM image cannot hold"})
    void badInput_exitsWithOneLine_andWritesNothing(String command, String input, int code, String message)
            throws IOException {
        Files.writeString(dir.resolve("bad.pgm"), "P5 4 4 255\n");
        Files.writeString(dir.resolve("bad.yaml"), "image: bad.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                + "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
        Files.writeString(dir.resolve("noresolution.yaml"), "image: bad.pgm\norigin: [0, 0, 0]\nnegate: 0\n"
                + "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
        Files.write(dir.resolve("m.npy"), new byte[] {1});
        Files.writeString(dir.resolve("bad.json"), "{\"info\": {\"width\": 2,, }");
        Files.copy(MAPS.resolve("ten_by_ten/TenByTen.pgm"), dir.resolve("TenByTen.pgm"));
        Files.copy(TEN, dir.resolve("TenByTen.yaml"));
        String in = switch (input) {
            case "BAD_PGM" -> dir.resolve("bad.yaml").toString();
            case "BAD_YAML" -> dir.resolve("noresolution.yaml").toString();
            case "NPY" -> dir.resolve("m.npy").toString();
            case "BAD_JSON" -> dir.resolve("bad.json").toString();
            case "TEN" -> dir.resolve("TenByTen.yaml").toString();
            default -> dir.resolve(input).toString();
        };
        Path out = dir.resolve("out");
        List<String> args = switch (command) {
            case "sdf" -> List.of("sdf", in, "--out", out + ".yaml");
            case "inflate" -> List.of("inflate", in, "--radius", "-1", "--out", out + ".npy");
            case "costmap" -> List.of("costmap", in, "--inflation-radius", "1", "--cost-scaling", "1",
                    "--inscribed-radius", "2", "--out", out + ".npy");
            case "convert" -> List.of("convert", in, dir.resolve("TenByTen.pgm").toString().replace(".pgm", ".yaml"));
            case "convert-to" -> List.of("convert", in, out + ".yaml", "--resolution", "1");
            case "convert-scale-pgm" -> List.of("convert", in, out + ".yaml", "--mode", "scale", "--image-format",
                    "pgm");
            default -> List.of(command, in);
        };
        long before;
        try (Stream<Path> files = Files.list(dir)) {
            before = files.count();
        }
        DemoCommandTest.Result r = run(args.toArray(new String[0]));
        assertEquals(code, r.code(), r.err());
        assertEquals(1, r.err().lines().count(), r.err());
        assertTrue(r.err().startsWith("envrep: ") && r.err().contains(message), r.err());
        try (Stream<Path> files = Files.list(dir)) {
            assertEquals(before, files.count(), "nothing written");
        }
        assertFalse(Files.exists(Path.of(out + ".npy")));
        assertFalse(Files.exists(Path.of(out + ".yaml")));
    }

    /**
     * Scale mode writes a PNG by default (nav2's default), whose transparent pixels keep the unknown cells: the
     * map comes back cell for cell; a PGM could not hold them (refused, see badInput).
     */
    @Test
    void convert_scaleMode_keepsUnknownCells() throws IOException {
        Path src = MAPS.resolve("tb3_sandbox/tb3_sandbox.yaml");
        DemoCommandTest.Result r = run("convert", src.toString(), dir.resolve("s.yaml").toString(), "--mode", "scale");
        assertEquals(0, r.code(), r.err());
        assertTrue(Files.exists(dir.resolve("s.png")));
        assertFalse(Files.exists(dir.resolve("s.pgm")));
        RosMap.Loaded back = RosMap.read(dir.resolve("s.yaml"));
        assertEquals(RosMap.Mode.SCALE, back.metadata().mode());
        assertEquals(RosMap.read(src).values(), back.values());
    }

    /** JSON objects are unordered: 'data' before 'info' (as sorted keys put it) reads the same grid. */
    @Test
    void convert_jsonWithDataBeforeInfo_readsTheSameGrid() throws IOException, InterruptedException {
        Path json = dir.resolve("t.json");
        assertEquals(0, run("convert", TEN.toString(), json.toString()).code());
        JsonNode tree = new ObjectMapper().readTree(json.toFile());
        Path sorted = dir.resolve("sorted.json");
        Files.writeString(sorted, "{\"data\": " + tree.get("data") + ", \"info\": " + tree.get("info") + "}");
        assertTrue(Files.readString(sorted).indexOf("\"data\"") < Files.readString(sorted).indexOf("\"info\""));
        DemoCommandTest.Result r = run("convert", sorted.toString(), dir.resolve("back.yaml").toString());
        assertEquals(0, r.code(), r.err());
        assertEquals(RosMap.read(TEN).grid(), RosMap.read(dir.resolve("back.yaml")).grid());
        Files.writeString(sorted, "{\"data\": [0, 0, 0], \"info\": {\"resolution\": 1, \"width\": 2, "
                + "\"height\": 2}}");
        DemoCommandTest.Result bad = run("info", sorted.toString());
        assertEquals(3, bad.code());
        assertTrue(bad.err().contains("'data' has 3 values; expected width x height = 4"), bad.err());
        Files.writeString(sorted, "{\"data\": [0, 0, 0]}");
        DemoCommandTest.Result none = run("info", sorted.toString());
        assertEquals(3, none.code());
        assertTrue(none.err().contains("missing info.width or info.height"), none.err());
        Files.writeString(sorted, "{\"data\": [0, 0, 0, 0, 0], \"info\": {\"resolution\": 1, \"width\": 5, "
                + "\"height\": 1}}");
        DemoCommandTest.Result over = run("info", sorted.toString(), "--max-cells", "4");
        assertEquals(3, over.code());
        assertTrue(over.err().contains("'data' has more than the limit of 4 cells"), over.err());
        // a header claiming 28000 x 28000 over three values is refused without allocating the 784 MB it claims
        Files.writeString(sorted, "{\"info\": {\"resolution\": 1, \"width\": 28000, \"height\": 28000}, "
                + "\"data\": [0, 0, 0]}");
        DemoCommandTest.Result claim = run("info", sorted.toString());
        assertEquals(3, claim.code());
        assertTrue(claim.err().contains("'data' has 3 values; expected width x height = 784000000"), claim.err());
        // and in a JVM of 128 MB with the cell limit raised above the claim, where allocating the claim would run out
        // of memory (exit 1)
        String modules = System.getProperty("jdk.module.path");
        if (modules != null) {
            Process small = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                    "-Xmx128m", "-p", modules, "-m", "io.envrep.cli/io.envrep.cli.Main", "info", sorted.toString(),
                    "--max-cells", "800000000")
                    .redirectErrorStream(true).start();
            String output = new String(small.getInputStream().readAllBytes(), java.nio.charset.StandardCharsets.UTF_8);
            assertEquals(3, small.waitFor(), output);
            assertTrue(output.contains("expected width x height = 784000000"), output);
        }
        // text after the message, and a negative width, are refused as such
        Files.writeString(sorted, "{\"info\": {\"resolution\": 1, \"width\": 1, \"height\": 1}, \"data\": [0]} {}");
        DemoCommandTest.Result after = run("info", sorted.toString());
        assertEquals(3, after.code());
        assertTrue(after.err().contains("text after the message"), after.err());
        // a key twice (a second info after the data would skip its checks; a second data would run on)
        Files.writeString(sorted, "{\"info\": {\"resolution\": 1, \"width\": 1, \"height\": 1}, \"data\": [0], "
                + "\"info\": {\"width\": 4294967297, \"height\": -4294967295}}");
        DemoCommandTest.Result twice = run("info", sorted.toString());
        assertEquals(3, twice.code(), twice.err());
        assertTrue(twice.err().contains("Duplicate field 'info'"), twice.err());
        Files.writeString(sorted, "{\"info\": {\"resolution\": 1, \"width\": -2, \"height\": 1}, \"data\": [0]}");
        DemoCommandTest.Result negative = run("info", sorted.toString());
        assertEquals(3, negative.code());
        assertTrue(negative.err().contains("-2") && !negative.err().contains("missing"), negative.err());
    }

    /** The costmap's option errors name the option; footprints without area or turned inside out are refused. */
    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "--inflation-radius NaN --robot-radius 0.2|--inflation-radius: inflation radius must be finite",
        "--cost-scaling -1 --robot-radius 0.2|--cost-scaling: cost scaling factor must be finite and >= 0",
        "--robot-radius 0.2 --footprint-padding NaN|--footprint-padding: footprint padding must be finite",
        "--robot-radius 0.5 --footprint-padding -1|--footprint-padding: footprint padding -1.0 m would shrink",
        "--footprint 1,1;1,1;1,1|--footprint: footprint has no area",
        "--footprint 1,0;-1,0;0,1;0,-1|--footprint: footprint has no area (its 4 vertices lie on one line, or its edges cross",
        "--footprint 1e308,0;0,1e308;-1e308,-1e308|--footprint: footprint coordinates are too large",
        "--robot-radius -1|--robot-radius: robot radius must be finite and > 0 m"})
    void costmap_badOptions_nameTheOption(String options, String message) {
        List<String> args = new java.util.ArrayList<>(List.of("costmap", TEN.toString(), "--out",
                dir.resolve("c.npy").toString()));
        if (!options.contains("--inflation-radius")) {
            args.addAll(List.of("--inflation-radius", "3"));
        }
        if (!options.contains("--cost-scaling")) {
            args.addAll(List.of("--cost-scaling", "1"));
        }
        args.addAll(List.of(options.split(" ")));
        DemoCommandTest.Result r = run(args.toArray(new String[0]));
        assertEquals(2, r.code(), r.err());
        assertTrue(r.err().startsWith("envrep: " + message), r.err());
        assertEquals(1, r.err().lines().count(), r.err());
        assertFalse(Files.exists(dir.resolve("c.npy")));
    }

    /** A map the distance kernels cannot take is refused naming the map (exit 3), by each command that needs them. */
    @Test
    void kernelLimits_nameTheMap() throws IOException {
        Path wide = dir.resolve("wide.csv");
        Files.writeString(wide, "0,".repeat(49_999) + "1\n");
        for (List<String> args : List.of(List.of("sdf", wide.toString(), "--out", dir.resolve("w.npy").toString()),
                List.of("inflate", wide.toString(), "--radius", "30", "--out", dir.resolve("w.npy").toString()),
                List.of("costmap", wide.toString(), "--inflation-radius", "0.5", "--cost-scaling", "1",
                        "--robot-radius", "0.2", "--out", dir.resolve("w.npy").toString()))) {
            List<String> all = new java.util.ArrayList<>(args);
            all.addAll(List.of("--resolution", "0.05"));
            DemoCommandTest.Result r = run(all.toArray(new String[0]));
            assertEquals(3, r.code(), args.get(0) + ": " + r.err());
            assertTrue(r.err().startsWith("envrep: " + wide + ": grid of 1 x 50000 cells is too large"), r.err());
            assertFalse(Files.exists(dir.resolve("w.npy")));
        }
    }

    /** An output path that is a folder is refused before anything is written (no file is left beside it). */
    @Test
    void outputs_thatAreFolders_areRefused() throws IOException {
        Path folder = Files.createDirectory(dir.resolve("out.npy"));
        long before;
        try (Stream<Path> files = Files.list(dir)) {
            before = files.count();
        }
        DemoCommandTest.Result r = run("convert", TEN.toString(), folder.toString());
        assertEquals(2, r.code(), r.err());
        assertEquals("envrep: " + folder + ": is a folder; expected the path of a file to write\n", r.err());
        try (Stream<Path> files = Files.list(dir)) {
            assertEquals(before, files.count());
        }
        assertTrue(Files.isDirectory(folder));
    }

    /** An output reached through a symbolic link (or a hard link) to an input is still that input: refused. */
    @Test
    void outputs_throughLinksToAnInput_areRefused() throws IOException {
        Path maps = Files.createDirectory(dir.resolve("maps"));
        Files.copy(TEN, maps.resolve("TenByTen.yaml"));
        Files.copy(MAPS.resolve("ten_by_ten/TenByTen.pgm"), maps.resolve("TenByTen.pgm"));
        byte[] yaml = Files.readAllBytes(maps.resolve("TenByTen.yaml"));
        byte[] pgm = Files.readAllBytes(maps.resolve("TenByTen.pgm"));
        Path link;
        try {
            link = Files.createSymbolicLink(dir.resolve("link"), maps);
        } catch (UnsupportedOperationException | IOException e) {
            org.junit.jupiter.api.Assumptions.abort("no symbolic links here: " + e);
            return;
        }
        Path in = maps.resolve("TenByTen.yaml");
        for (Path out : List.of(link.resolve("TenByTen.yaml"), dir.resolve("link/../maps/TenByTen.yaml"))) {
            DemoCommandTest.Result r = run("inflate", in.toString(), "--radius", "1", "--out", out.toString());
            assertEquals(2, r.code(), out + ": " + r.err());
            assertTrue(r.err().contains("refusing to write over an input file"), r.err());
        }
        Files.createLink(dir.resolve("hard.yaml"), maps.resolve("TenByTen.yaml"));
        assertEquals(2, run("convert", in.toString(), dir.resolve("hard.yaml").toString()).code());
        assertArrayEquals(yaml, Files.readAllBytes(maps.resolve("TenByTen.yaml")));
        assertArrayEquals(pgm, Files.readAllBytes(maps.resolve("TenByTen.pgm")));
    }

    /**
     * Outputs get a new file's usual permissions (what the umask leaves, as map_saver's), not the owner-only ones
     * of a temporary file.
     */
    @Test
    void outputs_haveTheDefaultPermissionsOfANewFile() throws IOException {
        org.junit.jupiter.api.Assumptions.assumeTrue(dir.getFileSystem().supportedFileAttributeViews()
                .contains("posix"));
        Path reference = Files.createFile(dir.resolve("reference"));
        assertEquals(0, run("convert", TEN.toString(), dir.resolve("o.yaml").toString()).code());
        for (String name : List.of("o.yaml", "o.pgm")) {
            assertEquals(Files.getPosixFilePermissions(reference), Files.getPosixFilePermissions(dir.resolve(name)),
                    name);
        }
    }

    @Test
    void scaleMode_roundTripsEveryValue() throws IOException {
        byte[] v = new byte[101];
        for (int i = 0; i <= 100; i++) {
            v[i] = (byte) i;
        }
        Path json = dir.resolve("v.json");
        try (java.io.OutputStream o = Files.newOutputStream(json)) {
            OccupancyGridJson.write(io.envrep.core.grid.OccupancyValues.of(io.envrep.core.grid.GridGeometry.of(1, 101,
                    0.05), v), o);
        }
        assertEquals(0, run("convert", json.toString(), dir.resolve("s.yaml").toString(), "--mode", "scale").code());
        assertArrayEquals(v, RosMap.read(dir.resolve("s.yaml")).values().copyValues());
    }

    @Test
    void badOptions_areUsageErrors() throws IOException {
        assertEquals(2, run("info", TEN.toString(), "--max-cells", "0").code());
        assertEquals(2, run("sdf", TEN.toString(), "--out", dir.resolve("x.npy").toString(), "--convention", "boundary",
                "--metric", "manhattan").code());
        assertEquals(3, run("info", TEN.toString(), "--max-cells", "50").code());
        Path csv = dir.resolve("big.csv");
        Files.writeString(csv, "0,0,0\n0,0,0\n");
        assertEquals(3, run("info", csv.toString(), "--resolution", "1", "--max-cells", "4").code());
        assertEquals(0, run("info", csv.toString(), "--resolution", "1", "--max-cells", "6").code());
        Files.writeString(dir.resolve("tilted.json"), "{\"info\": {\"resolution\": 1, \"width\": 1, \"height\": 1, "
                + "\"origin\": {\"orientation\": {\"x\": 0.7, \"y\": 0, \"z\": 0, \"w\": 0.7}}}, \"data\": [0]}");
        DemoCommandTest.Result r = run("info", dir.resolve("tilted.json").toString());
        assertEquals(3, r.code());
        assertTrue(r.err().contains("unit quaternion about z"), r.err());
    }

    @Test
    void csvInput_withoutResolution_isUsageError() throws IOException {
        Path csv = dir.resolve("m.csv");
        Files.writeString(csv, "0,1\n");
        DemoCommandTest.Result r = run("info", csv.toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("--resolution is required"), r.err());
        DemoCommandTest.Result ok = run("info", csv.toString(), "--resolution", "0.05", "--origin", "1,2,0", "--json");
        assertEquals(0, ok.code(), ok.err());
        assertEquals(1.0, new ObjectMapper().readTree(ok.out()).get("origin").get("x").asDouble());
        // a byte order mark is skipped; a byte that is not UTF-8 is bad data on its line (exit 3), not an I/O error
        Files.write(csv, new byte[] {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF, '0', ',', '1', '\n', '1', ',', '0', '\n'});
        DemoCommandTest.Result bom = run("info", csv.toString(), "--resolution", "1", "--json");
        assertEquals(0, bom.code(), bom.err());
        assertEquals(2, new ObjectMapper().readTree(bom.out()).get("occupied").asInt());
        Files.write(csv, new byte[] {'0', ',', '1', '\n', '1', ',', (byte) 0xE9, '\n'});
        DemoCommandTest.Result latin = run("info", csv.toString(), "--resolution", "1");
        assertEquals(3, latin.code(), latin.err());
        assertEquals("envrep: " + csv + ": at or after line 1: not text in the file's encoding (UTF-8 for the command "
                + "line); expected comma-separated cell values 0, 1 or -1\n", latin.err());
    }
}
