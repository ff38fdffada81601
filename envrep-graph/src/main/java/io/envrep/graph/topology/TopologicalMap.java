package io.envrep.graph.topology;

import io.envrep.core.grid.WorldPoint;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.jgrapht.Graph;
import org.jgrapht.GraphPath;
import org.jgrapht.alg.shortestpath.DijkstraShortestPath;
import org.jgrapht.graph.AsUnmodifiableGraph;
import org.jgrapht.alg.shortestpath.ContractionHierarchyBidirectionalDijkstra;
import org.jgrapht.alg.shortestpath.ContractionHierarchyPrecomputation;
import org.jgrapht.alg.shortestpath.ContractionHierarchyPrecomputation.ContractionHierarchy;
import org.jgrapht.graph.DirectedWeightedMultigraph;
import org.jgrapht.graph.WeightedMultigraph;
import org.jgrapht.util.ConcurrencyUtil;

/**
 * A topological map (seed section 6): places joined by connections with non-negative weights, directed or
 * undirected, built with a {@link Builder}. Two places may be joined by several connections (two corridors around
 * a pillar); a place is never joined to itself. Immutable once built and safe to query from many threads;
 * {@link #graph()} is a read-only JGraphT view on which any JGraphT algorithm runs.
 */
public final class TopologicalMap {

    /** Shortest-route algorithms. */
    public enum Algorithm {
        /** Dijkstra's algorithm, O((V + E) log V). */
        DIJKSTRA,
        /** A* with the Euclidean distance between place positions as heuristic (needs admissible weights). */
        A_STAR,
        /** Dijkstra from both ends at once. */
        BIDIRECTIONAL_DIJKSTRA,
        /**
         * Bidirectional Dijkstra on a contraction hierarchy (JGraphT's), for maps queried very often: the hierarchy
         * is computed on the first such query and kept. That precomputation is slow on grid-like graphs, and grows
         * faster than the graph: {@code LatticeRoutingBenchmark} (square lattices with random weights) took 0.66, 4.7
         * and 51 s for 900, 2 500 and 10 000 places (a 2-core AMD EPYC VM, JGraphT 1.5.3, one thread), against
         * 2-20 ms for one Dijkstra query, so it pays off only after thousands of queries on one map. Roadmaps from {@code VoronoiRoadmap} have tens to
         * hundreds of places.
         */
        CONTRACTION_HIERARCHY
    }

    private final Graph<Place, Connection> graph;
    private final Map<Long, Place> placesById;
    private final boolean euclideanAdmissible;
    private volatile ContractionHierarchy<Place, Connection> hierarchy;

    private TopologicalMap(Graph<Place, Connection> graph, Map<Long, Place> placesById) {
        this.graph = new AsUnmodifiableGraph<>(graph);
        this.placesById = Map.copyOf(placesById);
        boolean admissible = true;
        for (Connection c : graph.edgeSet()) {
            Place a = graph.getEdgeSource(c);
            Place b = graph.getEdgeTarget(c);
            double length = Math.hypot(a.position().x() - b.position().x(), a.position().y() - b.position().y());
            admissible &= c.weight() >= length * (1 - 1e-12);
        }
        this.euclideanAdmissible = admissible;
    }

    /**
     * Whether every connection weighs at least the straight-line distance between its places, which makes the
     * Euclidean heuristic admissible, so that {@link Algorithm#A_STAR} finds minimum-cost routes.
     *
     * @return true if A* is exact on this map
     */
    public boolean isEuclideanHeuristicAdmissible() {
        return euclideanAdmissible;
    }

