package io.envrep.geometry.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.locationtech.jts.geom.Geometry;

class GeometryFilesTest {

    @TempDir
    Path dir;

    @Test
    void wktAndGeoJson_roundTrip() throws IOException {
        Path wkt = dir.resolve("o.wkt");
        Files.writeString(wkt, "MULTIPOLYGON (((2 2, 4.5 2, 4.5 3.5, 2 3.5, 2 2)), ((1 7, 2 6, 3 7, 2 8, 1 7)))");
        Geometry g = GeometryFiles.read(wkt, false);
        assertEquals(2, g.getNumGeometries());
        StringWriter json = new StringWriter();
        GeometryFiles.write(g, "o.geojson", json);
        Path geojson = dir.resolve("o.geojson");
        Files.writeString(geojson, json.toString());
        Geometry back = GeometryFiles.read(geojson, false);
        assertTrue(back.equalsExact(g), back.toText());
        StringWriter text = new StringWriter();
        GeometryFiles.write(back, "p.wkt", text);
        assertTrue(text.toString().startsWith("MULTIPOLYGON"), text.toString());
    }

    @Test
    void invalidGeometry_isRefusedWithReasonAndLocation_orRepaired() throws IOException {
        Path bow = dir.resolve("bow.wkt");
        Files.writeString(bow, "POLYGON ((0 0, 2 2, 2 0, 0 2, 0 0))");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> GeometryFiles.read(bow, false));
        assertEquals(bow + ": invalid geometry: Self-intersection at (1.0, 1.0); expected a valid geometry, or a read "
                + "with repair", e.getMessage());
        assertTrue(GeometryFiles.read(bow, true).isValid());
    }

    @Test
    void malformedEmptyOrUnknown_isRefusedNamingTheFile() throws IOException {
        Path bad = dir.resolve("bad.wkt");
        Files.writeString(bad, "POLYGON ((0 0, 2");
        assertTrue(assertThrows(IllegalArgumentException.class, () -> GeometryFiles.read(bad, false)).getMessage()
                .startsWith(bad + ": malformed WKT: "));
        Path empty = dir.resolve("empty.wkt");
        Files.writeString(empty, "POLYGON EMPTY");
        assertTrue(assertThrows(IllegalArgumentException.class, () -> GeometryFiles.read(empty, false)).getMessage()
                .contains("the geometry is empty"));
        Path json = dir.resolve("bad.geojson");
        Files.writeString(json, "{\"type\": \"Polygon\", \"coordinates\": 7}");
        assertTrue(assertThrows(IllegalArgumentException.class, () -> GeometryFiles.read(json, false)).getMessage()
                .startsWith(json + ": malformed GeoJSON"));
        Path other = dir.resolve("o.shp");
        Files.writeString(other, "x");
        assertThrows(IllegalArgumentException.class, () -> GeometryFiles.read(other, false));
    }

    /**
     * RFC 7946 3.2: a feature's geometry may be null (an unlocated feature); it is skipped, not a parse error.
     * Features' geometries come back as a collection, as JTS's reader gives them; errors name the feature, or the
     * line and column of malformed JSON.
     */
    @Test
    void geoJson_featuresWithoutGeometry_areSkipped_andErrorsSayWhere() throws IOException {
        Path fc = dir.resolve("fc.geojson");
        Files.writeString(fc, "{\"type\": \"FeatureCollection\", \"features\": [\n"
                + "{\"type\": \"Feature\", \"geometry\": null, \"properties\": {\"note\": \"a label\"}},\n"
                + "{\"type\": \"Feature\", \"properties\": {}, \"geometry\": {\"type\": \"Polygon\", "
                + "\"coordinates\": [[[1, 1], [2, 1], [2, 2], [1, 2], [1, 1]]]}},\n"
                + "{\"type\": \"Feature\", \"geometry\": {\"type\": \"LineString\", \"coordinates\": "
                + "[[3, 0], [3, 4.25]]}, \"properties\": null}]}");
        Geometry g = GeometryFiles.read(fc, false);
        assertEquals("GEOMETRYCOLLECTION (POLYGON ((1 1, 2 1, 2 2, 1 2, 1 1)), LINESTRING (3 0, 3 4.25))",
                g.toText());
        Path lone = dir.resolve("lone.geojson");
        Files.writeString(lone, "{\"type\": \"Feature\", \"geometry\": null, \"properties\": {}}");
        assertTrue(GeometryFiles.read(lone, false, true).isEmpty());
        assertTrue(assertThrows(IllegalArgumentException.class, () -> GeometryFiles.read(lone, false)).getMessage()
                .contains("the geometry is empty"));
        Path third = dir.resolve("third.geojson");
        Files.writeString(third, "{\"type\": \"FeatureCollection\", \"features\": [{\"type\": \"Feature\", "
                + "\"geometry\": null}, {\"type\": \"Feature\", \"geometry\": null}, {\"type\": \"Feature\", "
                + "\"geometry\": {\"type\": \"Polygon\", \"coordinates\": 7}}]}");
        String m = assertThrows(IllegalArgumentException.class, () -> GeometryFiles.read(third, false)).getMessage();
        assertTrue(m.startsWith(third + ": malformed GeoJSON: feature 2: "), m);
        Path cut = dir.resolve("cut.geojson");
        Files.writeString(cut, "{\"type\": \"FeatureCollection\",\n \"features\": [");
        m = assertThrows(IllegalArgumentException.class, () -> GeometryFiles.read(cut, false)).getMessage();
        assertTrue(m.startsWith(cut + ": malformed GeoJSON: at line 2, column "), m);
        assertTrue(!m.contains("Source"), m);
        Path trailing = dir.resolve("trailing.geojson");
        Files.writeString(trailing, "{\"type\": \"Point\", \"coordinates\": [1, 2]} and more");
        m = assertThrows(IllegalArgumentException.class, () -> GeometryFiles.read(trailing, false)).getMessage();
        assertTrue(m.startsWith(trailing + ": malformed GeoJSON: at line 1, column "), m);
        Path deep = dir.resolve("deep.geojson");
        Files.writeString(deep, "[".repeat(1200) + "]".repeat(1200));
        m = assertThrows(IllegalArgumentException.class, () -> GeometryFiles.read(deep, false)).getMessage();
        assertTrue(m.startsWith(deep + ": malformed GeoJSON: ") && m.contains("nesting depth"), m);
        Path notObject = dir.resolve("list.geojson");
        Files.writeString(notObject, "[1, 2]");
        assertEquals(notObject + ": malformed GeoJSON: expected a GeoJSON object, got array", assertThrows(
                IllegalArgumentException.class, () -> GeometryFiles.read(notObject, false)).getMessage());
    }

    /**
     * Hostile files get one line: collections nested too deeply (the readers recurse a level at a time), text that
     * is not UTF-8 (with the byte), and GeoJSON that JTS's reader would take quietly: a duplicate key, a geometry
     * without coordinates, a Feature without its geometry member.
     */
    @Test
    void hostileFiles_areRefusedInOneLine() throws IOException {
        Path deepWkt = dir.resolve("deep.wkt");
        // (deep enough for the reader's recursion to run out of any thread's stack)
        Files.writeString(deepWkt, "GEOMETRYCOLLECTION (".repeat(200_000) + "POINT (1 1)" + ")".repeat(200_000));
        String m = assertThrows(IllegalArgumentException.class, () -> GeometryFiles.read(deepWkt, false)).getMessage();
        assertEquals(deepWkt + ": WKT nested too deeply to read (the reader ran out of stack); expected at most 100 "
                + "levels of collections", m);
        Path nested = dir.resolve("nested.wkt");
        Files.writeString(nested, "GEOMETRYCOLLECTION (".repeat(150) + "POINT (1 1)" + ")".repeat(150));
        m = assertThrows(IllegalArgumentException.class, () -> GeometryFiles.read(nested, false)).getMessage();
        assertEquals(nested + ": collections nested more than 100 deep; expected at most 100 levels", m);
        Path binary = dir.resolve("bin.wkt");
        Files.write(binary, new byte[] {'P', 'O', (byte) 0xC3, 'x'});
        assertEquals(binary + ": byte 2: not UTF-8 text; expected a WKT or GeoJSON text file", assertThrows(
                IllegalArgumentException.class, () -> GeometryFiles.read(binary, false)).getMessage());
        String square = "{\"type\": \"Polygon\", \"coordinates\": [[[0, 0], [1, 0], [1, 1], [0, 0]]]}";
        for (String[] bad : new String[][] {
            {"{\"type\": \"FeatureCollection\", \"features\": [], \"features\": []}", "Duplicate field"},
            {"{\"type\": \"Polygon\"}", "a Polygon needs a \"coordinates\" array"},
            {"{\"type\": \"Feature\", \"properties\": {}}", "a Feature needs a \"geometry\" member"},
            {"{\"type\": \"GeometryCollection\", \"geometries\": [" + square + ", {\"type\": \"Circle\"}]}",
                "got \"Circle\""},
            {"{\"type\": \"Polygon\", \"coordinates\": [[[0, 0], [1, 0], [1, 1], [0, 0.5]]]}",
                "Polygon coordinates[0]: a ring needs at least 4 positions, the last equal to the first, got 4 not "
                    + "closed"},
            {"{\"type\": \"LineString\", \"coordinates\": [[0, 0], [1, \"a\"]]}",
                "LineString coordinates[1]: expected a position [x, y] of finite numbers, got [1,\"a\"]"},
            {"{\"type\": \"MultiPolygon\", \"coordinates\": [[[0, 0], [1, 0], [1, 1], [0, 0]]]}",
                "MultiPolygon coordinates[0][0][0]: expected a position [x, y] of numbers, got 0"},
            {"{\"type\": \"LineString\", \"coordinates\": [[0, 0, \"z\"], [1, 1]]}",
                "LineString coordinates[0]: expected a position [x, y] of finite numbers, got [0,0,\"z\"]"},
            {"{\"type\": \"LineString\", \"coordinates\": [[0, 0], [1, 1e400]]}",
                "LineString coordinates[1]: expected a position [x, y] of finite numbers"},
            {"{\"type\": \"LineString\", \"coordinates\": [[0, 0]]}",
                "LineString coordinates: a line needs at least 2 positions, got 1"},
            {"{\"type\": \"Polygon\", \"coordinates\": [[], [[0, 0], [1, 0], [1, 1], [0, 0]]]}",
                "Polygon coordinates[0]: an empty part; expected positions"},
            {"{\"type\": \"" + "T".repeat(5000) + "\", \"coordinates\": []}", "got \"TTTTTTTTTT"}}) {
            Path f = dir.resolve("bad.geojson");
            Files.writeString(f, bad[0]);
            m = assertThrows(IllegalArgumentException.class, () -> GeometryFiles.read(f, false), bad[0]).getMessage();
            assertTrue(m.startsWith(f + ": malformed GeoJSON: ") && m.contains(bad[1]), m);
            assertTrue(m.length() < f.toString().length() + 300, "one short line: " + m.length());
        }
        // a ring closed with 0.0 where it opened with 0 is closed
        Path closed = dir.resolve("closed.geojson");
        Files.writeString(closed, "{\"type\": \"Polygon\", \"coordinates\": [[[0, 0], [1, 0], [1, 1], [0.0, 0.0]]]}");
        assertEquals(0.5, GeometryFiles.read(closed, false).getArea());
        // integers beyond a long (which JTS's JSON reader refuses), a MultiPoint of one point, a byte order mark
        Path big = dir.resolve("big.geojson");
        Files.writeString(big, "\uFEFF{\"type\": \"FeatureCollection\", \"features\": [{\"type\": \"Feature\", "
                + "\"geometry\": {\"type\": \"LineString\", \"coordinates\": [[9223372036854775808, 1], [0, 1]]}},"
                + "{\"type\": \"Feature\", \"geometry\": {\"type\": \"MultiPoint\", \"coordinates\": [[2, 3]]}}]}");
        Geometry g = GeometryFiles.read(big, false);
        assertEquals(9.223372036854775808e18, g.getGeometryN(0).getCoordinates()[0].x);
        assertEquals(1, g.getGeometryN(1).getNumGeometries());
        // an empty coordinates array is an empty geometry (RFC 7946 3.1), not an error
        Path emptyCoordinates = dir.resolve("e.geojson");
        Files.writeString(emptyCoordinates, "{\"type\": \"Polygon\", \"coordinates\": []}");
        assertTrue(GeometryFiles.read(emptyCoordinates, false, true).isEmpty());
    }

    /** Several geometries in one WKT file are all read; text after a geometry that is not one is refused. */
    @Test
    void wkt_everyGeometryIsRead_andTrailingTextIsRefused() throws IOException {
        // two squares sharing an edge, one a line: a collection, valid (a MultiPolygon of them would not be)
        Path adjacent = dir.resolve("adjacent.wkt");
        Files.writeString(adjacent, "POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0))\nPOLYGON ((1 0, 2 0, 2 1, 1 1, 1 0))\n");
        Geometry squares = GeometryFiles.read(adjacent, false);
        assertEquals("GeometryCollection", squares.getGeometryType());
        assertEquals(2, squares.getNumGeometries());
        Path two = dir.resolve("two.wkt");
        Files.writeString(two, "POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0))\nPOLYGON ((3 3, 4 3, 4 4, 3 4, 3 3))\n");
        Geometry g = GeometryFiles.read(two, false);
        assertEquals(2, g.getNumGeometries());
        assertEquals(2.0, g.getArea(), 0);
        Path trailing = dir.resolve("trailing.wkt");
        Files.writeString(trailing, "POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0)) garbage");
        assertTrue(assertThrows(IllegalArgumentException.class, () -> GeometryFiles.read(trailing, false))
                .getMessage().startsWith(trailing + ": malformed WKT: "));
        Path blank = dir.resolve("blank.wkt");
        Files.writeString(blank, "  \n");
        assertTrue(assertThrows(IllegalArgumentException.class, () -> GeometryFiles.read(blank, false))
                .getMessage().contains("no geometry"));
    }

    /**
     * WKT keeps every double (seeded random coordinates over 30 orders of magnitude, as a rotation of a map's
     * outline produces them); GeoJSON follows RFC 7946: no "crs" member, exterior rings counterclockwise and holes
     * clockwise.
     */
    @Test
    void write_wktKeepsEveryDouble_andGeoJsonFollowsRfc7946() throws Exception {
        java.util.Random random = new java.util.Random(7);
        org.locationtech.jts.geom.Coordinate[] cs = new org.locationtech.jts.geom.Coordinate[2000];
        for (int i = 0; i < cs.length; i++) {
            cs[i] = new org.locationtech.jts.geom.Coordinate((random.nextDouble() - 0.5) * Math.pow(10,
                    random.nextInt(30) - 18), 1e9 + random.nextDouble());
        }
        Geometry line = new org.locationtech.jts.geom.GeometryFactory().createLineString(cs);
        StringWriter wkt = new StringWriter();
        GeometryFiles.write(line, "l.wkt", wkt);
        Files.writeString(dir.resolve("l.wkt"), wkt.toString());
        assertTrue(GeometryFiles.read(dir.resolve("l.wkt"), false).equalsExact(line));
        Geometry square = GeometryFiles.check(new org.locationtech.jts.io.WKTReader().read(
                "POLYGON ((0 0, 0 4, 4 4, 4 0, 0 0), (1 1, 2 1, 2 2, 1 2, 1 1))"), "square", false);
        StringWriter json = new StringWriter();
        GeometryFiles.write(square, "s.geojson", json);
        assertTrue(!json.toString().contains("crs"), json.toString());
        Files.writeString(dir.resolve("s.geojson"), json.toString());
        org.locationtech.jts.geom.Polygon back = (org.locationtech.jts.geom.Polygon) GeometryFiles.read(
                dir.resolve("s.geojson"), false);
        assertTrue(org.locationtech.jts.algorithm.Orientation.isCCW(back.getExteriorRing().getCoordinates()));
        assertTrue(!org.locationtech.jts.algorithm.Orientation.isCCW(back.getInteriorRingN(0).getCoordinates()));
        assertTrue(back.equalsTopo(square));
    }
}
