package io.envrep.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import io.envrep.core.distance.DistanceMetric;
import io.envrep.core.distance.DistanceTransform;
import io.envrep.core.grid.Cell;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.inflation.DiscInflation;
import io.envrep.core.io.SeedCsv;
import io.envrep.core.picture.GridPictures;
import io.envrep.core.sdf.SignedDistanceField;
import io.envrep.geometry.raster.PolygonRasterizer;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.PrintWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/**
 * {@code envrep demo}: the seed lab end to end (occupancy grid, signed distance field, disc inflation), printing
 * the seed's summary and writing its three CSV files plus three pictures.
 */
@Command(name = "demo", mixinStandardHelpOptions = true,
        description = {"Runs the seed lab end to end: rasterise the obstacles, compute the signed distance field, "
                + "inflate for a disc robot, and write occupancy_grid.csv, inflated_occupancy_grid.csv, "
                + "signed_distance_field.csv (the seed's CSV format) and occupancy.png, signed_distance.png, "
                + "inflated.png into the output folder."})
final class DemoCommand implements Callable<Integer> {

    /** The seed lab's environments. */
    enum Scenario {
        /** The Python lab: 10 m x 10 m at 0.05 m, three polygons. */
        polygons,
        /** The C++/Java/MATLAB lab: 160 x 200 cells at 0.05 m, three rectangles in cell indices. */
        rectangles
    }

    /** Metric names on the command line. */
    enum Metric {
        euclidean(DistanceMetric.EUCLIDEAN), manhattan(DistanceMetric.MANHATTAN), chessboard(DistanceMetric.CHESSBOARD);

        final DistanceMetric metric;

        Metric(DistanceMetric metric) {
            this.metric = metric;
        }
    }

    static final double SEED_RESOLUTION = 0.05;

    @Spec
    private CommandSpec spec;

    @Option(names = "--scenario", defaultValue = "polygons", paramLabel = "NAME",
            description = "polygons (the seed's Python lab, default) or rectangles (the seed's C++/Java/MATLAB lab)")
    private Scenario scenario;

    @Option(names = "--metric", defaultValue = "euclidean", paramLabel = "NAME",
            description = "euclidean (exact, default), manhattan (the seed's brushfire fallback) or chessboard")
    private Metric metric;

    @Option(names = "--radius", defaultValue = "0.30", paramLabel = "METRES",
            description = "robot radius in metres (default 0.30); a cell is occupied after inflation iff sdf < radius")
    private double radius;

    @Option(names = "--out", defaultValue = "envrep-demo", paramLabel = "DIR",
            description = "output folder (default envrep-demo/), created if missing")
    private Path out;

    @Option(names = "--json", description = "print one JSON object instead of the text summary")
    private boolean json;

    @Mixin
    private Verbosity verbosity;

