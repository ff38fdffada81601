package io.envrep.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.io.RosMap;
import io.envrep.geometry.io.GeometryFiles;
import io.envrep.geometry.raster.PolygonRasterizer;
import io.envrep.geometry.vector.GridVectorizer;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.MultiLineString;
import org.locationtech.jts.io.ParseException;
import org.locationtech.jts.io.WKTReader;

class RasterizeCommandTest {

    private static final String SEED = "MULTIPOLYGON (((2 2, 4.5 2, 4.5 3.5, 2 3.5, 2 2)), "
            + "((6 6, 8.5 6.2, 8.2 8, 6.2 8.3, 6 6)), ((1 7, 2 6, 3 7, 2 8, 1 7)))";

    @TempDir
    Path dir;

    @Test
    void rasterize_seedPolygons_equalsTheLibraryOnTheBoundsGrid() throws IOException, ParseException {
        Path wkt = dir.resolve("seed.wkt");
        Files.writeString(wkt, SEED);
        Path out = dir.resolve("seed.yaml");
        DemoCommandTest.Result r = DemoCommandTest.run("rasterize", wkt.toString(), "--resolution", "0.05", "--bounds",
                "0,0,10,10", "--out", out.toString());
        assertEquals(0, r.code(), r.err());
        assertEquals(PolygonRasterizer.rasterize(new WKTReader().read(SEED), GridGeometry.of(200, 200, 0.05)),
                RosMap.read(out).grid());
    }

    @Test
    void rasterize_withoutBounds_coversTheEnvelope() throws IOException {
        Path wkt = dir.resolve("box.wkt");
        Files.writeString(wkt, "POLYGON ((1 2, 3 2, 3 3, 1 3, 1 2))");
        Path out = dir.resolve("box.yaml");
        assertEquals(0, DemoCommandTest.run("rasterize", wkt.toString(), "--resolution", "0.5", "--out",
                out.toString()).code());
        GridGeometry g = RosMap.read(out).grid().geometry();
        assertEquals(2, g.rows());
        assertEquals(4, g.cols());
        assertEquals(1.0, g.origin().x());
        assertEquals(2.0, g.origin().y());
    }

    /** vectorize then rasterize over the same bounds gives the depot map's occupied cells back. */
    @Test
    void vectorizeThenRasterize_depot_givesTheOccupiedCellsBack() throws IOException {
        Path depot = Path.of("../testdata/maps/depot/depot.yaml");
        Path wkt = dir.resolve("depot.wkt");
        DemoCommandTest.Result v = DemoCommandTest.run("vectorize", depot.toString(), "--out", wkt.toString());
        assertEquals(0, v.code(), v.err());
        Path back = dir.resolve("back.yaml");
        DemoCommandTest.Result r = DemoCommandTest.run("rasterize", wkt.toString(), "--resolution", "0.05", "--bounds",
                "0,0,30.2,15.35", "--out", back.toString());
        assertEquals(0, r.code(), r.err());
        var original = RosMap.read(depot).grid();
        var again = RosMap.read(back).grid();
        assertEquals(original.geometry().rows(), again.geometry().rows());
        assertEquals(original.count(io.envrep.core.grid.CellState.OCCUPIED),
                again.count(io.envrep.core.grid.CellState.OCCUPIED));
        for (int row = 0; row < original.geometry().rows(); row++) {
            for (int col = 0; col < original.geometry().cols(); col++) {
                assertEquals(original.isOccupied(row, col), again.isOccupied(row, col), "(" + row + ", " + col + ")");
            }
        }
        assertEquals(2, DemoCommandTest.run("vectorize", depot.toString(), "--out", dir.resolve("x.png").toString())
                .code());
    }

    /**
     * An all-free map vectorises to an empty geometry, which rasterises back over --bounds to the all-free map;
     * without bounds an empty geometry has no extent and is refused.
     */
    @Test
    void vectorizeThenRasterize_allFreeMap_givesItBack() throws IOException {
        Path csv = dir.resolve("free.csv");
        Files.writeString(csv, "0,0,0\n0,0,0\n");
        Path wkt = dir.resolve("free.wkt");
        DemoCommandTest.Result v = DemoCommandTest.run("vectorize", csv.toString(), "--resolution", "0.5", "--out",
                wkt.toString());
        assertEquals(0, v.code(), v.err());
        Path back = dir.resolve("back.csv");
        DemoCommandTest.Result r = DemoCommandTest.run("rasterize", wkt.toString(), "--resolution", "0.5", "--bounds",
                "0,0,1.5,1", "--out", back.toString());
        assertEquals(0, r.code(), r.err());
        assertEquals(Files.readString(csv), Files.readString(back));
        DemoCommandTest.Result none = DemoCommandTest.run("rasterize", wkt.toString(), "--resolution", "0.5",
                "--out", dir.resolve("none.csv").toString());
        assertEquals(3, none.code());
        assertTrue(none.err().contains("the geometry is empty"), none.err());
    }

