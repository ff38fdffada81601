package io.envrep.geometry.io;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.DoubleNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.StringReader;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CodingErrorAction;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryCollection;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.PrecisionModel;
import org.locationtech.jts.geom.util.GeometryFixer;
import org.locationtech.jts.io.ParseException;
import org.locationtech.jts.io.WKTFileReader;
import org.locationtech.jts.io.WKTReader;
import org.locationtech.jts.io.WKTWriter;
import org.locationtech.jts.io.geojson.GeoJsonReader;
import org.locationtech.jts.io.geojson.GeoJsonWriter;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.locationtech.jts.operation.valid.TopologyValidationError;

/**
 * Reads and writes obstacle geometry as WKT ({@code .wkt}) or GeoJSON ({@code .geojson}, {@code .json}) with the JTS
 * readers, and checks it: an invalid geometry (self-intersection, ring not closed, ...) is refused with JTS
 * {@link IsValidOp}'s reason and location unless repair is asked for ({@link GeometryFixer}); non-finite
 * coordinates and empty geometry are refused. GeoJSON features without a geometry ({@code "geometry": null}) are
 * skipped.
 */
public final class GeometryFiles {

    /**
     * Text after the GeoJSON value is refused, as after a WKT geometry, and so is a key twice in one object (even in
     * {@code properties}: Jackson keeps only the last, so a repeated {@code features} would drop obstacles).
     */
    private static final ObjectMapper JSON = new ObjectMapper().enable(
            DeserializationFeature.FAIL_ON_TRAILING_TOKENS).enable(JsonParser.Feature.STRICT_DUPLICATE_DETECTION);
    private static final java.util.Set<String> GEOMETRY_TYPES = java.util.Set.of("Point", "MultiPoint",
            "LineString", "MultiLineString", "Polygon", "MultiPolygon");
    /** How deep collections may nest. */
    private static final int MAX_DEPTH = 100;

    private GeometryFiles() {
    }

    /**
     * Reads a geometry file.
     *
     * @param path   the file ({@code .wkt}, {@code .geojson} or {@code .json})
     * @param repair whether to repair an invalid geometry with JTS GeometryFixer instead of refusing it
     * @return the geometry
     * @throws IOException              if the file cannot be read
     * @throws IllegalArgumentException if the text does not parse, the geometry is empty, has a non-finite
     *                                  coordinate, or is invalid (and not repaired); the message names the file
     */
    public static Geometry read(Path path, boolean repair) throws IOException {
        return read(path, repair, false);
    }

    /**
     * Reads a geometry file, as {@link #read(Path, boolean)}, optionally taking an empty geometry (for example
     * {@code POLYGON EMPTY}, what an all-free map vectorises to).
     *
     * @param path         the file ({@code .wkt}, {@code .geojson} or {@code .json})
     * @param repair       whether to repair an invalid geometry with JTS GeometryFixer instead of refusing it
     * @param emptyAllowed whether an empty geometry is returned instead of refused
     * @return the geometry
     * @throws IOException              if the file cannot be read
     * @throws IllegalArgumentException as {@link #read(Path, boolean)}
     */
    public static Geometry read(Path path, boolean repair, boolean emptyAllowed) throws IOException {
        String name = path.getFileName().toString().toLowerCase(Locale.ROOT);
        boolean wkt = name.endsWith(".wkt");
        if (!wkt && !name.endsWith(".geojson") && !name.endsWith(".json")) {
            throw new IllegalArgumentException(path + ": unknown geometry format; expected .wkt or .geojson");
        }
        String text = utf8(Files.readAllBytes(path), path);
        if (text.startsWith("\uFEFF")) {
            // a byte order mark (RFC 7946 11: may be ignored)
            text = text.substring(1);
        }
        String format = wkt ? "WKT" : "GeoJSON";
        Geometry g;
        try {
            g = wkt ? readWkt(text) : readGeoJson(text);
            requireDepth(g, path);
        } catch (ParseException e) {
            throw new IllegalArgumentException(path + ": malformed " + format + ": " + oneLine(e.getMessage()));
        } catch (StackOverflowError e) {
            // the JTS readers recurse once a nesting level
            throw new IllegalArgumentException(path + ": " + format + " nested too deeply to read (the reader ran "
                    + "out of stack); expected at most " + MAX_DEPTH + " levels of collections");
        } catch (IllegalArgumentException e) {
            throw e.getMessage() != null && e.getMessage().startsWith(path + ": ") ? e
                    : new IllegalArgumentException(path + ": malformed " + format + ": " + oneLine(e.getMessage()));
        } catch (RuntimeException e) {
            // the readers throw illegal-argument, class-cast and similar exceptions on text of the wrong shape
            throw new IllegalArgumentException(path + ": malformed " + format + ": " + oneLine(e.getMessage()));
        }
        return emptyAllowed && g.isEmpty() ? g : check(g, path.toString(), repair);
    }

