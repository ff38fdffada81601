package io.envrep.cli;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.OccupancyValues;
import io.envrep.core.grid.Pose2D;
import io.envrep.core.io.RosMap;
import io.envrep.geometry.io.GeometryFiles;
import io.envrep.geometry.raster.PolygonRasterizer;
import io.envrep.geometry.raster.RasterRule;
import io.envrep.geometry.raster.CenterArithmetic;
import java.io.IOException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code envrep rasterize GEOMETRY --resolution R --out MAP}: obstacle polygons to an occupancy grid. */
@Command(name = "rasterize", mixinStandardHelpOptions = true,
        description = "Rasterises obstacle polygons (.wkt or .geojson) into an occupancy map: with the center rule a "
                + "cell is occupied iff its centre is inside a polygon (the seed's point_in_polygon); any and all "
                + "bracket it. The grid covers --bounds, or the geometry's envelope rounded out to whole cells.")
final class RasterizeCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "GEOMETRY", description = "obstacles, .wkt or .geojson")
    private Path geometry;

    @Option(names = "--resolution", required = true, paramLabel = "METRES", description = "metres per cell")
    private double resolution;

    @Option(names = "--bounds", paramLabel = "MINX,MINY,MAXX,MAXY",
            description = "the map's extent in metres (default: the geometry's envelope)")
    private String bounds;

    @Option(names = "--rule", defaultValue = "CENTER", paramLabel = "RULE",
            description = "which cells a polygon occupies: center (the cell centre is inside; default), any (every "
                    + "cell it touches, conservative; lines allowed) or all (cells entirely inside)")
    private RasterRule rule;

    @Option(names = "--repair", description = "repair invalid polygons (JTS GeometryFixer) instead of refusing them")
    private boolean repair;

    @Option(names = "--out", required = true, paramLabel = "MAP", description = "the map to write")
    private Path out;

    @Option(names = "--image-format", defaultValue = "PGM", paramLabel = "FORMAT",
            description = "for .yaml output: pgm (default) or png")
    private RosMap.ImageFormat imageFormat;

    @Mixin
    private Verbosity verbosity;

    @Override
    public Integer call() {
        if (!(resolution > 0) || !Double.isFinite(resolution)) {
            throw new ParameterException(spec.commandLine(), "--resolution: must be finite and > 0, got " + resolution);
        }
        double[] b = bounds == null ? null : parseBounds(bounds);
        MapFiles.requireGridOutput(out);
        Geometry g;
        try {
            // with --bounds an empty geometry (what an all-free map vectorises to) is an all-free map
            g = GeometryFiles.read(geometry, repair, b != null);
        } catch (NoSuchFileException e) {
            throw new CliException(CliException.FAILED, geometry + ": no such file");
        } catch (IOException e) {
            throw new CliException(CliException.FAILED, geometry + ": cannot read: " + e.getMessage(), e);
        }
        Envelope env = g.getEnvelopeInternal();
        if (b == null) {
            b = new double[] {env.getMinX(), env.getMinY(), env.getMaxX(), env.getMaxY()};
        } else if (!env.isNull() && !contains(b, env)) {
            throw new CliException(CliException.DATA, geometry + ": the geometry's envelope " + env
                    + " is not inside --bounds " + bounds);
        }
        // whole cells, with 1e-9 of a cell of slack so that 30.2 m at 0.05 m is 604 cells, not 605
        double colsExact = Math.ceil((b[2] - b[0]) / resolution - 1e-9);
        double rowsExact = Math.ceil((b[3] - b[1]) / resolution - 1e-9);
        if (Math.max(1, rowsExact) * Math.max(1, colsExact) > GridGeometry.MAX_CELLS) {
            throw new CliException(CliException.DATA, geometry + ": " + rowsExact + " x " + colsExact + " cells at "
                    + resolution + " m is more than " + GridGeometry.MAX_CELLS + " cells");
        }
        int cols = (int) Math.max(1, colsExact);
        int rows = (int) Math.max(1, rowsExact);
        GridGeometry frame = new GridGeometry(rows, cols, resolution, Pose2D.ofPosition(b[0], b[1]));
        Geometry shapes = g;
        OccupancyGrid grid = g.isEmpty() ? OccupancyGrid.builder(frame).fill(CellState.FREE).build()
                : MapFiles.onMap(geometry, () -> PolygonRasterizer.of(new PolygonRasterizer.Options(rule,
                        CenterArithmetic.STANDARD)).apply(shapes, frame));
        AtomicOutputs outputs = new AtomicOutputs();
        MapFiles.addGrid(outputs, out, OccupancyValues.of(grid), RosMap.Mode.TRINARY, imageFormat);
        outputs.refuseOverwriting(List.of(geometry)).commit();
        return 0;
    }

    /** Whether the bounds contain the envelope, up to a relative 1e-9 (cell corners carry rounding). */
    private static boolean contains(double[] b, Envelope env) {
        double slack = 1e-9 * Math.max(1, Math.max(Math.max(Math.abs(b[0]), Math.abs(b[2])),
                Math.max(Math.abs(b[1]), Math.abs(b[3]))));
        return env.getMinX() >= b[0] - slack && env.getMaxX() <= b[2] + slack && env.getMinY() >= b[1] - slack
                && env.getMaxY() <= b[3] + slack;
    }

    private double[] parseBounds(String text) {
        double[] v = CommaNumbers.parse(text, 4);
        if (v == null) {
            throw new ParameterException(spec.commandLine(), "--bounds: expected minx,miny,maxx,maxy as four finite "
                    + "numbers, got '" + text + "'");
        }
        if (!(v[0] < v[2] && v[1] < v[3])) {
            throw new ParameterException(spec.commandLine(), "--bounds: expected minx < maxx and miny < maxy, got '"
                    + text + "'");
        }
        return v;
    }
}