    @Test
    void rasterize_badInput_exitsWithOneLineAndWritesNothing() throws IOException {
        Path bow = dir.resolve("bow.wkt");
        Files.writeString(bow, "POLYGON ((0 0, 2 2, 2 0, 0 2, 0 0))");
        Path out = dir.resolve("o.yaml");
        DemoCommandTest.Result invalid = DemoCommandTest.run("rasterize", bow.toString(), "--resolution", "0.1",
                "--out", out.toString());
        assertEquals(3, invalid.code());
        assertTrue(invalid.err().contains("Self-intersection at (1.0, 1.0)"), invalid.err());
        assertEquals(1, invalid.err().lines().count());
        assertFalse(Files.exists(out));
        assertEquals(0, DemoCommandTest.run("rasterize", bow.toString(), "--resolution", "0.1", "--repair", "--out",
                out.toString()).code());
        Path wkt = dir.resolve("seed.wkt");
        Files.writeString(wkt, SEED);
        assertEquals(3, DemoCommandTest.run("rasterize", wkt.toString(), "--resolution", "0.05", "--bounds",
                "0,0,5,5", "--out", dir.resolve("p.yaml").toString()).code());
        assertEquals(2, DemoCommandTest.run("rasterize", wkt.toString(), "--resolution", "0.05", "--bounds",
                "0,0,5", "--out", dir.resolve("p.yaml").toString()).code());
        assertEquals(2, DemoCommandTest.run("rasterize", wkt.toString(), "--resolution", "-1", "--out",
                dir.resolve("p.yaml").toString()).code());
        assertFalse(Files.exists(dir.resolve("p.yaml")));
        // a line without --rule any is refused naming the file
        Path line = dir.resolve("line.wkt");
        Files.writeString(line, "LINESTRING (0 0, 1 1)");
        DemoCommandTest.Result notPolygonal = DemoCommandTest.run("rasterize", line.toString(), "--resolution", "0.1",
                "--out", dir.resolve("l.yaml").toString());
        assertEquals(3, notPolygonal.code(), notPolygonal.err());
        assertTrue(notPolygonal.err().startsWith("envrep: " + line + ": "), notPolygonal.err());
        assertFalse(Files.exists(dir.resolve("l.yaml")));
    }

    /**
     * vectorize --segments writes the outline's rings as one MultiLineString, the library's boundaries exactly
     * (WKT) and simplified (GeoJSON, fewer segments); usage errors exit 2, bad map data 3, and nothing is written.
     */
    @Test
    void vectorizeSegments_depot_writesTheBoundaryRings() throws IOException, ParseException {
        Path depot = Path.of("../testdata/maps/depot/depot.yaml");
        Path wkt = dir.resolve("depot-segments.wkt");
        DemoCommandTest.Result v = DemoCommandTest.run("vectorize", depot.toString(), "--segments", "--out",
                wkt.toString());
        assertEquals(0, v.code(), v.err());
        Geometry written = new WKTReader().read(Files.readString(wkt));
        MultiLineString expected = GridVectorizer.boundaries(RosMap.read(depot).grid(), 0);
        assertTrue(written instanceof MultiLineString, written.getGeometryType());
        // WKT keeps about 16 significant digits, so the comparison allows 1e-9 m per coordinate
        assertTrue(expected.equalsExact(written, 1e-9), "the library's rings, vertex for vertex");
        Path geojson = dir.resolve("depot-segments.geojson");
        assertEquals(0, DemoCommandTest.run("vectorize", depot.toString(), "--simplify", "0.2", "--segments",
                "--out", geojson.toString()).code());
        Geometry simplified = GeometryFiles.read(geojson, false);
        assertTrue(simplified instanceof MultiLineString, simplified.getGeometryType());
        assertTrue(simplified.getNumPoints() < written.getNumPoints(), simplified.getNumPoints() + " points");

        Path nothing = dir.resolve("nothing.wkt");
        assertEquals(2, DemoCommandTest.run("vectorize", depot.toString(), "--segments", "--out",
                dir.resolve("x.png").toString()).code());
        assertEquals(2, DemoCommandTest.run("vectorize", depot.toString(), "--segments", "--simplify", "-1",
                "--out", nothing.toString()).code());
        Path bad = dir.resolve("bad.npy");
        Files.write(bad, new byte[] {1, 2, 3});
        DemoCommandTest.Result badData = DemoCommandTest.run("vectorize", bad.toString(), "--resolution", "0.05",
                "--segments", "--out", nothing.toString());
        assertEquals(3, badData.code(), badData.err());
        assertEquals(1, badData.err().lines().count(), badData.err());
        assertFalse(Files.exists(nothing));
        assertFalse(Files.exists(dir.resolve("x.png")));
    }
}
