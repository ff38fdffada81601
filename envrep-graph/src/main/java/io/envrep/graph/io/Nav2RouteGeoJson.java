package io.envrep.graph.io;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.envrep.core.grid.WorldPoint;
import io.envrep.graph.topology.Connection;
import io.envrep.graph.topology.Place;
import io.envrep.graph.topology.TopologicalMap;
import java.io.IOException;
import java.io.Reader;
import java.io.Writer;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.jgrapht.Graph;

/**
 * nav2_route's graph files (nav2_route/graphs/*.geojson): a GeoJSON FeatureCollection whose Point features are
 * places (property {@code id}, an integer; coordinates {@code [x, y]}) and whose MultiLineString features are
 * DIRECTED connections (properties {@code startid}, {@code endid}, optional {@code cost} and {@code overridable}).
 * Costs as nav2_route with its default scorers: a connection that is overridable (nav2's default) costs the
 * Euclidean length between its two places (DistanceScorer), whatever its {@code cost}; one with
 * {@code "overridable": false} costs its {@code cost}, which must then be given and positive (nav2 refuses the
 * graph otherwise). envrep writes its own costs (a roadmap connection's path length) as not overridable, so that
 * nav2 uses them too. A connection's line coordinates become its
 * polyline (nav2's own files have two points per line; envrep's roadmaps write the whole path). envrep adds an
 * optional {@code clearance} property in metres to places and connections (left out when unknown or infinite,
 * JSON has no infinity); other properties are ignored.
 */
public final class Nav2RouteGeoJson {

    /** Text after the JSON value, and a key twice in one object, are refused. */
    private static final ObjectMapper JSON = new ObjectMapper().enable(
            com.fasterxml.jackson.databind.DeserializationFeature.FAIL_ON_TRAILING_TOKENS).enable(
                    com.fasterxml.jackson.core.JsonParser.Feature.STRICT_DUPLICATE_DETECTION);

    private Nav2RouteGeoJson() {
    }

