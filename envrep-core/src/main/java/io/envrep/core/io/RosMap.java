package io.envrep.core.io;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.OccupancyValues;
import io.envrep.core.grid.Pose2D;
import io.envrep.core.internal.ByteRuns;
import io.envrep.core.internal.GreyImage;
import io.envrep.core.internal.GridAccess;
import io.envrep.core.internal.PgmCodec;
import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.ColorModel;
import java.awt.image.IndexColorModel;
import java.awt.image.Raster;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.Writer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Iterator;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import org.yaml.snakeyaml.LoaderOptions;
import org.yaml.snakeyaml.Yaml;
import org.yaml.snakeyaml.constructor.SafeConstructor;
import org.yaml.snakeyaml.error.YAMLException;

/**
 * ROS map_server / nav2 maps: a YAML file and the image beside it.
 *
 * <p>Reading (nav2's {@code loadMapYaml} / {@code loadMapFromFile}): keys {@code image} (relative to the YAML's
 * folder), {@code resolution}, {@code origin [x, y, yaw]}, {@code negate} (0/1 or a boolean),
 * {@code occupied_thresh}, {@code free_thresh} are required, {@code mode} ({@code trinary} by default,
 * {@code scale}, {@code raw}) is optional. For a pixel of grey value v (the mean of R, G, B for colour images) in
 * {@code 0..maxval}: {@code p = (maxval - v) / maxval}, or {@code v / maxval} with negate. Trinary: occupied (100)
 * if {@code p >= occupied_thresh}, free (0) if {@code p <= free_thresh}, else unknown (-1), nav2's rule;
 * {@link ThresholdRule#ROS1} uses the strict {@code >} and {@code <}. Scale: the same ends, and
 * {@code round((p - free) / (occ - free) * 100)} between them (ROS 1: {@code 1 + 98 (p - free) / (occ - free)}
 * truncated). Raw: {@code v} if {@code 0 <= v <= 100}, else -1 (nav2). A pixel with alpha below 255 is unknown in
 * trinary and scale mode (nav2). The image's top row is the map's top row (max y): rows are flipped.
 *
 * <p>Images: PGM (P5 and P2, 8- and 16-bit, read by envrep's own hardened reader) and anything javax.imageio reads
 * (PNG grey, RGB, with alpha; BMP).
 *
 * <p>Writing (map_saver): trinary images with pixels 254 free, 0 occupied, 205 unknown and the fixed thresholds
 * 0.65 / 0.196 in the YAML; scale images with grey {@code 255 (100 - v) / 100} (rounded) and unknown (a value
 * outside 0..100) fully transparent, so in a PNG only (nav2 saves scale maps as PNG by default; a PGM has no
 * transparency, and a scale map with unknown cells is refused rather than written with them turned into free
 * space); raw images with {@code v}, unknown 255.
 */
public final class RosMap {

    /** How pixel values become occupancy values. */
    public enum Mode {
        /** Occupied, free or unknown by the two thresholds (the default). */
        TRINARY,
        /** Occupancy percentages between the thresholds. */
        SCALE,
        /** The pixel value is the occupancy value. */
        RAW
    }

    /** Which threshold comparisons decide trinary and scale cells. */
    public enum ThresholdRule {
        /** nav2 (since its Eigen loader): {@code p >= occupied_thresh} occupied, {@code p <= free_thresh} free. */
        NAV2,
        /** ROS 1 map_server: {@code p > occupied_thresh} occupied, {@code p < free_thresh} free. */
        ROS1
    }

    /** Image formats for writing. */
    public enum ImageFormat {
        /** Binary 8-bit PGM (P5), as map_saver writes. */
        PGM,
        /** PNG (grey, or grey with alpha for scale mode). */
        PNG
    }

