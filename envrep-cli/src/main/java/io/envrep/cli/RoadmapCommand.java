package io.envrep.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import io.envrep.core.picture.GridPictures;
import io.envrep.graph.io.GraphExport;
import io.envrep.graph.io.Nav2RouteGeoJson;
import io.envrep.graph.roadmap.VoronoiRoadmap;
import io.envrep.graph.topology.Connection;
import io.envrep.graph.topology.TopologicalMap;
import java.io.OutputStreamWriter;
import java.io.PrintWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code envrep roadmap MAP --radius R --out GRAPH}: the pruned Voronoi roadmap of a map's free space. */
@Command(name = "roadmap", mixinStandardHelpOptions = true,
        description = "Builds the roadmap of a map for a disc robot: the pruned generalised Voronoi diagram of the free "
                + "space (cells with sdf >= R + sqrt(2)/2 cell), places at junctions and dead ends, connections with "
                + "their polyline, length and clearance. Writes .geojson (nav2_route, with polylines), .graphml, .dot "
                + "or .json (JGraphT's).")
final class RoadmapCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "MAP", description = "the map (.yaml, .npy, .csv or .json)")
    private Path map;

    @Option(names = "--radius", required = true, paramLabel = "METRES", description = "the robot radius in metres")
    private double radius;

    @Option(names = "--out", required = true, paramLabel = "GRAPH",
            description = "the graph to write: .geojson, .graphml, .dot or .json")
    private Path out;

    @Option(names = "--picture", paramLabel = "FILE.png", description = "also draw the roadmap over the map")
    private Path picture;

    @Option(names = "--min-angle", defaultValue = "120", paramLabel = "DEGREES",
            description = "a cell is medial when it sees two nearest obstacles at least this far apart (default 120)")
    private double minAngle;

    @Option(names = "--min-dead-end", paramLabel = "METRES",
            description = "prune dead ends shorter than this (default: twice the radius)")
    private Double minDeadEnd;

    @Option(names = "--json", description = "print a JSON summary: places, connections, length, build_ms")
    private boolean json;

    @Mixin
    private MapInput input;

    @Mixin
    private Verbosity verbosity;

    @Override
    public Integer call() throws Exception {
        String ext = MapFiles.extension(out);
        GraphExport.Format format = switch (ext) {
            case "geojson" -> null;
            case "graphml" -> GraphExport.Format.GRAPHML;
            case "dot" -> GraphExport.Format.DOT;
            case "json" -> GraphExport.Format.JSON;
            default -> throw new ParameterException(spec.commandLine(), "--out: expected a .geojson, .graphml, .dot "
                    + "or .json file, got '" + out + "'");
        };
        if (picture != null && !MapFiles.extension(picture).equals("png")) {
            throw new ParameterException(spec.commandLine(), "--picture: expected a .png file, got '" + picture + "'");
        }
        if (!(radius >= 0) || !Double.isFinite(radius) || minDeadEnd == null && !Double.isFinite(2 * radius)) {
            throw new ParameterException(spec.commandLine(), "--radius: must be finite and >= 0 m (and twice it, the "
                    + "default --min-dead-end, finite), got " + radius);
        }
        if (!(minAngle > 0 && minAngle <= 180)) {
            throw new ParameterException(spec.commandLine(), "--min-angle: must be in (0, 180] degrees, got "
                    + minAngle);
        }
        if (minDeadEnd != null && (!(minDeadEnd >= 0) || !Double.isFinite(minDeadEnd))) {
            throw new ParameterException(spec.commandLine(), "--min-dead-end: must be finite and >= 0 m, got "
                    + minDeadEnd);
        }
        VoronoiRoadmap.Options options = new VoronoiRoadmap.Options(radius, minAngle, minDeadEnd == null ? 2 * radius
                : minDeadEnd);
        MapFiles.Loaded loaded = MapFiles.read(map, input);
        long t0 = System.nanoTime();
        VoronoiRoadmap roadmap = VoronoiRoadmap.build(loaded.grid(), options);
        double buildMs = (System.nanoTime() - t0) / 1e6;
        TopologicalMap graph = roadmap.map();
        AtomicOutputs outputs = new AtomicOutputs();
        outputs.add(out, o -> {
            Writer w = new OutputStreamWriter(o, StandardCharsets.UTF_8);
            if (format == null) {
                Nav2RouteGeoJson.write(graph, w);
            } else {
                GraphExport.write(graph, format, w);
            }
            w.flush();
        });
        if (picture != null) {
            outputs.add(picture, o -> GridPictures.writePng(RoutePictures.draw(loaded.grid(), roadmap.freeSpace(),
                    graph, List.of()), o));
        }
        outputs.refuseOverwriting(loaded.files()).commit();
        double length = 0;
        for (Connection c : graph.graph().edgeSet()) {
            length += c.lengthMeters();
        }
        PrintWriter stdout = spec.commandLine().getOut();
        if (json) {
            Map<String, Object> o = new LinkedHashMap<>();
            o.put("places", graph.places().size());
            o.put("connections", graph.graph().edgeSet().size());
            o.put("length", length);
            o.put("build_ms", buildMs);
            stdout.println(new ObjectMapper().writeValueAsString(o));
        } else {
            stdout.println(String.format(Locale.ROOT, "roadmap: %d places, %d connections, %.2f m, built in %.0f ms",
                    graph.places().size(), graph.graph().edgeSet().size(), length, buildMs));
        }
        stdout.flush();
        return 0;
    }
}
