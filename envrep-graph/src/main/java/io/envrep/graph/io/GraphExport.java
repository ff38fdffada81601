package io.envrep.graph.io;

import io.envrep.graph.topology.Connection;
import io.envrep.graph.topology.Place;
import io.envrep.graph.topology.TopologicalMap;
import java.io.IOException;
import java.io.Writer;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import org.jgrapht.Graph;
import org.jgrapht.nio.Attribute;
import org.jgrapht.nio.AttributeType;
import org.jgrapht.nio.BaseExporter;
import org.jgrapht.nio.DefaultAttribute;
import org.jgrapht.nio.GraphExporter;
import org.jgrapht.nio.dot.DOTExporter;
import org.jgrapht.nio.graphml.GraphMLExporter;
import org.jgrapht.nio.json.JSONExporter;

/**
 * Writes topological maps with JGraphT's exporters (jgrapht-io) as GraphML, DOT or JSON. Vertices are identified
 * by the place id and carry {@code x}, {@code y} (metres), {@code name} and {@code clearance} (metres, when
 * known and finite); edges carry {@code weight}, {@code length} and {@code clearance} (when known and finite). Polylines are not written in these
 * formats (use {@link Nav2RouteGeoJson} for the full geometry).
 */
public final class GraphExport {

    /** The export formats. */
    public enum Format {
        /** GraphML (XML), with typed attribute keys. */
        GRAPHML,
        /** Graphviz DOT; positions as {@code pos="x,y!"} for neato. */
        DOT,
        /** JGraphT's JSON: {@code {"nodes": [...], "edges": [...]}}. */
        JSON
    }

    private GraphExport() {
    }

    /**
     * Writes a map.
     *
     * @param map    the map
     * @param format the format
     * @param out    the destination; written, not closed
     * @throws IOException if writing fails
     */
    public static void write(TopologicalMap map, Format format, Writer out) throws IOException {
        Objects.requireNonNull(map, "map");
        Objects.requireNonNull(format, "format");
        Graph<Place, Connection> g = map.graph();
        Map<Connection, String> edgeIds = new IdentityHashMap<>();
        for (Connection c : g.edgeSet()) {
            edgeIds.put(c, "e" + edgeIds.size());
        }
        GraphExporter<Place, Connection> exporter;
        switch (format) {
            case GRAPHML: {
                GraphMLExporter<Place, Connection> x = new GraphMLExporter<>(p -> Long.toString(p.id()));
                for (String key : new String[] {"x", "y", "clearance"}) {
                    x.registerAttribute(key, GraphMLExporter.AttributeCategory.NODE, AttributeType.DOUBLE);
                }
                x.registerAttribute("name", GraphMLExporter.AttributeCategory.NODE, AttributeType.STRING);
                for (String key : new String[] {"length", "clearance"}) {
                    x.registerAttribute(key, GraphMLExporter.AttributeCategory.EDGE, AttributeType.DOUBLE);
                }
                x.setExportEdgeWeights(true);
                exporter = configure(x, edgeIds, false);
                break;
            }
            case DOT:
                exporter = configure(new DOTExporter<>(p -> Long.toString(p.id())), edgeIds, true);
                break;
            default:
                exporter = configure(new JSONExporter<>(p -> Long.toString(p.id())), edgeIds, false);
        }
        exporter.exportGraph(g, out);
        out.flush();
    }

    private static <X extends BaseExporter<Place, Connection> & GraphExporter<Place, Connection>> X configure(
            X exporter, Map<Connection, String> edgeIds, boolean dot) {
        exporter.setEdgeIdProvider(edgeIds::get);
        exporter.setVertexAttributeProvider(p -> {
            Map<String, Attribute> a = new LinkedHashMap<>();
            a.put("x", DefaultAttribute.createAttribute(p.position().x()));
            a.put("y", DefaultAttribute.createAttribute(p.position().y()));
            if (!p.name().isEmpty()) {
                a.put(dot ? "label" : "name", DefaultAttribute.createAttribute(p.name()));
            }
            if (Double.isFinite(p.clearanceMeters())) {
                a.put("clearance", DefaultAttribute.createAttribute(p.clearanceMeters()));
            }
            if (dot) {
                a.put("pos", DefaultAttribute.createAttribute(String.format(Locale.ROOT, "%s,%s!", p.position().x(),
                        p.position().y())));
            }
            return a;
        });
        exporter.setEdgeAttributeProvider(c -> {
            Map<String, Attribute> a = new LinkedHashMap<>();
            if (!(exporter instanceof GraphMLExporter)) {
                a.put("weight", DefaultAttribute.createAttribute(c.weight()));
            }
            a.put("length", DefaultAttribute.createAttribute(c.lengthMeters()));
            if (Double.isFinite(c.clearanceMeters())) {
                a.put("clearance", DefaultAttribute.createAttribute(c.clearanceMeters()));
            }
            return a;
        });
        return exporter;
    }
}
