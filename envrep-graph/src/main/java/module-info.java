/**
 * envrep graph: topological maps (places and connections) and routing, backed by JGraphT.
 *
 * <p>JGraphT's {@code Graph<Place, Connection>} is part of this module's API ({@link
 * io.envrep.graph.topology.TopologicalMap#graph()}), so that any JGraphT algorithm runs on envrep maps: hence
 * {@code requires transitive org.jgrapht.core}.
 */
module io.envrep.graph {
    requires transitive io.envrep.core;
    requires transitive org.jgrapht.core;
    requires com.fasterxml.jackson.databind;
    requires org.jgrapht.io;

    exports io.envrep.graph.topology;
    exports io.envrep.graph.io;
    exports io.envrep.graph.planning;
    exports io.envrep.graph.roadmap;
}
