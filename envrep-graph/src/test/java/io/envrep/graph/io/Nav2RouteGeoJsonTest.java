package io.envrep.graph.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.WorldPoint;
import io.envrep.graph.topology.Place;
import io.envrep.graph.topology.TopologicalMap;
import java.io.IOException;
import java.io.StringReader;
import java.io.StringWriter;
import org.junit.jupiter.api.Test;

class Nav2RouteGeoJsonTest {

    /**
     * A graph in nav2_route's shape: nodes with id and frame, directed edges with startid / endid, one with a cost
     * that is not overridable.
     */
    static final String GRAPH = "{\"type\": \"FeatureCollection\", \"features\": ["
            + "{\"type\": \"Feature\", \"properties\": {\"id\": 0, \"frame\": \"map\"}, \"geometry\": {\"type\": "
            + "\"Point\", \"coordinates\": [0.0, 0.0]}},"
            + "{\"type\": \"Feature\", \"properties\": {\"id\": 1, \"frame\": \"map\"}, \"geometry\": {\"type\": "
            + "\"Point\", \"coordinates\": [3.0, 4.0]}},"
            + "{\"type\": \"Feature\", \"properties\": {\"id\": 2, \"frame\": \"map\"}, \"geometry\": {\"type\": "
            + "\"Point\", \"coordinates\": [6.0, 0.0]}},"
            + "{\"type\": \"Feature\", \"properties\": {\"id\": 3, \"startid\": 0, \"endid\": 1}, \"geometry\": "
            + "{\"type\": \"MultiLineString\", \"coordinates\": [[[0.0, 0.0], [3.0, 4.0]]]}},"
            + "{\"type\": \"Feature\", \"properties\": {\"id\": 4, \"startid\": 1, \"endid\": 2, \"cost\": 2.5, "
            + "\"overridable\": false}, "
            + "\"geometry\": {\"type\": \"MultiLineString\", \"coordinates\": [[[3.0, 4.0], [6.0, 0.0]]]}}]}";

    @Test
    void read_nav2Graph_missingCostIsTheEuclideanLength_andEdgesAreDirected() throws IOException {
        TopologicalMap map = Nav2RouteGeoJson.read(new StringReader(GRAPH), "g.geojson");
        assertEquals(7.5, map.route(0, 2).cost(), 1e-12);
        assertFalse(map.route(2, 0).found());
        StringWriter out = new StringWriter();
        Nav2RouteGeoJson.write(map, out);
        TopologicalMap back = Nav2RouteGeoJson.read(new StringReader(out.toString()), "back.geojson");
        assertEquals(7.5, back.route(0, 2).cost(), 1e-12);
        assertFalse(back.route(2, 0).found());
        assertEquals(3, back.places().size());
    }

    /**
     * nav2_route's costs: an overridable connection (the default) costs its length whatever its file cost (nav2's
     * sample_graph.geojson has cost 0.0 on overridable edges); one that is not overridable needs a cost > 0.
     */
    @Test
    void read_costs_followNav2sOverridableRule() throws IOException {
        TopologicalMap ignored = Nav2RouteGeoJson.read(new StringReader(GRAPH.replace(", \"overridable\": false", "")),
                "g.geojson");
        assertEquals(10.0, ignored.route(0, 2).cost(), 1e-12);
        TopologicalMap zero = Nav2RouteGeoJson.read(new StringReader(GRAPH.replace("\"cost\": 2.5, \"overridable\": "
                + "false", "\"cost\": 0.0, \"overridable\": true")), "g.geojson");
        assertEquals(10.0, zero.route(0, 2).cost(), 1e-12);
        IllegalArgumentException none = assertThrows(IllegalArgumentException.class, () -> Nav2RouteGeoJson.read(
                new StringReader(GRAPH.replace("\"cost\": 2.5, ", "")), "g.geojson"));
        assertEquals("g.geojson: feature 4: connection 1 -> 2 is not overridable, so it needs a cost > 0 (as "
                + "nav2_route), got none", none.getMessage());
        assertThrows(IllegalArgumentException.class, () -> Nav2RouteGeoJson.read(new StringReader(GRAPH.replace(
                "\"cost\": 2.5", "\"cost\": 0")), "g.geojson"));
        assertThrows(IllegalArgumentException.class, () -> Nav2RouteGeoJson.read(new StringReader(GRAPH.replace(
                "\"overridable\": false", "\"overridable\": \"no\"")), "g.geojson"));
    }

