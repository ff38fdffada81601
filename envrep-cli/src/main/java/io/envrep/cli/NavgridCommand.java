package io.envrep.cli;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.geometry.io.GeometryFiles;
import io.envrep.geometry.segment.GeometricMap;
import io.envrep.graph.io.PathPlannerNavGrid;
import java.io.IOException;
import java.io.OutputStreamWriter;
import java.io.PrintWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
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

/** {@code envrep navgrid MAP|GEOMETRY --radius R --out navgrid.json}: PathPlanner's navigation grid. */
@Command(name = "navgrid", mixinStandardHelpOptions = true,
        description = "Writes PathPlanner's navgrid.json (field_size, nodeSizeMeters, grid: true = obstacle) from a map "
                + "or from obstacle polygons and lines (.wkt, .geojson), with the robot radius applied: a node is free "
                + "only if every map cell it overlaps is free for the robot's centre, or, for obstacle geometry, if "
                + "every point of it is at least the radius from the obstacles (measured exactly). The map's world "
                + "frame is the field frame.")
final class NavgridCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "MAP|GEOMETRY", description = "a map, or obstacles as .wkt / .geojson")
    private Path input;

    @Option(names = "--radius", required = true, paramLabel = "METRES", description = "the robot radius in metres")
    private double radius;

    @Option(names = "--node-size", defaultValue = "0.2", paramLabel = "METRES",
            description = "the node size in metres (default 0.2, PathPlanner's)")
    private double nodeSize;

    @Option(names = "--field", paramLabel = "X,Y",
            description = "the field size in metres (default: from the origin to the map's far corner; required for "
                    + "geometry)")
    private String field;

    @Option(names = "--out", required = true, paramLabel = "FILE.json", description = "the navgrid.json to write")
    private Path out;

    @Mixin
    private MapInput mapInput;

    @Mixin
    private Verbosity verbosity;

    @Override
    public Integer call() {
        if (!Double.isFinite(radius) || radius < 0) {
            throw new ParameterException(spec.commandLine(), "--radius: must be finite and >= 0 m, got " + radius);
        }
        if (!(nodeSize > 0) || !Double.isFinite(nodeSize)) {
            throw new ParameterException(spec.commandLine(), "--node-size: must be finite and > 0 m, got " + nodeSize);
        }
        if (!MapFiles.extension(out).equals("json")) {
            throw new ParameterException(spec.commandLine(), "--out: expected a .json file, got '" + out + "'");
        }
        double[] size = field == null ? null : parseField();
        String ext = MapFiles.extension(input);
        PathPlannerNavGrid nav;
        List<Path> inputs;
        if (ext.equals("wkt") || ext.equals("geojson")) {
            if (size == null) {
                throw new ParameterException(spec.commandLine(), "--field X,Y is required for obstacle geometry");
            }
            Geometry g;
            try {
                // an empty geometry (what an all-free map vectorises to) leaves every node in the field free
                g = GeometryFiles.read(input, false, true);
            } catch (NoSuchFileException e) {
                throw new CliException(CliException.FAILED, input + ": no such file");
            } catch (IOException e) {
                throw new CliException(CliException.FAILED, input + ": cannot read: " + e.getMessage(), e);
            }
            GeometricMap obstacles = g.isEmpty() ? null : MapFiles.onMap(input, () -> GeometricMap.of(g));
            if (g.isEmpty()) {
                // legitimate (an all-free map vectorises to it), but a navigation grid without obstacles deserves a
                // word
                PrintWriter err = spec.commandLine().getErr();
                err.println("envrep: warning: " + input + ": no obstacles; every node inside the field is free");
                err.flush();
            } else {
                Envelope env = g.getEnvelopeInternal();
                warnOutside(env.getMinX(), env.getMinY(), env.getMaxX(), env.getMaxY(), size, "geometry",
                        "has no nodes (obstacles there still count within the radius of the field)");
            }
            // exact: a node is an obstacle if a point of its closed square is within the radius of an obstacle (or
            // touches one), or if it reaches beyond the field
            double[] extent = size;
            nav = MapFiles.onMap(input, () -> PathPlannerNavGrid.of(extent[0], extent[1], nodeSize, (row, col) -> {
                Envelope node = new Envelope(col * nodeSize, (col + 1) * nodeSize, row * nodeSize,
                        (row + 1) * nodeSize);
                if (node.getMaxX() > extent[0] + 1e-9 * nodeSize || node.getMaxY() > extent[1] + 1e-9 * nodeSize) {
                    return true;
                }
                double d = obstacles == null ? Double.POSITIVE_INFINITY : obstacles.distance(node);
                return d == 0 || d < radius;
            }));
            inputs = List.of(input);
        } else {
            MapFiles.Loaded loaded = MapFiles.read(input, mapInput);
            OccupancyGrid grid = loaded.grid();
            inputs = loaded.files();
            GridGeometry geo = grid.geometry();
            double minX = Double.POSITIVE_INFINITY;
            double minY = Double.POSITIVE_INFINITY;
            double maxX = Double.NEGATIVE_INFINITY;
            double maxY = Double.NEGATIVE_INFINITY;
            for (double[] corner : new double[][] {{0, 0}, {geo.widthMeters(), 0}, {0, geo.heightMeters()},
                {geo.widthMeters(), geo.heightMeters()}}) {
                var w = geo.gridToWorld(corner[0], corner[1]);
                minX = Math.min(minX, w.x());
                minY = Math.min(minY, w.y());
                maxX = Math.max(maxX, w.x());
                maxY = Math.max(maxY, w.y());
            }
            if (size == null) {
                if (!(maxX > 0) || !(maxY > 0)) {
                    throw new CliException(CliException.DATA, input + ": the map lies at x <= 0 or y <= 0, outside a "
                            + "PathPlanner field; give --field X,Y");
                }
                size = new double[] {maxX, maxY};
            }
            warnOutside(minX, minY, maxX, maxY, size, "map", "is left out");
            double[] extent = size;
            nav = MapFiles.onMap(input, () -> PathPlannerNavGrid.of(grid, radius, nodeSize, extent[0], extent[1]));
        }
        new AtomicOutputs().add(out, o -> {
            Writer w = new OutputStreamWriter(o, StandardCharsets.UTF_8);
            nav.write(w);
            w.flush();
        }).refuseOverwriting(inputs).commit();
        return 0;
    }

    /**
     * PathPlanner's field starts at (0, 0): says so on stderr when part of the input falls outside it (most ROS maps
     * have a negative origin), rather than leave it out silently.
     */
    private void warnOutside(double minX, double minY, double maxX, double maxY, double[] size, String what,
            String outcome) {
        double slack = 1e-9 * Math.max(1, Math.max(Math.abs(maxX), Math.abs(maxY)));
        if (minX < -slack || minY < -slack || maxX > size[0] + slack || maxY > size[1] + slack) {
            PrintWriter err = spec.commandLine().getErr();
            err.println(String.format(java.util.Locale.ROOT, "envrep: warning: %s: the %s spans x %.3f to %.3f m "
                    + "and y %.3f to %.3f m; the part outside the PathPlanner field [0, %.3f] x [0, %.3f] m %s",
                    input, what, minX, maxX, minY, maxY, size[0], size[1], outcome));
            err.flush();
        }
    }

    private double[] parseField() {
        double[] v = CommaNumbers.parse(field, 2);
        if (v != null && v[0] > 0 && v[1] > 0) {
            return v;
        }
        throw new ParameterException(spec.commandLine(), "--field: expected X,Y in metres, both > 0, got '" + field
                + "'");
    }
}
