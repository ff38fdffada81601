package io.envrep.cli;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.JsonParseException;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.core.JsonLocation;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyValues;
import io.envrep.core.grid.Pose2D;
import io.envrep.core.io.MapFormatException;
import io.envrep.core.io.ReadLimits;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.util.Arrays;

/**
 * A {@code nav_msgs/OccupancyGrid} message as JSON, in rosbridge's shape: {@code header.frame_id},
 * {@code info.{resolution, width, height, origin.position, origin.orientation}} and {@code data}, a flat list of
 * int8 values (-1 unknown, 0..100), row 0 = the bottom row. The origin's yaw is the quaternion's rotation about z.
 * Streamed with Jackson, so a large map costs no per-cell objects.
 */
final class OccupancyGridJson {

    /** A key twice in one object is refused (a second 'info' or 'data' would replace or extend the first). */
    private static final JsonFactory FACTORY = JsonFactory.builder().enable(
            com.fasterxml.jackson.core.StreamReadFeature.STRICT_DUPLICATE_DETECTION).build();

    private OccupancyGridJson() {
    }

    static void write(OccupancyValues values, OutputStream out) throws IOException {
        GridGeometry g = values.geometry();
        try (JsonGenerator j = FACTORY.createGenerator(out, JsonEncoding.UTF8)) {
            j.disable(JsonGenerator.Feature.AUTO_CLOSE_TARGET);
            j.writeStartObject();
            j.writeObjectFieldStart("header");
            j.writeStringField("frame_id", "map");
            j.writeEndObject();
            j.writeObjectFieldStart("info");
            j.writeNumberField("resolution", g.resolution());
            j.writeNumberField("width", g.cols());
            j.writeNumberField("height", g.rows());
            j.writeObjectFieldStart("origin");
            j.writeObjectFieldStart("position");
            j.writeNumberField("x", g.origin().x());
            j.writeNumberField("y", g.origin().y());
            j.writeNumberField("z", 0.0);
            j.writeEndObject();
            j.writeObjectFieldStart("orientation");
            j.writeNumberField("x", 0.0);
            j.writeNumberField("y", 0.0);
            j.writeNumberField("z", Math.sin(g.origin().yaw() / 2));
            j.writeNumberField("w", Math.cos(g.origin().yaw() / 2));
            j.writeEndObject();
            j.writeEndObject();
            j.writeEndObject();
            j.writeArrayFieldStart("data");
            for (byte v : values.valuesView()) {
                j.writeNumber(v);
            }
            j.writeEndArray();
            j.writeEndObject();
        }
    }