    @Test
    void write_undirectedMap_writesBothDirections() throws IOException {
        TopologicalMap map = TopologicalMap.undirected().add(new Place(5, "dock", new WorldPoint(1, 1)))
                .add(new Place(9, "", new WorldPoint(2, 1))).connect(5, 9, 4).build();
        StringWriter out = new StringWriter();
        Nav2RouteGeoJson.write(map, out);
        TopologicalMap back = Nav2RouteGeoJson.read(new StringReader(out.toString()), "u.geojson");
        assertEquals(4.0, back.route(9, 5).cost());
        assertEquals("dock", back.place(5).name());
    }

    @Test
    void badGraphs_areRefusedNamingTheFeature() {
        IllegalArgumentException unknown = assertThrows(IllegalArgumentException.class, () -> Nav2RouteGeoJson.read(
                new StringReader(GRAPH.replace("\"endid\": 2", "\"endid\": 7")), "g.geojson"));
        assertEquals("g.geojson: feature 4: connection 1 -> 7 names a place that is not in the file",
                unknown.getMessage());
        IllegalArgumentException noId = assertThrows(IllegalArgumentException.class, () -> Nav2RouteGeoJson.read(
                new StringReader(GRAPH.replace("{\"id\": 2, \"frame\"", "{\"frame\"")), "g.geojson"));
        assertTrue(noId.getMessage().startsWith("g.geojson: feature 2: property 'id' must be an integer"),
                noId.getMessage());
        IllegalArgumentException negative = assertThrows(IllegalArgumentException.class, () -> Nav2RouteGeoJson.read(
                new StringReader(GRAPH.replace("\"cost\": 2.5", "\"cost\": -1")), "g.geojson"));
        assertTrue(negative.getMessage().contains("is not overridable, so it needs a cost > 0"), negative.getMessage());
        IllegalArgumentException textCost = assertThrows(IllegalArgumentException.class, () -> Nav2RouteGeoJson.read(
                new StringReader(GRAPH.replace("\"cost\": 2.5", "\"cost\": \"cheap\"")), "g.geojson"));
        assertTrue(textCost.getMessage().contains("property 'cost' must be a number"), textCost.getMessage());
        IllegalArgumentException malformed = assertThrows(IllegalArgumentException.class, () -> Nav2RouteGeoJson.read(
                new StringReader("{\"features\": [,]}"), "g.geojson"));
        assertTrue(malformed.getMessage().startsWith("g.geojson: malformed JSON at line 1"), malformed.getMessage());
        IllegalArgumentException cut = assertThrows(IllegalArgumentException.class, () -> Nav2RouteGeoJson.read(
                new StringReader("{\"features\": [\n"), "g.geojson"));
        assertTrue(cut.getMessage().endsWith("(start marker at (line 1, column 14))"), cut.getMessage());
        IllegalArgumentException infinite = assertThrows(IllegalArgumentException.class, () -> Nav2RouteGeoJson.read(
                new StringReader("{\"features\": [{\"type\": \"Feature\", \"geometry\": {\"type\": \"Point\", "
                        + "\"coordinates\": [0, 0]}, \"properties\": {\"id\": 1}}, {\"type\": \"Feature\", "
                        + "\"geometry\": {\"type\": \"Point\", \"coordinates\": [1, 0]}, \"properties\": {\"id\": 2}}, "
                        + "{\"type\": \"Feature\", \"geometry\": {\"type\": \"LineString\", \"coordinates\": "
                        + "[[0, 0], [1e400, 0]]}, \"properties\": {\"startid\": 1, \"endid\": 2}}]}"), "g.geojson"));
        assertTrue(infinite.getMessage().startsWith("g.geojson: feature 2: line coordinates must be [x, y] pairs of "
                + "finite numbers"), infinite.getMessage());
        IllegalArgumentException after = assertThrows(IllegalArgumentException.class, () -> Nav2RouteGeoJson.read(
                new StringReader(GRAPH + " {}"), "g.geojson"));
        assertTrue(after.getMessage().startsWith("g.geojson: malformed JSON at line "), after.getMessage());
        IllegalArgumentException deep = assertThrows(IllegalArgumentException.class, () -> Nav2RouteGeoJson.read(
                new StringReader("[".repeat(1200) + "]".repeat(1200)), "g.geojson"));
        assertTrue(deep.getMessage().startsWith("g.geojson: malformed JSON: ") && deep.getMessage().contains(
                "nesting depth"), deep.getMessage());
    }
}
