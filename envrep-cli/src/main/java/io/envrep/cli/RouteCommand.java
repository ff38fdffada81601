package io.envrep.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import io.envrep.core.picture.GridPictures;
import io.envrep.graph.io.Nav2RouteGeoJson;
import io.envrep.graph.planning.HybridPlanner;
import io.envrep.graph.planning.PlannedPath;
import io.envrep.graph.roadmap.VoronoiRoadmap;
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

/**
 * {@code envrep route GRAPH.geojson --from ID --to ID}: the minimum-cost route on a nav2_route graph; {@code envrep
 * route MAP --from x,y --to x,y --radius R}: a path for a disc robot on a map.
 */
@Command(name = "route", mixinStandardHelpOptions = true,
        description = {"On a graph (.geojson, nav2_route: Point features are places with an integer id, MultiLineString "
                + "features directed connections with startid, endid and an optional cost): the minimum-cost route "
                + "between two place ids.",
            "On a map (.yaml, .npy, .csv, .json): a path for a disc robot of --radius between two world points, by "
                + "grid A*, the roadmap, or the hybrid planner (default: roadmap route, grid joins, shortcuts, pulled taut). "
                + "--queries answers many x0,y0,x1,y1 lines, one JSON object per line (a query with a bad point gets "
                + "one with its \"error\", and the command exits 3 after answering the others).",
            "Exit code 1 when there is no route (nothing is written), 3 for bad data (unknown ids, points outside the "
                + "map or in an obstacle with no free cell within --repair)."})