    /**
     * The contents of a map YAML file.
     *
     * @param image          the image path as written in the YAML (relative to the YAML's folder unless absolute)
     * @param resolution     metres per pixel
     * @param origin         the pose of the lower-left pixel's outer corner
     * @param negate         whether grey values are inverted
     * @param occupiedThresh the occupied threshold in [0, 1]
     * @param freeThresh     the free threshold in [0, 1], below {@code occupiedThresh}
     * @param mode           the mode
     */
    public record Metadata(String image, double resolution, Pose2D origin, boolean negate, double occupiedThresh,
            double freeThresh, Mode mode) {

        /**
         * Validates the metadata.
         *
         * @param image          the component of the same name
         * @param resolution     the component of the same name
         * @param origin         the component of the same name
         * @param negate         the component of the same name
         * @param occupiedThresh the component of the same name
         * @param freeThresh     the component of the same name
         * @param mode           the component of the same name
         * @throws IllegalArgumentException if the resolution is not finite and positive, a threshold is outside
         *                                  [0, 1], or {@code freeThresh >= occupiedThresh}
         */
        public Metadata {
            Objects.requireNonNull(image, "image");
            Objects.requireNonNull(origin, "origin");
            Objects.requireNonNull(mode, "mode");
            if (!(resolution > 0) || !Double.isFinite(resolution)) {
                throw new IllegalArgumentException("resolution must be finite and > 0, got " + resolution);
            }
            if (!(occupiedThresh >= 0 && occupiedThresh <= 1)) {
                throw new IllegalArgumentException("occupied_thresh must be in [0, 1], got " + occupiedThresh);
            }
            if (!(freeThresh >= 0 && freeThresh <= 1)) {
                throw new IllegalArgumentException("free_thresh must be in [0, 1], got " + freeThresh);
            }
            if (freeThresh >= occupiedThresh) {
                throw new IllegalArgumentException("free_thresh must be below occupied_thresh, got free_thresh "
                        + freeThresh + " and occupied_thresh " + occupiedThresh);
            }
        }

        /**
         * What map_saver writes for a trinary map: negate 0, thresholds 0.65 / 0.196.
         *
         * @param image      the image file name
         * @param geometry   the frame (resolution and origin)
         * @return the metadata
         */
        public static Metadata savedTrinary(String image, GridGeometry geometry) {
            return new Metadata(image, geometry.resolution(), geometry.origin(), false, 0.65, 0.196, Mode.TRINARY);
        }
    }

    /**
     * Options of a read.
     *
     * @param rule   the threshold rule
     * @param limits the largest map accepted
     */
    public record ReadOptions(ThresholdRule rule, ReadLimits limits) {

        /**
         * Validates the options.
         *
         * @param rule   the component of the same name
         * @param limits the component of the same name
         */
        public ReadOptions {
            Objects.requireNonNull(rule, "rule");
            Objects.requireNonNull(limits, "limits");
        }

        /**
         * nav2's rule and the default limits.
         *
         * @return the options
         */
        public static ReadOptions defaults() {
            return new ReadOptions(ThresholdRule.NAV2, ReadLimits.defaults());
        }
    }

    /**
     * A loaded map.
     *
     * @param values   the occupancy values, row 0 at the bottom
     * @param metadata the YAML's contents
     */
    public record Loaded(OccupancyValues values, Metadata metadata) {

        /**
         * Validates the map.
         *
         * @param values   the component of the same name
         * @param metadata the component of the same name
         */
        public Loaded {
            Objects.requireNonNull(values, "values");
            Objects.requireNonNull(metadata, "metadata");
        }

        /**
         * The trinary grid ({@link OccupancyValues#toGrid()}; a trinary map converts exactly).
         *
         * @return the grid
         */
        public OccupancyGrid grid() {
            return values.toGrid();
        }
    }

    private RosMap() {
    }

    /**
     * Reads a map with nav2's rule and the default limits.
     *
     * @param yaml the YAML file
     * @return the map
     * @throws IOException        if a file cannot be read
     * @throws MapFormatException if a file is malformed or inconsistent
     */
    public static Loaded read(Path yaml) throws IOException {
        return read(yaml, ReadOptions.defaults());
    }

    /**
     * Reads a map.
     *
     * @param yaml    the YAML file
     * @param options rule and limits
     * @return the map
     * @throws IOException        if a file cannot be read
     * @throws MapFormatException if a file is malformed or inconsistent
     */
    public static Loaded read(Path yaml, ReadOptions options) throws IOException {
        Metadata m = readMetadata(yaml);
        Path folder = yaml.toAbsolutePath().getParent();
        Path image = folder.resolve(m.image());
        if (!Files.isRegularFile(image)) {
            throw new MapFormatException(yaml + ": image '" + m.image() + "' not found (looked for " + image + ")");
        }
        StreamedRows streamed = new StreamedRows(m, options.rule());
        GreyImage img = readImage(image, options.limits(), streamed);
        byte[] values = img == null ? streamed.values : toValues(img, m, options.rule());
        GridGeometry g = img == null ? new GridGeometry(streamed.height, streamed.width, m.resolution(), m.origin())
                : new GridGeometry(img.height(), img.width(), m.resolution(), m.origin());
        // the tables hold only -1..100: valid by construction
        return new Loaded(GridAccess.factory().values(g, values), m);
    }