    /**
     * The minimum-cost route by a chosen algorithm.
     *
     * @param fromId    the start place id
     * @param toId      the goal place id
     * @param algorithm the algorithm
     * @return the route, or {@link Route#none()}
     * @throws IllegalArgumentException if an id is not a place of this map
     * @throws IllegalStateException    for A* on a map whose weights make the Euclidean heuristic inadmissible
     */
    public Route route(long fromId, long toId, Algorithm algorithm) {
        Place from = place(fromId);
        Place to = place(toId);
        org.jgrapht.alg.interfaces.ShortestPathAlgorithm<Place, Connection> alg;
        switch (algorithm) {
            case A_STAR:
                if (!euclideanAdmissible) {
                    throw new IllegalStateException("A* needs every connection weight >= the straight-line distance "
                            + "between its places (the Euclidean heuristic is not admissible on this map); use "
                            + "DIJKSTRA");
                }
                alg = new org.jgrapht.alg.shortestpath.AStarShortestPath<>(graph, (a, b) -> Math.hypot(
                        a.position().x() - b.position().x(), a.position().y() - b.position().y()));
                break;
            case BIDIRECTIONAL_DIJKSTRA:
                alg = new org.jgrapht.alg.shortestpath.BidirectionalDijkstraShortestPath<>(graph);
                break;
            case CONTRACTION_HIERARCHY:
                if (from.equals(to)) {
                    return new Route(true, List.of(from), 0);
                }
                alg = new ContractionHierarchyBidirectionalDijkstra<>(hierarchy());
                break;
            default:
                alg = new DijkstraShortestPath<>(graph);
        }
        GraphPath<Place, Connection> path = alg.getPath(from, to);
        return path == null ? Route.none() : new Route(true, path.getVertexList(), path.getWeight());
    }

    private ContractionHierarchy<Place, Connection> hierarchy() {
        ContractionHierarchy<Place, Connection> h = hierarchy;
        if (h == null) {
            synchronized (this) {
                h = hierarchy;
                if (h == null) {
                    java.util.concurrent.ThreadPoolExecutor pool = ConcurrencyUtil.createThreadPoolExecutor(1);
                    try {
                        // A fixed seed: the contraction order, hence the hierarchy, is the same on every run.
                        h = new ContractionHierarchyPrecomputation<>(graph, () -> new java.util.Random(42), pool)
                                .computeContractionHierarchy();
                    } finally {
                        pool.shutdownNow();
                    }
                    hierarchy = h;
                }
            }
        }
        return h;
    }

    /**
     * Up to k loopless routes in order of cost (Yen's algorithm).
     *
     * @param fromId the start place id
     * @param toId   the goal place id
     * @param k      how many, {@code >= 1}
     * @return the routes, cheapest first; empty when the goal cannot be reached
     * @throws IllegalArgumentException if an id is unknown or k is below 1
     */
    public java.util.List<Route> alternatives(long fromId, long toId, int k) {
        if (k < 1) {
            throw new IllegalArgumentException("k must be >= 1, got " + k);
        }
        Place from = place(fromId);
        Place to = place(toId);
        java.util.List<Route> routes = new java.util.ArrayList<>();
        for (GraphPath<Place, Connection> p : new org.jgrapht.alg.shortestpath.YenKShortestPath<>(graph)
                .getPaths(from, to, k)) {
            routes.add(new Route(true, p.getVertexList(), p.getWeight()));
        }
        return routes;
    }

    /**
     * All places, in no particular order.
     *
     * @return the places
     */
    public java.util.Collection<Place> places() {
        return placesById.values();
    }

    /**
     * A builder of an undirected map.
     *
     * @return the builder
     */
    public static Builder undirected() {
        return new Builder(false);
    }

    /**
     * A builder of a directed map (each connection goes one way).
     *
     * @return the builder
     */
    public static Builder directed() {
        return new Builder(true);
    }

    /**
     * The read-only JGraphT view of the map; edge weights are the connection weights.
     *
     * @return the graph
     */
    public Graph<Place, Connection> graph() {
        return graph;
    }

    /**
     * The place with an id.
     *
     * @param id the id
     * @return the place
     * @throws IllegalArgumentException if the map has no such place
     */
    public Place place(long id) {
        Place p = placesById.get(id);
        if (p == null) {
            throw new IllegalArgumentException("place id " + id + " is not in this map of " + placesById.size()
                    + " places");
        }
        return p;
    }

    /**
     * The minimum-cost route between two places, by Dijkstra's algorithm: O((V + E) log V).
     *
     * @param fromId the start place id
     * @param toId   the goal place id
     * @return the route, or {@link Route#none()} when the goal cannot be reached
     * @throws IllegalArgumentException if either id is not a place of this map
     */
    public Route route(long fromId, long toId) {
        return route(fromId, toId, Algorithm.DIJKSTRA);
    }

