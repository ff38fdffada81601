package io.envrep.graph.topology;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.WorldPoint;
import java.util.List;
import java.util.stream.Collectors;
import org.jgrapht.alg.shortestpath.BellmanFordShortestPath;
import org.junit.jupiter.api.Test;

class TopologicalMapTest {

    private static Place place(long id, String name) {
        return new Place(id, name, new WorldPoint(id, 0));
    }

    /** Seed Problem 5: w(A,B)=1, w(B,C)=2, w(A,C)=4, w(C,D)=1, w(B,D)=5; the shortest A to D is A→B→C→D, cost 4. */
    @Test
    void route_seedProblem5_isABCDWithCost4() {
        TopologicalMap map = TopologicalMap.undirected().add(place(0, "A")).add(place(1, "B")).add(place(2, "C"))
                .add(place(3, "D")).connect(0, 1, 1).connect(1, 2, 2).connect(0, 2, 4).connect(2, 3, 1)
                .connect(1, 3, 5).build();
        Route route = map.route(0, 3);
        assertTrue(route.found());
        assertEquals(4.0, route.cost());
        assertEquals(List.of("A", "B", "C", "D"), route.places().stream().map(Place::name)
                .collect(Collectors.toList()));
        // The JGraphT view runs any JGraphT algorithm: Bellman-Ford agrees.
        assertEquals(4.0, new BellmanFordShortestPath<>(map.graph()).getPathWeight(map.place(0), map.place(3)));
    }

    @Test
    void route_againstOneWayConnection_isExplicitlyNone() {
        TopologicalMap map = TopologicalMap.directed().add(place(0, "A")).add(place(1, "B")).connect(0, 1, 2.5)
                .build();
        assertEquals(2.5, map.route(0, 1).cost());
        Route back = map.route(1, 0);
        assertFalse(back.found());
        assertTrue(back.places().isEmpty());
        assertEquals(Double.POSITIVE_INFINITY, back.cost());
    }

    @Test
    void badInput_isRefusedNamingTheValue() {
        TopologicalMap.Builder b = TopologicalMap.undirected().add(place(0, "A")).add(place(1, "B"));
        assertEquals("connection weight must be finite and >= 0, got -1.0 for 0 -> 1",
                assertThrows(IllegalArgumentException.class, () -> b.connect(0, 1, -1)).getMessage());
        assertEquals("place id 7 has not been added",
                assertThrows(IllegalArgumentException.class, () -> b.connect(0, 7, 1)).getMessage());
        assertEquals("place id must be unique, got 0 twice",
                assertThrows(IllegalArgumentException.class, () -> b.add(place(0, "again"))).getMessage());
        TopologicalMap map = b.build();
        assertThrows(IllegalArgumentException.class, () -> map.route(0, 9));
        assertThrows(UnsupportedOperationException.class, () -> map.graph().removeVertex(map.place(0)));
    }

    @Test
    void parallelConnections_keepTheirPolylinesAndTheCheaperOneRoutes() {
        TopologicalMap map = TopologicalMap.undirected().add(place(0, "A")).add(place(1, "B"))
                .connect(0, 1, 5, List.of(new WorldPoint(0, 1), new WorldPoint(1, 1)), 0.4)
                .connect(0, 1, 3, List.of(new WorldPoint(0, -1), new WorldPoint(1, -1)), 0.2)
                .build();
        assertEquals(2, map.graph().edgeSet().size());
        assertEquals(3.0, map.route(0, 1).cost());
        for (Connection c : map.graph().edgeSet()) {
            assertEquals(4, c.polyline().size());
            assertEquals(map.place(0).position(), c.polyline().get(0));
            assertEquals(map.place(1).position(), c.polyline().get(3));
            assertEquals(3.0, c.lengthMeters(), 1e-12);
        }
        assertEquals("a connection must join two different places, got 1 -> 1",
                assertThrows(IllegalArgumentException.class,
                        () -> TopologicalMap.undirected().add(place(1, "B")).connect(1, 1, 1)).getMessage());
        assertThrows(IllegalArgumentException.class, () -> new Place(3, "", new WorldPoint(Double.NaN, 0)));
    }
}