    /**
     * Reads a graph.
     *
     * @param in     the GeoJSON text; read, not closed
     * @param source its name, for messages
     * @return the directed map
     * @throws IOException              if reading fails
     * @throws IllegalArgumentException if the JSON is malformed, a feature lacks its ids, an id repeats or a
     *                                  connection names an unknown place (the message names the feature index)
     */
    public static TopologicalMap read(Reader in, String source) throws IOException {
        JsonNode root;
        try {
            root = JSON.readTree(in);
        } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
            // (no location for the stream's size limits: nesting depth, number length)
            throw new IllegalArgumentException(source + ": malformed JSON" + (e.getLocation() == null ? ""
                    : " at line " + e.getLocation().getLineNr() + ", column " + e.getLocation().getColumnNr())
                    + ": " + e.getOriginalMessage().replaceAll(
                            "\\[Source: [^;\\]]*; line: (\\d+), column: (\\d+)]", "(line $1, column $2)"));
        }
        JsonNode features = root == null ? null : root.get("features");
        if (features == null || !features.isArray()) {
            throw new IllegalArgumentException(source + ": expected a GeoJSON FeatureCollection with 'features'");
        }
        TopologicalMap.Builder b = TopologicalMap.directed();
        Map<Long, WorldPoint> positions = new HashMap<>();
        List<JsonNode> edges = new ArrayList<>();
        List<Integer> edgeIndex = new ArrayList<>();
        for (int i = 0; i < features.size(); i++) {
            JsonNode f = features.get(i);
            String type = f.path("geometry").path("type").asText("");
            JsonNode props = f.path("properties");
            if (type.equals("Point")) {
                long id = integer(props, "id", source, i);
                JsonNode c = f.path("geometry").path("coordinates");
                if (!c.isArray() || c.size() < 2 || !c.get(0).isNumber() || !c.get(1).isNumber()) {
                    throw new IllegalArgumentException(source + ": feature " + i + ": a Point needs coordinates [x, y]");
                }
                String name = props.path("name").asText("");
                double clearance = optionalNumber(props, "clearance", source, i);
                WorldPoint p;
                try {
                    p = new WorldPoint(c.get(0).asDouble(), c.get(1).asDouble());
                    b.add(new Place(id, name, p, clearance));
                } catch (IllegalArgumentException e) {
                    throw new IllegalArgumentException(source + ": feature " + i + ": " + e.getMessage());
                }
                positions.put(id, p);
            } else if (type.equals("MultiLineString") || type.equals("LineString")) {
                edges.add(f);
                edgeIndex.add(i);
            }
        }
        for (int k = 0; k < edges.size(); k++) {
            JsonNode props = edges.get(k).path("properties");
            int i = edgeIndex.get(k);
            long from = integer(props, "startid", source, i);
            long to = integer(props, "endid", source, i);
            WorldPoint a = positions.get(from);
            WorldPoint c = positions.get(to);
            if (a == null || c == null) {
                throw new IllegalArgumentException(source + ": feature " + i + ": connection " + from + " -> " + to
                        + " names a place that is not in the file");
            }
            JsonNode costNode = props.get("cost");
            if (costNode != null && !costNode.isNumber()) {
                throw new IllegalArgumentException(source + ": feature " + i + ": property 'cost' must be a number, got "
                        + costNode);
            }
            JsonNode overridableNode = props.get("overridable");
            if (overridableNode != null && !overridableNode.isBoolean()) {
                throw new IllegalArgumentException(source + ": feature " + i + ": property 'overridable' must be true "
                        + "or false, got " + overridableNode);
            }
            double cost;
            if (overridableNode == null || overridableNode.asBoolean()) {
                cost = Math.hypot(a.x() - c.x(), a.y() - c.y());
            } else if (costNode == null || !(costNode.asDouble() > 0)) {
                throw new IllegalArgumentException(source + ": feature " + i + ": connection " + from + " -> " + to
                        + " is not overridable, so it needs a cost > 0 (as nav2_route), got "
                        + (costNode == null ? "none" : costNode.asText()));
            } else {
                cost = costNode.asDouble();
            }
            List<WorldPoint> line = polyline(edges.get(k).path("geometry"), source, i);
            double clearance = optionalNumber(props, "clearance", source, i);
            try {
                b.connect(from, to, cost, line, clearance);
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException(source + ": feature " + i + ": " + e.getMessage());
            }
        }
        return b.build();
    }

    /**
     * Writes a map as a nav2_route graph: every place a Point, every connection a MultiLineString with its cost
     * (an undirected connection is written both ways).
     *
     * @param map the map
     * @param out the destination; written, not closed
     * @throws IOException if writing fails
     */
    public static void write(TopologicalMap map, Writer out) throws IOException {
        Objects.requireNonNull(map, "map");
        ObjectNode root = JSON.createObjectNode();
        root.put("type", "FeatureCollection");
        ArrayNode features = root.putArray("features");
        List<Place> places = new ArrayList<>(map.places());
        places.sort((x, y) -> Long.compare(x.id(), y.id()));
        for (Place p : places) {
            ObjectNode f = features.addObject();
            f.put("type", "Feature");
            ObjectNode props = f.putObject("properties");
            props.put("id", p.id());
            props.put("frame", "map");
            if (Double.isFinite(p.clearanceMeters())) {
                props.put("clearance", p.clearanceMeters());
            }
            if (!p.name().isEmpty()) {
                props.put("name", p.name());
            }
            ObjectNode geometry = f.putObject("geometry");
            geometry.put("type", "Point");
            geometry.putArray("coordinates").add(p.position().x()).add(p.position().y());
        }
        Graph<Place, Connection> g = map.graph();
        long nextId = places.isEmpty() ? 0 : places.get(places.size() - 1).id() + 1;
        for (Connection c : g.edgeSet()) {
            Place s = g.getEdgeSource(c);
            Place t = g.getEdgeTarget(c);
            nextId = edge(features, nextId, s, t, c, false);
            if (!g.getType().isDirected()) {
                nextId = edge(features, nextId, t, s, c, true);
            }
        }
        com.fasterxml.jackson.core.JsonGenerator gen = JSON.getFactory().createGenerator(out);
        gen.disable(com.fasterxml.jackson.core.JsonGenerator.Feature.AUTO_CLOSE_TARGET);
        JSON.writerWithDefaultPrettyPrinter().writeValue(gen, root);
        out.flush();
    }

    private static List<WorldPoint> polyline(JsonNode geometry, String source, int feature) {
        JsonNode c = geometry.path("coordinates");
        List<JsonNode> lines = new ArrayList<>();
        if (geometry.path("type").asText().equals("LineString")) {
            lines.add(c);
        } else {
            c.forEach(lines::add);
        }
        List<WorldPoint> points = new ArrayList<>();
        for (JsonNode line : lines) {
            for (JsonNode q : line) {
                if (!q.isArray() || q.size() < 2 || !q.get(0).isNumber() || !q.get(1).isNumber()
                        || !Double.isFinite(q.get(0).asDouble()) || !Double.isFinite(q.get(1).asDouble())) {
                    throw new IllegalArgumentException(source + ": feature " + feature
                            + ": line coordinates must be [x, y] pairs of finite numbers, got " + q);
                }
                points.add(new WorldPoint(q.get(0).asDouble(), q.get(1).asDouble()));
            }
        }
        return points;
    }

    private static double optionalNumber(JsonNode props, String key, String source, int feature) {
        JsonNode v = props.get(key);
        if (v == null || v.isNull()) {
            return Double.NaN;
        }
        if (!v.isNumber()) {
            throw new IllegalArgumentException(source + ": feature " + feature + ": property '" + key
                    + "' must be a number, got " + v);
        }
        return v.asDouble();
    }

    private static long edge(ArrayNode features, long id, Place s, Place t, Connection c, boolean reversed) {
        ObjectNode f = features.addObject();
        f.put("type", "Feature");
        ObjectNode props = f.putObject("properties");
        props.put("id", id);
        props.put("startid", s.id());
        props.put("endid", t.id());
        props.put("cost", c.weight());
        props.put("overridable", false);
        if (Double.isFinite(c.clearanceMeters())) {
            props.put("clearance", c.clearanceMeters());
        }
        ObjectNode geometry = f.putObject("geometry");
        geometry.put("type", "MultiLineString");
        ArrayNode line = geometry.putArray("coordinates").addArray();
        List<WorldPoint> points = c.polyline();
        for (int k = 0; k < points.size(); k++) {
            WorldPoint q = points.get(reversed ? points.size() - 1 - k : k);
            line.addArray().add(q.x()).add(q.y());
        }
        return id + 1;
    }

    private static long integer(JsonNode props, String key, String source, int feature) {
        JsonNode v = props.get(key);
        if (v == null || !v.canConvertToLong() || !v.isIntegralNumber()) {
            throw new IllegalArgumentException(source + ": feature " + feature + ": property '" + key
                    + "' must be an integer, got " + v);
        }
        return v.asLong();
    }
}