    /** A reader's message on one line of at most 200 characters (control characters become spaces). */
    private static String oneLine(String message) {
        String text = String.valueOf(message).replaceAll("\\p{Cntrl}+", " ").trim();
        return text.length() <= 200 ? text : text.substring(0, 197) + "...";
    }

    /** The bytes as UTF-8 text, or a refusal naming the first byte that is not UTF-8. */
    private static String utf8(byte[] bytes, Path path) {
        CharsetDecoder decoder = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                .onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer in = ByteBuffer.wrap(bytes);
        try {
            return decoder.decode(in).toString();
        } catch (CharacterCodingException e) {
            throw new IllegalArgumentException(path + ": byte " + in.position() + ": not UTF-8 text; expected a WKT "
                    + "or GeoJSON text file");
        }
    }

    /** Refuses collections nested more than {@link #MAX_DEPTH} deep (the geometry code recurses once a level). */
    private static void requireDepth(Geometry g, Path path) {
        List<Geometry> level = List.of(g);
        for (int depth = 0; !level.isEmpty(); depth++) {
            if (depth > MAX_DEPTH) {
                throw new IllegalArgumentException(path + ": collections nested more than " + MAX_DEPTH
                        + " deep; expected at most " + MAX_DEPTH + " levels");
            }
            List<Geometry> next = new ArrayList<>();
            for (Geometry part : level) {
                if (part instanceof GeometryCollection) {
                    for (int k = 0; k < part.getNumGeometries(); k++) {
                        next.add(part.getGeometryN(k));
                    }
                }
            }
            level = next;
        }
    }

    /**
     * A GeoJSON text: a geometry, a Feature or a FeatureCollection (its features' geometries as a collection, as JTS's
     * reader gives them). A feature whose geometry is {@code null} (RFC 7946 3.2: an unlocated feature) contributes
     * nothing; a Feature with none is an empty collection.
     */
    private static Geometry readGeoJson(String text) throws ParseException {
        GeometryFactory factory = new GeometryFactory();
        GeoJsonReader reader = new GeoJsonReader(factory);
        JsonNode root;
        try {
            root = JSON.readTree(text);
        } catch (JsonProcessingException e) {
            // (no location for the stream's size limits: nesting depth, number length)
            throw new ParseException((e.getLocation() == null ? "" : "at line " + e.getLocation().getLineNr()
                    + ", column " + e.getLocation().getColumnNr() + ": ") + e.getOriginalMessage().replaceAll(
                            "\\[Source: [^;\\]]*; line: (\\d+), column: (\\d+)]", "(line $1, column $2)"));
        }
        if (root == null || !root.isObject()) {
            throw new ParseException("expected a GeoJSON object, got " + (root == null ? "no value"
                    : root.getNodeType().toString().toLowerCase(Locale.ROOT)));
        }
        String type = root.path("type").asText("");
        if (type.equals("Feature")) {
            return featureGeometry(root, reader).orElse(factory.createGeometryCollection());
        }
        if (!type.equals("FeatureCollection")) {
            requireGeometry(root);
            return reader.read(root.toString());
        }
        JsonNode features = root.get("features");
        if (features == null || !features.isArray()) {
            throw new ParseException("a FeatureCollection needs a \"features\" array");
        }
        List<Geometry> parts = new ArrayList<>();
        for (int i = 0; i < features.size(); i++) {
            try {
                featureGeometry(features.get(i), reader).ifPresent(parts::add);
            } catch (ParseException | RuntimeException e) {
                throw new ParseException("feature " + i + ": " + e.getMessage());
            }
        }
        return factory.createGeometryCollection(parts.toArray(new Geometry[0]));
    }

