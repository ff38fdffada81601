package io.envrep.graph.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.envrep.core.grid.Cell;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import io.envrep.graph.topology.Place;
import io.envrep.graph.topology.TopologicalMap;
import java.io.StringReader;
import java.io.StringWriter;
import java.util.List;
import org.jgrapht.graph.DefaultEdge;
import org.jgrapht.graph.SimpleGraph;
import org.jgrapht.nio.graphml.GraphMLImporter;
import org.junit.jupiter.api.Test;

class GraphExportTest {

    static TopologicalMap sample() {
        return TopologicalMap.undirected().add(new Place(7, "dock", new WorldPoint(0, 0), 0.5))
                .add(new Place(9, "", new WorldPoint(3, 4))).add(new Place(11, "", new WorldPoint(3, 0)))
                .connect(7, 9, 5.0, List.of(), 0.4).connect(9, 11, 4.0).build();
    }

    @Test
    void json_listsPlacesWithPositionsAndConnectionsWithWeights() throws Exception {
        StringWriter out = new StringWriter();
        GraphExport.write(sample(), GraphExport.Format.JSON, out);
        JsonNode root = new ObjectMapper().readTree(out.toString());
        assertEquals(3, root.get("nodes").size());
        JsonNode dock = root.get("nodes").get(0);
        assertEquals("7", dock.get("id").asText());
        assertEquals("dock", dock.get("name").asText());
        assertEquals(0.5, dock.get("clearance").asDouble());
        assertEquals(2, root.get("edges").size());
        double total = 0;
        for (JsonNode e : root.get("edges")) {
            total += e.get("weight").asDouble();
            assertEquals(e.get("weight").asDouble(), e.get("length").asDouble(), 1e-12);
        }
        assertEquals(9.0, total);
    }

    @Test
    void graphml_readsBackWithJGraphT() throws Exception {
        StringWriter out = new StringWriter();
        GraphExport.write(sample(), GraphExport.Format.GRAPHML, out);
        SimpleGraph<String, DefaultEdge> g = new SimpleGraph<>(null, DefaultEdge::new, false);
        GraphMLImporter<String, DefaultEdge> importer = new GraphMLImporter<>();
        importer.setVertexFactory(id -> id);
        importer.importGraph(g, new StringReader(out.toString()));
        assertEquals(3, g.vertexSet().size());
        assertTrue(g.containsEdge("7", "9") && g.containsEdge("9", "11"));
        assertFalse(g.containsEdge("7", "11"));
        assertTrue(out.toString().contains("attr.name=\"clearance\""));
    }

    @Test
    void dot_hasPositionsForNeato() throws Exception {
        StringWriter out = new StringWriter();
        GraphExport.write(sample(), GraphExport.Format.DOT, out);
        String dot = out.toString();
        assertTrue(dot.startsWith("strict graph G {") || dot.startsWith("graph G {"), dot);
        assertTrue(dot.contains("pos=\"3.0,4.0!\""), dot);
        assertTrue(dot.contains("7 -- 9"), dot);
    }

    @Test
    void navgrid_appliesTheRadiusAndPathPlannersLayout() throws Exception {
        // 4 m x 2 m field at 0.05 m, one occupied cell at (x, y) = (1.025, 0.525)
        OccupancyGrid grid = OccupancyGrid.builder(GridGeometry.of(40, 80, 0.05)).fill(CellState.FREE)
                .set(10, 20, CellState.OCCUPIED).build();
        PathPlannerNavGrid nav = PathPlannerNavGrid.of(grid, 0.3, 0.2, 4.0, 2.0);
        assertEquals(10, nav.rows());
        assertEquals(20, nav.cols());
        // node (2, 5) holds the obstacle; a node whose cells are all farther than 0.3 m is free
        assertTrue(nav.isObstacle(2, 5));
        assertTrue(nav.isObstacle(2, 6), "within the 0.3 m buffer");
        assertFalse(nav.isObstacle(2, 8), "x from 1.6 m: more than 0.3 m from the obstacle cell centre");
        assertFalse(nav.isObstacle(7, 15));
        PathPlannerNavGrid bigger = PathPlannerNavGrid.of(grid, 0, 0.2, 5.0, 2.0);
        assertTrue(bigger.isObstacle(0, 24), "beyond the map is an obstacle");
        assertFalse(bigger.isObstacle(0, 0));
        StringWriter out = new StringWriter();
        nav.write(out);
        JsonNode root = new ObjectMapper().readTree(out.toString());
        assertEquals(4.0, root.get("field_size").get("x").asDouble());
        assertEquals(2.0, root.get("field_size").get("y").asDouble());
        assertEquals(0.2, root.get("nodeSizeMeters").asDouble());
        assertEquals(10, root.get("grid").size());
        assertTrue(root.get("grid").get(2).get(5).asBoolean());
        assertThrows(IllegalArgumentException.class, () -> PathPlannerNavGrid.of(grid, 0.3, 0, 4, 2));
        assertThrows(IllegalArgumentException.class, () -> PathPlannerNavGrid.of(grid, 0.3, 1e-6, 1e4, 1e4));
    }
}
