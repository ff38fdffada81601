package io.envrep.bench;

import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.Pose2D;
import io.envrep.core.io.Npy;
import io.envrep.core.io.ReadLimits;
import io.envrep.core.io.RosMap;
import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * The maps benchmarks run on: a generated office map of a size, or a map file ({@code .npy} uint8 grid at 0.05 m,
 * or a ROS {@code .yaml}). {@link #main} writes the generated maps as {@code .npy} so that the peers script times
 * scipy and OpenCV on exactly the same cells.
 */
public final class BenchMaps {

    /** Resolution of generated maps and of {@code .npy} map files. */
    public static final double RESOLUTION = 0.05;
    /** Seed of the generated maps. */
    public static final long SEED = 42L;

    private BenchMaps() {
    }

    /**
     * The map for a benchmark.
     *
     * @param size cells per side of the generated office map, used when {@code file} is empty
     * @param file a {@code .npy} or {@code .yaml} map file, or empty
     * @return the grid
     */
    public static OccupancyGrid load(int size, String file) {
        if (file == null || file.isEmpty()) {
            return OfficeMaps.generate(size, RESOLUTION, SEED);
        }
        try {
            Path p = Path.of(file);
            if (file.endsWith(".yaml") || file.endsWith(".yml")) {
                return RosMap.read(p).grid();
            }
            return Npy.readGrid(Files.readAllBytes(p), file, ReadLimits.defaults(), RESOLUTION, Pose2D.ORIGIN);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * Writes {@code office-SIZE.npy} for each size given.
     *
     * @param args the output folder, then sizes
     * @throws IOException if writing fails
     */
    public static void main(String[] args) throws IOException {
        Path dir = Path.of(args[0]);
        Files.createDirectories(dir);
        for (int i = 1; i < args.length; i++) {
            int size = Integer.parseInt(args[i]);
            try (OutputStream out = Files.newOutputStream(dir.resolve("office-" + size + ".npy"))) {
                Npy.writeGrid(OfficeMaps.generate(size, RESOLUTION, SEED), out);
            }
        }
    }
}
