package io.envrep.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RouteCommandTest {

    /** A nav2_route-shaped graph: 0 -> 1 (length 5, no cost given) -> 2 (cost 2.5). */
    private static final String GRAPH = "{\"type\": \"FeatureCollection\", \"features\": ["
            + "{\"type\": \"Feature\", \"properties\": {\"id\": 0}, \"geometry\": {\"type\": \"Point\", "
            + "\"coordinates\": [0.0, 0.0]}},"
            + "{\"type\": \"Feature\", \"properties\": {\"id\": 1}, \"geometry\": {\"type\": \"Point\", "
            + "\"coordinates\": [3.0, 4.0]}},"
            + "{\"type\": \"Feature\", \"properties\": {\"id\": 2}, \"geometry\": {\"type\": \"Point\", "
            + "\"coordinates\": [6.0, 0.0]}},"
            + "{\"type\": \"Feature\", \"properties\": {\"id\": 3, \"startid\": 0, \"endid\": 1}, "
            + "\"geometry\": {\"type\": \"MultiLineString\", \"coordinates\": [[[0.0, 0.0], [3.0, 4.0]]]}},"
            + "{\"type\": \"Feature\", \"properties\": {\"id\": 4, \"startid\": 1, \"endid\": 2, "
            + "\"cost\": 2.5}, \"geometry\": {\"type\": \"MultiLineString\", \"coordinates\": "
            + "[[[3.0, 4.0], [6.0, 0.0]]]}}]}";

    @TempDir
    Path dir;

    @Test
    void route_graph_printsPathAndCost_orExits1() throws IOException {
        Path g = dir.resolve("g.geojson");
        Files.writeString(g, GRAPH);
        DemoCommandTest.Result r = DemoCommandTest.run("route", g.toString(), "--from", "0", "--to", "2", "--json");
        assertEquals(0, r.code(), r.err());
        JsonNode j = new ObjectMapper().readTree(r.out());
        assertEquals("[0,1,2]", j.get("path").toString());
        assertEquals(7.5, j.get("cost").asDouble(), 1e-12);
        DemoCommandTest.Result none = DemoCommandTest.run("route", g.toString(), "--from", "2", "--to", "0");
        assertEquals(1, none.code());
        assertEquals("envrep: " + g + ": no route from 2 to 0\n", none.err());
        DemoCommandTest.Result unknown = DemoCommandTest.run("route", g.toString(), "--from", "0", "--to", "42");
        assertEquals(3, unknown.code());
        assertTrue(unknown.err().contains("place id 42 is not in this map"), unknown.err());
        assertEquals(2, DemoCommandTest.run("route", g.toString(), "--from", "x", "--to", "1").code());
    }
}