    /**
     * Maps an 8-bit PGM's rows as they are read into their place in the grid (flipped: the image's top row is the
     * grid's last), when the grey-value table has at most three runs (trinary maps; scale maps with no grey value
     * between the thresholds).
     *
     * <p>DESIGN NOTE: this replaced reading the raster whole and then mapping it in place, a second pass over
     * 1.7 MB that no longer fitted the cache: the warehouse map in 0.318 against 0.342 ms (medians of 30 rounds of
     * 300 loads in one JVM, the old code in two class loaders, before and after; the file's bytes alone 0.164 ms),
     * on a 2-core AMD EPYC VM. In a prototype, chunks of 16 rows (16 KB) were slower, 256 rows no faster than 64.
     */
    private static final class StreamedRows implements PgmCodec.Streaming {
        private final Metadata metadata;
        private final ThresholdRule rule;
        private byte[] values;
        private int width;
        private int height;

        StreamedRows(Metadata metadata, ThresholdRule rule) {
            this.metadata = metadata;
            this.rule = rule;
        }

        @Override
        public PgmCodec.RowSink sink(int w, int h, int maxValue) {
            ByteRuns runs = ByteRuns.of(byteTable(greyTable(maxValue, metadata, rule), maxValue));
            if (runs == null) {
                return null;
            }
            width = w;
            height = h;
            byte[] out = new byte[w * h];
            values = out;
            return (chunk, first, count) -> {
                for (int k = 0; k < count; k++) {
                    runs.apply(chunk, k * w, out, (h - 1 - first - k) * w, w);
                }
            };
        }
    }

    /** The occupancy value of every grey value {@code 0..maxValue} without alpha. */
    private static byte[] greyTable(int maxValue, Metadata m, ThresholdRule rule) {
        byte[] table = new byte[maxValue + 1];
        for (int v = 0; v <= maxValue; v++) {
            table[v] = valueOf(v, false, maxValue, m, rule);
        }
        return table;
    }

    /**
     * A grey table of an 8-bit image over all 256 byte values: samples above maxval are refused by the decoder, so
     * the entries above it only continue the last run.
     */
    private static byte[] byteTable(byte[] table, int maxValue) {
        byte[] full = new byte[256];
        for (int v = 0; v < 256; v++) {
            full[v] = table[Math.min(v, maxValue)];
        }
        return full;
    }

    /**
     * Reads and validates a map YAML file (not the image).
     *
     * @param yaml the YAML file
     * @return its contents
     * @throws IOException        if the file cannot be read
     * @throws MapFormatException if a key is missing or mistyped, or a value is out of range
     */
    public static Metadata readMetadata(Path yaml) throws IOException {
        Object doc;
        try (InputStream in = Files.newInputStream(yaml)) {
            // a key given twice is refused (SnakeYAML would keep the last and log a warning)
            LoaderOptions options = new LoaderOptions();
            options.setAllowDuplicateKeys(false);
            doc = new Yaml(new SafeConstructor(options)).load(in);
        } catch (YAMLException e) {
            if (e.getCause() instanceof java.nio.charset.CharacterCodingException) {
                throw new MapFormatException(yaml + ": not UTF-8 text; expected a map_server YAML file");
            }
            throw new MapFormatException(yaml + ": not valid YAML: " + e.getMessage().replaceAll("\\s+", " ").trim());
        }
        if (!(doc instanceof Map)) {
            throw new MapFormatException(yaml + ": expected a YAML mapping with keys image, resolution, origin, "
                    + "negate, occupied_thresh, free_thresh");
        }
        Map<?, ?> map = (Map<?, ?>) doc;
        String image = string(yaml, map, "image");
        double resolution = number(yaml, map, "resolution");
        Object originValue = required(yaml, map, "origin");
        if (!(originValue instanceof List) || ((List<?>) originValue).size() != 3) {
            throw new MapFormatException(yaml + ": key 'origin': expected a list of 3 numbers [x, y, yaw], got "
                    + originValue);
        }
        double[] o = new double[3];
        for (int i = 0; i < 3; i++) {
            Object v = ((List<?>) originValue).get(i);
            if (!(v instanceof Number) || !Double.isFinite(((Number) v).doubleValue())) {
                throw new MapFormatException(yaml + ": key 'origin': element " + i + " must be a finite number, got "
                        + v);
            }
            o[i] = ((Number) v).doubleValue();
        }
        Object negateValue = required(yaml, map, "negate");
        boolean negate;
        if (negateValue instanceof Boolean) {
            negate = (Boolean) negateValue;
        } else if (negateValue instanceof Integer && ((Integer) negateValue == 0 || (Integer) negateValue == 1)) {
            negate = (Integer) negateValue == 1;
        } else {
            throw new MapFormatException(yaml + ": key 'negate': expected 0, 1, true or false, got " + negateValue);
        }
        double occ = number(yaml, map, "occupied_thresh");
        double free = number(yaml, map, "free_thresh");
        Mode mode = Mode.TRINARY;
        if (map.containsKey("mode")) {
            Object v = map.get("mode");
            String s = String.valueOf(v).toLowerCase(Locale.ROOT);
            switch (s) {
                case "trinary":
                    mode = Mode.TRINARY;
                    break;
                case "scale":
                    mode = Mode.SCALE;
                    break;
                case "raw":
                    mode = Mode.RAW;
                    break;
                default:
                    throw new MapFormatException(yaml + ": key 'mode': expected trinary, scale or raw, got " + v);
            }
        }
        try {
            return new Metadata(image, resolution, new Pose2D(o[0], o[1], o[2]), negate, occ, free, mode);
        } catch (IllegalArgumentException e) {
            throw new MapFormatException(yaml + ": " + e.getMessage());
        }
    }