    @Override
    public Integer call() throws Exception {
        if (!Double.isFinite(radius) || radius < 0) {
            throw new ParameterException(spec.commandLine(),
                    "--radius: must be a finite number of metres >= 0, got " + radius);
        }
        OccupancyGrid grid = scenario == Scenario.polygons ? seedPolygons() : seedRectangles();
        SignedDistanceField sdf = SignedDistanceField.compute(grid, DistanceTransform.Options.of(metric.metric));
        OccupancyGrid inflated = DiscInflation.inflate(grid, sdf, radius);

        AtomicOutputs.prepareFolder(out, "--out");
        int ppc = 3;
        List<Path> written = new AtomicOutputs()
                .add(out.resolve("occupancy_grid.csv"), o -> SeedCsv.writeGrid(grid, text(o)))
                .add(out.resolve("inflated_occupancy_grid.csv"), o -> SeedCsv.writeGrid(inflated, text(o)))
                .add(out.resolve("signed_distance_field.csv"), o -> SeedCsv.writeField(sdf, text(o)))
                .add(out.resolve("occupancy.png"), o -> GridPictures.writePng(GridPictures.occupancy(grid, ppc), o))
                .add(out.resolve("signed_distance.png"),
                        o -> GridPictures.writePng(GridPictures.signedDistance(sdf, ppc), o))
                .add(out.resolve("inflated.png"),
                        o -> GridPictures.writePng(GridPictures.inflated(grid, inflated, ppc), o))
                .commit();

        PrintWriter stdout = spec.commandLine().getOut();
        GridGeometry g = grid.geometry();
        String note = null;
        if (metric.metric == DistanceMetric.MANHATTAN) {
            double euclidean = DiscInflation.inflate(grid, SignedDistanceField.compute(grid), radius).freeRatio();
            note = "Manhattan distance over-estimates clearance, so this inflation is not conservative "
                    + "(free ratio " + PythonFloats.repr(inflated.freeRatio()) + " against "
                    + PythonFloats.repr(euclidean) + " with the exact Euclidean metric)";
        }
        if (json) {
            Map<String, Object> o = new LinkedHashMap<>();
            o.put("scenario", scenario.name());
            o.put("metric", metric.name());
            o.put("radius", radius);
            o.put("rows", g.rows());
            o.put("cols", g.cols());
            o.put("resolution", g.resolution());
            o.put("free_ratio_original", grid.freeRatio());
            o.put("free_ratio_inflated", inflated.freeRatio());
            List<String> files = new ArrayList<>();
            written.forEach(p -> files.add(p.toString()));
            o.put("files", files);
            if (note != null) {
                o.put("note", note);
            }
            stdout.println(new ObjectMapper().writeValueAsString(o));
        } else {
            stdout.println("Scenario: " + scenario.name() + ", metric: " + metric.name() + ", radius: "
                    + PythonFloats.repr(radius) + " m, resolution: " + PythonFloats.repr(g.resolution()) + " m");
            stdout.println("Grid size (H,W): (" + g.rows() + ", " + g.cols() + ")");
            stdout.println("Free ratio (original): " + PythonFloats.repr(grid.freeRatio()));
            stdout.println("Free ratio (inflated): " + PythonFloats.repr(inflated.freeRatio()));
            if (note != null) {
                stdout.println("Note: " + note + ".");
            }
            List<String> names = new ArrayList<>();
            written.forEach(p -> names.add(p.toString()));
            stdout.println("Files written: " + String.join(", ", names));
        }
        stdout.flush();
        return 0;
    }

    private static Writer text(OutputStream o) {
        return new OutputStreamWriter(o, StandardCharsets.US_ASCII);
    }

    /**
     * The seed Python lab's grid: bounds [0, 10] x [0, 10] m at 0.05 m (200 x 200 cells, as
     * {@code np.arange(0.025, 10, 0.05)} gives) and its three polygons, rasterised as its
     * {@code rasterize_polygons} does.
     */
    static OccupancyGrid seedPolygons() {
        GeometryFactory f = new GeometryFactory();
        double[][][] polys = {
            {{2.0, 2.0}, {4.5, 2.0}, {4.5, 3.5}, {2.0, 3.5}},
            {{6.0, 6.0}, {8.5, 6.2}, {8.2, 8.0}, {6.2, 8.3}},
            {{1.0, 7.0}, {2.0, 6.0}, {3.0, 7.0}, {2.0, 8.0}},
        };
        Polygon[] polygons = new Polygon[polys.length];
        for (int i = 0; i < polys.length; i++) {
            Coordinate[] cs = new Coordinate[polys[i].length + 1];
            for (int k = 0; k < polys[i].length; k++) {
                cs[k] = new Coordinate(polys[i][k][0], polys[i][k][1]);
            }
            cs[polys[i].length] = cs[0];
            polygons[i] = f.createPolygon(cs);
        }
        Geometry obstacles = f.createMultiPolygon(polygons);
        return PolygonRasterizer.of(PolygonRasterizer.Options.SEED)
                .apply(obstacles, GridGeometry.of(200, 200, SEED_RESOLUTION));
    }

    /** The seed C++/Java/MATLAB lab's grid: 160 x 200 cells at 0.05 m, rectangles inclusive in cell indices. */
    static OccupancyGrid seedRectangles() {
        return OccupancyGrid.builder(GridGeometry.of(160, 200, SEED_RESOLUTION))
                .fillRectangle(new Cell(30, 40), new Cell(55, 100), CellState.OCCUPIED)
                .fillRectangle(new Cell(90, 120), new Cell(130, 180), CellState.OCCUPIED)
                .fillRectangle(new Cell(110, 20), new Cell(140, 45), CellState.OCCUPIED)
                .build();
    }
}
