package io.envrep.graph.topology;

import java.util.HashMap;
import java.util.Map;
import java.util.Objects;
import org.jgrapht.Graph;
import org.jgrapht.GraphPath;
import org.jgrapht.alg.shortestpath.DijkstraShortestPath;
import org.jgrapht.graph.AsUnmodifiableGraph;
import org.jgrapht.graph.DefaultDirectedWeightedGraph;
import org.jgrapht.graph.SimpleWeightedGraph;

/**
 * A topological map (seed section 6): places joined by connections with non-negative weights, directed or
 * undirected, built with a {@link Builder}. Immutable once built; {@link #graph()} is a read-only JGraphT view on
 * which any JGraphT algorithm runs.
 */
public final class TopologicalMap {

    /** Shortest-route algorithms. */
    public enum Algorithm {
        /** Dijkstra's algorithm, O((V + E) log V). */
        DIJKSTRA,
        /** A* with the Euclidean distance between place positions as heuristic (needs admissible weights). */
        A_STAR,
        /** Dijkstra from both ends at once. */
        BIDIRECTIONAL_DIJKSTRA
    }

    private final Graph<Place, Connection> graph;
    private final Map<Long, Place> placesById;
    private final boolean euclideanAdmissible;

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
            default:
                alg = new DijkstraShortestPath<>(graph);
        }
        GraphPath<Place, Connection> path = alg.getPath(from, to);
        return path == null ? Route.none() : new Route(true, path.getVertexList(), path.getWeight());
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
            this.graph = directed ? new DefaultDirectedWeightedGraph<>(null, null)
                    : new SimpleWeightedGraph<>(null, null);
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
         * Connects two places (from → to in a directed map).
         *
         * @param fromId id of the first place
         * @param toId   id of the second place
         * @param weight the weight, finite and {@code >= 0}
         * @return this builder
         * @throws IllegalArgumentException if an id is unknown, the weight is negative or not finite, the two ids
         *                                  are equal, or the two places are already connected
         */
        public Builder connect(long fromId, long toId, double weight) {
            if (!(weight >= 0) || !Double.isFinite(weight)) {
                throw new IllegalArgumentException("connection weight must be finite and >= 0, got " + weight
                        + " for " + fromId + " -> " + toId);
            }
            Place from = known(fromId);
            Place to = known(toId);
            if (fromId == toId) {
                throw new IllegalArgumentException("a connection must join two different places, got " + fromId
                        + " -> " + toId);
            }
            Connection c = new Connection(weight);
            if (!graph.addEdge(from, to, c)) {
                throw new IllegalArgumentException("places " + fromId + " and " + toId + " are already connected");
            }
            graph.setEdgeWeight(c, weight);
            return this;
        }

        /**
         * Finishes the map. The builder may go on being used; later changes do not affect the built map.
         *
         * @return the map
         */
        public TopologicalMap build() {
            Graph<Place, Connection> copy = graph.getType().isDirected()
                    ? new DefaultDirectedWeightedGraph<>(null, null) : new SimpleWeightedGraph<>(null, null);
            org.jgrapht.Graphs.addGraph(copy, graph);
            return new TopologicalMap(copy, placesById);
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