    /**
     * Writes a map YAML file for the given metadata, in map_saver's key order.
     *
     * @param m   the metadata
     * @param out the destination; written, not closed
     * @throws IOException if writing fails
     */
    public static void writeMetadata(Metadata m, Writer out) throws IOException {
        StringBuilder sb = new StringBuilder();
        sb.append("image: ").append(m.image()).append('\n');
        sb.append("mode: ").append(m.mode().name().toLowerCase(Locale.ROOT)).append('\n');
        sb.append("resolution: ").append(yamlFloat(m.resolution())).append('\n');
        sb.append("origin: [").append(yamlFloat(m.origin().x())).append(", ").append(yamlFloat(m.origin().y()))
                .append(", ").append(yamlFloat(m.origin().yaw())).append("]\n");
        sb.append("negate: ").append(m.negate() ? 1 : 0).append('\n');
        sb.append("occupied_thresh: ").append(yamlFloat(m.occupiedThresh())).append('\n');
        sb.append("free_thresh: ").append(yamlFloat(m.freeThresh())).append('\n');
        out.write(sb.toString());
        out.flush();
    }

    /**
     * A finite double as a YAML float that YAML 1.1 readers (PyYAML, SnakeYAML) and yaml-cpp read back exactly:
     * Java's shortest round-trip digits, with the exponent's sign written ({@code 1.0e+9}, not {@code 1.0E9}, which
     * YAML 1.1 reads as a string).
     */
    static String yamlFloat(double v) {
        String s = Double.toString(v);
        int e = s.indexOf('E');
        if (e < 0) {
            return s;
        }
        String exponent = s.substring(e + 1);
        return s.substring(0, e) + "e" + (exponent.startsWith("-") ? exponent : "+" + exponent);
    }

    /** How many values a scale-mode image writes as unknown: those outside 0..100. */
    private static long scaleUnknown(OccupancyValues values) {
        long n = 0;
        for (byte v : values.valuesView()) {
            n += v < 0 || v > 100 ? 1 : 0;
        }
        return n;
    }

