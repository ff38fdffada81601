package io.envrep.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import io.envrep.graph.io.Nav2RouteGeoJson;
import io.envrep.graph.topology.Place;
import io.envrep.graph.topology.Route;
import io.envrep.graph.topology.TopologicalMap;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code envrep route GRAPH.geojson --from ID --to ID}: the minimum-cost route on a nav2_route graph. */
@Command(name = "route", mixinStandardHelpOptions = true,
        description = "Finds the minimum-cost route between two places of a nav2_route GeoJSON graph (Point features "
                + "are places with an integer id, MultiLineString features directed connections with startid, endid "
                + "and an optional cost). Exit code 1 when there is no route.")
final class RouteCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "GRAPH", description = "the graph (.geojson)")
    private Path graph;

    @Option(names = "--from", required = true, paramLabel = "ID", description = "the start place id")
    private long from;

    @Option(names = "--to", required = true, paramLabel = "ID", description = "the goal place id")
    private long to;

    @Option(names = "--algorithm", defaultValue = "DIJKSTRA", paramLabel = "NAME",
            description = "dijkstra (default), a_star (Euclidean heuristic; needs weights >= lengths) or "
                    + "bidirectional_dijkstra")
    private TopologicalMap.Algorithm algorithm;

    @Option(names = "--json", description = "print one JSON object with the path (place ids) and its cost")
    private boolean json;

    @Mixin
    private Verbosity verbosity;

    @Override
    public Integer call() throws Exception {
        TopologicalMap map;
        try (Reader r = Files.newBufferedReader(graph, StandardCharsets.UTF_8)) {
            map = Nav2RouteGeoJson.read(r, graph.toString());
        } catch (NoSuchFileException e) {
            throw new CliException(CliException.FAILED, graph + ": no such file");
        } catch (IOException e) {
            throw new CliException(CliException.FAILED, graph + ": cannot read: " + e.getMessage(), e);
        }
        for (long id : new long[] {from, to}) {
            try {
                map.place(id);
            } catch (IllegalArgumentException e) {
                throw new CliException(CliException.DATA, graph + ": " + e.getMessage());
            }
        }
        Route route = map.route(from, to, algorithm);
        if (!route.found()) {
            throw new CliException(CliException.FAILED, graph + ": no route from " + from + " to " + to);
        }
        List<Long> ids = new ArrayList<>();
        for (Place p : route.places()) {
            ids.add(p.id());
        }
        PrintWriter out = spec.commandLine().getOut();
        if (json) {
            Map<String, Object> o = new LinkedHashMap<>();
            o.put("path", ids);
            o.put("cost", route.cost());
            out.println(new ObjectMapper().writeValueAsString(o));
        } else {
            out.println("route: " + ids + ", cost " + PythonFloats.repr(route.cost()));
        }
        out.flush();
        return 0;
    }
}