    /** A Feature's geometry, empty if it is null. */
    private static Optional<Geometry> featureGeometry(JsonNode feature, GeoJsonReader reader) throws ParseException {
        if (!feature.isObject() || !feature.path("type").asText("").equals("Feature")) {
            throw new ParseException("expected an object of type \"Feature\"");
        }
        JsonNode geometry = feature.get("geometry");
        if (geometry == null) {
            throw new ParseException("a Feature needs a \"geometry\" member (null for none)");
        }
        if (geometry.isNull()) {
            return Optional.empty();
        }
        requireGeometry(geometry);
        return Optional.of(reader.read(geometry.toString()));
    }

    /**
     * Refuses a geometry object without its {@code "coordinates"} (or a collection without its
     * {@code "geometries"}), which JTS's reader would take as empty (an empty array is an empty geometry).
     */
    private static void requireGeometry(JsonNode geometry) throws ParseException {
        String type = geometry.path("type").asText("");
        if (type.equals("GeometryCollection")) {
            JsonNode parts = geometry.get("geometries");
            if (parts == null || !parts.isArray()) {
                throw new ParseException("a GeometryCollection needs a \"geometries\" array");
            }
            for (JsonNode part : parts) {
                requireGeometry(part);
            }
        } else if (!GEOMETRY_TYPES.contains(type)) {
            throw new ParseException("expected a geometry type (Point, LineString, Polygon, their Multi forms or "
                    + "GeometryCollection), got " + (type.isEmpty() ? "none" : brief(geometry.get("type"))));
        } else if (!geometry.path("coordinates").isArray()) {
            throw new ParseException("a " + type + " needs a \"coordinates\" array");
        } else {
            int depth = type.equals("Point") ? 0 : type.equals("MultiPoint") || type.equals("LineString") ? 1
                    : type.equals("MultiPolygon") ? 3 : 2;
            requireCoordinates(geometry.get("coordinates"), depth, type.endsWith("Polygon") ? depth - 1 : -1,
                    type.endsWith("LineString"), type + " coordinates");
        }
    }

    /**
     * Refuses coordinates that are not nested arrays of positions {@code [x, y]} (finite numbers; more may follow)
     * to this depth, lines (at depth 1, if {@code lines}) of fewer than two positions, empty parts inside a geometry (an empty array at the top is
     * an empty geometry), or rings, at depth {@code ringDepth}, that are not closed with at least four positions,
     * naming where (JTS's reader says only that the geometry did not parse). Numbers are rewritten as doubles, which
     * JTS's JSON reader takes whatever their spelling (it refuses integers beyond a long).
     */
    private static void requireCoordinates(JsonNode node, int depth, int ringDepth, boolean lines, String where)
            throws ParseException {
        if (depth == 0) {
            if (!node.isArray() || node.size() < 2) {
                throw new ParseException(where + ": expected a position [x, y] of numbers, got " + brief(node));
            }
            for (JsonNode v : node) {
                if (!v.isNumber() || !Double.isFinite(v.asDouble())) {
                    throw new ParseException(where + ": expected a position [x, y] of finite numbers, got "
                            + brief(node));
                }
            }
            for (int k = 0; k < node.size(); k++) {
                ((ArrayNode) node).set(k, DoubleNode.valueOf(node.get(k).asDouble()));
            }
            return;
        }
        if (!node.isArray()) {
            throw new ParseException(where + ": expected an array, got " + brief(node));
        }
        for (int i = 0; i < node.size(); i++) {
            JsonNode part = node.get(i);
            if (depth > 1 && part.isArray() && part.isEmpty()) {
                throw new ParseException(where + "[" + i + "]: an empty part; expected positions");
            }
            requireCoordinates(part, depth - 1, ringDepth - 1, lines, where + "[" + i + "]");
        }
        if (depth == 1 && lines && node.size() == 1) {
            throw new ParseException(where + ": a line needs at least 2 positions, got 1");
        }
        if (ringDepth == 0 && node.size() > 0 && (node.size() < 4 || !samePosition(node.get(0),
                node.get(node.size() - 1)))) {
            throw new ParseException(where + ": a ring needs at least 4 positions, the last equal to the first, got "
                    + node.size() + (node.size() >= 4 ? " not closed" : ""));
        }
    }