final class RouteCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "GRAPH|MAP", description = "a graph (.geojson) or a map")
    private Path input;

    @Option(names = "--from", paramLabel = "ID|X,Y", description = "the start: a place id, or x,y in metres on a map")
    private String from;

    @Option(names = "--to", paramLabel = "ID|X,Y", description = "the goal: a place id, or x,y in metres on a map")
    private String to;

    @Option(names = "--algorithm", paramLabel = "NAME",
            description = "graphs: dijkstra (default), a_star (Euclidean heuristic; needs weights >= lengths), "
                    + "bidirectional_dijkstra or contraction_hierarchy (which first computes the hierarchy: seconds "
                    + "on graphs of thousands of places, so it pays off only in the library, over many queries)")
    private TopologicalMap.Algorithm algorithm;

    @Option(names = "--radius", paramLabel = "METRES", description = "maps: the robot radius in metres (required)")
    private Double radius;

    @Option(names = "--planner", paramLabel = "NAME",
            description = "maps: grid (A* through cell centres), roadmap, or hybrid (default)")
    private HybridPlanner.Mode planner;

    @Option(names = "--roadmap", paramLabel = "GRAPH.geojson",
            description = "maps: reuse a roadmap written by 'envrep roadmap' (planning_ms then counts the query alone)")
    private Path roadmapFile;

    @Option(names = "--queries", paramLabel = "PAIRS.csv",
            description = "maps: answer every line x0,y0,x1,y1 of this file, one JSON object per line")
    private Path queries;

    @Option(names = "--repair", paramLabel = "METRES",
            description = "maps: move a start or goal that is not free by at most this much (default 1.0)")
    private Double repair;

    @Option(names = "--picture", paramLabel = "FILE.png", description = "maps: draw the roadmap and the path")
    private Path picture;

    @Option(names = "--json", description = "print one JSON object: for a graph {path: [ids], cost}; for a map "
            + "{path: [[x, y], ...], length, cost, clearance, planning_ms, start_moved, goal_moved}")
    private boolean json;

    @Mixin
    private MapInput mapInput;

    @Mixin
    private Verbosity verbosity;

    @Override
    public Integer call() throws Exception {
        return MapFiles.extension(input).equals("geojson") ? onGraph() : onMap();
    }

    private Integer onGraph() throws Exception {
        for (Object mapOnly : new Object[] {radius, planner, roadmapFile, queries, repair, picture}) {
            if (mapOnly != null) {
                throw new ParameterException(spec.commandLine(), "--radius, --planner, --roadmap, --queries, "
                        + "--repair and --picture are for maps; " + input + " is a graph");
            }
        }
        TopologicalMap.Algorithm algorithm = this.algorithm == null ? TopologicalMap.Algorithm.DIJKSTRA
                : this.algorithm;
        if (from == null || to == null) {
            throw new ParameterException(spec.commandLine(), "--from and --to: both place ids are required");
        }
        long fromId = parseId(from, "--from");
        long toId = parseId(to, "--to");
        TopologicalMap map = readGraph(input);
        for (long id : new long[] {fromId, toId}) {
            try {
                map.place(id);
            } catch (IllegalArgumentException e) {
                throw new CliException(CliException.DATA, input + ": " + e.getMessage());
            }
        }
        Route route;
        try {
            route = map.route(fromId, toId, algorithm);
        } catch (IllegalStateException e) {
            // the algorithm cannot answer exactly on this graph (A* with an inadmissible heuristic): the graph does
            // not suit the option, which is a data error, not "no route"
            throw new CliException(CliException.DATA, input + ": --algorithm " + algorithm.name().toLowerCase(
                    java.util.Locale.ROOT) + ": " + e.getMessage().replace("DIJKSTRA", "--algorithm dijkstra"), e);
        }
        if (!route.found()) {
            throw new CliException(CliException.FAILED, input + ": no route from " + fromId + " to " + toId);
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

    private Integer onMap() throws Exception {
        if (algorithm != null) {
            throw new ParameterException(spec.commandLine(), "--algorithm is for graphs (.geojson); on a map choose "
                    + "--planner grid|roadmap|hybrid");
        }
        HybridPlanner.Mode planner = this.planner == null ? HybridPlanner.Mode.HYBRID : this.planner;
        double repair = this.repair == null ? 1.0 : this.repair;
        if (radius == null || !Double.isFinite(radius) || radius < 0) {
            throw new ParameterException(spec.commandLine(), "--radius: a finite robot radius in metres >= 0 is "
                    + "required on a map, got " + radius);
        }
        if (!(repair >= 0) || !Double.isFinite(repair)) {
            throw new ParameterException(spec.commandLine(), "--repair: must be finite and >= 0 m, got " + repair);
        }
        if ((queries == null) == (from == null || to == null)) {
            throw new ParameterException(spec.commandLine(), "give either --from x,y and --to x,y, or --queries FILE");
        }
        if (picture != null && (queries != null || !MapFiles.extension(picture).equals("png"))) {
            throw new ParameterException(spec.commandLine(), "--picture: expected a .png file and one query");
        }
        List<double[]> pairs = new ArrayList<>();
        if (queries != null) {
            pairs = readQueries(queries);
        } else {
            double[] a = parsePoint(from, "--from");
            double[] b = parsePoint(to, "--to");
            pairs.add(new double[] {a[0], a[1], b[0], b[1]});
        }
        MapFiles.Loaded loaded = MapFiles.read(input, mapInput);
        OccupancyGrid grid = loaded.grid();
        long setup = System.nanoTime();
        HybridPlanner hybrid;
        TopologicalMap roadmap;
        if (roadmapFile != null) {
            roadmap = readGraph(roadmapFile);
            hybrid = HybridPlanner.of(grid, roadmap, new HybridPlanner.Options(radius, repair));
            setup = System.nanoTime();
        } else if (planner == HybridPlanner.Mode.GRID) {
            roadmap = TopologicalMap.undirected().build();
            hybrid = HybridPlanner.of(grid, roadmap, new HybridPlanner.Options(radius, repair));
        } else {
            VoronoiRoadmap built = VoronoiRoadmap.build(grid, VoronoiRoadmap.Options.ofRadius(radius));
            roadmap = built.map();
            hybrid = HybridPlanner.of(grid, built, repair);
        }
        double setupMs = (System.nanoTime() - setup) / 1e6;
        List<Map<String, Object>> results = new ArrayList<>();
        boolean allFound = true;
        PlannedPath last = null;
        // in a batch, a query with a bad point gets an object with its error and the others are still answered
        String firstBad = null;
        int bad = 0;
        for (int i = 0; i < pairs.size(); i++) {
            double[] q = pairs.get(i);
            long t0 = System.nanoTime();
            PlannedPath p;
            try {
                p = hybrid.plan(new WorldPoint(q[0], q[1]), new WorldPoint(q[2], q[3]), planner);
            } catch (IllegalArgumentException e) {
                if (queries == null) {
                    throw new CliException(CliException.DATA, input + ": " + e.getMessage());
                }
                firstBad = firstBad != null ? firstBad : queries + ": line " + (int) q[4] + ": " + e.getMessage();
                bad++;
                results.add(toJson(null, e.getMessage(), (System.nanoTime() - t0) / 1e6));
                continue;
            }
            double ms = (System.nanoTime() - t0) / 1e6 + (queries == null ? setupMs : 0);
            allFound &= p.found();
            last = p;
            results.add(toJson(p, null, ms));
        }
        if (picture != null && allFound) {
            PlannedPath drawn = last;
            TopologicalMap shown = planner == HybridPlanner.Mode.GRID ? null : roadmap;
            new AtomicOutputs().add(picture, o -> GridPictures.writePng(RoutePictures.draw(grid, hybrid.freeSpace(),
                    shown, drawn.points()), o)).refuseOverwriting(loaded.files()).commit();
        }
        PrintWriter out = spec.commandLine().getOut();
        ObjectMapper mapper = new ObjectMapper();
        for (Map<String, Object> r : results) {
            if (json || queries != null) {
                out.println(mapper.writeValueAsString(r));
            } else if (Boolean.TRUE.equals(r.get("found"))) {
                out.println(String.format(Locale.ROOT, "route: %d points, length %.3f m, clearance %.3f m, "
                        + "planned in %.1f ms", ((List<?>) r.get("path")).size(), (Double) r.get("length"),
                        (Double) r.get("clearance"), (Double) r.get("planning_ms")));
            }
        }
        out.flush();
        if (firstBad != null) {
            throw new CliException(CliException.DATA, firstBad + (bad > 1 ? " (and " + (bad - 1) + " more "
                    + (bad > 2 ? "queries with an \"error\" in their objects" : "query with an \"error\" in its object")
                    + ")" : ""));
        }
        if (!allFound) {
            throw new CliException(CliException.FAILED, input + ": no route"
                    + (pairs.size() > 1 ? " for some queries (their objects have found: false)" : " from " + from
                    + " to " + to));
        }
        return 0;
    }

    /** A query's JSON object: the path, or (p null) the error that kept it from being planned. */
    private static Map<String, Object> toJson(PlannedPath p, String error, double planningMs) {
        Map<String, Object> o = new LinkedHashMap<>();
        List<double[]> points = new ArrayList<>();
        boolean found = p != null && p.found();
        for (WorldPoint w : p == null ? List.<WorldPoint>of() : p.points()) {
            points.add(new double[] {w.x(), w.y()});
        }
        o.put("found", found);
        o.put("path", points);
        o.put("length", found ? p.lengthMeters() : null);
        o.put("cost", found ? p.lengthMeters() : null);
        o.put("clearance", found && Double.isFinite(p.clearanceMeters()) ? p.clearanceMeters() : null);
        o.put("planning_ms", planningMs);
        o.put("start_moved", p == null ? null : p.startMovedMeters());
        o.put("goal_moved", p == null ? null : p.goalMovedMeters());
        if (error != null) {
            o.put("error", error);
        }
        return o;
    }

    private TopologicalMap readGraph(Path file) {
        try (Reader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            return Nav2RouteGeoJson.read(r, file.toString());
        } catch (NoSuchFileException e) {
            throw new CliException(CliException.FAILED, file + ": no such file");
        } catch (IOException e) {
            throw new CliException(CliException.FAILED, file + ": cannot read: " + e.getMessage(), e);
        } catch (IllegalArgumentException e) {
            throw new CliException(CliException.DATA, e.getMessage());
        }
    }

    /** The queries of a file: x0, y0, x1, y1 and the line number, a line each. */
    private List<double[]> readQueries(Path file) {
        List<String> lines;
        try {
            lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            throw new CliException(CliException.FAILED, file + ": no such file");
        } catch (IOException e) {
            throw new CliException(CliException.FAILED, file + ": cannot read: " + e.getMessage(), e);
        }
        List<double[]> pairs = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            String line = lines.get(i).trim();
            if (line.isEmpty() || line.startsWith("#")) {
                continue;
            }
            double[] v = CommaNumbers.parse(line, 4);
            if (v == null) {
                throw new CliException(CliException.DATA, file + ": line " + (i + 1) + ": expected x0,y0,x1,y1 as "
                        + "four finite numbers, got '" + line + "'");
            }
            // the line number rides along, for messages (comments and blank lines are skipped)
            pairs.add(new double[] {v[0], v[1], v[2], v[3], i + 1});
        }
        if (pairs.isEmpty()) {
            throw new CliException(CliException.DATA, file + ": no queries (expected lines x0,y0,x1,y1)");
        }
        return pairs;
    }

    private double[] parsePoint(String text, String option) {
        double[] v = CommaNumbers.parse(text, 2);
        if (v == null) {
            throw new ParameterException(spec.commandLine(), option + ": expected x,y in metres, got '" + text + "'");
        }
        return v;
    }

    private long parseId(String text, String option) {
        try {
            return Long.parseLong(text.trim());
        } catch (NumberFormatException e) {
            throw new ParameterException(spec.commandLine(), option + ": expected an integer place id on a graph, "
                    + "got '" + text + "'");
        }
    }
}
