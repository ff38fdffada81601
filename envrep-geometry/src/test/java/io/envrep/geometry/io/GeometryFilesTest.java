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
}
