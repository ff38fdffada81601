package io.envrep.cli;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.OccupancyValues;
import io.envrep.core.io.Npy;
import io.envrep.core.io.RosMap;
import io.envrep.core.io.SeedCsv;
import io.envrep.core.picture.GridPictures;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStreamWriter;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;

/**
 * Map files by extension (CLI.md's format table): reading {@code .yaml}, {@code .npy}, {@code .csv},
 * {@code .json}; writing those and {@code .png} pictures, through {@link AtomicOutputs}.
 */
final class MapFiles {

    /** A map as read: its ROS values (exact for scale and raw maps) and the files it came from. */
    record Loaded(OccupancyValues values, List<Path> files) {
        OccupancyGrid grid() {
            return values.toGrid();
        }
    }

    private MapFiles() {
    }

    static String extension(Path p) {
        String name = p.getFileName().toString().toLowerCase(Locale.ROOT);
        int dot = name.lastIndexOf('.');
        return dot < 0 ? "" : name.substring(dot + 1);
    }

    static Loaded read(Path path, MapInput in) {
        String ext = extension(path);
        try {
            switch (ext) {
                case "yaml":
                case "yml": {
                    RosMap.Loaded m = RosMap.read(path, new RosMap.ReadOptions(in.rule, in.limits()));
                    Path image = path.toAbsolutePath().getParent().resolve(m.metadata().image());
                    return new Loaded(m.values(), List.of(path, image));
                }
                case "npy": {
                    requireSizeWithin(path, in);
                    OccupancyGrid g = Npy.readGrid(Files.readAllBytes(path), path.toString(), in.limits(),
                            requireResolution(in, path), in.origin);
                    return new Loaded(OccupancyValues.of(g), List.of(path));
                }
                case "csv": {
                    double res = requireResolution(in, path);
                    try (Reader r = Files.newBufferedReader(path, StandardCharsets.UTF_8)) {
                        return new Loaded(OccupancyValues.of(SeedCsv.readGrid(r, path.toString(), res, in.origin,
                                in.limits())),
                                List.of(path));
                    }
                }
                case "json":
                    try (InputStream s = Files.newInputStream(path)) {
                        return new Loaded(OccupancyGridJson.read(s, path.toString(), in.limits()), List.of(path));
                    }
                default:
                    throw new CliException(CliException.USAGE, path + ": unknown map format '." + ext
                            + "'; expected .yaml, .npy, .csv or .json");
            }
        } catch (NoSuchFileException e) {
            throw new CliException(CliException.FAILED, path + ": no such file");
        } catch (IOException e) {
            throw new CliException(CliException.FAILED, path + ": cannot read: " + e.getMessage(), e);
        }
    }

    /** A file much larger than the cell limit allows is refused before it is read into memory. */
    private static void requireSizeWithin(Path path, MapInput in) throws IOException {
        long size = Files.size(path);
        long allowed = in.limits().maxCells() * 8 + (1 << 20);
        if (size > allowed) {
            throw new CliException(CliException.DATA, path + ": file of " + size + " bytes is larger than a map of at "
                    + "most " + in.limits().maxCells() + " cells can be");
        }
    }

    private static double requireResolution(MapInput in, Path path) {
        if (in.resolution == null) {
            throw new CliException(CliException.USAGE, path + ": --resolution is required to read ." + extension(path)
                    + " maps (the format carries no frame)");
        }
        if (!(in.resolution > 0) || !Double.isFinite(in.resolution)) {
            throw new CliException(CliException.USAGE, "--resolution: must be finite and > 0, got " + in.resolution);
        }
        return in.resolution;
    }

    /**
     * Checks, before any work, that an output path has a map format.
     *
     * @param out the output path
     * @throws CliException USAGE for another extension
     */
    static void requireGridOutput(Path out) {
        String ext = extension(out);
        if (!List.of("yaml", "yml", "npy", "csv", "json", "png").contains(ext)) {
            throw new CliException(CliException.USAGE, out + ": unknown output format '." + ext
                    + "'; expected .yaml, .npy, .csv, .json or .png");
        }
    }

    /**
     * Adds the files of a map output: {@code .yaml} (and its image), {@code .npy}, {@code .csv}, {@code .json} or a
     * {@code .png} picture.
     */
    static void addGrid(AtomicOutputs outputs, Path out, OccupancyValues values, RosMap.Mode mode,
            RosMap.ImageFormat format) {
        String ext = extension(out);
        switch (ext) {
            case "yaml":
            case "yml": {
                String base = out.getFileName().toString().replaceFirst("\\.[^.]*$", "");
                String imageName = base + (format == RosMap.ImageFormat.PNG ? ".png" : ".pgm");
                Path image = out.resolveSibling(imageName);
                GridGeometry g = values.geometry();
                // scale images map 0..100 linearly onto the grey range: thresholds 0 and 1 read every value back
                RosMap.Metadata meta = mode == RosMap.Mode.TRINARY ? RosMap.Metadata.savedTrinary(imageName, g)
                        : new RosMap.Metadata(imageName, g.resolution(), g.origin(), false, 1.0, 0.0, mode);
                outputs.add(image, o -> RosMap.writeImage(values, mode, format, o));
                outputs.add(out, o -> {
                    OutputStreamWriter w = new OutputStreamWriter(o, StandardCharsets.UTF_8);
                    RosMap.writeMetadata(meta, w);
                });
                break;
            }
            case "npy":
                outputs.add(out, o -> Npy.writeGrid(values.toGrid(), o));
                break;
            case "csv":
                outputs.add(out, o -> SeedCsv.writeGrid(values.toGrid(), new OutputStreamWriter(o,
                        StandardCharsets.US_ASCII)));
                break;
            case "json":
                outputs.add(out, o -> OccupancyGridJson.write(values, o));
                break;
            case "png":
                outputs.add(out, o -> GridPictures.writePng(GridPictures.occupancy(values.toGrid(),
                        GridPictures.defaultPixelsPerCell(values.geometry())), o));
                break;
            default:
                requireGridOutput(out);
        }
    }

    /**
     * Runs the work done on a map, naming the map in the one-line error when the library refuses its data (an
     * {@link IllegalArgumentException}, for example a grid too large for a kernel): exit 3.
     */
    static <T> T onMap(Path map, java.util.function.Supplier<T> work) {
        try {
            return work.get();
        } catch (IllegalArgumentException e) {
            throw new CliException(CliException.DATA, map + ": " + e.getMessage(), e);
        }
    }
}
