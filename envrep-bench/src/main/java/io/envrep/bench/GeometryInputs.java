package io.envrep.bench;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.io.Npy;
import io.envrep.geometry.raster.PolygonRasterizer;
import java.io.IOException;
import java.io.OutputStream;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.MultiPolygon;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.io.WKTReader;
import org.locationtech.jts.io.WKTWriter;

/**
 * The rasterisation input of {@link GeometryBenchmark}: 10 star polygons of 1000 vertices (centres uniform in
 * [5, 45]² m, radii 2..4 m per vertex) and the 1000 x 1000 grid of 0.05 m cells at the origin. {@link #main}
 * writes them for the peers script, so that OpenCV's {@code fillPoly} rasterises exactly the same polygons.
 */
public final class GeometryInputs {

    /** Seed of the benchmark's polygons (and, continuing the same generator, its segments). */
    public static final long SEED = 42L;

    private GeometryInputs() {
    }

    /**
     * The 10 star polygons, drawing from {@code random} (so that a caller can continue the same sequence).
     *
     * @param random the generator, advanced by 10 · 1002 draws
     * @return the polygons
     */
    public static MultiPolygon stars(Random random) {
        GeometryFactory f = new GeometryFactory();
        Polygon[] stars = new Polygon[10];
        for (int k = 0; k < 10; k++) {
            double cx = 5 + random.nextDouble() * 40;
            double cy = 5 + random.nextDouble() * 40;
            Coordinate[] cs = new Coordinate[1001];
            for (int i = 0; i < 1000; i++) {
                double a = 2 * Math.PI * i / 1000;
                double r = 2 + 2 * random.nextDouble();
                cs[i] = new Coordinate(cx + r * Math.cos(a), cy + r * Math.sin(a));
            }
            cs[1000] = cs[0];
            stars[k] = f.createPolygon(cs);
        }
        return f.createMultiPolygon(stars);
    }

    /**
     * The benchmark's grid: 1000 x 1000 cells of 0.05 m, origin (0, 0, 0).
     *
     * @return the grid geometry
     */
    public static GridGeometry grid() {
        return GridGeometry.of(1000, 1000, 0.05);
    }

    /**
     * Writes {@code polygons.wkt} (JTS WKTWriter, shortest round-trip decimals; checked to read back to the same
     * doubles) and {@code envrep-center.npy} (envrep's CENTER rasterisation, {@code uint8}, 1 occupied, row 0 = the
     * bottom row, i.e. cell (r, c) has its centre at ((c + 0.5) · 0.05, (r + 0.5) · 0.05) m) into a folder.
     *
     * @param args the output folder
     * @throws Exception if writing fails or the WKT does not read back to the same polygons
     */
    public static void main(String[] args) throws Exception {
        if (args.length != 1) {
            throw new IllegalArgumentException("usage: GeometryInputs OUTDIR, got " + args.length + " arguments");
        }
        Path dir = Path.of(args[0]);
        Files.createDirectories(dir);
        MultiPolygon stars = stars(new Random(SEED));
        String wkt = new WKTWriter().write(stars);
        if (!new WKTReader().read(wkt).equalsExact(stars)) {
            throw new IllegalStateException("WKT does not round-trip the polygons exactly");
        }
        try (Writer w = Files.newBufferedWriter(dir.resolve("polygons.wkt"), StandardCharsets.UTF_8)) {
            w.write(wkt);
            w.write('\n');
        }
        try (OutputStream out = Files.newOutputStream(dir.resolve("envrep-center.npy"))) {
            Npy.writeGrid(PolygonRasterizer.rasterize(stars, grid()), out);
        }
    }
}