    /**
     * Writes the image of a map in a mode (map_saver's pixel rules, see the class comment).
     *
     * @param values the occupancy values; not modified
     * @param mode   the mode
     * @param format the image format
     * @param out    the destination; written, not closed
     * @throws IOException              if writing fails
     * @throws IllegalArgumentException for scale mode in a PGM image if a value is unknown (nothing is written)
     */
    public static void writeImage(OccupancyValues values, Mode mode, ImageFormat format, OutputStream out)
            throws IOException {
        if (mode == Mode.SCALE && format == ImageFormat.PGM) {
            long unknown = scaleUnknown(values);
            if (unknown > 0) {
                throw new IllegalArgumentException("a scale-mode map keeps its " + unknown + " unknown cells as "
                        + "transparent pixels, which a PGM image cannot hold: write it as PNG");
            }
        }
        GridGeometry g = values.geometry();
        int w = g.cols();
        int h = g.rows();
        byte[] v = values.valuesView();
        byte[] grey = new byte[w * h];
        byte[] alpha = mode == Mode.SCALE && format == ImageFormat.PNG ? new byte[w * h] : null;
        for (int r = 0; r < h; r++) {
            int dst = (h - 1 - r) * w;
            int src = r * w;
            for (int c = 0; c < w; c++) {
                int x = v[src + c];
                int pixel;
                switch (mode) {
                    case TRINARY:
                        pixel = x < 0 ? 205 : x <= OccupancyValues.FREE_AT_MOST ? 254
                                : x >= OccupancyValues.OCCUPIED_AT_LEAST ? 0 : 205;
                        break;
                    case SCALE:
                        // unknown: grey 0.5 under full transparency, as nav2 (only a PNG gets here with one)
                        pixel = x < 0 || x > 100 ? 128 : (int) Math.round(255.0 * (100 - x) / 100.0);
                        break;
                    default:
                        pixel = x < 0 ? 255 : x;
                }
                grey[dst + c] = (byte) pixel;
                if (alpha != null) {
                    alpha[dst + c] = (byte) (x < 0 || x > 100 ? 0 : 255);
                }
            }
        }
        if (format == ImageFormat.PGM) {
            PgmCodec.encode(grey, w, h, g.resolution(), out);
            return;
        }
        BufferedImage img = new BufferedImage(w, h, alpha == null ? BufferedImage.TYPE_BYTE_GRAY
                : BufferedImage.TYPE_INT_ARGB);
        if (alpha == null) {
            img.getRaster().setDataElements(0, 0, w, h, grey);
        } else {
            int[] argb = new int[w * h];
            for (int i = 0; i < argb.length; i++) {
                int gv = grey[i] & 0xFF;
                argb[i] = ((alpha[i] & 0xFF) << 24) | (gv << 16) | (gv << 8) | gv;
            }
            img.setRGB(0, 0, w, h, argb, 0, w);
        }
        if (!ImageIO.write(img, "png", out)) {
            throw new IOException("no PNG writer available in this Java runtime");
        }
    }

    /**
     * Writes a trinary grid as map_saver does: {@code NAME.yaml} and {@code NAME.pgm} beside it (not atomic: the
     * command line writes through temporary files).
     *
     * @param grid the grid; not modified
     * @param yaml the YAML path; the image goes beside it with the same base name
     * @throws IOException if writing fails
     */
    public static void write(OccupancyGrid grid, Path yaml) throws IOException {
        String base = yaml.getFileName().toString().replaceFirst("\\.ya?ml$", "");
        Path image = yaml.resolveSibling(base + ".pgm");
        try (OutputStream o = Files.newOutputStream(image)) {
            writeImage(OccupancyValues.of(grid), Mode.TRINARY, ImageFormat.PGM, o);
        }
        try (Writer w = Files.newBufferedWriter(yaml)) {
            writeMetadata(Metadata.savedTrinary(image.getFileName().toString(), grid.geometry()), w);
        }
    }

    /** The image, or null if it was a PGM whose rows went to {@code streaming}. */
    private static GreyImage readImage(Path image, ReadLimits limits, PgmCodec.Streaming streaming)
            throws IOException {
        String name = image.getFileName().toString().toLowerCase(Locale.ROOT);
        if (name.endsWith(".pgm")) {
            return PgmCodec.read(image, limits, streaming);
        }
        try (ImageInputStream in = ImageIO.createImageInputStream(image.toFile())) {
            Iterator<ImageReader> readers = in == null ? null : ImageIO.getImageReaders(in);
            if (readers == null || !readers.hasNext()) {
                throw new MapFormatException(image + ": not an image format envrep reads; expected PGM, PNG or BMP");
            }
            ImageReader reader = readers.next();
            try {
                reader.setInput(in);
                long width = reader.getWidth(0);
                long height = reader.getHeight(0);
                limits.check(image + ": header", width, height);
                requireDataForSize(image, reader, width, height);
                return toGrey(reader.read(0));
            } catch (javax.imageio.IIOException | java.io.EOFException e) {
                throw new MapFormatException(image + ": cannot decode image: " + (e.getMessage() == null
                        ? "it ends early" : e.getMessage()));
            } catch (MapFormatException e) {
                throw e;
            } catch (RuntimeException e) {
                // the JDK's decoders throw index, negative-size and null-pointer exceptions on malformed files
                throw new MapFormatException(image + ": cannot decode image: malformed " + reader.getFormatName()
                        + " data (" + e.getClass().getSimpleName() + (e.getMessage() == null ? "" : ": "
                        + e.getMessage()) + ")");
            } finally {
                reader.dispose();
            }
        }
    }