    /**
     * A mutable builder of a {@link TopologicalMap}. Not thread-safe.
     */
    public static final class Builder {
        private final Graph<Place, Connection> graph;
        private final Map<Long, Place> placesById = new HashMap<>();

        private Builder(boolean directed) {
            this.graph = newGraph(directed);
        }

        /**
         * Adds a place.
         *
         * @param place the place
         * @return this builder
         * @throws IllegalArgumentException if a place with the same id was added before
         */
        public Builder add(Place place) {
            Objects.requireNonNull(place, "place");
            if (placesById.putIfAbsent(place.id(), place) != null) {
                throw new IllegalArgumentException("place id must be unique, got " + place.id() + " twice");
            }
            graph.addVertex(place);
            return this;
        }

        /**
         * Connects two places (from → to in a directed map) by the straight segment between them.
         *
         * @param fromId id of the first place
         * @param toId   id of the second place
         * @param weight the weight, finite and {@code >= 0}
         * @return this builder
         * @throws IllegalArgumentException if an id is unknown, the weight is negative or not finite, or the two
         *                                  ids are equal
         */
        public Builder connect(long fromId, long toId, double weight) {
            return connect(fromId, toId, weight, List.of(), Double.NaN);
        }

        /**
         * Connects two places along a world polyline, with its minimum clearance. The connection's polyline runs
         * from the first place's position through the given points to the second place's position; an end point
         * that equals a position is not repeated. Places may be joined by several connections.
         *
         * @param fromId          id of the first place
         * @param toId            id of the second place
         * @param weight          the weight, finite and {@code >= 0}
         * @param via             the points between the two places (may be empty, or include either position)
         * @param clearanceMeters the minimum clearance along the connection in metres, or NaN when unknown
         * @return this builder
         * @throws IllegalArgumentException if an id is unknown, the weight is negative or not finite, the two ids
         *                                  are equal, a point is not finite or the clearance is negative
         */
        public Builder connect(long fromId, long toId, double weight, List<WorldPoint> via, double clearanceMeters) {
            if (!(weight >= 0) || !Double.isFinite(weight)) {
                throw new IllegalArgumentException("connection weight must be finite and >= 0, got " + weight
                        + " for " + fromId + " -> " + toId);
            }
            if (clearanceMeters < 0) {
                throw new IllegalArgumentException("connection clearance must be >= 0 m or NaN, got "
                        + clearanceMeters + " for " + fromId + " -> " + toId);
            }
            Place from = known(fromId);
            Place to = known(toId);
            if (fromId == toId) {
                throw new IllegalArgumentException("a connection must join two different places, got " + fromId
                        + " -> " + toId);
            }
            List<WorldPoint> polyline = new ArrayList<>(via.size() + 2);
            polyline.add(from.position());
            for (WorldPoint p : via) {
                if (!Double.isFinite(p.x()) || !Double.isFinite(p.y())) {
                    throw new IllegalArgumentException("connection " + fromId + " -> " + toId
                            + " has a point that is not finite: " + p);
                }
                if (!p.equals(polyline.get(polyline.size() - 1))) {
                    polyline.add(p);
                }
            }
            if (!to.position().equals(polyline.get(polyline.size() - 1)) || polyline.size() == 1) {
                polyline.add(to.position());
            }
            Connection c = new Connection(weight, polyline, clearanceMeters);
            graph.addEdge(from, to, c);
            graph.setEdgeWeight(c, weight);
            return this;
        }

        /**
         * Finishes the map. The builder may go on being used; later changes do not affect the built map.
         *
         * @return the map
         */
        public TopologicalMap build() {
            Graph<Place, Connection> copy = newGraph(graph.getType().isDirected());
            org.jgrapht.Graphs.addGraph(copy, graph);
            return new TopologicalMap(copy, placesById);
        }

        private static Graph<Place, Connection> newGraph(boolean directed) {
            return directed ? new DirectedWeightedMultigraph<>(null, null) : new WeightedMultigraph<>(null, null);
        }

        private Place known(long id) {
            Place p = placesById.get(id);
            if (p == null) {
                throw new IllegalArgumentException("place id " + id + " has not been added");
            }
            return p;
        }
    }
}
