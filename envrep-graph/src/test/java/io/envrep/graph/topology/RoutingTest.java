package io.envrep.graph.topology;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.WorldPoint;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class RoutingTest {

    /**
     * nav2_route's test_route_planner.cpp 4 x 4 grid (ANCHORS 7): node index 4y + x, unit edges both ways except
     * 11 -> 15 and 14 -> 15, which are one way.
     */
    static TopologicalMap.Builder nav2Grid(boolean withEdgeZeroToFour) {
        TopologicalMap.Builder b = TopologicalMap.directed();
        for (int y = 0; y < 4; y++) {
            for (int x = 0; x < 4; x++) {
                b.add(new Place(4 * y + x, "", new WorldPoint(x, y)));
            }
        }
        for (int y = 0; y < 4; y++) {
            for (int x = 0; x < 4; x++) {
                int i = 4 * y + x;
                if (x + 1 < 4) {
                    link(b, i, i + 1, withEdgeZeroToFour);
                }
                if (y + 1 < 4) {
                    link(b, i, i + 4, withEdgeZeroToFour);
                }
            }
        }
        return b;
    }

    private static void link(TopologicalMap.Builder b, int i, int j, boolean withEdgeZeroToFour) {
        if (!(i == 0 && j == 4 && !withEdgeZeroToFour)) {
            b.connect(i, j, 1.0);
        }
        if (!(j == 15 && (i == 11 || i == 14))) {
            b.connect(j, i, 1.0);
        }
    }

    @Test
    void nav2Route4x4_casesMatchNav2() {
        TopologicalMap map = nav2Grid(true).build();
        for (TopologicalMap.Algorithm a : TopologicalMap.Algorithm.values()) {
            Route r = map.route(0, 15, a);
            assertEquals(6.0, r.cost(), a.name());
            assertEquals(7, r.places().size(), "6 edges");
            assertFalse(map.route(15, 0, a).found(), "15 -> 0 has no route (11 -> 15 and 14 -> 15 are one way)");
            assertEquals(3.0, map.route(0, 12, a).cost());
        }
        assertTrue(map.isEuclideanHeuristicAdmissible());
        // blocking 0 -> 4: 0 -> 12 costs 5 over 5 edges
        Route detour = nav2Grid(false).build().route(0, 12);
        assertEquals(5.0, detour.cost());
        assertEquals(6, detour.places().size());
    }

    /** A*, bidirectional Dijkstra, contraction hierarchies and Dijkstra agree on seeded random geometric graphs. */
    @Test
    void algorithms_agreeOnSeededRandomGraphs() {
        Random random = new Random(20261213L);
        for (int k = 0; k < 20; k++) {
            TopologicalMap.Builder b = TopologicalMap.undirected();
            int n = 30;
            WorldPoint[] p = new WorldPoint[n];
            for (int i = 0; i < n; i++) {
                p[i] = new WorldPoint(random.nextDouble() * 10, random.nextDouble() * 10);
                b.add(new Place(i, "", p[i]));
            }
            for (int e = 0; e < 70; e++) {
                int i = random.nextInt(n);
                int j = random.nextInt(n);
                if (i != j) {
                    // a random graph may draw the same pair twice: parallel connections are allowed
                    b.connect(i, j, Math.hypot(p[i].x() - p[j].x(), p[i].y() - p[j].y()) * (1 + random.nextDouble()));
                }
            }
            TopologicalMap map = b.build();
            for (int q = 0; q < 10; q++) {
                int from = random.nextInt(n);
                int to = random.nextInt(n);
                Route d = map.route(from, to, TopologicalMap.Algorithm.DIJKSTRA);
                for (TopologicalMap.Algorithm a : TopologicalMap.Algorithm.values()) {
                    Route r = map.route(from, to, a);
                    assertEquals(d.found(), r.found());
                    if (d.found()) {
                        assertEquals(d.cost(), r.cost(), 1e-9, a.name());
                    }
                }
                List<Route> alt = map.alternatives(from, to, 3);
                if (d.found()) {
                    assertEquals(d.cost(), alt.get(0).cost(), 1e-9);
                    for (int i = 1; i < alt.size(); i++) {
                        assertTrue(alt.get(i).cost() >= alt.get(i - 1).cost());
                    }
                } else {
                    assertTrue(alt.isEmpty());
                }
            }
        }
    }

    @Test
    void aStar_onInadmissibleWeights_isRefused() {
        TopologicalMap map = TopologicalMap.undirected().add(new Place(0, "", new WorldPoint(0, 0)))
                .add(new Place(1, "", new WorldPoint(10, 0))).connect(0, 1, 1.0).build();
        assertFalse(map.isEuclideanHeuristicAdmissible());
        assertThrows(IllegalStateException.class, () -> map.route(0, 1, TopologicalMap.Algorithm.A_STAR));
        assertEquals(1.0, map.route(0, 1, TopologicalMap.Algorithm.DIJKSTRA).cost());
        assertThrows(IllegalArgumentException.class, () -> map.alternatives(0, 1, 0));
    }
}