    /**
     * Refuses an image whose header claims more pixels than its data could hold, before the decoder allocates them:
     * for PNG, deflate expands a byte into at most 1032, and a row holds a filter byte and its samples; for GIF,
     * JPEG and WBMP, no byte of the file stands for more than 4096 pixels (LZW codes of at most 12 bits name strings
     * of at most 4096 pixels; a baseline JPEG block of 64 pixels takes at least two bits; WBMP stores a bit a
     * pixel). BMP is not checked: its run-length codes may end the bitmap early or skip any number of pixels.
     */
    private static void requireDataForSize(Path image, ImageReader reader, long width, long height)
            throws IOException {
        long size = Files.size(image);
        if ("bmp".equalsIgnoreCase(reader.getFormatName())) {
            return;
        }
        if (!"png".equalsIgnoreCase(reader.getFormatName())) {
            if (size * 4096 < width * height) {
                throw new MapFormatException(image + ": header: " + width + " x " + height + " pixels are more than "
                        + "the " + size + " bytes of the file can hold");
            }
            return;
        }
        javax.imageio.ImageTypeSpecifier type = reader.getRawImageType(0);
        int bits = type == null ? 1 : Math.max(1, type.getColorModel().getPixelSize());
        long raw = height * (1 + (width * bits + 7) / 8);
        if (size * 1032 < raw) {
            throw new MapFormatException(image + ": header: " + width + " x " + height + " pixels need " + raw
                    + " bytes of image data, more than the " + size + " bytes of the file can hold compressed");
        }
    }

    /**
     * Grey samples of a decoded image: the stored grey samples of a grey image (1 to 16 bits, with or without alpha;
     * read from the raster, since the colour model would convert them from linear grey to sRGB), else R + G + B of
     * the image's 8-bit sRGB colours (maxValue 765: p = (765 - (R + G + B)) / 765 is the mean-of-channels rule),
     * with its alpha. Indexed and colour images go through the colour model.
     */
    private static GreyImage toGrey(BufferedImage img) {
        int w = img.getWidth();
        int h = img.getHeight();
        ColorModel model = img.getColorModel();
        if (!(model instanceof IndexColorModel) && model.getColorSpace().getType() == ColorSpace.TYPE_GRAY) {
            Raster raster = img.getRaster();
            char[] samples = new char[w * h];
            int[] row = new int[w];
            for (int y = 0; y < h; y++) {
                raster.getSamples(0, y, w, 1, 0, row);
                for (int x = 0; x < w; x++) {
                    samples[y * w + x] = (char) row[x];
                }
            }
            byte[] alpha = null;
            if (model.hasAlpha()) {
                // opaque is the band's largest value; anything less reads as below 255
                int opaque = (1 << model.getComponentSize(1)) - 1;
                alpha = new byte[w * h];
                for (int y = 0; y < h; y++) {
                    raster.getSamples(0, y, w, 1, 1, row);
                    for (int x = 0; x < w; x++) {
                        alpha[y * w + x] = (byte) (row[x] == opaque ? 255 : Math.min(254, row[x] * 255 / opaque));
                    }
                }
            }
            return new GreyImage(w, h, (1 << model.getComponentSize(0)) - 1, samples, null, 0, alpha);
        }
        boolean hasAlpha = model.hasAlpha();
        char[] samples = new char[w * h];
        byte[] alpha = hasAlpha ? new byte[w * h] : null;
        int[] argb = new int[w];
        for (int y = 0; y < h; y++) {
            img.getRGB(0, y, w, 1, argb, 0, w);
            for (int x = 0; x < w; x++) {
                int c = argb[x];
                samples[y * w + x] = (char) (((c >> 16) & 0xFF) + ((c >> 8) & 0xFF) + (c & 0xFF));
                if (alpha != null) {
                    alpha[y * w + x] = (byte) (c >>> 24);
                }
            }
        }
        return new GreyImage(w, h, 765, samples, null, 0, alpha);
    }