    /** Whether two JSON positions have the same x and y (as numbers: 0 and 0.0 are the same). */
    private static boolean samePosition(JsonNode a, JsonNode b) {
        return a.isArray() && b.isArray() && a.size() >= 2 && b.size() >= 2 && a.get(0).asDouble() == b.get(0)
                .asDouble() && a.get(1).asDouble() == b.get(1).asDouble();
    }

    /** A JSON value for a message, cut to 40 characters. */
    private static String brief(JsonNode node) {
        String text = node.toString();
        return text.length() <= 40 ? text : text.substring(0, 37) + "...";
    }

    /**
     * Every geometry of a WKT text, one or several (then as a collection), so that text after the first is neither
     * dropped nor ignored: a second geometry is read, anything else is a parse error.
     */
    private static Geometry readWkt(String text) throws IOException, ParseException {
        GeometryFactory factory = new GeometryFactory();
        List<Geometry> all = new WKTFileReader(new StringReader(text), new WKTReader(factory)).read();
        if (all.isEmpty()) {
            throw new ParseException("no geometry; expected a WKT geometry such as POLYGON ((...))");
        }
        // a collection, not buildGeometry's MultiPolygon, in which polygons sharing an edge would be invalid
        return all.size() == 1 ? all.get(0) : factory.createGeometryCollection(all.toArray(new Geometry[0]));
    }

    /**
     * Checks a geometry as {@link #read} does.
     *
     * @param g      the geometry
     * @param source what it came from, for messages
     * @param repair whether to repair an invalid geometry
     * @return the geometry, or its repaired form
     * @throws IllegalArgumentException if it is empty, has a non-finite coordinate or is invalid (and not repaired)
     */
    public static Geometry check(Geometry g, String source, boolean repair) {
        Objects.requireNonNull(g, "g");
        if (g.isEmpty()) {
            throw new IllegalArgumentException(source + ": the geometry is empty (" + g.getGeometryType() + ")");
        }
        for (Coordinate c : g.getCoordinates()) {
            if (!Double.isFinite(c.x) || !Double.isFinite(c.y)) {
                throw new IllegalArgumentException(source + ": coordinates must be finite, got " + c);
            }
        }
        IsValidOp valid = new IsValidOp(g);
        if (!valid.isValid()) {
            if (repair) {
                Geometry fixed = GeometryFixer.fix(g);
                if (fixed.isEmpty() || fixed.getDimension() < g.getDimension()) {
                    throw new IllegalArgumentException(source + ": invalid geometry that repair collapses to "
                            + (fixed.isEmpty() ? "nothing" : fixed.getGeometryType()));
                }
                return fixed;
            }
            TopologyValidationError e = valid.getValidationError();
            throw new IllegalArgumentException(source + ": invalid geometry: " + e.getMessage() + " at ("
                    + e.getCoordinate().x + ", " + e.getCoordinate().y + "); expected a valid geometry, or a read with repair");
        }
        return g;
    }

    /**
     * Writes a geometry as WKT or GeoJSON, chosen by the file name.
     *
     * @param g    the geometry
     * @param name the target file name ({@code .wkt} or {@code .geojson})
     * @param out  the destination; written, not closed
     * @throws IOException              if writing fails
     * @throws IllegalArgumentException for another extension
     */
    public static void write(Geometry g, String name, Writer out) throws IOException {
        String n = name.toLowerCase(Locale.ROOT);
        if (n.endsWith(".wkt")) {
            // a precision model this fine makes the writer print each ordinate's shortest round-trip digits, so a
            // read gives the same doubles back (the default, 16 significant digits, moves about 1 in 2 and can turn a
            // valid outline invalid)
            WKTWriter w = new WKTWriter(2);
            w.setPrecisionModel(new PrecisionModel(1e300));
            out.write(w.write(g));
        } else if (n.endsWith(".geojson") || n.endsWith(".json")) {
            // RFC 7946: no "crs" member, exterior rings counterclockwise
            GeoJsonWriter w = new GeoJsonWriter();
            w.setEncodeCRS(false);
            w.setForceCCW(true);
            out.write(w.write(g));
        } else {
            throw new IllegalArgumentException(name + ": unknown geometry format; expected .wkt or .geojson");
        }
        out.write('\n');
        out.flush();
    }
}