    static OccupancyValues read(InputStream in, String source, ReadLimits limits) throws IOException {
        double resolution = Double.NaN;
        // (Long.MIN_VALUE: not given)
        long width = Long.MIN_VALUE;
        long height = Long.MIN_VALUE;
        double[] position = {0, 0};
        double[] quaternion = {0, 0, 0, 1};
        byte[] data = null;
        boolean sized = true;
        int count = 0;
        try (JsonParser p = FACTORY.createParser(in)) {
            expect(p, p.nextToken() == JsonToken.START_OBJECT, source, "a JSON object");
            while (p.nextToken() == JsonToken.FIELD_NAME) {
                String field = p.currentName();
                p.nextToken();
                if ("info".equals(field)) {
                    expect(p, p.currentToken() == JsonToken.START_OBJECT, source, "'info' to be an object");
                    while (p.nextToken() == JsonToken.FIELD_NAME) {
                        String key = p.currentName();
                        p.nextToken();
                        switch (key) {
                            case "resolution":
                                resolution = number(p, source, "info.resolution");
                                break;
                            case "width":
                                width = integer(p, source, "info.width");
                                break;
                            case "height":
                                height = integer(p, source, "info.height");
                                break;
                            case "origin":
                                readOrigin(p, source, position, quaternion);
                                break;
                            default:
                                p.skipChildren();
                        }
                    }
                } else if ("data".equals(field)) {
                    // sized by 'info' when it came first (the usual order); else grown, within the limit
                    sized = width != Long.MIN_VALUE && height != Long.MIN_VALUE;
                    if (sized) {
                        limits.check(source + ": info", width, height);
                    }
                    expect(p, p.currentToken() == JsonToken.START_ARRAY, source, "'data' to be a list of int8 values");
                    // grown as the values come (to width x height at most), so that a header claiming a huge grid
                    // over a short list allocates no more than the list
                    long cap = sized ? width * height : limits.maxCells();
                    data = new byte[(int) Math.min(1024, cap)];
                    while (p.nextToken() != JsonToken.END_ARRAY) {
                        long v = integer(p, source, "data[" + count + "]");
                        if (v < -1 || v > 100) {
                            throw error(p, source, "data[" + count + "] is " + v + "; expected -1 or 0..100");
                        }
                        if (count >= data.length) {
                            if (count >= cap) {
                                throw error(p, source, sized ? "'data' has more than width x height = " + cap
                                        + " values" : "'data' has more than the limit of " + cap + " cells");
                            }
                            data = Arrays.copyOf(data, (int) Math.min(cap, 2L * data.length));
                        }
                        data[count++] = (byte) v;
                    }
                } else {
                    p.skipChildren();
                }
            }
            if (p.nextToken() != null) {
                throw error(p, source, "text after the message; expected one JSON object");
            }
        } catch (com.fasterxml.jackson.core.exc.InputCoercionException e) {
            JsonLocation l = e.getLocation();
            throw new MapFormatException(source + ": line " + l.getLineNr() + ", column " + l.getColumnNr()
                    + ": number out of range: " + plain(e.getOriginalMessage()));
        } catch (JsonParseException e) {
            JsonLocation l = e.getLocation();
            throw new MapFormatException(source + ": line " + l.getLineNr() + ", column " + l.getColumnNr()
                    + ": malformed JSON: " + plain(e.getOriginalMessage()));
        }
        if (data == null) {
            throw new MapFormatException(source + ": missing 'data'; expected a nav_msgs/OccupancyGrid message");
        }
        if (width == Long.MIN_VALUE || height == Long.MIN_VALUE) {
            throw new MapFormatException(source + ": missing info.width or info.height; expected a "
                    + "nav_msgs/OccupancyGrid message");
        }
        limits.check(source + ": info", width, height);
        if (count != width * height) {
            throw new MapFormatException(source + ": 'data' has " + count + " values; expected width x height = "
                    + width * height);
        }
        if (data.length != count) {
            data = Arrays.copyOf(data, count);
        }
        if (!(resolution > 0) || !Double.isFinite(resolution)) {
            throw new MapFormatException(source + ": info.resolution must be finite and > 0, got " + resolution);
        }
        double norm = Math.sqrt(quaternion[0] * quaternion[0] + quaternion[1] * quaternion[1]
                + quaternion[2] * quaternion[2] + quaternion[3] * quaternion[3]);
        if (Math.abs(quaternion[0]) > 1e-9 || Math.abs(quaternion[1]) > 1e-9 || Math.abs(norm - 1) > 1e-6) {
            throw new MapFormatException(source + ": info.origin.orientation must be a unit quaternion about z (x = y = "
                    + "0), got (" + quaternion[0] + ", " + quaternion[1] + ", " + quaternion[2] + ", " + quaternion[3]
                    + ")");
        }
        double yaw = Math.atan2(2 * (quaternion[3] * quaternion[2] + quaternion[0] * quaternion[1]),
                1 - 2 * (quaternion[1] * quaternion[1] + quaternion[2] * quaternion[2]));
        GridGeometry g = new GridGeometry((int) height, (int) width, resolution, new Pose2D(position[0], position[1],
                yaw));
        return OccupancyValues.of(g, data);
    }

    /** Jackson's message without the source placeholder it puts in nested locations ("[Source: REDACTED ...]"). */
    private static String plain(String message) {
        return message.replaceAll("\\[Source: [^;\\]]*; line: (\\d+), column: (\\d+)]", "(line $1, column $2)");
    }

    private static void readOrigin(JsonParser p, String source, double[] position, double[] quaternion)
            throws IOException {
        expect(p, p.currentToken() == JsonToken.START_OBJECT, source, "'info.origin' to be an object");
        while (p.nextToken() == JsonToken.FIELD_NAME) {
            String part = p.currentName();
            p.nextToken();
            if (!"position".equals(part) && !"orientation".equals(part)) {
                p.skipChildren();
                continue;
            }
            while (p.nextToken() == JsonToken.FIELD_NAME) {
                String axis = p.currentName();
                p.nextToken();
                double v = number(p, source, "info.origin." + part + "." + axis);
                int i = "x".equals(axis) ? 0 : "y".equals(axis) ? 1 : "z".equals(axis) ? 2 : "w".equals(axis) ? 3 : -1;
                if ("position".equals(part) && i >= 0 && i < 2) {
                    position[i] = v;
                } else if ("orientation".equals(part) && i >= 0) {
                    quaternion[i] = v;
                }
            }
        }
    }

    private static double number(JsonParser p, String source, String what) throws IOException {
        if (!p.currentToken().isNumeric()) {
            throw error(p, source, what + " must be a number, got " + p.getText());
        }
        double v = p.getDoubleValue();
        if (!Double.isFinite(v)) {
            throw error(p, source, what + " must be finite, got " + v);
        }
        return v;
    }

    private static long integer(JsonParser p, String source, String what) throws IOException {
        if (p.currentToken() != JsonToken.VALUE_NUMBER_INT) {
            throw error(p, source, what + " must be an integer, got " + p.getText());
        }
        return p.getLongValue();
    }

    private static void expect(JsonParser p, boolean ok, String source, String what) {
        if (!ok) {
            throw error(p, source, "expected " + what);
        }
    }

    private static MapFormatException error(JsonParser p, String source, String message) {
        JsonLocation l = p.currentLocation();
        return new MapFormatException(source + ": line " + l.getLineNr() + ", column " + l.getColumnNr() + ": "
                + message);
    }
}