    /** The occupancy values of a decoded image, row 0 at the bottom, in a new array. */
    private static byte[] toValues(GreyImage img, Metadata m, ThresholdRule rule) {
        int w = img.width();
        int h = img.height();
        double max = img.maxValue();
        if (img.alpha() == null && img.maxValue() <= 1023) {
            // DESIGN NOTE: at most 1024 distinct grey values: decide each once and look pixels up (the warehouse
            // map loaded 27x slower than reading its bytes with the per-pixel arithmetic below).
            byte[] table = greyTable(img.maxValue(), m, rule);
            if (img.bytes() != null) {
                // 8-bit samples in the file's bytes: a table of at most three runs maps eight pixels at a time
                ByteRuns runs = ByteRuns.of(byteTable(table, img.maxValue()));
                if (runs != null) {
                    byte[] b = img.bytes();
                    byte[] out = new byte[w * h];
                    for (int j = 0; j < h; j++) {
                        runs.apply(b, img.offset() + j * w, out, (h - 1 - j) * w, w);
                    }
                    return out;
                }
            }
            byte[] out = new byte[w * h];
            for (int j = 0; j < h; j++) {
                int src = j * w;
                int dst = (h - 1 - j) * w;
                if (img.bytes() != null) {
                    byte[] b = img.bytes();
                    int o = img.offset() + src;
                    for (int x = 0; x < w; x++) {
                        out[dst + x] = table[b[o + x] & 0xFF];
                    }
                } else {
                    char[] samples = img.samples();
                    for (int x = 0; x < w; x++) {
                        out[dst + x] = table[samples[src + x]];
                    }
                }
            }
            return out;
        }
        byte[] out = new byte[w * h];
        for (int j = 0; j < h; j++) {
            int src = j * w;
            int dst = (h - 1 - j) * w;
            for (int x = 0; x < w; x++) {
                int v = img.sample(src + x);
                boolean transparent = img.alpha() != null && (img.alpha()[src + x] & 0xFF) < 255;
                out[dst + x] = valueOf(v, transparent, max, m, rule);
            }
        }
        return out;
    }

    /** The occupancy value of one pixel (see the class comment). */
    private static byte valueOf(int v, boolean transparent, double max, Metadata m, ThresholdRule rule) {
        boolean nav2 = rule == ThresholdRule.NAV2;
        double occ = m.occupiedThresh();
        double free = m.freeThresh();
        int value;
        if (m.mode() == Mode.RAW) {
            int raw = max == 255 ? v : (int) Math.round(v * 255.0 / max);
            value = raw <= 100 ? raw : -1;
        } else if (transparent) {
            value = -1;
        } else {
            double p = m.negate() ? v / max : (max - v) / max;
            boolean isOcc = nav2 ? p >= occ : p > occ;
            boolean isFree = nav2 ? p <= free : p < free;
            if (isOcc) {
                value = 100;
            } else if (isFree) {
                value = 0;
            } else if (m.mode() == Mode.TRINARY) {
                value = -1;
            } else if (nav2) {
                value = (int) Math.round((p - free) / (occ - free) * 100.0);
            } else {
                value = (int) (1 + 98 * (p - free) / (occ - free));
            }
        }
        return (byte) value;
    }

    private static Object required(Path yaml, Map<?, ?> map, String key) {
        if (!map.containsKey(key) || map.get(key) == null) {
            throw new MapFormatException(yaml + ": missing key '" + key + "'");
        }
        return map.get(key);
    }

    private static String string(Path yaml, Map<?, ?> map, String key) {
        Object v = required(yaml, map, key);
        if (!(v instanceof String) || ((String) v).isEmpty()) {
            throw new MapFormatException(yaml + ": key '" + key + "': expected a file name, got " + v);
        }
        return (String) v;
    }

    private static double number(Path yaml, Map<?, ?> map, String key) {
        Object v = required(yaml, map, key);
        if (!(v instanceof Number)) {
            throw new MapFormatException(yaml + ": key '" + key + "': expected a number, got '" + v + "'");
        }
        double d = ((Number) v).doubleValue();
        if (!Double.isFinite(d)) {
            throw new MapFormatException(yaml + ": key '" + key + "': expected a finite number, got " + d);
        }
        return d;
    }
}
